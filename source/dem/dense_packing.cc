#include <spall/base/exceptions.h>
#include <spall/dem/cell_grid.h>
#include <spall/dem/dense_packing.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace spall::dem
{
  namespace
  {
    /**
     * Reorders the spheres by cell of a grid of size @p h (z, then y, then x), so that
     * neighbours sit close in memory: the sweeps then hit the cache instead of memory.
     */
    void
    sort_by_cell (std::vector<Vec3> &x, std::vector<double> &radius, const double h)
    {
      Vec3 lo{1e300, 1e300, 1e300};
      for (const Vec3 &c : x)
        for (unsigned int d = 0; d < 3; ++d)
          lo[d] = std::min (lo[d], c[d]);
      std::vector<std::pair<std::uint64_t, std::uint32_t>> key (x.size ());
      for (std::size_t i = 0; i < x.size (); ++i)
        {
          const auto cell = [&] (unsigned int d) { return static_cast<std::uint64_t> ((x[i][d] - lo[d]) / h); };
          key[i] = {(cell (2) << 42) | (cell (1) << 21) | cell (0), static_cast<std::uint32_t> (i)};
        }
      std::sort (key.begin (), key.end ());
      std::vector<Vec3> x_sorted (x.size ());
      std::vector<double> r_sorted (x.size ());
      for (std::size_t k = 0; k < key.size (); ++k)
        {
          x_sorted[k] = x[key[k].second];
          r_sorted[k] = radius[key[k].second];
        }
      x.swap (x_sorted);
      radius.swap (r_sorted);
    }

    struct Pair
    {
      std::uint32_t i, j;
    };

    /** Pairs closer than the sum of their radii plus @p skin. */
    std::vector<Pair>
    near_pairs (const std::vector<Vec3> &x, const std::vector<double> &r, const double r_max,
                const double skin)
    {
      std::vector<Pair> pairs;
      CellGrid grid;
      grid.build (x, x.size (), 2. * r_max + skin);
      grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
        const double reach = r[i] + r[j] + skin;
        if (norm_square (x[j] - x[i]) < reach * reach)
          pairs.push_back ({static_cast<std::uint32_t> (i), static_cast<std::uint32_t> (j)});
      });
      return pairs;
    }

    /** The pairs of @p from closer than the sum of their radii plus @p skin, in order. */
    std::vector<Pair>
    near_pairs (const std::vector<Pair> &from, const std::vector<Vec3> &x, const std::vector<double> &r,
                const double skin)
    {
      std::vector<Pair> pairs;
      pairs.reserve (from.size ());
      for (const Pair &p : from)
        {
          const double reach = r[p.i] + r[p.j] + skin;
          if (norm_square (x[p.j] - x[p.i]) < reach * reach)
            pairs.push_back (p);
        }
      return pairs;
    }

    /** Whether some centre of @p x lies farther than @p distance from its place in @p before. */
    bool
    moved_farther (const std::vector<Vec3> &x, const std::vector<Vec3> &before, const double distance)
    {
      if (before.size () != x.size ())
        return true;
      for (std::size_t i = 0; i < x.size (); ++i)
        if (norm_square (x[i] - before[i]) > distance * distance)
          return true;
      return false;
    }
  } // namespace

  Vec3
  outward_normal (const PackingDomain &domain, const Vec3 &x, const double h)
  {
    Vec3 g;
    for (unsigned int d = 0; d < 3; ++d)
      {
        Vec3 p = x, m = x;
        p[d] += h;
        m[d] -= h;
        g[d] = domain.signed_distance (p) - domain.signed_distance (m);
      }
    const double n = norm (g);
    return n > 0. ? (1. / n) * g : Vec3{};
  }

  RadiusRange::RadiusRange (const DensePackingSettings &s)
    : r_min (2. * s.mean_radius / (1. + s.radius_ratio))
    , r_max (s.radius_ratio * r_min)
    // Uniform radii in [a, b]: E[r^3] = (b^4 - a^4) / (4 (b - a)).
    , mean_cube (s.radius_ratio > 1. ? (std::pow (r_max, 4) - std::pow (r_min, 4)) / (4. * (r_max - r_min))
                                     : std::pow (r_min, 3))
  {}

  double
  domain_volume (const PackingDomain &domain, const std::size_t n_cells)
  {
    const Vec3 size = domain.upper - domain.lower;
    const double h = std::cbrt (size.x * size.y * size.z / static_cast<double> (n_cells));
    const int nx = std::max (1, int (std::ceil (size.x / h))), ny = std::max (1, int (std::ceil (size.y / h))),
              nz = std::max (1, int (std::ceil (size.z / h)));
    const Vec3 cell{size.x / nx, size.y / ny, size.z / nz};
    std::size_t inside = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          inside += domain.signed_distance (domain.lower + Vec3{(i + 0.5) * cell.x, (j + 0.5) * cell.y,
                                                                (k + 0.5) * cell.z}) < 0.;
    return static_cast<double> (inside) * cell.x * cell.y * cell.z;
  }

  std::vector<Sphere>
  dense_packing (const PackingDomain &domain, const DensePackingSettings &s, DensePackingStats *stats)
  {
    const RadiusRange radii (s);
    const double r_min = radii.r_min, r_max = radii.r_max;
    // Volume cells of about half a mean radius (at most 4 million): the count of DEs
    // needs the volume to a fraction of a percent.
    const Vec3 box = domain.upper - domain.lower;
    const double cell = 0.5 * s.mean_radius;
    const double volume = domain_volume (
      domain, static_cast<std::size_t> (std::min (4e6, std::max (1e4, box.x * box.y * box.z / (cell * cell * cell)))));
    const std::size_t n = s.count > 0 ? s.count
                                      : static_cast<std::size_t> (std::llround (
                                          s.target_compactness * volume / (4. / 3. * M_PI * radii.mean_cube)));
    base::check_input (n > 0 && n < 2000000000, "dense packing: the region of volume " + std::to_string (volume) +
                                                  " m^3 gives " + std::to_string (n) + " DEs of mean radius " +
                                                  std::to_string (s.mean_radius) + " m");
    std::mt19937_64 random (s.seed);
    std::uniform_real_distribution<double> unit (0., 1.);
    std::vector<double> radius (n);
    for (double &r : radius)
      r = radii.draw (unit (random));
    base::check_input (volume > 0., "dense packing: the region is empty (volume 0)");
    std::vector<Vec3> x (n);
    for (Vec3 &c : x)
      for (int attempt = 0;; ++attempt)
        {
          base::check_input (attempt < 10000000, "dense packing: no point found inside the region");
          c = domain.lower + Vec3{unit (random) * (domain.upper.x - domain.lower.x),
                                  unit (random) * (domain.upper.y - domain.lower.y),
                                  unit (random) * (domain.upper.z - domain.lower.z)};
          if (domain.signed_distance (c) < 0.)
            break;
        }

    // Growth from half size, then relaxation at full size.
    // Half the tolerances for the stop test: the last correction step moves DEs again.
    const double overlap_tolerance = 0.5 * s.overlap_tolerance * r_min;
    const double protrusion_tolerance = 0.5 * s.protrusion_tolerance * r_min;
    // Two-level Verlet lists: the pairs within skin R_min / 2, filtered from a coarse
    // list within 3 R_min made by the cell grid. A pair outside the coarse list cannot
    // come within the fine skin before some centre has moved by (coarse - fine) / 2,
    // five times the fine trigger: the grid search, 3/4 of the time with one list, runs
    // far less often, and a fine rebuild reads a dozen pairs per sphere in order
    // (measured on 300,000 DEs: 66 s -> 48 s; coarse skins 1.5 / 2 / 2.5 / 3.5 R_min
    // were slower on 50,000).
    const double skin = 0.5 * r_min, coarse_skin = 3.0 * r_min;
    std::vector<double> r (n);
    std::vector<Vec3> at_build, at_coarse_build;
    std::vector<Pair> pairs, coarse_pairs;
    std::vector<std::uint8_t> near_surface (n);
    DensePackingStats result;
    result.volume = volume;
    // Each sweep moves the centres at once (Gauss-Seidel: twice as fast as moving them
    // all after the sweep, and denser), by 1.8 times the share of the overlap
    // (over-relaxation: near jamming the plain correction converges slowly; measured,
    // 1.8 gives a denser packing in fewer sweeps than 1, 1.3 or 1.6). The count is set for the target compactness
    // over the whole volume, but the surface keeps the DEs next to it looser: when the
    // relaxation stalls (the worst overlap has not dropped by 10 % over a window of 30
    // sweeps), every radius shrinks by 0.1 %.
    double scale = 0.5, size = 1., window_start_overlap = 1e300;
    const unsigned int window = 30;
    const double over_relaxation = 1.8;
    for (unsigned int it = 0; it < s.max_iterations; ++it)
      {
        scale = std::min (1., scale * 1.03);
        for (std::size_t i = 0; i < n; ++i)
          r[i] = size * scale * radius[i];
        const bool rebuild_coarse = moved_farther (x, at_coarse_build, 0.5 * (coarse_skin - skin));
        if (rebuild_coarse)
          {
            sort_by_cell (x, radius, 2. * r_max);
            for (std::size_t i = 0; i < n; ++i)
              r[i] = size * scale * radius[i];
          }
        if (rebuild_coarse || moved_farther (x, at_build, 0.5 * skin))
          {
            // With the full radii (of the current size): the lists stay valid while the
            // radii grow towards them.
            std::vector<double> full (n);
            for (std::size_t i = 0; i < n; ++i)
              full[i] = size * radius[i];
            if (rebuild_coarse)
              {
                coarse_pairs = near_pairs (x, full, r_max, coarse_skin);
                at_coarse_build = x;
              }
            pairs = near_pairs (coarse_pairs, x, full, skin);
            at_build = x;
            // DEs deeper than their radius plus the skin cannot reach the surface
            // before the next rebuild: their distance is not evaluated until then.
            for (std::size_t i = 0; i < n; ++i)
              near_surface[i] = domain.signed_distance (x[i]) + radius[i] + skin > 0.;
          }
        double worst_overlap = 0., worst_protrusion = 0.;
        for (const Pair &p : pairs)
          {
            double overlap;
            Vec3 move_i, move_j;
            if (!overlap_moves (x[p.i], x[p.j], r[p.i], r[p.j], over_relaxation, overlap, move_i, move_j))
              continue;
            worst_overlap = std::max (worst_overlap, overlap);
            x[p.i] -= move_i;
            x[p.j] += move_j;
          }
        for (std::size_t i = 0; i < n; ++i)
          {
            if (!near_surface[i])
              continue;
            const double protrusion = domain.signed_distance (x[i]) + r[i];
            if (protrusion > 0.)
              {
                worst_protrusion = std::max (worst_protrusion, protrusion);
                x[i] -= protrusion * outward_normal (domain, x[i], 0.1 * r_min);
              }
          }
        result.iterations = it + 1;
        result.max_overlap = worst_overlap / r_min;
        result.max_protrusion = worst_protrusion / r_min;
        if (scale == 1. && worst_overlap <= overlap_tolerance && worst_protrusion <= protrusion_tolerance)
          {
            result.converged = true;
            break;
          }
        if (scale == 1. && it % window == 0)
          {
            const double worst = std::max (worst_overlap, worst_protrusion);
            if (worst > 0.9 * window_start_overlap)
              size *= 0.999;
            window_start_overlap = worst;
          }
      }
    result.radius_scale = size;
    if (stats)
      *stats = result;
    std::vector<Sphere> spheres (n);
    for (std::size_t i = 0; i < n; ++i)
      spheres[i] = {x[i], r[i]};
    return spheres;
  }
} // namespace spall::dem
