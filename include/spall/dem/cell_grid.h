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

  private:
    std::int64_t cell_of (const Vec3 &x, int &cx, int &cy, int &cz) const;

    const std::vector<Vec3> *points = nullptr;
    std::size_t n_points = 0;
    Vec3 origin;
    double inv_h = 1.;
    int nx = 1, ny = 1, nz = 1;
    std::vector<std::uint32_t> cell_start, sorted;
    std::vector<std::int64_t> point_cell;
  };

  template <typename Visitor>
  void
  CellGrid::for_each_candidate_pair (Visitor &&visit) const
  {
    for (std::size_t i = 0; i < n_points; ++i)
      {
        int cx, cy, cz;
        cell_of ((*points)[i], cx, cy, cz);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              {
                const int x = cx + dx, y = cy + dy, z = cz + dz;
                if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz)
                  continue;
                const std::int64_t c = (static_cast<std::int64_t> (z) * ny + y) * nx + x;
                // A cell lists its points in increasing index (counting sort): the
                // partners j > i start after a binary search.
                const auto end = sorted.begin () + cell_start[c + 1];
                for (auto k = std::upper_bound (sorted.begin () + cell_start[c], end, static_cast<std::uint32_t> (i));
                     k != end; ++k)
                  visit (i, static_cast<std::size_t> (*k));
              }
      }
  }
} // namespace spall::dem
