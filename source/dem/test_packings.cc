#include <spall/dem/test_packings.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace spall::dem
{
  std::vector<Sphere>
  lattice_packing (const LatticeType type, const double r, const Vec3 &lower, const Vec3 &upper,
                   const SphereFilter &keep)
  {
    // fcc: cubic cell of side 2 sqrt(2) R with 4 spheres; simple cubic: side 2R, 1 sphere.
    const bool fcc = type == LatticeType::face_centred;
    const double a = fcc ? 2. * std::sqrt (2.) * r : 2. * r;
    const std::vector<Vec3> basis =
      fcc ? std::vector<Vec3>{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}
          : std::vector<Vec3>{{0, 0, 0}};
    int n[3];
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = static_cast<int> (std::floor ((upper[d] - lower[d] - 2. * r) / a + 1e-9)) + 1;
    std::vector<Sphere> spheres;
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          for (const Vec3 &b : basis)
            {
              const Vec3 x{lower.x + r + a * (i + b.x), lower.y + r + a * (j + b.y),
                           lower.z + r + a * (k + b.z)};
              bool inside = true;
              for (unsigned int d = 0; d < 3; ++d)
                inside = inside && x[d] + r <= upper[d] * (1. + 1e-12) + 1e-12 * r;
              if (inside && keep (x, r))
                spheres.push_back ({x, r});
            }
    return spheres;
  }

  std::vector<Sphere>
  random_loose_packing (const double mean_radius, const double radius_ratio, const Vec3 &lower,
                        const Vec3 &upper, const SphereFilter &keep, const std::size_t n_target,
                        const std::uint64_t seed, const std::size_t max_failures)
  {
    const double r_min = 2. * mean_radius / (1. + radius_ratio);
    const double r_max = radius_ratio * r_min;
    std::mt19937_64 random (seed);
    std::uniform_real_distribution<double> unit (0., 1.);
    // A fixed grid of cells of at least 2 R_max; each stores the spheres whose centre it
    // holds. Not finer than one sphere of the target per cell: tiny radii in a large box
    // would ask for billions of empty cells.
    const double volume = (upper.x - lower.x) * (upper.y - lower.y) * (upper.z - lower.z);
    const double per_sphere = volume / static_cast<double> (std::max<std::size_t> (n_target, 1));
    const double h = std::max (2. * r_max, std::cbrt (per_sphere));
    int n[3];
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = std::max (1, static_cast<int> (std::ceil ((upper[d] - lower[d]) / h)));
    std::vector<std::vector<std::uint32_t>> cells (static_cast<std::size_t> (n[0]) * n[1] * n[2]);
    auto cell_index = [&] (const Vec3 &x, int c[3]) {
      for (unsigned int d = 0; d < 3; ++d)
        c[d] = std::clamp (static_cast<int> ((x[d] - lower[d]) / h), 0, n[d] - 1);
    };
    std::vector<Sphere> spheres;
    std::size_t failures = 0;
    while (spheres.size () < n_target && failures < max_failures)
      {
        const double r = r_min + (r_max - r_min) * unit (random);
        Vec3 x;
        for (unsigned int d = 0; d < 3; ++d)
          x[d] = lower[d] + r + (upper[d] - lower[d] - 2. * r) * unit (random);
        bool free = keep (x, r);
        int c[3];
        cell_index (x, c);
        for (int dz = -1; free && dz <= 1; ++dz)
          for (int dy = -1; free && dy <= 1; ++dy)
            for (int dx = -1; free && dx <= 1; ++dx)
              {
                const int cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
                if (cx < 0 || cy < 0 || cz < 0 || cx >= n[0] || cy >= n[1] || cz >= n[2])
                  continue;
                for (const std::uint32_t s : cells[(static_cast<std::size_t> (cz) * n[1] + cy) * n[0] + cx])
                  {
                    const double reach = r + spheres[s].radius;
                    if (norm_square (spheres[s].centre - x) < reach * reach)
                      {
                        free = false;
                        break;
                      }
                  }
              }
        if (!free)
          {
            ++failures;
            continue;
          }
        failures = 0;
        cells[(static_cast<std::size_t> (c[2]) * n[1] + c[1]) * n[0] + c[0]].push_back (
          static_cast<std::uint32_t> (spheres.size ()));
        spheres.push_back ({x, r});
      }
    return spheres;
  }
} // namespace spall::dem
