#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>

#include <cstddef>
#include <type_traits>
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
  void sum_in_place (double *values, std::size_t n);
  /**
   * Element-wise sum over the ranks of exact sums, in place: the same bits for any
   * number of ranks and any order (base::ExactSum).
   */
  void sum_in_place (std::vector<base::ExactSum> &values);
  void sum_in_place (std::vector<base::ExactVec3> &values);
  /** Element-wise maximum over the ranks, in place. */
  void max_in_place (std::vector<double> &values);
  std::size_t sum (std::size_t local);
  double min (double local);
  double max (double local);
  std::size_t max (std::size_t local);
  bool all (bool local);
  /** The lowest rank holding the largest @p local (NaN counts as the largest). */
  unsigned int rank_of_max (double local);
  /** Replaces the @p n bytes at @p data by those of rank @p root. */
  void broadcast_bytes (void *data, std::size_t n, unsigned int root);
  /** Replaces @p value (plain data) by that of rank @p root. */
  template <typename T>
  void
  broadcast (T &value, const unsigned int root)
  {
    static_assert (std::is_trivially_copyable_v<T>);
    broadcast_bytes (&value, sizeof (T), root);
  }
} // namespace spall::parallel
