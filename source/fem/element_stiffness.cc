#include <spall/fem/element_stiffness.h>

namespace spall::fem
{
  void
  element_stiffness_matrix (const dealii::FEValues<3> &values, const base::ElasticMaterial &material,
                            dealii::FullMatrix<double> &k, const std::vector<double> *weights)
  {
    const auto &fe = values.get_fe ();
    const unsigned int n = fe.n_dofs_per_cell ();
    const double lambda = material.lame_lambda (), mu = material.shear_modulus ();
    k.reinit (n, n);
    for (unsigned int i = 0; i < n; ++i)
      {
        const unsigned int ci = fe.system_to_component_index (i).first;
        for (unsigned int j = 0; j < n; ++j)
          {
            const unsigned int cj = fe.system_to_component_index (j).first;
            double sum = 0.;
            for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
              {
                const auto gi = values.shape_grad (i, q), gj = values.shape_grad (j, q);
                const double dx = weights ? (*weights)[q] * values.JxW (q) : values.JxW (q);
                sum += (lambda * gi[ci] * gj[cj] + mu * ((ci == cj ? gi * gj : 0.) + gi[cj] * gj[ci])) * dx;
              }
            k (i, j) = sum;
          }
      }
  }
} // namespace spall::fem
