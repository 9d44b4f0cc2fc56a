#pragma once

#include <spall/base/vec3.h>

#include <cstddef>
#include <vector>

namespace spall::parallel
{
  /**
   * Global reductions over MPI_COMM_WORLD, collective. Sums of doubles depend on the
   * order in which MPI combines the ranks, so they agree with a serial sum to round-off,
   * not bit for bit; minima, maxima and integer sums are exact.
   */
  double sum (double local);
  base::Vec3 sum (const base::Vec3 &local);
  /** Element-wise sum of @p values over the ranks, in place. */
  void sum_in_place (std::vector<double> &values);
  std::size_t sum (std::size_t local);
  double min (double local);
  double max (double local);
  std::size_t max (std::size_t local);
  bool all (bool local);
} // namespace spall::parallel
