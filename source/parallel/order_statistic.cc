#include <spall/parallel/order_statistic.h>
#include <spall/parallel/traffic.h>

#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace spall::parallel
{
  namespace
  {
    std::uint64_t
    bits_of (const double v)
    {
      std::uint64_t b;
      std::memcpy (&b, &v, sizeof b);
      return b;
    }
  } // namespace

  double
  kth_smallest (const std::vector<double> &local, std::uint64_t k)
  {
    if (k == 0)
      throw std::logic_error ("kth_smallest: k counts from 1");
    constexpr int digit = 16;
    constexpr std::size_t n_bins = std::size_t{1} << digit;
    std::vector<std::uint64_t> count (n_bins);
    // The bits found so far, and a mask of them.
    std::uint64_t found = 0, known = 0;
    for (int shift = 64 - digit; shift >= 0; shift -= digit)
      {
        std::fill (count.begin (), count.end (), 0);
        for (const double v : local)
          {
            const std::uint64_t b = bits_of (v);
            if ((b & known) == found)
              ++count[(b >> shift) & (n_bins - 1)];
          }
        count_collective (n_bins * sizeof (std::uint64_t));
        MPI_Allreduce (MPI_IN_PLACE, count.data (), static_cast<int> (n_bins), MPI_UINT64_T, MPI_SUM,
                       MPI_COMM_WORLD);
        std::size_t bin = 0;
        while (bin < n_bins && count[bin] < k)
          k -= count[bin++];
        if (bin == n_bins)
          throw std::logic_error ("kth_smallest: k is larger than the number of values");
        found |= static_cast<std::uint64_t> (bin) << shift;
        known |= static_cast<std::uint64_t> (n_bins - 1) << shift;
      }
    double v;
    std::memcpy (&v, &found, sizeof v);
    return v;
  }
} // namespace spall::parallel
