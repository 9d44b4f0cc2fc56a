#pragma once

#include <spall/base/vec3.h>

#include <string>
#include <vector>

namespace spall::mesh
{
  class HostMesh;

  /** Signed distance to an axis-aligned box (negative inside). */
  double box_signed_distance (const base::Vec3 &x, const base::Vec3 &lower, const base::Vec3 &upper);
  /**
   * Signed distance to {radial <= 0 and axial <= 0} from the signed distances to its two
   * bounding surfaces, meeting at a right angle (a capped cylinder).
   */
  double capped_signed_distance (double radial, double axial);

  /**
   * A named part of space that selects DE groups, loads and the DEM zone. Written in
   * scene files as one of
   *   all
   *   box X0 Y0 Z0 X1 Y1 Z1                 (corners, m)
   *   sphere X Y Z R
   *   cylinder X0 Y0 Z0 X1 Y1 Z1 R          (axis end points and radius)
   *   material ID                           (cells of the host mesh with that id)
   * or one of these followed by `minus REGION` (any number of times): the first region
   * without the others, e.g. an L-shaped block `box 0 0 0 2 2 1 minus box 1 1 -1 3 3 2`.
   */
  class Region
  {
  public:
    /** Parses @p spec; throws base::InputError naming @p where on bad input. */
    static Region parse (const std::string &spec, const std::string &where,
                         const HostMesh &mesh);
    static std::string syntax ();

    bool contains (const base::Vec3 &x) const;
    const std::string &description () const { return text; }

    /**
     * Signed distance to the region's surface, negative inside (exact for one shape,
     * a bound from inside for `minus`: the max of the shape's and the negated holes'
     * distances); -infinity for `all`. Throws base::InputError for `material`, whose
     * surface is not known in closed form.
     */
    double signed_distance (const base::Vec3 &x) const;
    /**
     * The signed distance to the part of the region's surface that lies inside the box
     * [@p lower, @p upper] (the host mesh's bounding box): a face of a box, or an end cap of
     * a cylinder, that lies within @p tolerance of the box's boundary or beyond it is taken
     * away, so that the region goes on through it. What a DEM–FE coupling's band follows: the surface the
     * DEM zone shares with the rest of the mesh, not the free faces of the body. A box, a
     * sphere or a cylinder without holes; throws base::InputError naming @p where for
     * others.
     */
    double signed_distance_within (const base::Vec3 &x, const base::Vec3 &lower, const base::Vec3 &upper,
                                   double tolerance, const std::string &where) const;
    /** True for box, sphere and cylinder (and these minus others): a finite region. */
    bool bounded () const;
    /** Shrinks the box [lower, upper] to its intersection with a box holding the region. */
    void clip_box (base::Vec3 &lower, base::Vec3 &upper) const;

  private:
    enum class Kind
    {
      all,
      box,
      sphere,
      cylinder,
      material
    };
    static Region parse_one (const std::string &spec, const std::string &where,
                             const HostMesh &mesh);
    double shape_signed_distance (const base::Vec3 &x) const;

    Kind kind = Kind::all;
    std::vector<Region> holes;
    base::Vec3 a, b;
    double radius = 0.;
    int material = 0;
    const HostMesh *mesh = nullptr;
    std::string text;
  };
} // namespace spall::mesh
