#pragma once

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <spall/fem/elastic_material.h>

namespace spall::fem
{
  using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

  /**
   * The stiffness action y = K x of small-strain isotropic elasticity on a vector-valued
   * FE_Q(degree) space, matrix-free (deal.II MatrixFree / FEEvaluation, sum
   * factorisation with degree + 1 Gauss points per direction): stress
   * sigma = lambda tr(eps) I + 2 mu eps from eps = sym(grad x) at each quadrature point,
   * tested with sym(grad v). Nothing is assembled; the cost per step is a few passes
   * over the cells.
   */
  class ElasticityOperator
  {
  public:
    void reinit (const dealii::DoFHandler<3> &dofs, unsigned int degree, const ElasticMaterial &material);

    /** y = K x; @p x must have its ghost values up to date (it is read only). */
    void vmult (Vector &y, const Vector &x) const;

    /** A vector with this operator's parallel layout (owned and ghost dofs). */
    void initialize_vector (Vector &v) const { data.initialize_dof_vector (v); }

    const dealii::MatrixFree<3, double> &matrix_free () const { return data; }

  private:
    template <int degree>
    void cell_loop (const dealii::MatrixFree<3, double> &data, Vector &y, const Vector &x,
                    const std::pair<unsigned int, unsigned int> &cells) const;

    dealii::MappingQ1<3> mapping;
    dealii::MatrixFree<3, double> data;
    dealii::AffineConstraints<double> no_constraints;
    unsigned int degree = 1;
    double lambda = 0., mu = 0.;
  };
} // namespace spall::fem
