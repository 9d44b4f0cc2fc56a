// The DEM side of the DEM–FE coupling's weights (DemPart::weight_for_coupling,
// COUPLING §1): the links weighted at their midpoints, the DEs by their links' mean.
#include <spall/dem/dem_part.h>

#include <algorithm>

namespace spall::dem
{
  void
  DemPart::weight_for_coupling (const std::function<double (const Vec3 &)> &dem_weight, const double floor)
  {
    ParticleStore &p = particles;
    std::vector<double> link_weight (cohesive.size ());
    // Per owned DE, the sum and count of its links' weights, in the links' key order:
    // the same sum on every rank that holds the DE's links.
    std::vector<double> sum (p.n_owned, 0.), count (p.n_owned, 0.);
    for (std::size_t l = 0; l < cohesive.size (); ++l)
      {
        const std::uint32_t i = cohesive.first[l], j = cohesive.second[l];
        // The floor keeps a link of weight 0 a spring (and its law's elastic limit, S T / K_N, defined).
        link_weight[l] = std::max (dem_weight (0.5 * (p.initial_position[i] + p.initial_position[j])), floor);
        for (const std::uint32_t end : {i, j})
          if (end < p.n_owned)
            {
              sum[end] += link_weight[l];
              count[end] += 1.;
            }
      }
    cohesive.set_weights (link_weight);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        // A DE without a link keeps its weight at its centre (it has none to average).
        const double w = count[i] > 0. ? sum[i] / count[i] : dem_weight (p.initial_position[i]);
        const double factor = std::max (w, floor);
        p.mass[i] *= factor;
        p.inertia[i] *= factor;
        if (p.inv_mass[i] != 0.)
          p.inv_mass[i] = 1. / p.mass[i];
        if (p.inv_inertia[i] != 0.)
          p.inv_inertia[i] = 1. / p.inertia[i];
      }
    // Contacts that form in the band are weighted as its links are (COUPLING §4).
    if (contacts)
      contacts->set_weight (dem_weight, floor);
    // The ghosts are copies of the owned records: made anew, they carry the new masses;
    // the contact candidates, made anew, take the weights. No DE has moved, so none
    // migrates; the lists are rebuilt where they were (no contact holds a state yet).
    rebuild_local_lists (built_reach, {});
    ++redistributions;
  }
} // namespace spall::dem
