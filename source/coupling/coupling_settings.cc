#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/coupling/coupling_settings.h>

#include <sstream>

namespace spall::coupling
{
  void
  CouplingSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Coupling");
    base::declare_string (prm, "Band width", "4 diameters",
                          "Width W of the overlap band inside the DEM zone, along the zone's surface shared with "
                          "the rest of the mesh: a length in m ('0.04') or in mean DE diameters ('4 diameters'). "
                          "At least 2 diameters; W >= max(2 h, 4 d) keeps reflections below 0.15 % for waves "
                          "longer than max(5 h, 8 d) (COUPLING §3, doc/coupling.md).");
    base::declare_choice (prm, "Weights", "linear", "linear|cubic|constant",
                          "The DEs' share w_D across the band, s from 0 at its DE side to 1 at the zone's "
                          "surface: linear 1 - s, cubic 1 - 3 s^2 + 2 s^3, or constant 1/2 (reflects more: "
                          "for comparison only).");
    base::declare_choice (prm, "Multipliers", "exact", "exact|lumped",
                          "exact: the band's velocities from the condensed system (M_F + N^T M_D N) V = M_F V* + "
                          "N^T M_D v*, solved to round-off ('Band solver'); lumped: that system's rows summed "
                          "into its diagonal (cheaper; loses 1-13 % of a pulse's energy, COUPLING §2).");
    base::declare_choice (prm, "Band solver", "factorization", "factorization|cg",
                          "How 'Multipliers = exact' solves: a Cholesky factor of the band's system made once "
                          "(its size in the log and the summary), or conjugate gradients every step (no factor "
                          "to hold: for bands whose factor would not fit in memory).");
    base::declare_double (prm, "Mass floor", 1e-3, 1e-6, 0.1, "-",
                          "epsilon: a band DE's mass is max(w, epsilon) m, a node's max(sum w_F dm, epsilon M).");
    base::declare_double (prm, "Solver tolerance", 1e-13, 1e-16, 1e-6, "-",
                          "Relative residual at which the conjugate gradients of 'Band solver = cg' stop.");
    base::declare_double (prm, "Band breakage warning", 0.01, 0., 1., "-",
                          "Fraction of the band's cohesive links broken at which the run is warned: DEs in the "
                          "band follow the FE field, so no crack can open there (COUPLING §4).");
    base::declare_double (prm, "Band breakage stop", 0.05, 0., 1., "-",
                          "Fraction of the band's links broken at which the run stops: move the band away from "
                          "the damage (a larger DEM zone) or make it wider.");
    base::declare_double (prm, "Material mismatch warning", 0.2, 0., 10., "-",
                          "Relative difference of Young's modulus or density between the DEs' concrete and the "
                          "solid above which set-up warns (a 20 % mismatch reflects about 0.1 %, COUPLING §3).");
    prm.leave_subsection ();
  }

  namespace
  {
    /** "0.04" (m) or "4 diameters". */
    void
    parse_width (const std::string &text, double &width, bool &in_diameters, const std::string &where)
    {
      std::istringstream in (text);
      std::string unit, rest;
      const bool number = static_cast<bool> (in >> width);
      in >> unit >> rest;
      in_diameters = unit == "diameters" || unit == "diameter" || unit == "d";
      base::check_input (number && (unit.empty () || unit == "m" || in_diameters) && rest.empty () && width > 0.,
                         where + ", entry 'Band width': '" + text +
                           "' is not a positive length in m ('0.04') or in DE diameters ('4 diameters')");
    }
  } // namespace

  void
  CouplingSettings::parse_parameters (dealii::ParameterHandler &prm, const std::string &where)
  {
    prm.enter_subsection ("Coupling");
    parse_width (prm.get ("Band width"), width, width_in_diameters, where);
    const std::string w = prm.get ("Weights");
    weights = w == "linear" ? WeightShape::linear : w == "cubic" ? WeightShape::cubic : WeightShape::constant;
    multipliers = prm.get ("Multipliers") == "exact" ? MultiplierSolve::exact : MultiplierSolve::lumped;
    solver = prm.get ("Band solver") == "cg" ? BandSolver::conjugate_gradients : BandSolver::factorization;
    mass_floor = prm.get_double ("Mass floor");
    solver_tolerance = prm.get_double ("Solver tolerance");
    breakage_warning = prm.get_double ("Band breakage warning");
    breakage_stop = prm.get_double ("Band breakage stop");
    mismatch_warning = prm.get_double ("Material mismatch warning");
    base::check_input (breakage_warning <= breakage_stop,
                       where + ": 'Band breakage warning' (" + prm.get ("Band breakage warning") +
                         ") must not exceed 'Band breakage stop' (" + prm.get ("Band breakage stop") + ")");
    prm.leave_subsection ();
  }
} // namespace spall::coupling
