#include <spall/coupling/envelope_cholesky.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace spall::coupling
{
  namespace
  {
    constexpr std::uint32_t unnumbered = std::numeric_limits<std::uint32_t>::max ();

    /** The kept neighbours of each row (itself excluded). */
    std::vector<std::vector<std::uint32_t>>
    kept_neighbours (const std::vector<std::uint32_t> &row_start, const std::vector<std::uint32_t> &column,
                     const std::vector<bool> &keep)
    {
      std::vector<std::vector<std::uint32_t>> neighbours (keep.size ());
      for (std::uint32_t r = 0; r < keep.size (); ++r)
        if (keep[r])
          for (std::uint32_t e = row_start[r]; e < row_start[r + 1]; ++e)
            if (column[e] != r && keep[column[e]])
              neighbours[r].push_back (column[e]);
      return neighbours;
    }

    /**
     * Breadth-first levels from @p root over the unnumbered rows: the rows in the order
     * met, each level's new rows by increasing degree (then index). Returns the order.
     */
    std::vector<std::uint32_t>
    breadth_first (const std::uint32_t root, const std::vector<std::vector<std::uint32_t>> &neighbours,
                   const std::vector<std::uint32_t> &numbered, std::vector<std::uint32_t> &seen, const std::uint32_t mark)
    {
      std::vector<std::uint32_t> order{root};
      seen[root] = mark;
      for (std::size_t head = 0; head < order.size (); ++head)
        {
          std::vector<std::uint32_t> fresh;
          for (const std::uint32_t n : neighbours[order[head]])
            if (numbered[n] == unnumbered && seen[n] != mark)
              {
                seen[n] = mark;
                fresh.push_back (n);
              }
          std::sort (fresh.begin (), fresh.end (), [&neighbours] (const std::uint32_t a, const std::uint32_t b) {
            return neighbours[a].size () != neighbours[b].size () ? neighbours[a].size () < neighbours[b].size () : a < b;
          });
          order.insert (order.end (), fresh.begin (), fresh.end ());
        }
      return order;
    }
  } // namespace

  void
  EnvelopeCholesky::order_rows (const std::vector<std::uint32_t> &row_start, const std::vector<std::uint32_t> &column,
                                const std::vector<bool> &keep)
  {
    const auto neighbours = kept_neighbours (row_start, column, keep);
    std::vector<std::uint32_t> numbered (keep.size (), unnumbered), seen (keep.size (), unnumbered);
    std::uint32_t mark = 0;
    row_of.clear ();
    for (std::uint32_t r = 0; r < keep.size (); ++r)
      if (keep[r] && numbered[r] == unnumbered)
        {
          // A start far out on this component: the last row reached from r (two sweeps,
          // George and Liu's pseudo-peripheral node, simplified).
          std::uint32_t root = r;
          for (int sweep = 0; sweep < 2; ++sweep)
            root = breadth_first (root, neighbours, numbered, seen, mark++).back ();
          for (const std::uint32_t n : breadth_first (root, neighbours, numbered, seen, mark++))
            {
              numbered[n] = static_cast<std::uint32_t> (row_of.size ());
              row_of.push_back (n);
            }
        }
    std::reverse (row_of.begin (), row_of.end ());
  }

  void
  EnvelopeCholesky::factorize (const std::vector<std::uint32_t> &row_start, const std::vector<std::uint32_t> &column,
                               const std::vector<double> &value, const std::vector<bool> &keep)
  {
    order_rows (row_start, column, keep);
    const std::size_t n = row_of.size ();
    std::vector<std::uint32_t> index_of (keep.size (), unnumbered);
    for (std::uint32_t i = 0; i < n; ++i)
      index_of[row_of[i]] = i;
    first.assign (n, 0);
    start.assign (n + 1, 0);
    for (std::uint32_t i = 0; i < n; ++i)
      {
        const std::uint32_t r = row_of[i];
        first[i] = i;
        for (std::uint32_t e = row_start[r]; e < row_start[r + 1]; ++e)
          if (keep[column[e]])
            first[i] = std::min (first[i], index_of[column[e]]);
        start[i + 1] = start[i] + (i - first[i] + 1);
      }
    factor.assign (start[n], 0.);
    for (std::uint32_t i = 0; i < n; ++i)
      {
        const std::uint32_t r = row_of[i];
        for (std::uint32_t e = row_start[r]; e < row_start[r + 1]; ++e)
          if (keep[column[e]] && index_of[column[e]] <= i)
            factor[start[i] + (index_of[column[e]] - first[i])] = value[e];
      }
    // Row by row: L_ij = (A_ij − Σ_k L_ik L_jk) / L_jj over the rows' common envelope,
    // then L_ii = sqrt(A_ii − Σ_k L_ik²).
    for (std::uint32_t i = 0; i < n; ++i)
      {
        double *const li = &factor[start[i]];
        const std::uint32_t fi = first[i];
        for (std::uint32_t j = fi; j < i; ++j)
          {
            const double *const lj = &factor[start[j]];
            const std::uint32_t fj = first[j];
            double s = li[j - fi];
            for (std::uint32_t k = std::max (fi, fj); k < j; ++k)
              s -= li[k - fi] * lj[k - fj];
            li[j - fi] = s / lj[j - fj];
          }
        double d = li[i - fi];
        for (std::uint32_t k = fi; k < i; ++k)
          d -= li[k - fi] * li[k - fi];
        if (!(d > 0.))
          throw std::runtime_error ("envelope Cholesky: the matrix is not positive definite (pivot " +
                                    std::to_string (d) + " at row " + std::to_string (row_of[i]) + ")");
        li[i - fi] = std::sqrt (d);
      }
  }

  template <typename Value>
  void
  EnvelopeCholesky::sweep (const std::vector<Value> &b, std::vector<Value> &x, std::vector<Value> &work) const
  {
    const std::size_t n = row_of.size ();
    work.resize (n);
    // L y = b, then Lᵀ x = y (by columns of L: each solved entry taken off the rows above).
    for (std::uint32_t i = 0; i < n; ++i)
      {
        const double *const li = &factor[start[i]];
        Value s = b[row_of[i]];
        for (std::uint32_t k = first[i]; k < i; ++k)
          s -= li[k - first[i]] * work[k];
        work[i] = (1. / li[i - first[i]]) * s;
      }
    for (std::size_t i = n; i-- > 0;)
      {
        const double *const li = &factor[start[i]];
        work[i] = (1. / li[i - first[i]]) * work[i];
        for (std::uint32_t k = first[i]; k < i; ++k)
          work[k] -= li[k - first[i]] * work[i];
      }
    for (std::uint32_t i = 0; i < n; ++i)
      x[row_of[i]] = work[i];
  }

  void
  EnvelopeCholesky::solve (const std::vector<double> &b, std::vector<double> &x) const
  {
    sweep (b, x, y);
  }

  void
  EnvelopeCholesky::solve (const std::vector<base::Vec3> &b, std::vector<base::Vec3> &x) const
  {
    sweep (b, x, y3);
  }
} // namespace spall::coupling
