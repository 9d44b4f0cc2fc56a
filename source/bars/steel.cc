#include <deal.II/base/parameter_handler.h>

#include <spall/bars/steel.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>

namespace spall::bars
{
  void
  Steel::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_double (prm, "Young's modulus", 210e9, 1e9, 1e13, "Pa", "E of the steel.");
    base::declare_double (prm, "Poisson's ratio", 0.3, 0., 0.499, "-", "nu (gives the torsion modulus G).");
    base::declare_double (prm, "Density", 7850., 100., 1e5, "kg/m^3", "rho.");
    base::declare_double (prm, "Yield stress", 500e6, 1e6, 1e11, "Pa", "Initial yield stress sigma_y.");
    base::declare_double (prm, "Hardening modulus", 0., 0., 1e13, "Pa",
                          "Slope H of the stress against the plastic strain (0: perfectly plastic). From "
                          "an ultimate stress f_u reached at a strain e_u: H = (f_u - f_y) / (e_u - f_y / E).");
    base::declare_double (prm, "Rupture strain", 0., 0., 10., "-",
                          "Total tensile strain at which a fibre breaks (0: never). MODEL §3: 0.179, 0.105, 0.097 "
                          "for the CEA beam's bars.");
  }

  void
  Steel::parse_parameters (const dealii::ParameterHandler &prm, const std::string &where)
  {
    youngs_modulus = prm.get_double ("Young's modulus");
    poisson_ratio = prm.get_double ("Poisson's ratio");
    density = prm.get_double ("Density");
    yield_stress = prm.get_double ("Yield stress");
    hardening_modulus = prm.get_double ("Hardening modulus");
    const double rupture = prm.get_double ("Rupture strain");
    rupture_strain = rupture > 0. ? rupture : 1e300;
    base::check_input (rupture_strain > yield_stress / youngs_modulus,
                       where + ": entry 'Rupture strain' (" + std::to_string (rupture) +
                         ") is below the yield strain sigma_y / E = " +
                         std::to_string (yield_stress / youngs_modulus) + "; it must be above it, or 0 (never)");
  }
} // namespace spall::bars
