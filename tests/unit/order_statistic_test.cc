// parallel::kth_smallest on one rank: the k-th smallest of values with repeats, zeros,
// subnormals and a wide range, bit for bit the one std::nth_element picks.
#include <spall/parallel/order_statistic.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

namespace
{
  using spall::parallel::kth_smallest;

  std::vector<double>
  awkward_values ()
  {
    std::mt19937_64 random (7);
    std::uniform_real_distribution<double> ratio (1., 1.5), exponent (-300., 300.);
    std::vector<double> v;
    for (int k = 0; k < 20000; ++k)
      v.push_back (ratio (random)); // the packing report's ratios D / (R_I + R_J)
    for (int k = 0; k < 2000; ++k)
      v.push_back (std::pow (10., exponent (random)));
    v.insert (v.end (), 500, 1.25);
    v.insert (v.end (), 30, 0.);
    v.push_back (std::numeric_limits<double>::denorm_min ());
    v.push_back (std::numeric_limits<double>::max ());
    std::shuffle (v.begin (), v.end (), random);
    return v;
  }

  TEST (OrderStatistic, IsTheValueNthElementFinds)
  {
    const std::vector<double> v = awkward_values ();
    for (const std::size_t k : {std::size_t{1}, std::size_t{2}, std::size_t{31}, std::size_t{32}, v.size () / 3,
                                v.size () / 2, v.size () - 1, v.size ()})
      {
        std::vector<double> sorted = v;
        std::nth_element (sorted.begin (), sorted.begin () + static_cast<long> (k - 1), sorted.end ());
        EXPECT_EQ (kth_smallest (v, k), sorted[k - 1]) << "k = " << k;
      }
  }

  TEST (OrderStatistic, RefusesAKOutsideTheValues)
  {
    EXPECT_THROW (kth_smallest ({1., 2.}, 3), std::logic_error);
    EXPECT_THROW (kth_smallest ({1., 2.}, 0), std::logic_error);
  }
} // namespace
