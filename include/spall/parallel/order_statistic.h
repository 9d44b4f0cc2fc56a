#pragma once

#include <cstdint>
#include <vector>

namespace spall::parallel
{
  /**
   * The @p k-th smallest (k from 1) of the values all ranks hold together, exactly: the
   * same bits for any split of the values among the ranks, as std::nth_element would
   * find on all of them at once. The values must be finite and not negative, and k at
   * most their number. Collective.
   *
   * For such doubles the order of the bit patterns, read as unsigned integers, is that
   * of the values: the pattern is found 16 bits at a time, from a histogram of the
   * candidates' next 16 bits summed over the ranks (4 reductions of 512 kB).
   */
  double kth_smallest (const std::vector<double> &local, std::uint64_t k);
} // namespace spall::parallel
