#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/dem/cohesive_law_settings.h>

#include <cmath>

namespace spall::dem
{
  void
  declare_cohesive_law_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_double (prm, "Tensile strength", 3e6, 1., 1e10, "Pa",
                          "Local tensile strength T: a link softens beyond F_N = -S T.");
    base::declare_double (prm, "Cohesion", 6e6, 0., 1e10, "Pa",
                          "Local cohesion C0 of the Mohr-Coulomb shear limit F_N tan(phi_i) + S C0.");
    base::declare_double (prm, "Internal friction angle", 15., 0., 80., "deg", "phi_i.");
    base::declare_double (prm, "Softening coefficient", 10., 1e-3, 1e3, "-",
                          "zeta: softening slope K_N / zeta; rupture at (1 + zeta) S T / K_N of "
                          "elongation.");
    base::declare_bool (prm, "Cohesion follows damage", false,
                        "Scale C0 by (1 - damage) while the normal part softens (the thesis "
                        "keeps it until rupture).");
    base::declare_double (prm, "Reference radius", 0., 0., 1e3, "m",
                          "Mean DE radius at which 'Softening coefficient' was identified; "
                          "when set, zeta is rescaled to this assembly's mean radius so as "
                          "to keep the fracture energy (MODEL 2.3, eq. 2.12). 0: no rescaling.");
  }

  CohesiveStrength
  parse_cohesive_law_parameters (dealii::ParameterHandler &prm, const double mean_radius, const std::string &where)
  {
    CohesiveStrength s;
    s.tensile_strength = prm.get_double ("Tensile strength");
    s.cohesion = prm.get_double ("Cohesion");
    s.tan_friction = std::tan (prm.get_double ("Internal friction angle") * M_PI / 180.);
    s.softening = prm.get_double ("Softening coefficient");
    s.cohesion_follows_damage = prm.get_bool ("Cohesion follows damage");
    const double reference = prm.get_double ("Reference radius");
    if (reference > 0.)
      {
        const double zeta = rescaled_softening (s.softening, reference, mean_radius);
        base::check_input (zeta > 0., where + ", entry 'Reference radius': with zeta = " +
                                        base::exact_text (s.softening) + " at a mean radius of " +
                                        base::exact_text (reference) + " m, this assembly (mean radius " +
                                        base::exact_text (mean_radius) +
                                        " m) would need zeta <= 0: its DEs are too coarse for that fracture energy");
        s.softening = zeta;
      }
    return s;
  }

  void
  declare_strain_rate_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_double (prm, "Rate exponent", 0.033, 0., 0.2, "-",
                          "delta of the CEB formula for the dynamic increase factor of T: "
                          "0.033 (Hentz); the thesis used 0.026 for Meppen II-4.");
    base::declare_double (prm, "Filter frequency", 1e5, 1., 1e12, "Hz",
                          "Cut-off frequency of the low-pass filter on the link strain rate "
                          "(the rate is noisy under shocks).");
    base::declare_double (prm, "Shear factor cap", 2., 1., 100., "-",
                          "Largest dynamic increase factor on the cohesion C0 (Erzar & "
                          "Forquin 2014).");
  }

  StrainRateEffect
  parse_strain_rate_parameters (dealii::ParameterHandler &prm)
  {
    StrainRateEffect r;
    r.exponent = prm.get_double ("Rate exponent");
    r.filter_frequency = prm.get_double ("Filter frequency");
    r.shear_cap = prm.get_double ("Shear factor cap");
    return r;
  }

  void
  declare_rolling_resistance_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_double (prm, "Stiffness coefficient", 1., 0., 1e3, "-",
                          "beta_r: rolling stiffness beta_r K_S R_I R_J.");
    base::declare_double (prm, "Plastic coefficient", 0.5, 0., 1e3, "-",
                          "eta_r: the rolling moment is capped at eta_r |F_N| min(R_I, R_J).");
  }

  RollingResistance
  parse_rolling_resistance_parameters (dealii::ParameterHandler &prm)
  {
    RollingResistance r;
    r.stiffness_coefficient = prm.get_double ("Stiffness coefficient");
    r.plastic_coefficient = prm.get_double ("Plastic coefficient");
    return r;
  }
} // namespace spall::dem
