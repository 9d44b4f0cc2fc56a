#include <deal.II/base/parameter_handler.h>

#include <spall/base/elastic_material.h>
#include <spall/base/parameters.h>

namespace spall::base
{
  void
  ElasticMaterial::declare_parameters (dealii::ParameterHandler &prm, const std::string &what)
  {
    declare_double (prm, "Density", 2400., 1., 1e5, "kg/m^3", "Mass density rho of " + what + ".");
    declare_double (prm, "Young's modulus", 30e9, 1e3, 1e13, "Pa", "Young's modulus E of " + what + ".");
    declare_double (prm, "Poisson's ratio", 0.2, 0., 0.499, "-", "Poisson's ratio nu of " + what + ".");
  }

  void
  ElasticMaterial::parse_parameters (const dealii::ParameterHandler &prm)
  {
    density = prm.get_double ("Density");
    youngs_modulus = prm.get_double ("Young's modulus");
    poisson_ratio = prm.get_double ("Poisson's ratio");
  }
} // namespace spall::base
