#pragma once

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <spall/base/elastic_material.h>

#include <vector>

namespace spall::fem
{
  /**
   * The stiffness matrix of one cell of vector FE_Q elements for small-strain isotropic
   * elasticity, K_ij = ∫ lambda div(phi_i) div(phi_j) + 2 mu eps(phi_i) : eps(phi_j),
   * from @p values reinitialised on the cell (gradients and JxW). With phi_i = N_i e_c
   * this is lambda g_i[c_i] g_j[c_j] + mu (delta_{c_i c_j} g_i.g_j + g_i[c_j] g_j[c_i]).
   * With @p weights (one per quadrature point: the DEM–FE coupling's w_F) each point's
   * term is multiplied by its weight.
   */
  void element_stiffness_matrix (const dealii::FEValues<3> &values, const base::ElasticMaterial &material,
                                 dealii::FullMatrix<double> &k, const std::vector<double> *weights = nullptr);
} // namespace spall::fem
