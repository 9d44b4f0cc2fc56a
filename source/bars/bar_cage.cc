#include <deal.II/base/parameter_handler.h>

#include <spall/bars/bar_cage.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>

#include <cmath>

namespace spall::bars
{
  void
  BarCage::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_vec3 (prm, "Lower corner", {0., 0., 0.}, -1e4, 1e4, "m", "Lower corner of the beam's concrete.");
    base::declare_vec3 (prm, "Upper corner", {1., 0.15, 0.2}, -1e4, 1e4, "m", "Upper corner of the beam's concrete.");
    base::declare_choice (prm, "Axis", "x", "x|y|z", "The beam's axis.");
    base::declare_choice (prm, "Up", "z", "x|y|z", "The vertical of the beam's section (not the axis).");
    base::declare_double (prm, "Cover", 0.02, 0., 10., "m", "Distance from the concrete faces to the stirrups' axes.");
    base::declare_integer (prm, "Bottom bars", 2, 2, 100, "Longitudinal bars along the bottom side.");
    base::declare_double (prm, "Bottom diameter", 0.012, 1e-4, 1., "m", "Their diameter.");
    base::declare_integer (prm, "Top bars", 2, 2, 100, "Longitudinal bars along the top side.");
    base::declare_double (prm, "Top diameter", 0.008, 1e-4, 1., "m", "Their diameter.");
    base::declare_double (prm, "Stirrup diameter", 0.006, 1e-4, 1., "m", "Diameter of the stirrups.");
    base::declare_double (prm, "Stirrup spacing", 0.1, 1e-3, 100., "m", "Distance between stirrups (adjusted).");
    base::declare_string (prm, "Steel", "Steel", "The subsection 'Bars/<name>' of the longitudinal bars' steel.");
    base::declare_string (prm, "Stirrup steel", "Steel", "The subsection 'Bars/<name>' of the stirrups' steel.");
    base::declare_double (prm, "Element length", 0.05, 1e-5, 1e3, "m", "Largest element length.");
  }

  std::vector<BarPolyline>
  BarCage::parse_parameters (const dealii::ParameterHandler &prm, const std::string &name, const std::string &where)
  {
    const base::Vec3 lower = base::get_vec3 (prm, "Lower corner"), upper = base::get_vec3 (prm, "Upper corner");
    const unsigned int axis = static_cast<unsigned int> (prm.get ("Axis")[0] - 'x');
    const unsigned int up = static_cast<unsigned int> (prm.get ("Up")[0] - 'x');
    base::check_input (axis != up, where + ": entries 'Axis' and 'Up' name the same direction");
    const unsigned int side = 3 - axis - up;
    const double cover = prm.get_double ("Cover"), element_length = prm.get_double ("Element length");
    for (const unsigned int d : {axis, up, side})
      base::check_input (upper[d] - lower[d] > 2. * cover, where + ": the beam is narrower than twice the entry "
                                                               "'Cover' along " + std::string (1, char ('x' + d)));
    const double s0 = lower[side] + cover, s1 = upper[side] - cover;
    const double w0 = lower[up] + cover, w1 = upper[up] - cover;
    const std::vector<double> bottom = evenly_spaced (s0, s1, static_cast<unsigned int> (prm.get_integer ("Bottom bars")));
    const std::vector<double> top = evenly_spaced (s0, s1, static_cast<unsigned int> (prm.get_integer ("Top bars")));
    const double a0 = lower[axis] + cover, a1 = upper[axis] - cover;
    const unsigned int n_spaces = std::max (
      1u, static_cast<unsigned int> (std::lround ((a1 - a0) / prm.get_double ("Stirrup spacing"))));
    const std::vector<double> stations = evenly_spaced (a0, a1, n_spaces + 1);
    auto point = [&] (const double a, const double s, const double w) {
      base::Vec3 x;
      x[axis] = a;
      x[side] = s;
      x[up] = w;
      return x;
    };

    std::vector<BarPolyline> bars;
    // Longitudinal bars through every stirrup.
    for (const auto &[positions, height, diameter] :
         {std::tuple{bottom, w0, prm.get_double ("Bottom diameter")}, std::tuple{top, w1, prm.get_double ("Top diameter")}})
      for (const double s : positions)
        {
          BarPolyline bar;
          bar.name = name + " longitudinal bar " + std::to_string (bars.size () + 1);
          bar.steel = prm.get ("Steel");
          bar.diameter = diameter;
          for (const double a : stations)
            bar.points.push_back (point (a, s, height));
          cut_into_elements (bar, element_length);
          bars.push_back (bar);
        }
    // Closed stirrups: along the bottom through its bars, up, back along the top, down.
    for (const double a : stations)
      {
        BarPolyline stirrup;
        stirrup.name = name + " stirrup " + std::to_string (bars.size () + 1);
        stirrup.steel = prm.get ("Stirrup steel");
        stirrup.diameter = prm.get_double ("Stirrup diameter");
        for (const double s : bottom)
          stirrup.points.push_back (point (a, s, w0));
        for (auto s = top.rbegin (); s != top.rend (); ++s)
          stirrup.points.push_back (point (a, *s, w1));
        stirrup.points.push_back (point (a, s0, w0));
        cut_into_elements (stirrup, element_length);
        bars.push_back (stirrup);
      }
    return bars;
  }
} // namespace spall::bars
