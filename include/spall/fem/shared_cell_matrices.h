#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <spall/base/elastic_material.h>

#include <cstdint>
#include <vector>

namespace spall::fem
{
  /**
   * y = K x element by element, with one stored element stiffness matrix per distinct
   * cell shape: cells that are translates of one another (a box mesh, the layers of an
   * extruded one) share it. Per cell it keeps only its shape's number and its dofs'
   * local indices (about 100 bytes for FE_Q(1), against some 3 kB per dof for an
   * assembled matrix), and y += K_e x_e runs from cache, column by column so that the
   * compiler vectorises it. On a mesh whose cells all differ it would store a matrix
   * per cell: worthwhile() tells.
   */
  class SharedCellMatrices
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * Finds the distinct shapes of the locally owned cells and their element matrices
     * (Gauss quadrature of @p degree + 1 points). @p layout gives the local numbering
     * (owned and ghost dofs) of the vectors vmult will see.
     */
    void reinit (const dealii::DoFHandler<3> &dofs, unsigned int degree, const base::ElasticMaterial &material,
                 const Vector &layout);
    /** Few shapes against cells: the stored matrices cost little memory. */
    bool worthwhile () const { return n_shapes () * 16 <= n_cells () || n_shapes () <= 64; }

    /** y = K x; updates x's ghost values if they are not, and compresses y. */
    void vmult (Vector &y, const Vector &x) const;

    std::size_t n_cells () const { return cell_shape.size (); }
    std::size_t n_shapes () const { return dofs_per_cell == 0 ? 0 : matrices.size () / (dofs_per_cell * dofs_per_cell); }

  private:
    unsigned int dofs_per_cell = 0;
    /** The shapes' element matrices, each n × n, symmetric, column after column. */
    std::vector<double> matrices;
    std::vector<std::uint32_t> cell_shape;
    /** dofs_per_cell local indices per cell, in the element matrix's order. */
    std::vector<std::uint32_t> cell_dofs;
  };
} // namespace spall::fem
