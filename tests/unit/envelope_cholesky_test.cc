// The band system's Cholesky factor in envelope storage (coupling/envelope_cholesky.h):
// exact solves, on a subset of the rows too, and the same bits on every call.
#include <spall/coupling/envelope_cholesky.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace
{
  /** A mass-like matrix of an n x n grid of nodes (each coupled to its 8 neighbours), in compressed rows. */
  struct Grid
  {
    std::vector<std::uint32_t> row_start{0}, column;
    std::vector<double> value;

    explicit Grid (const int n)
    {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          {
            std::map<std::uint32_t, double> row;
            for (int di = -1; di <= 1; ++di)
              for (int dj = -1; dj <= 1; ++dj)
                if (i + di >= 0 && i + di < n && j + dj >= 0 && j + dj < n)
                  row[static_cast<std::uint32_t> ((i + di) * n + j + dj)] =
                    (di == 0 && dj == 0) ? 4. + 0.01 * ((i * 7 + j * 3) % 5) : 1. / (2. + std::abs (di) + std::abs (dj));
            for (const auto &[c, a] : row)
              {
                column.push_back (c);
                value.push_back (a);
              }
            row_start.push_back (static_cast<std::uint32_t> (column.size ()));
          }
    }

    std::vector<double>
    times (const std::vector<double> &x) const
    {
      std::vector<double> y (x.size (), 0.);
      for (std::size_t r = 0; r + 1 < row_start.size (); ++r)
        for (std::uint32_t e = row_start[r]; e < row_start[r + 1]; ++e)
          y[r] += value[e] * x[column[e]];
      return y;
    }
  };

  TEST (EnvelopeCholesky, SolvesOnTheKeptRows)
  {
    // A 30 x 30 grid, every seventh row fixed at a value: A_kk x_k = b_k − A_kf x_f
    // solved to round-off, the fixed entries left alone.
    const int n = 30;
    const Grid grid (n);
    std::vector<bool> keep (n * n, true);
    std::vector<double> exact (n * n);
    for (int r = 0; r < n * n; ++r)
      {
        keep[r] = r % 7 != 3;
        exact[r] = std::sin (0.1 * r) + 0.5;
      }
    const std::vector<double> b = grid.times (exact);
    // The right-hand side of the kept rows, the fixed values moved over.
    std::vector<double> fixed_only (n * n, 0.);
    for (int r = 0; r < n * n; ++r)
      if (!keep[r])
        fixed_only[r] = exact[r];
    const std::vector<double> moved = grid.times (fixed_only);
    std::vector<double> rhs (n * n);
    for (int r = 0; r < n * n; ++r)
      rhs[r] = b[r] - moved[r];
    spall::coupling::EnvelopeCholesky factor;
    factor.factorize (grid.row_start, grid.column, grid.value, keep);
    std::vector<double> x (n * n, -7.);
    factor.solve (rhs, x);
    double error = 0.;
    for (int r = 0; r < n * n; ++r)
      if (keep[r])
        error = std::max (error, std::abs (x[r] - exact[r]));
      else
        EXPECT_EQ (x[r], -7.);
    EXPECT_LT (error, 1e-13);
    // Reverse Cuthill-McKee keeps the envelope near n^1.5 (n^2 rows of bandwidth ~ 2n), far below the dense n^4 / 2.
    EXPECT_LT (factor.envelope_size (), 3u * n * n * n);
    std::vector<double> again (n * n, -7.);
    factor.solve (rhs, again);
    EXPECT_EQ (again, x);
  }

  TEST (EnvelopeCholesky, RefusesAMatrixThatIsNotPositiveDefinite)
  {
    const std::vector<std::uint32_t> row_start{0, 2, 4}, column{0, 1, 0, 1};
    const std::vector<double> value{1., 2., 2., 1.};
    spall::coupling::EnvelopeCholesky factor;
    EXPECT_THROW (factor.factorize (row_start, column, value, {true, true}), std::runtime_error);
  }
} // namespace
