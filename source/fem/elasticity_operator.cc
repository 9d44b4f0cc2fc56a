#include <deal.II/fe/mapping_q1.h>
#include <deal.II/matrix_free/fe_evaluation.h>

#include <spall/fem/elasticity_operator.h>

#include <stdexcept>

namespace spall::fem
{
  void
  ElasticityOperator::reinit (const dealii::DoFHandler<3> &dofs, const unsigned int fe_degree,
                              const ElasticMaterial &material)
  {
    degree = fe_degree;
    lambda = material.lame_lambda ();
    mu = material.shear_modulus ();
    no_constraints.clear ();
    no_constraints.close ();
    typename dealii::MatrixFree<3, double>::AdditionalData settings;
    settings.tasks_parallel_scheme = dealii::MatrixFree<3, double>::AdditionalData::none;
    settings.mapping_update_flags = dealii::update_gradients | dealii::update_JxW_values;
    data.reinit (mapping, dofs, no_constraints, dealii::QGauss<1> (degree + 1), settings);
  }

  template <int fe_degree>
  void
  ElasticityOperator::cell_loop (const dealii::MatrixFree<3, double> &matrix_free, Vector &y, const Vector &x,
                                 const std::pair<unsigned int, unsigned int> &cells) const
  {
    dealii::FEEvaluation<3, fe_degree, fe_degree + 1, 3, double> phi (matrix_free);
    for (unsigned int cell = cells.first; cell < cells.second; ++cell)
      {
        phi.reinit (cell);
        phi.gather_evaluate (x, dealii::EvaluationFlags::gradients);
        for (unsigned int q = 0; q < phi.n_q_points; ++q)
          {
            const auto strain = phi.get_symmetric_gradient (q);
            auto stress = (2. * mu) * strain;
            const auto volumetric = lambda * dealii::trace (strain);
            for (unsigned int d = 0; d < 3; ++d)
              stress[d][d] += volumetric;
            phi.submit_symmetric_gradient (stress, q);
          }
        phi.integrate_scatter (dealii::EvaluationFlags::gradients, y);
      }
  }

  void
  ElasticityOperator::vmult (Vector &y, const Vector &x) const
  {
    switch (degree)
      {
        case 1:
          data.cell_loop (&ElasticityOperator::cell_loop<1>, this, y, x, true);
          break;
        case 2:
          data.cell_loop (&ElasticityOperator::cell_loop<2>, this, y, x, true);
          break;
        default:
          throw std::logic_error ("ElasticityOperator: degree 1 or 2 only");
      }
  }
} // namespace spall::fem
