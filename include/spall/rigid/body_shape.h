#pragma once

#include <spall/bars/rotation.h>
#include <spall/base/vec3.h>
#include <spall/dem/wall_shape.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace spall::rigid
{
  using base::Vec3;
  class TriangleSurface;

  /** Volume, centre and principal moments of a shape of unit density, in its own frame. */
  struct MassProperties
  {
    double volume = 0.;
    /** The centre of mass in the shape's frame (on the axis of a cylinder). */
    Vec3 centroid;
    /** The moments of inertia about the centre of mass along the frame's axes (its principal axes). */
    Vec3 principal_moments;
  };

  /**
   * The solid shape of a rigid body, in the body's frame (its axes, origin at the centre
   * of mass once `centre_on_mass` has been called):
   * - sphere of `radius`;
   * - box of `half_size` along x, y, z;
   * - cylinder of `radius` and `length` along z, its tail a flat end, its nose (at +z)
   *   flat, hemispherical (a radius-R cap, part of the length) or a tangent ogive of
   *   radius `ogive_calibres` × 2R (the CRH of ballistics; nose length
   *   sqrt(ρ² − (ρ − R)²)), the missiles and falling drums of impact tests;
   * - mesh: a closed triangulated surface read from gmsh (TriangleSurface), in its
   *   principal frame (frame_axes() gives the file's): an engine, a cask, a rock.
   * A cylinder is a revolved profile of segments and one arc, so that its distance and
   * its mass properties are those of a plane curve: exact distances, and integrals
   * by Gauss rules on the arc's angle (smooth to the tip, where r(z) is not).
   */
  class BodyShape
  {
  public:
    enum class Kind
    {
      sphere,
      box,
      cylinder,
      mesh
    };
    enum class Nose
    {
      flat,
      hemispherical,
      ogive
    };

    static BodyShape sphere (double radius);
    static BodyShape box (const Vec3 &half_size);
    static BodyShape cylinder (double radius, double length, Nose nose, double ogive_calibres);
    /** A closed surface mesh (@p file names it in describe()), in its principal frame. */
    static BodyShape mesh (std::shared_ptr<const TriangleSurface> surface, const std::string &file);
    /** A mesh's principal axes in its file's frame (columns); the identity for the others. */
    bars::Mat3 frame_axes () const;

    /**
     * Where point @p x of the body's frame is: distance to the surface (negative inside)
     * and the outward normal there.
     */
    dem::SurfacePoint locate (const Vec3 &x) const;
    MassProperties unit_density_properties () const;
    /** Moves the frame's origin to the centre of mass, so that locate and the moments refer to it. */
    void centre_on_mass ();
    /** The largest distance of a surface point from the origin: no DE farther than it plus its radius touches. */
    double bounding_radius () const;
    /** The tip of a cylinder's nose (the point at +z on the axis), the centre of others, in the frame. */
    Vec3 nose_tip () const;

    /** A triangulation of the surface in the frame, for pictures (VTU output): its corners and their indices. */
    void surface (std::vector<Vec3> &corners, std::vector<std::array<std::uint32_t, 3>> &triangles) const;

    Kind kind () const { return shape_kind; }
    std::string describe () const;

  private:
    /** A cylinder's profile in (z, r): the nose's arc (hemisphere, ogive) as centre, radius and start z. */
    struct Arc
    {
      double z0 = 0., r0 = 0., radius = 0., start = 0.;
    };
    dem::SurfacePoint locate_in_cylinder (const Vec3 &x) const;
    Arc nose_arc () const;
    double nose_length () const;

    Kind shape_kind = Kind::sphere;
    std::shared_ptr<const TriangleSurface> mesh_surface;
    std::string mesh_file;
    Nose nose = Nose::flat;
    double radius = 0., length = 0., ogive_calibres = 0.;
    Vec3 half_size;
    /** Where the frame's origin is in the shape's construction frame (a cylinder's tail centre at 0). */
    Vec3 origin;
  };
} // namespace spall::rigid
