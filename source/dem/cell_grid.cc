#include <spall/dem/cell_grid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spall::dem
{
  namespace
  {
    /** Coordinates per direction of the sparse grid: 21 bits each in a 64-bit key. */
    constexpr std::int64_t sparse_range = std::int64_t (1) << 21;
  } // namespace

  void
  CellGrid::coordinates_of (const Vec3 &x, std::int64_t c[3]) const
  {
    for (unsigned int d = 0; d < 3; ++d)
      {
        const double v = (x[d] - origin[d]) * inv_h;
        // NaN fails both comparisons and lands in cell 0, as do points below the box.
        c[d] = v >= 1. ? (v < static_cast<double> (n[d] - 1) ? static_cast<std::int64_t> (v) : n[d] - 1) : 0;
      }
  }

  std::int64_t
  CellGrid::cell_index (const std::int64_t c[3]) const
  {
    if (!sparse)
      return (c[2] * n[1] + c[1]) * n[0] + c[0];
    const std::uint64_t key = key_of (c);
    const auto found = std::lower_bound (occupied.begin (), occupied.end (), key);
    return found != occupied.end () && *found == key ? found - occupied.begin () : -1;
  }

  void
  CellGrid::build (const std::vector<Vec3> &pts, const std::size_t n_pts, const double cell_size)
  {
    if (!(cell_size > 0.))
      throw std::logic_error ("CellGrid: the cell size must be positive");
    points = &pts;
    n_points = n_pts;
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < n_pts; ++i)
      if (std::isfinite (pts[i].x + pts[i].y + pts[i].z))
        for (unsigned int d = 0; d < 3; ++d)
          {
            lo[d] = std::min (lo[d], pts[i][d]);
            hi[d] = std::max (hi[d], pts[i][d]);
          }
    origin = lo.x <= hi.x ? lo : Vec3{};
    inv_h = 1. / cell_size;
    double dense_cells = 1.;
    for (unsigned int d = 0; d < 3; ++d)
      dense_cells *= lo.x <= hi.x ? std::floor ((hi[d] - lo[d]) * inv_h) + 1. : 1.;
    sparse = !(dense_cells <= 8. * static_cast<double> (n_pts) + 1000.);
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = sparse ? sparse_range
                    : (lo.x <= hi.x ? static_cast<std::int64_t> (std::floor ((hi[d] - lo[d]) * inv_h)) + 1 : 1);

    point_cell.resize (n_pts);
    std::int64_t c[3];
    if (sparse)
      {
        for (std::size_t i = 0; i < n_pts; ++i)
          {
            coordinates_of (pts[i], c);
            point_cell[i] = static_cast<std::int64_t> (key_of (c));
          }
        occupied.assign (point_cell.begin (), point_cell.end ());
        std::sort (occupied.begin (), occupied.end ());
        occupied.erase (std::unique (occupied.begin (), occupied.end ()), occupied.end ());
        for (std::size_t i = 0; i < n_pts; ++i)
          point_cell[i] = std::lower_bound (occupied.begin (), occupied.end (), static_cast<std::uint64_t> (point_cell[i])) -
                          occupied.begin ();
      }
    else
      {
        occupied.clear ();
        for (std::size_t i = 0; i < n_pts; ++i)
          {
            coordinates_of (pts[i], c);
            point_cell[i] = cell_index (c);
          }
      }
    const std::size_t n_cells = sparse ? occupied.size () : static_cast<std::size_t> (n[0] * n[1] * n[2]);
    cell_start.assign (n_cells + 1, 0);
    for (std::size_t i = 0; i < n_pts; ++i)
      ++cell_start[point_cell[i] + 1];
    for (std::size_t k = 0; k < n_cells; ++k)
      cell_start[k + 1] += cell_start[k];
    sorted.resize (n_pts);
    std::vector<std::uint32_t> fill (cell_start.begin (), cell_start.end () - 1);
    for (std::size_t i = 0; i < n_pts; ++i)
      sorted[fill[point_cell[i]]++] = static_cast<std::uint32_t> (i);
  }
} // namespace spall::dem
