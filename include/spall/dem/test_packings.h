#pragma once

#include <spall/base/vec3.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace spall::dem
{
  using base::Vec3;

  /** A sphere of a packing: centre and radius. */
  struct Sphere
  {
    Vec3 centre;
    double radius;
  };

  /** Says whether a sphere (centre, radius) belongs to the region being filled. */
  using SphereFilter = std::function<bool (const Vec3 &, double)>;

  /**
   * Simple packings for verification scenes and tests, until [pack] brings the dense
   * polydisperse generator. Each fills the box [lower, upper] and keeps the spheres
   * that @p keep accepts, ordered by z, then y, then x of their lattice index (the
   * order is the global id order).
   */
  enum class LatticeType
  {
    simple_cubic, ///< spacing 2R along the axes: 6 touching neighbours
    face_centred  ///< fcc, spacing 2R between nearest neighbours: 12 touching neighbours
  };

  std::vector<Sphere> lattice_packing (LatticeType type, double radius, const Vec3 &lower,
                                       const Vec3 &upper, const SphereFilter &keep);

  /**
   * Random sequential addition of non-overlapping spheres with radii uniform in
   * [R_min, R_max] (R_max/R_min = @p radius_ratio, mean @p mean_radius): loose
   * (compactness about 0.3) and disordered. Stops after @p n_target spheres or
   * @p max_failures consecutive rejected attempts. Reproducible for a given @p seed.
   */
  std::vector<Sphere> random_loose_packing (double mean_radius, double radius_ratio,
                                            const Vec3 &lower, const Vec3 &upper,
                                            const SphereFilter &keep, std::size_t n_target,
                                            std::uint64_t seed,
                                            std::size_t max_failures = 20000);
} // namespace spall::dem
