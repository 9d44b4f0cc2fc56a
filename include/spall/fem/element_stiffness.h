#pragma once

#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>

#include <spall/base/elastic_material.h>

namespace spall::fem
{
  /**
   * The stiffness matrix of one cell of vector FE_Q elements for small-strain isotropic
   * elasticity, K_ij = ∫ lambda div(phi_i) div(phi_j) + 2 mu eps(phi_i) : eps(phi_j),
   * from @p values reinitialised on the cell (gradients and JxW). With phi_i = N_i e_c
   * this is lambda g_i[c_i] g_j[c_j] + mu (delta_{c_i c_j} g_i.g_j + g_i[c_j] g_j[c_i]).
   */
  void element_stiffness_matrix (const dealii::FEValues<3> &values, const base::ElasticMaterial &material,
                                 dealii::FullMatrix<double> &k);
} // namespace spall::fem
