#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/base/mpi.h>
#include <deal.II/matrix_free/fe_evaluation.h>

#include <spall/base/exceptions.h>
#include <spall/fem/elasticity_operator.h>
#include <spall/fem/element_stiffness.h>
#include <spall/fem/ghost_traffic.h>

#include <stdexcept>

namespace spall::fem
{
  void
  ElasticityOperator::reinit (const dealii::DoFHandler<3> &dofs, const unsigned int fe_degree,
                              const base::ElasticMaterial &material, const Kind kind, const PointWeight *weight)
  {
    degree = fe_degree;
    chosen = kind != Kind::automatic ? kind : Kind::cell_matrices;
    base::check_input (!weight || chosen != Kind::matrix_free,
                       "subsection 'Solid', entry 'Operator': matrix-free does not take the weights of a DEM-FE "
                       "coupling or of a 'Region' with void cells yet; choose 'auto', 'assembled' or 'cell matrices'");
    lambda = material.lame_lambda ();
    mu = material.shear_modulus ();
    no_constraints.clear ();
    no_constraints.close ();
    typename dealii::MatrixFree<3, double>::AdditionalData settings;
    settings.tasks_parallel_scheme = dealii::MatrixFree<3, double>::AdditionalData::none;
    settings.mapping_update_flags = dealii::update_gradients | dealii::update_JxW_values;
    // The MatrixFree object also sets the vectors' parallel layout for both kinds.
    data.reinit (mapping, dofs, no_constraints, dealii::QGauss<1> (degree + 1), settings);
    if (chosen == Kind::cell_matrices)
      {
        cell_matrices.find_shapes (dofs, weight, degree);
        // Every rank takes the same kind (assembling is collective).
        const bool everywhere =
          dealii::Utilities::MPI::min (cell_matrices.worthwhile () ? 1 : 0, dofs.get_communicator ()) == 1;
        if (kind == Kind::automatic && !everywhere)
          {
            cell_matrices = SharedCellMatrices ();
            chosen = degree == 1 || weight ? Kind::assembled : Kind::matrix_free;
          }
        else
          cell_matrices.compute_matrices (dofs.get_fe (), degree, material);
      }
    if (chosen == Kind::assembled)
      assemble (dofs, material, weight);
  }

  void
  ElasticityOperator::assemble (const dealii::DoFHandler<3> &dofs, const base::ElasticMaterial &material,
                                const PointWeight *weight)
  {
    const dealii::IndexSet &owned = dofs.locally_owned_dofs ();
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs (dofs, relevant);
    dealii::DynamicSparsityPattern pattern (relevant);
    dealii::DoFTools::make_sparsity_pattern (dofs, pattern);
    dealii::SparsityTools::distribute_sparsity_pattern (pattern, owned, dofs.get_communicator (), relevant);
    matrix.reinit (owned, owned, pattern, dofs.get_communicator ());
    const dealii::QGauss<3> gauss (degree + 1);
    dealii::FEValues<3> values (mapping, dofs.get_fe (), gauss, dealii::update_gradients | dealii::update_JxW_values);
    dealii::FullMatrix<double> cell_matrix;
    std::vector<dealii::types::global_dof_index> indices (dofs.get_fe ().n_dofs_per_cell ());
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          values.reinit (cell);
          std::vector<double> w;
          if (weight)
            {
              w = quadrature_weights (cell, gauss, *weight);
              if (all_equal (w, 0.))
                continue; // the DEM core
            }
          element_stiffness_matrix (values, material, cell_matrix, weight ? &w : nullptr);
          cell->get_dof_indices (indices);
          matrix.add (indices, cell_matrix);
        }
    matrix.compress (dealii::VectorOperation::add);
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
    if (chosen == Kind::assembled)
      {
        // Trilinos imports x's ghost columns: about one ghost update.
        count_ghost_update (*x.get_partitioner ());
        matrix.vmult (y, x);
        return;
      }
    if (chosen == Kind::cell_matrices)
      {
        cell_matrices.vmult (y, x);
        return;
      }
    // MatrixFree updates x's ghosts and compresses y.
    count_ghost_update (*x.get_partitioner ());
    count_compress (*y.get_partitioner ());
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
