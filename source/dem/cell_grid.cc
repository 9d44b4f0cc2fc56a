#include <spall/dem/cell_grid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spall::dem
{
  std::int64_t
  CellGrid::cell_of (const Vec3 &x, int &cx, int &cy, int &cz) const
  {
    cx = std::clamp (static_cast<int> ((x.x - origin.x) * inv_h), 0, nx - 1);
    cy = std::clamp (static_cast<int> ((x.y - origin.y) * inv_h), 0, ny - 1);
    cz = std::clamp (static_cast<int> ((x.z - origin.z) * inv_h), 0, nz - 1);
    return (static_cast<std::int64_t> (cz) * ny + cy) * nx + cx;
  }

  void
  CellGrid::build (const std::vector<Vec3> &pts, const std::size_t n, const double cell_size)
  {
    if (!(cell_size > 0.))
      throw std::logic_error ("CellGrid: the cell size must be positive");
    points = &pts;
    n_points = n;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        {
          lo[d] = std::min (lo[d], pts[i][d]);
          hi[d] = std::max (hi[d], pts[i][d]);
        }
    origin = n > 0 ? lo : Vec3{};
    // Cap the cell count so that a few DEs flying far away cannot blow up memory: the
    // grid stays correct with larger cells, only less selective.
    double h = cell_size;
    auto count = [&] (unsigned int d) {
      return n > 0 ? static_cast<int> (std::floor ((hi[d] - lo[d]) / h)) + 1 : 1;
    };
    while (static_cast<double> (count (0)) * count (1) * count (2) > 8. * n + 1000.)
      h *= 1.5;
    inv_h = 1. / h;
    nx = count (0);
    ny = count (1);
    nz = count (2);
    const std::size_t n_cells = static_cast<std::size_t> (nx) * ny * nz;
    cell_start.assign (n_cells + 1, 0);
    point_cell.resize (n);
    int cx, cy, cz;
    for (std::size_t i = 0; i < n; ++i)
      {
        point_cell[i] = cell_of (pts[i], cx, cy, cz);
        ++cell_start[point_cell[i] + 1];
      }
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_start[c + 1] += cell_start[c];
    sorted.resize (n);
    std::vector<std::uint32_t> fill (cell_start.begin (), cell_start.end () - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted[fill[point_cell[i]]++] = static_cast<std::uint32_t> (i);
  }
} // namespace spall::dem
