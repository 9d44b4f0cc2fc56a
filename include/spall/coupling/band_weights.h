#pragma once

#include <spall/base/vec3.h>
#include <spall/mesh/region.h>

#include <string>

namespace spall::coupling
{
  /** How the DEs' share of the energy falls across the band (COUPLING §1). */
  enum class WeightShape
  {
    /** w_D = 1 − s. */
    linear,
    /** w_D = 1 − 3 s² + 2 s³: smooth at both edges. */
    cubic,
    /** w_D = ½ across the band: COUPLING's counter-example (reflects more), for tests. */
    constant
  };

  /**
   * The overlap band of a DEM–FE coupling and its weights. The DEM zone is a region of
   * the host mesh; the band is its outer layer of width W, along the part of its surface
   * that it shares with the rest of the mesh (Region::signed_distance_within: free faces
   * of the body are no interface, nor faces of the zone closer to them than a DE
   * diameter, @p free_face_tolerance: no DE fits between). With s = 1 + (d + r) / W
   * clamped to [0, 1], d the signed distance to that surface and r = @p inset, s is 0 at
   * the band's inner edge and in the core, 1 from r inside the zone's surface on. The
   * coupling takes r = 3 mean radii: a packing keeps its outermost DE centres a radius or
   * more inside the zone, their links a diameter, and the assembly's free surface, short
   * of links, then weighs nothing (reflection 0.26 % at lambda = 6 d against 0.79 % with
   * r = 1 radius; doc/coupling.md); the DEs' weight w_D(s) and the FE's w_F = 1 − w_D share
   * every energy between them.
   */
  class BandWeights
  {
  public:
    /** Throws base::InputError naming @p where for a zone without a usable surface. */
    BandWeights (const mesh::Region &zone, const base::Vec3 &mesh_lower, const base::Vec3 &mesh_upper, double width,
                 WeightShape shape, double free_face_tolerance, double inset, const std::string &where);

    /** s at @p x: 0 in the core, 1 outside the DEM zone. */
    double band_coordinate (const base::Vec3 &x) const;
    double dem (const base::Vec3 &x) const { return dem_of (band_coordinate (x)); }
    double fe (const base::Vec3 &x) const { return 1. - dem (x); }
    /** Inside the band proper, 0 < s < 1. */
    bool in_band (const base::Vec3 &x) const
    {
      const double s = band_coordinate (x);
      return s > 0. && s < 1.;
    }
    double width () const { return band_width; }
    WeightShape shape () const { return weight_shape; }

    /** w_D of the band coordinate @p s. */
    double dem_of (double s) const;

  private:
    mesh::Region zone;
    base::Vec3 lower, upper;
    double band_width;
    WeightShape weight_shape;
    double tolerance, inset;
    std::string where;
  };
} // namespace spall::coupling
