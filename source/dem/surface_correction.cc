#include <spall/dem/surface_correction.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spall::dem
{
  namespace
  {
    /**
     * The mean of @p density over the DEs deeper than @p interior_depth; over the deeper
     * half of the deepest if fewer than 10 are (a part too thin to have an interior).
     */
    double
    bulk_value (const std::vector<double> &density, const std::vector<double> &depth, const double interior_depth)
    {
      const std::size_t interior =
        static_cast<std::size_t> (std::count_if (depth.begin (), depth.end (), [&] (double d) { return d > interior_depth; }));
      const double threshold =
        interior >= 10 ? interior_depth : 0.5 * *std::max_element (depth.begin (), depth.end ());
      double sum = 0.;
      std::size_t count = 0;
      for (std::size_t i = 0; i < density.size (); ++i)
        if (depth[i] > threshold)
          {
            sum += density[i];
            ++count;
          }
      return count > 0 ? sum / static_cast<double> (count) : 0.;
    }
  } // namespace

  std::vector<double>
  surface_stiffness_factors (const ParticleStore &all, const CohesiveLinks &links, const double compactness,
                             const std::vector<double> &depth, const double interior_depth,
                             const SurfaceCorrection &correction)
  {
    const std::size_t n = all.size ();
    std::vector<double> own (n, 0.), volume (n);
    for (std::size_t i = 0; i < n; ++i)
      volume[i] = 4. * M_PI * all.radius[i] * all.radius[i] * all.radius[i] / (3. * compactness);
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const double d0 = links.initial_distance[l];
        own[links.first[l]] += links.normal_stiffness[l] * d0 * d0;
        own[links.second[l]] += links.normal_stiffness[l] * d0 * d0;
      }
    // Each DE with its linked neighbours.
    std::vector<double> stiffness = own, tributary = volume;
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const std::uint32_t i = links.first[l], j = links.second[l];
        stiffness[i] += own[j];
        tributary[i] += volume[j];
        stiffness[j] += own[i];
        tributary[j] += volume[i];
      }
    std::vector<double> density (n);
    for (std::size_t i = 0; i < n; ++i)
      density[i] = stiffness[i] / tributary[i];
    const double bulk = bulk_value (density, depth, interior_depth);
    std::vector<double> factor (n, 1.);
    if (bulk <= 0.)
      return factor;
    for (std::size_t i = 0; i < n; ++i)
      if (density[i] > 0.)
        factor[i] = std::clamp (std::pow (bulk / density[i], correction.exponent), 1., correction.largest_factor);
    return factor;
  }
} // namespace spall::dem
