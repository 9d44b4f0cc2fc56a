#include <deal.II/base/parameter_handler.h>

#include <spall/bars/bar_layout.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>

#include <algorithm>
#include <cmath>

namespace spall::bars
{
  namespace
  {
    Support
    parse_support (const std::string &word)
    {
      return word == "clamped" ? Support::clamped : word == "pinned" ? Support::pinned : Support::free;
    }
  } // namespace

  void
  StraightBar::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_vec3 (prm, "From", {0., 0., 0.}, -1e4, 1e4, "m", "First end of the bar's axis.");
    base::declare_vec3 (prm, "To", {1., 0., 0.}, -1e4, 1e4, "m", "Second end of the bar's axis.");
    base::declare_integer (prm, "Elements", 0, 0, 1000000,
                           "Number of beam elements (0: from 'Element length').");
    base::declare_double (prm, "Element length", 0.05, 1e-5, 1e3, "m",
                          "Largest element length when 'Elements' is 0 (MODEL §3: about 5 cm in structures).");
    base::declare_double (prm, "Diameter", 0.01, 1e-4, 1., "m", "Bar diameter (a full circular section).");
    base::declare_string (prm, "Steel", "Steel", "The subsection 'Bars/<name>' of the bar's steel.");
    base::declare_choice (prm, "Start", "free", "free|pinned|clamped",
                          "Support at 'From': pinned fixes the translations, clamped the rotations too.");
    base::declare_choice (prm, "End", "free", "free|pinned|clamped", "Support at 'To'.");
  }

  unsigned int
  elements_for (const double length, const double element_length)
  {
    return std::max (1u, static_cast<unsigned int> (std::ceil (length / element_length - 1e-9)));
  }

  std::vector<double>
  evenly_spaced (const double low, const double high, const unsigned int n)
  {
    std::vector<double> p;
    for (unsigned int k = 0; k < n; ++k)
      p.push_back (low + (high - low) * k / (n - 1));
    return p;
  }

  void
  cut_into_elements (BarPolyline &bar, const double element_length)
  {
    bar.n_elements.clear ();
    for (std::size_t k = 0; k + 1 < bar.points.size (); ++k)
      bar.n_elements.push_back (elements_for (base::norm (bar.points[k + 1] - bar.points[k]), element_length));
  }

  BarPolyline
  StraightBar::parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                 const std::string &where)
  {
    BarPolyline bar;
    bar.name = name;
    const base::Vec3 from = base::get_vec3 (prm, "From"), to = base::get_vec3 (prm, "To");
    const double length = base::norm (to - from);
    base::check_input (length > 0., where + ": entries 'From' and 'To' are the same point; a bar needs a length");
    bar.points = {from, to};
    const long n = prm.get_integer ("Elements");
    bar.n_elements = {n > 0 ? static_cast<unsigned int> (n) : elements_for (length, prm.get_double ("Element length"))};
    bar.diameter = prm.get_double ("Diameter");
    bar.steel = prm.get ("Steel");
    bar.start = parse_support (prm.get ("Start"));
    bar.end = parse_support (prm.get ("End"));
    return bar;
  }

  void
  BarNetwork::add (const BarPolyline &bar, const unsigned int bar_index)
  {
    std::uint32_t previous = node_at (bar.points.front ());
    supports[previous] = std::max (supports[previous], bar.start);
    for (std::size_t segment = 0; segment + 1 < bar.points.size (); ++segment)
      {
        const base::Vec3 &from = bar.points[segment], &to = bar.points[segment + 1];
        for (unsigned int k = 1; k <= bar.n_elements[segment]; ++k)
          {
            const double s = static_cast<double> (k) / bar.n_elements[segment];
            const std::uint32_t next = node_at ((1. - s) * from + s * to);
            base::check_input (next != previous, "bar '" + bar.name + "': its elements are shorter than the node "
                                                 "merging tolerance; use fewer elements");
            elements.push_back ({{previous, next}});
            element_bar.push_back (bar_index);
            previous = next;
          }
      }
    supports[previous] = std::max (supports[previous], bar.end);
  }

  std::uint32_t
  BarNetwork::node_at (const base::Vec3 &x)
  {
    const double cell = 2. * tolerance;
    const long long i = std::llround (x.x / cell), j = std::llround (x.y / cell), k = std::llround (x.z / cell);
    for (long long di = -1; di <= 1; ++di)
      for (long long dj = -1; dj <= 1; ++dj)
        for (long long dk = -1; dk <= 1; ++dk)
          {
            const auto found = grid.find ({i + di, j + dj, k + dk});
            if (found != grid.end ())
              for (const std::uint32_t n : found->second)
                if (base::norm (nodes[n] - x) <= tolerance)
                  return n;
          }
    nodes.push_back (x);
    supports.push_back (Support::free);
    grid[{i, j, k}].push_back (static_cast<std::uint32_t> (nodes.size () - 1));
    return static_cast<std::uint32_t> (nodes.size () - 1);
  }
} // namespace spall::bars
