// One piece of a shell: its geometry and section (shell_piece.h).
#include <deal.II/base/parameter_handler.h>

#include <spall/base/elastic_material.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/fem/shell_piece.h>

namespace spall::fem
{
  void
  ShellPiece::declare_parameters (dealii::ParameterHandler &prm)
  {
    ShellGeometry::declare_parameters (prm);
    base::declare_double (prm, "Thickness", 0.01, 0., 1e3, "m", "The shell's thickness (at the start).");
    prm.declare_entry ("Density", "7850", dealii::Patterns::Double (1e-3, 1e6), "[kg/m^3] Density of the piece.");
    prm.declare_entry ("Young's modulus", "210e9", dealii::Patterns::Double (1., 1e13), "[Pa] Young's modulus.");
    prm.declare_entry ("Poisson's ratio", "0.3", dealii::Patterns::Double (-0.99, 0.499), "[-] Poisson's ratio.");
    base::declare_integer (prm, "Points through thickness", 3, 2, 5,
                           "Gauss points through the thickness (2 integrates elastic bending exactly).");
    base::declare_double (prm, "Hourglass coefficient", 0.05, 0., 0.5, "-",
                          "r of the stiffness-form hourglass control of the membrane and bending modes (the "
                          "transverse one has the stiffness of its shear).");
    base::declare_double (prm, "Yield stress", 0., 0., 1e10, "Pa",
                          "sigma_0 of J2 plasticity in plane stress (0: elastic).");
    base::declare_double (prm, "Hardening modulus", 0., 0., 1e12, "Pa",
                          "H of the linear isotropic hardening: sigma_y = sigma_0 + H eps_p.");
    base::declare_double (prm, "Cowper-Symonds D", 0., 0., 1e12, "1/s",
                          "D of the rate factor 1 + (rate / D)^(1/q) on sigma_y (0: none; mild steel 40.4).");
    base::declare_double (prm, "Cowper-Symonds q", 5., 0.1, 100., "-", "q of the rate factor (mild steel 5).");
    base::declare_double (prm, "Drilling coefficient", 0.05, 0., 1., "-",
                          "delta of the drilling springs delta G t A that hold each node's rotation about the normal "
                          "to the cell's in-plane spin (0: free, as plain Belytschko-Lin-Tsay).");
  }

  void
  ShellPiece::parse_parameters (const dealii::ParameterHandler &prm, const std::string &at, const std::string &scene_file)
  {
    where = at;
    geometry.parse_parameters (prm, where, scene_file);
    section.thickness = prm.get_double ("Thickness");
    section.density = prm.get_double ("Density");
    section.youngs_modulus = prm.get_double ("Young's modulus");
    section.poisson_ratio = prm.get_double ("Poisson's ratio");
    section.n_points = static_cast<unsigned int> (prm.get_integer ("Points through thickness"));
    section.hourglass = prm.get_double ("Hourglass coefficient");
    section.drilling = prm.get_double ("Drilling coefficient");
    section.yield_stress = prm.get_double ("Yield stress");
    section.hardening_modulus = prm.get_double ("Hardening modulus");
    section.cowper_symonds_d = prm.get_double ("Cowper-Symonds D");
    section.cowper_symonds_q = prm.get_double ("Cowper-Symonds q");
    base::check_input (section.thickness > 0., where + ", entry 'Thickness': a shell needs a thickness > 0");
    base::check_input (section.yield_stress < section.youngs_modulus,
                       where + ", entry 'Yield stress': " + base::exact_text (section.yield_stress) + " Pa is not below "
                               "'Young's modulus' (" + base::exact_text (section.youngs_modulus) + " Pa)");
    base::check_input (section.hardening_modulus < section.youngs_modulus,
                       where + ", entry 'Hardening modulus': " + base::exact_text (section.hardening_modulus) +
                         " Pa is not below 'Young's modulus' (" + base::exact_text (section.youngs_modulus) + " Pa)");
    base::check_input (section.yield_stress > 0. || (section.hardening_modulus == 0. && section.cowper_symonds_d == 0.),
                       where + ", entries 'Hardening modulus' and 'Cowper-Symonds D': they shape a plastic steel; "
                               "set its 'Yield stress' too (0 is an elastic piece)");
  }
} // namespace spall::fem
