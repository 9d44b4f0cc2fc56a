#pragma once

#include <spall/dem/cohesive_links.h>
#include <spall/dem/ghost_layer.h>
#include <spall/dem/particle_store.h>

#include <cstdint>
#include <vector>

namespace spall::dem
{
  /** A fragment: DEs connected through intact cohesive links (MODEL §6). */
  struct Fragment
  {
    /** Smallest global id of its DEs: a name that does not depend on the ranks. */
    std::uint64_t label;
    std::uint64_t n_des;
    double mass;
    Vec3 momentum;
    /**
     * The mass in fixed point (units of 2^-30 of the heaviest DE), summed exactly, so
     * that the order of fragments of nearly equal mass does not depend on the ranks.
     */
    std::uint64_t mass_units;
  };

  /**
   * Fragment label of every DE of @p particles (owned and ghosts): connected components
   * through intact links, found by union–find on each rank and by exchanging the
   * smallest labels across the ghost layer until no rank sees a change. Collective.
   */
  std::vector<std::uint64_t> fragment_labels (const ParticleStore &particles,
                                              const CohesiveLinks &links, const GhostLayer &ghosts);

  /** Every fragment, largest mass first (ties by label), on every rank. Collective. */
  std::vector<Fragment> collect_fragments (const ParticleStore &particles,
                                           const std::vector<std::uint64_t> &labels);
} // namespace spall::dem
