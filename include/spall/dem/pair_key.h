#pragma once

#include <cstdint>

namespace spall::dem
{
  /**
   * Key of an unordered pair of global DE ids (each below 2^32), for sorted lookups of
   * bonded pairs and for matching contacts across candidate-list rebuilds.
   */
  inline std::uint64_t
  pair_key (const std::uint64_t a, const std::uint64_t b)
  {
    return a < b ? (a << 32 | b) : (b << 32 | a);
  }

  /** A pair of local DE indices with its key, first = the smaller global id. */
  struct KeyedPair
  {
    std::uint64_t key;
    std::uint32_t first, second;
  };
} // namespace spall::dem
