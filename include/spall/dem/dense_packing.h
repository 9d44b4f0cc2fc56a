#pragma once

#include <spall/base/vec3.h>
#include <spall/dem/test_packings.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace spall::dem
{
  /** The space to fill: a bounding box and the signed distance to its surface. */
  struct PackingDomain
  {
    Vec3 lower, upper;
    /** Negative inside; need not be exact far from the surface, only a bound. */
    std::function<double (const Vec3 &)> signed_distance;
  };

  struct DensePackingSettings
  {
    /** Mean radius; radii uniform in [R_min, R_max] with R_max / R_min = radius_ratio. */
    double mean_radius = 0.01, radius_ratio = 3.;
    /** Number of DEs; 0: as many as target_compactness gives with mean_radius. */
    std::size_t count = 0;
    double target_compactness = 0.62;
    std::uint64_t seed = 1;
    /**
     * Largest overlap of two DEs and protrusion through the surface, in R_min. An
     * overlap only shortens a link's rest length; a protrusion puts matter outside.
     */
    double overlap_tolerance = 0.02, protrusion_tolerance = 0.01;
    unsigned int max_iterations = 20000;
  };

  struct DensePackingStats
  {
    unsigned int iterations = 0;
    double volume = 0., max_overlap = 0., max_protrusion = 0.;
    /** Factor applied to all radii when the target compactness could not be reached. */
    double radius_scale = 1.;
    bool converged = false;
  };

  /**
   * Fills @p domain with a disordered polydisperse sphere assembly by growth and
   * collective rearrangement: centres drawn at random inside, radii grown from half
   * size to full size (3 % per sweep) while every overlap between two spheres and every
   * protrusion through the surface is removed by moving the centres (each pair shares
   * the correction in proportion to the other's volume), then relaxed at full size
   * until every overlap and protrusion is below its tolerance, the radii shrinking
   * slightly whenever the relaxation stalls. Random positions and no preferred axis
   * make the contact fabric isotropic. Deterministic for a seed (serial).
   */
  std::vector<Sphere> dense_packing (const PackingDomain &domain, const DensePackingSettings &settings,
                                     DensePackingStats *stats = nullptr);

  /** Volume of @p domain, by counting the centres of a fine grid of cells. */
  double domain_volume (const PackingDomain &domain, std::size_t n_cells = 4000000);

  /** The radii a dense packing draws: uniform in [r_min, r_max], with E[r^3]. */
  struct RadiusRange
  {
    double r_min, r_max, mean_cube;
    explicit RadiusRange (const DensePackingSettings &settings);
    double draw (double unit_random) const { return r_min + (r_max - r_min) * unit_random; }
  };

  /**
   * The moves that remove the overlap of spheres i and j (centres @p xi, @p xj, radii
   * @p ri, @p rj), over-relaxed by @p over_relaxation: i moves away from j by its share
   * (the other's volume over both), j away from i by the rest. False where they do not
   * overlap; @p overlap receives the overlap.
   */
  inline bool
  overlap_moves (const Vec3 &xi, const Vec3 &xj, const double ri, const double rj, const double over_relaxation,
                 double &overlap, Vec3 &move_i, Vec3 &move_j)
  {
    const Vec3 d = xj - xi;
    const double contact = ri + rj, dist2 = norm_square (d);
    if (dist2 >= contact * contact)
      return false;
    const double dist = std::sqrt (dist2);
    overlap = contact - dist;
    const Vec3 e = dist > 0. ? (1. / dist) * d : Vec3{1., 0., 0.};
    const double vi = ri * ri * ri, vj = rj * rj * rj;
    move_i = (over_relaxation * overlap * vj / (vi + vj)) * e;
    move_j = (over_relaxation * overlap * vi / (vi + vj)) * e;
    return true;
  }

  /** Outward unit normal of the domain's surface at @p x, by central differences of step @p h. */
  Vec3 outward_normal (const PackingDomain &domain, const Vec3 &x, double h);
} // namespace spall::dem
