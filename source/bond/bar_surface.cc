#include <spall/bars/bar_part.h>
#include <spall/bond/bar_surface.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace spall::bond
{
  namespace
  {
    /** Length of the union of @p intervals. */
    double
    union_length (std::vector<std::pair<double, double>> &intervals)
    {
      std::sort (intervals.begin (), intervals.end ());
      double length = 0., end = -std::numeric_limits<double>::infinity ();
      for (const auto &[from, to] : intervals)
        {
          const double start = std::max (from, end);
          if (to > start)
            {
              length += to - start;
              end = to;
            }
        }
      return length;
    }

    /** The anchor P_S of @p link at t = 0, a point of the bar axis. */
    base::Vec3
    anchor_point (const BondLink &link, const BarAxis &axis)
    {
      const base::Vec3 a = axis.node_positions[axis.element_nodes[link.element][0]];
      const base::Vec3 b = axis.node_positions[axis.element_nodes[link.element][1]];
      return a + (link.s0 / link.d0) * (b - a);
    }
  } // namespace

  std::vector<double>
  bar_surface_factors (const std::vector<BondLink> &links, const BarAxis &axis)
  {
    const std::size_t n_elements = axis.element_nodes.size ();
    std::vector<std::vector<std::uint32_t>> on_element (n_elements);
    for (std::uint32_t l = 0; l < links.size (); ++l)
      on_element[links[l].element].push_back (l);

    std::vector<double> factor (n_elements, 1.);
    for (std::size_t e = 0; e < n_elements; ++e)
      {
        double sampled = 0.;
        for (const std::uint32_t l : on_element[e])
          sampled += links[l].surface;
        if (sampled == 0.)
          continue;
        const base::Vec3 a = axis.node_positions[axis.element_nodes[e][0]];
        const base::Vec3 b = axis.node_positions[axis.element_nodes[e][1]];
        const double length = base::norm (b - a);
        const base::Vec3 along = (1. / length) * (b - a);
        // The part of [0, length] within R of each anchor of this element and its neighbours.
        std::vector<std::pair<double, double>> covered;
        for (const std::uint32_t near : {static_cast<std::uint32_t> (e), axis.element_neighbours[e][0],
                                         axis.element_neighbours[e][1]})
          {
            if (near == bars::BarPart::no_element)
              continue;
            for (const std::uint32_t l : on_element[near])
              {
                const base::Vec3 p = anchor_point (links[l], axis);
                const double centre = dot (p - a, along);
                const double off_axis2 = std::max (0., norm_square (p - a) - centre * centre);
                const double r2 = links[l].radius * links[l].radius;
                if (off_axis2 >= r2)
                  continue;
                const double half = std::sqrt (r2 - off_axis2);
                const double from = std::max (0., centre - half), to = std::min (length, centre + half);
                if (to > from)
                  covered.emplace_back (from, to);
              }
          }
        factor[e] = M_PI * axis.element_diameters[e] * union_length (covered) / sampled;
      }
    return factor;
  }
} // namespace spall::bond
