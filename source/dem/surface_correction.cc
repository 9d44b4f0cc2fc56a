#include <spall/base/exact_sum.h>
#include <spall/dem/surface_correction.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spall::dem
{
  namespace
  {
    /**
     * The mean of @p density over the first @p n_counted DEs deeper than
     * @p interior_depth, over all ranks if @p ranks_together; over the deeper half of
     * the deepest if fewer than 10 are (a part too thin to have an interior). An exact
     * sum: the same mean for any split of the DEs.
     */
    double
    bulk_value (const std::vector<double> &density, const std::vector<double> &depth, const double interior_depth,
                const std::size_t n_counted, const bool ranks_together)
    {
      std::size_t interior = 0;
      double deepest = 0., largest = 0.;
      for (std::size_t i = 0; i < n_counted; ++i)
        {
          interior += depth[i] > interior_depth;
          deepest = std::max (deepest, depth[i]);
          largest = std::max (largest, density[i]);
        }
      if (ranks_together)
        {
          interior = parallel::sum (interior);
          deepest = parallel::max (deepest);
          largest = parallel::max (largest);
        }
      if (largest <= 0.)
        return 0.;
      const double threshold = interior >= 10 ? interior_depth : 0.5 * deepest;
      std::vector<base::ExactSum> sum (1); // of density / largest: terms up to 1, nothing lost
      std::size_t count = 0;
      for (std::size_t i = 0; i < n_counted; ++i)
        if (depth[i] > threshold)
          {
            sum[0].add (density[i] / largest);
            ++count;
          }
      if (ranks_together)
        {
          parallel::sum_in_place (sum);
          count = parallel::sum (count);
        }
      return count > 0 ? largest * sum[0].value () / static_cast<double> (count) : 0.;
    }
  } // namespace

  std::vector<double>
  surface_stiffness_factors (const ParticleStore &all, const CohesiveLinks &links, const double compactness,
                             const std::vector<double> &depth, const double interior_depth,
                             const SurfaceCorrection &correction, const std::optional<std::size_t> owned_of_pieces)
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
    const std::size_t counted = owned_of_pieces.value_or (n);
    const double bulk = bulk_value (density, depth, interior_depth, counted, owned_of_pieces.has_value ());
    std::vector<double> factor (n, 1.);
    if (bulk <= 0.)
      return factor;
    for (std::size_t i = 0; i < n; ++i)
      if (density[i] > 0.)
        factor[i] = std::clamp (std::pow (bulk / density[i], correction.exponent), 1., correction.largest_factor);
    return factor;
  }
} // namespace spall::dem
