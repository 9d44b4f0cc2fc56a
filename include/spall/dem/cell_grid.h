#pragma once

#include <spall/base/vec3.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace spall::dem
{
  using base::Vec3;

  /**
   * A uniform grid of cubic cells over the bounding box of a point set, with the points
   * sorted by cell (counting sort, CSR offsets). Used to find link and contact
   * candidates in O(N): with a cell size at least the largest interaction distance,
   * every pair within that distance lies in the same or adjacent cells.
   *
   * When the box would need more than 8 N + 1000 cells (a few DEs flown far from the
   * rest, or a state gone unstable), only the occupied cells are kept, sorted by their
   * integer coordinates and found by binary search: memory stays O(N) and the cells
   * keep their size, so the pairs visited stay those of the DEs' neighbourhoods. Points
   * with non-finite coordinates fall into one corner cell.
   */
  class CellGrid
  {
  public:
    /** Bins @p points into cells of size @p cell_size (> 0). */
    void build (const std::vector<Vec3> &points, std::size_t n_points, double cell_size);

    /**
     * Calls visit(i, j) once for every unordered pair i < j of points in the same or
     * adjacent cells, in a deterministic order (by i, then by cell, then by j).
     */
    template <typename Visitor>
    void for_each_candidate_pair (Visitor &&visit) const;

    /**
     * Calls visit(i, j) once for every unordered pair of points in the same or adjacent
     * cells, cell by cell (a cell with itself and its 13 neighbours ahead): no order by
     * index, but no search per point either, about 3 times faster where the order
     * does not matter.
     */
    template <typename Visitor>
    void for_each_candidate_pair_by_cell (Visitor &&visit) const;

    /** True when only the occupied cells are stored. */
    bool is_sparse () const { return sparse; }

  private:
    /** Integer cell coordinates of @p x, clamped to the grid (NaN: 0). */
    void coordinates_of (const Vec3 &x, std::int64_t c[3]) const;
    /** Index in cell_start of the cell at @p c, or -1 if it holds no point. */
    std::int64_t cell_index (const std::int64_t c[3]) const;
    static std::uint64_t key_of (const std::int64_t c[3])
    {
      return (static_cast<std::uint64_t> (c[2]) << 42) | (static_cast<std::uint64_t> (c[1]) << 21) |
             static_cast<std::uint64_t> (c[0]);
    }

    const std::vector<Vec3> *points = nullptr;
    std::size_t n_points = 0;
    Vec3 origin;
    double inv_h = 1.;
    /** Cells per direction (dense), or the coordinate range 2^21 (sparse). */
    std::int64_t n[3] = {1, 1, 1};
    bool sparse = false;
    /** Sparse: the keys of the occupied cells, sorted. */
    std::vector<std::uint64_t> occupied;
    std::vector<std::uint32_t> cell_start, sorted;
    std::vector<std::int64_t> point_cell;
  };

  template <typename Visitor>
  void
  CellGrid::for_each_candidate_pair (Visitor &&visit) const
  {
    for (std::size_t i = 0; i < n_points; ++i)
      {
        std::int64_t c[3];
        coordinates_of ((*points)[i], c);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              {
                const std::int64_t at[3] = {c[0] + dx, c[1] + dy, c[2] + dz};
                if (at[0] < 0 || at[1] < 0 || at[2] < 0 || at[0] >= n[0] || at[1] >= n[1] || at[2] >= n[2])
                  continue;
                const std::int64_t cell = cell_index (at);
                if (cell < 0)
                  continue;
                // A cell lists its points in increasing index (counting sort): the
                // partners j > i start after a binary search.
                const auto end = sorted.begin () + cell_start[cell + 1];
                for (auto k = std::upper_bound (sorted.begin () + cell_start[cell], end, static_cast<std::uint32_t> (i));
                     k != end; ++k)
                  visit (i, static_cast<std::size_t> (*k));
              }
      }
  }

  template <typename Visitor>
  void
  CellGrid::for_each_candidate_pair_by_cell (Visitor &&visit) const
  {
    // Half of the 26 neighbours: those ahead of the cell in (z, y, x) order.
    static constexpr int ahead[13][3] = {{1, 0, 0},   {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},   {-1, -1, 1},
                                         {0, -1, 1},  {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},   {1, 0, 1},
                                         {-1, 1, 1},  {0, 1, 1},  {1, 1, 1}};
    const std::size_t n_cells = cell_start.size () - 1;
    for (std::size_t cell = 0; cell < n_cells; ++cell)
      {
        const std::uint32_t begin = cell_start[cell], end = cell_start[cell + 1];
        if (begin == end)
          continue;
        for (std::uint32_t a = begin; a < end; ++a)
          for (std::uint32_t b = a + 1; b < end; ++b)
            visit (static_cast<std::size_t> (sorted[a]), static_cast<std::size_t> (sorted[b]));
        std::int64_t c[3];
        coordinates_of ((*points)[sorted[begin]], c);
        for (const auto &offset : ahead)
          {
            const std::int64_t at[3] = {c[0] + offset[0], c[1] + offset[1], c[2] + offset[2]};
            if (at[0] < 0 || at[1] < 0 || at[2] < 0 || at[0] >= n[0] || at[1] >= n[1] || at[2] >= n[2])
              continue;
            const std::int64_t other = cell_index (at);
            if (other < 0)
              continue;
            for (std::uint32_t a = begin; a < end; ++a)
              for (std::uint32_t b = cell_start[other]; b < cell_start[other + 1]; ++b)
                visit (static_cast<std::size_t> (sorted[a]), static_cast<std::size_t> (sorted[b]));
          }
      }
  }
} // namespace spall::dem
