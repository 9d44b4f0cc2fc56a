#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <spall/base/elastic_material.h>
#include <spall/fem/cell_shape.h>
#include <spall/fem/point_weight.h>

#include <cstdint>
#include <memory>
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
   * per cell: worthwhile() tells. Its cells are the owned and the ghost ones, in their
   * global order (global_cell_order.h), and each shape's matrix is computed on one
   * geometry all ranks agree on: K x is the same, bit for bit, for any number of ranks.
   */
  class SharedCellMatrices
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * Finds the distinct shapes (cell_shape.h) of the owned and ghost cells. With a
     * @p weight (the coupling's w_F), a cell whose Gauss points all have weight 1 keeps
     * its shape's matrix, one whose points all have 0 is left out, and every other cell
     * (the coupling band's) gets a weighted matrix of its own.
     */
    void find_shapes (const dealii::DoFHandler<3> &dofs, const PointWeight *weight = nullptr,
                      unsigned int degree = 1);
    /**
     * The shapes' element matrices (Gauss quadrature of @p degree + 1 points), each on
     * the geometry every rank takes for it, and the weighted cells' on their own
     * geometry. Collective.
     */
    void compute_matrices (const dealii::FiniteElement<3> &fe, unsigned int degree,
                           const base::ElasticMaterial &material);
    /** Cells with a weighted matrix of their own (the coupling band's). */
    std::size_t n_weighted_cells () const { return weighted_shape.size (); }
    /** Few shapes against cells: the stored matrices cost little memory. */
    bool worthwhile () const { return n_shapes () * 16 <= n_cells () || n_shapes () <= 64; }

    /**
     * y = K x on the owned dofs (y's ghosts cleared); x's ghost values need not be set.
     * Fastest with vectors of partitioner()'s layout.
     */
    void vmult (Vector &y, const Vector &x) const;

    std::size_t n_cells () const { return cell_shape.size (); }
    /** The layout of vectors vmult takes without copies: owned dofs and the ghost cells'. */
    const std::shared_ptr<const dealii::Utilities::MPI::Partitioner> &partitioner () const
    {
      return x_relevant.get_partitioner ();
    }
    std::size_t n_shapes () const { return keys.size (); }

  private:
    unsigned int dofs_per_cell = 0;
    /** The shapes' element matrices, each n × n, symmetric, column after column. */
    std::vector<double> matrices;
    std::vector<std::uint32_t> cell_shape;
    /** dofs_per_cell local indices per cell, in the element matrix's order. */
    std::vector<std::uint32_t> cell_dofs;
    /**
     * The weighted cells: their matrices (as matrices, one "shape" each), shape numbers
     * 0, 1, ... and dofs, and until compute_matrices their cells and Gauss weights.
     */
    std::vector<double> weighted_matrices;
    std::vector<std::uint32_t> weighted_shape, weighted_cell_dofs;
    std::vector<dealii::DoFHandler<3>::active_cell_iterator> weighted_cells;
    std::vector<std::vector<double>> weighted_gauss;
    /** Each shape's key and the smallest vertex offsets of this rank's cells of it. */
    std::vector<CellShapeKey> keys;
    std::vector<VertexOffsets> smallest_offsets;
    /** x and K x over the owned dofs and the ghost cells' (scratch of vmult). */
    mutable Vector x_relevant, y_relevant;
  };
} // namespace spall::fem
