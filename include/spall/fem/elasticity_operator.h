#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <spall/base/elastic_material.h>
#include <spall/fem/shared_cell_matrices.h>

namespace spall::fem
{
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

  /**
   * The stiffness action y = K x of small-strain isotropic elasticity on a vector-valued
   * FE_Q(degree) space, degree + 1 Gauss points per direction, in one of two ways:
   * - matrix-free (deal.II MatrixFree / FEEvaluation, sum factorisation): stress
   *   sigma = lambda tr(eps) I + 2 mu eps from eps = sym(grad x) at each quadrature
   *   point, tested with sym(grad v); nothing stored but the geometry;
   * - assembled: a Trilinos sparse matrix (element_stiffness_matrix), built once;
   * - cell matrices: element by element, one stored matrix per distinct cell shape
   *   (SharedCellMatrices), for meshes of few shapes (boxes, extrusions).
   * All give the same K x to round-off. Which is fastest depends on the degree, the
   * mesh and the SIMD width deal.II was built with (bench/fem, doc/performance.md):
   * `auto` takes cell matrices where the mesh has few shapes (on every rank), and
   * otherwise the assembled matrix for FE_Q(1) and matrix-free for FE_Q(2).
   */
  class ElasticityOperator
  {
  public:
    enum class Kind
    {
      automatic,
      matrix_free,
      assembled,
      cell_matrices
    };

    /**
     * With @p weight (the DEM–FE coupling's w_F, kept by the caller) the energy density
     * is weighted at the Gauss points: cell matrices and the assembled matrix take it;
     * matrix-free does not yet, and `auto` then takes the assembled matrix.
     */
    void reinit (const dealii::DoFHandler<3> &dofs, unsigned int degree, const base::ElasticMaterial &material,
                 Kind kind = Kind::automatic, const PointWeight *weight = nullptr);
    /** What reinit chose. */
    Kind kind () const { return chosen; }

    /** y = K x; @p x must have its ghost values up to date (it is read only). */
    void vmult (Vector &y, const Vector &x) const;

    /** A vector with this operator's parallel layout (owned and ghost dofs). */
    void
    initialize_vector (Vector &v) const
    {
      if (chosen == Kind::cell_matrices)
        v.reinit (cell_matrices.partitioner ());
      else
        data.initialize_dof_vector (v);
    }

    const dealii::MatrixFree<3, double> &matrix_free () const { return data; }

  private:
    template <int degree>
    void cell_loop (const dealii::MatrixFree<3, double> &data, Vector &y, const Vector &x,
                    const std::pair<unsigned int, unsigned int> &cells) const;

    void assemble (const dealii::DoFHandler<3> &dofs, const base::ElasticMaterial &material,
                   const PointWeight *weight);

    dealii::MappingQ1<3> mapping;
    dealii::MatrixFree<3, double> data;
    dealii::TrilinosWrappers::SparseMatrix matrix;
    SharedCellMatrices cell_matrices;
    Kind chosen = Kind::matrix_free;
    dealii::AffineConstraints<double> no_constraints;
    unsigned int degree = 1;
    double lambda = 0., mu = 0.;
  };
} // namespace spall::fem
