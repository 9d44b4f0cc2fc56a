#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/bond/bond_settings.h>

#include <sstream>

namespace spall::bond
{
  namespace
  {
    /** "u1:tau1, u2:tau2, ..." [m:Pa]. */
    std::vector<BondSlipPoint>
    parse_points (const std::string &text, const std::string &where)
    {
      std::vector<BondSlipPoint> points;
      std::istringstream in (text);
      std::string item;
      while (std::getline (in, item, ','))
        {
          const auto colon = item.find (':');
          BondSlipPoint point;
          std::size_t used_slip = 0, used_stress = 0;
          try
            {
              base::check_input (colon != std::string::npos, "");
              point.slip = std::stod (item.substr (0, colon), &used_slip);
              point.stress = std::stod (item.substr (colon + 1), &used_stress);
            }
          catch (const std::exception &)
            {
              throw base::InputError (where + ", entry 'Bond-slip points': '" + item +
                                      "' is not 'slip:stress' (m:Pa), e.g. '0.05e-3:3.6e6, 1e-3:15e6'");
            }
          points.push_back (point);
        }
      return points;
    }
  } // namespace

  void
  BondSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Bond");
    base::declare_double (prm, "Young's modulus", 30e9, 1e6, 1e12, "Pa",
                          "Concrete modulus E of the normal spring: K_N = E pi R^2 / h0 (CEA beam: 30 GPa).");
    base::declare_double (prm, "Tensile strength", 6e6, 1e3, 1e10, "Pa",
                          "T_N: the normal spring softens beyond T_N pi R^2 (CEA beam: 6 MPa).");
    base::declare_double (prm, "Softening", 10., 1e-3, 1e6, "-",
                          "zeta: softening slope K_N / zeta, rupture at (1 + zeta) times the elastic limit.");
    base::declare_double (prm, "Compressive strength", 0., 0., 1e12, "Pa",
                          "C_N, perfectly plastic limit of the normal spring in compression (0: elastic).");
    base::declare_choice (prm, "Bond-slip law", "fib", "fib|points",
                          "The tangential law: the fib Model Code 2010 curve of 'Concrete mean strength', or "
                          "the curve through 'Bond-slip points'.");
    base::declare_double (prm, "Concrete mean strength", 38e6, 1e6, 2e8, "Pa",
                          "f_cm of the fib curve: tau_max = 2.5 sqrt(f_cm [MPa]) MPa (good bond).");
    base::declare_double (prm, "Clear rib spacing", 10e-3, 1e-4, 0.1, "m", "s3 of the fib curve.");
    base::declare_string (prm, "Bond-slip points", "",
                          "slip:stress pairs [m:Pa], slips increasing: the first point is elastic (K_S = tau_1 "
                          "pi R^2 / u_1), the last stress the residual friction, e.g. "
                          "'0.05e-3:3.6e6, 1e-3:15.4e6, 2e-3:15.4e6, 10e-3:6.2e6'.");
    base::declare_double (prm, "Creation factor", 0., 0., 100., "-",
                          "lambda_a: a DE is bonded to a bar it projects on within lambda_a R_a of its axis (0: "
                          "thesis eq. 3.11, lambda_a = 3.2 sqrt(R_min / R_a)).");
    base::declare_choice (prm, "Bond surface", "DE section", "DE section|bar surface",
                          "The interaction surface S_int of a link, which both springs and strengths scale "
                          "with: pi R^2 of its DE (MODEL 4), or its share of the bar's surface pi d l, in "
                          "proportion to pi R^2 (the bond force per length is then pi d tau at any DE size).");
    base::declare_double (prm, "Damping ratio", 0., 0., 1., "-",
                          "Viscous damping ratio xi of both springs (thesis §3.4.5.4: 1 % typical; 0: none).");
    base::declare_bool (prm, "Write links", true,
                        "Write the links at every frame (bond_*.pvtu): a line from each DE to its anchor "
                        "on the bar, with its slip, opening, forces and state.");
    prm.leave_subsection ();
  }

  void
  BondSettings::parse_parameters (dealii::ParameterHandler &prm, const std::string &where)
  {
    prm.enter_subsection ("Bond");
    normal.young_modulus = prm.get_double ("Young's modulus");
    normal.tensile_strength = prm.get_double ("Tensile strength");
    normal.softening = prm.get_double ("Softening");
    const double c_n = prm.get_double ("Compressive strength");
    if (c_n > 0.)
      normal.compressive_strength = c_n;
    try
      {
        if (prm.get ("Bond-slip law") == "fib")
          curve = fib_model_code_2010_curve (prm.get_double ("Concrete mean strength"),
                                             prm.get_double ("Clear rib spacing"));
        else
          curve = BondSlipCurve (parse_points (prm.get ("Bond-slip points"), where));
      }
    catch (const std::invalid_argument &error)
      {
        throw base::InputError (where + ", entry 'Bond-slip points': " + error.what ());
      }
    const double factor = prm.get_double ("Creation factor");
    if (factor > 0.)
      creation_factor = factor;
    share_bar_surface = prm.get ("Bond surface") == "bar surface";
    damping_ratio = prm.get_double ("Damping ratio");
    write_links = prm.get_bool ("Write links");
    prm.leave_subsection ();
  }
} // namespace spall::bond
