// The cell grid finds every pair within its cell size, also when a few points are far
// away or not finite (it then keeps only the occupied cells), point by point and cell
// by cell.
#include <spall/dem/cell_grid.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>

namespace
{
  using spall::dem::CellGrid;
  using spall::dem::Vec3;

  std::set<std::pair<std::size_t, std::size_t>>
  close_pairs_by_grid (const std::vector<Vec3> &p, const double reach, bool &sparse, const bool by_cell = false)
  {
    CellGrid grid;
    grid.build (p, p.size (), reach);
    sparse = grid.is_sparse ();
    std::set<std::pair<std::size_t, std::size_t>> found;
    const auto visit = [&] (const std::size_t i, const std::size_t j) {
      EXPECT_NE (i, j);
      EXPECT_TRUE (found.insert ({std::min (i, j), std::max (i, j)}).second) << "pair visited twice";
    };
    if (by_cell)
      grid.for_each_candidate_pair_by_cell (visit);
    else
      grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
        EXPECT_LT (i, j);
        visit (i, j);
      });
    std::set<std::pair<std::size_t, std::size_t>> close;
    for (const auto &[i, j] : found)
      if (norm (p[i] - p[j]) <= reach)
        close.insert ({i, j});
    return close;
  }

  std::set<std::pair<std::size_t, std::size_t>>
  close_pairs_by_brute_force (const std::vector<Vec3> &p, const double reach)
  {
    std::set<std::pair<std::size_t, std::size_t>> close;
    for (std::size_t i = 0; i < p.size (); ++i)
      for (std::size_t j = i + 1; j < p.size (); ++j)
        if (norm (p[i] - p[j]) <= reach)
          close.insert ({i, j});
    return close;
  }

  std::vector<Vec3>
  cloud (const std::size_t n)
  {
    std::mt19937_64 random (7);
    std::uniform_real_distribution<double> u (0., 0.1);
    std::vector<Vec3> p (n);
    for (Vec3 &x : p)
      x = {u (random), u (random), u (random)};
    return p;
  }

  TEST (CellGrid, FindsEveryClosePairOfACompactCloud)
  {
    const std::vector<Vec3> p = cloud (2000);
    bool sparse = true;
    const auto by_grid = close_pairs_by_grid (p, 0.008, sparse);
    EXPECT_FALSE (sparse);
    EXPECT_EQ (by_grid, close_pairs_by_brute_force (p, 0.008));
    EXPECT_GT (by_grid.size (), 1000u);
    EXPECT_EQ (close_pairs_by_grid (p, 0.008, sparse, true), by_grid);
  }

  TEST (CellGrid, KeepsItsCellsWhenAFewPointsAreFarAwayOrNotFinite)
  {
    std::vector<Vec3> p = cloud (2000);
    p[10] = {1e6, -3e5, 2e4};           // flown off
    p[11] = {1e6 + 0.001, -3e5, 2e4};   // its neighbour far away
    p[12] = {std::numeric_limits<double>::quiet_NaN (), 0., 0.};
    p[13] = {std::numeric_limits<double>::infinity (), 0., 0.};
    bool sparse = false;
    const auto by_grid = close_pairs_by_grid (p, 0.008, sparse);
    EXPECT_TRUE (sparse);
    const auto expected = close_pairs_by_brute_force (p, 0.008);
    EXPECT_EQ (by_grid, expected);
    EXPECT_EQ (expected.count ({10, 11}), 1u);
    EXPECT_EQ (close_pairs_by_grid (p, 0.008, sparse, true), expected);
  }
} // namespace
