#pragma once

#include <spall/dem/particle_store.h>
#include <spall/mesh/region.h>

#include <cstdint>
#include <string>
#include <vector>

namespace spall::dem
{
  /** The owned DEs whose centre lies in a region, selected once at t = 0. */
  struct DeGroup
  {
    std::vector<std::uint32_t> members;
    std::string region;

    static DeGroup select (const ParticleStore &particles, const mesh::Region &region);
  };
} // namespace spall::dem
