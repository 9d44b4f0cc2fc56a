#pragma once

#include <spall/dem/particle_store.h>
#include <spall/mesh/region.h>

#include <cstdint>
#include <string>
#include <vector>

namespace spall::dem
{
  /**
   * The DEs whose centre lies in a region at t = 0. Membership is by global id, known
   * on every rank, so that it follows the DEs when they change rank; `members` lists
   * the owned ones by local index and is rebuilt by localize() after each migration.
   */
  struct DeGroup
  {
    std::vector<std::uint64_t> ids;
    std::vector<std::uint32_t> members;
    std::string region;

    /** Number of DEs in the group, over all ranks. */
    std::size_t size () const { return ids.size (); }

    /** Selects the DEs of @p region among the owned DEs of every rank. Collective. */
    static DeGroup select (const ParticleStore &particles, const mesh::Region &region);
    /** Rebuilds `members` from the owned DEs of @p particles. */
    void localize (const ParticleStore &particles);
  };
} // namespace spall::dem
