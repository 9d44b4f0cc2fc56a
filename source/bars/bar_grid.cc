#include <deal.II/base/parameter_handler.h>

#include <spall/bars/bar_grid.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>

#include <cmath>

namespace spall::bars
{
  void
  BarGrid::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_vec3 (prm, "Lower corner", {0., 0., 0.}, -1e4, 1e4, "m", "Lower corner of the slab's concrete.");
    base::declare_vec3 (prm, "Upper corner", {1., 1., 0.2}, -1e4, 1e4, "m", "Upper corner of the slab's concrete.");
    base::declare_choice (prm, "Normal", "z", "x|y|z", "The axis across the slab (its thickness).");
    base::declare_choice (prm, "Faces", "both", "lower|upper|both", "Which faces get a mesh of bars.");
    base::declare_double (prm, "Cover", 0.03, 0., 10., "m", "Distance from the concrete face to the bars' axes.");
    base::declare_double (prm, "Spacing", 0.2, 1e-3, 100., "m", "Distance between parallel bars (adjusted, see above).");
    base::declare_double (prm, "Diameter", 0.012, 1e-4, 1., "m", "Bar diameter.");
    base::declare_string (prm, "Steel", "Steel", "The subsection 'Bars/<name>' of the bars' steel.");
    base::declare_double (prm, "Element length", 0.05, 1e-5, 1e3, "m", "Largest element length.");
  }

  namespace
  {
    /** Positions from @p low to @p high (inclusive) at the spacing nearest @p spacing. */
    std::vector<double>
    positions (const double low, const double high, const double spacing)
    {
      const auto n = std::max (1u, static_cast<unsigned int> (std::lround ((high - low) / spacing)));
      return evenly_spaced (low, high, n + 1);
    }
  } // namespace

  std::vector<BarPolyline>
  BarGrid::parse_parameters (const dealii::ParameterHandler &prm, const std::string &name, const std::string &where)
  {
    const base::Vec3 lower = base::get_vec3 (prm, "Lower corner"), upper = base::get_vec3 (prm, "Upper corner");
    const unsigned int normal = static_cast<unsigned int> (prm.get ("Normal")[0] - 'x');
    const double cover = prm.get_double ("Cover"), element_length = prm.get_double ("Element length");
    const unsigned int u = (normal + 1) % 3, v = (normal + 2) % 3;
    for (const unsigned int d : {u, v})
      base::check_input (upper[d] - lower[d] > 2. * cover,
                         where + ": the box is narrower than twice the entry 'Cover' across the slab's plane");
    base::check_input (upper[normal] - lower[normal] > 2. * cover,
                       where + ": the slab is thinner than twice the entry 'Cover'");
    const double spacing = prm.get_double ("Spacing");
    const std::vector<double> along_u = positions (lower[u] + cover, upper[u] - cover, spacing);
    const std::vector<double> along_v = positions (lower[v] + cover, upper[v] - cover, spacing);
    std::vector<double> depths;
    if (prm.get ("Faces") != "upper")
      depths.push_back (lower[normal] + cover);
    if (prm.get ("Faces") != "lower")
      depths.push_back (upper[normal] - cover);

    std::vector<BarPolyline> bars;
    // A bar along axis `along` at coordinate `across` on axis `other`, through every crossing.
    auto add_bar = [&] (const unsigned int along, const std::vector<double> &stations, const unsigned int other,
                        const double across, const double depth) {
      BarPolyline bar;
      bar.name = name + " bar " + std::to_string (bars.size () + 1);
      bar.steel = prm.get ("Steel");
      bar.diameter = prm.get_double ("Diameter");
      for (const double s : stations)
        {
          base::Vec3 x;
          x[along] = s;
          x[other] = across;
          x[normal] = depth;
          bar.points.push_back (x);
        }
      cut_into_elements (bar, element_length);
      bars.push_back (bar);
    };
    for (const double depth : depths)
      {
        for (const double y : along_v)
          add_bar (u, along_u, v, y, depth);
        for (const double x : along_u)
          add_bar (v, along_v, u, x, depth);
      }
    return bars;
  }
} // namespace spall::bars
