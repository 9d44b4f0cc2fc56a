#pragma once

#include <spall/bars/rotation.h>
#include <spall/base/vec3.h>
#include <spall/dem/wall_shape.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace spall::rigid
{
  using base::Vec3;

  /**
   * A closed, consistently oriented triangulated surface: the shape of a rigid body read
   * from a gmsh surface mesh (`Shape = mesh`). At construction it is checked (every edge
   * shared by exactly two triangles that run it in opposite directions; a positive
   * enclosed volume, the triangles turned outwards if the file has them inwards), its
   * unit-density mass properties are integrated exactly (signed tetrahedra from the
   * origin: volume, centroid, inertia tensor) and it is moved to its principal frame:
   * centroid at the origin, axes along the inertia tensor's eigenvectors, `axes()`
   * telling where they lie in the file's frame.
   *
   * locate() is the exact signed distance to the triangles: the nearest point of each
   * (its face, an edge or a corner), the sign by the angle-weighted pseudonormal of that
   * feature (Bærentsen and Aanæs), robust at edges and corners. The search visits every
   * triangle, skipping those whose bounding sphere is farther than the best so far: a
   * body of some hundreds of triangles, not a scanned part of millions.
   */
  class TriangleSurface
  {
  public:
    /** @p corners and @p triangles (indices, any orientation) as read; @p where names the file for messages. */
    TriangleSurface (std::vector<Vec3> corners, std::vector<std::array<std::uint32_t, 3>> triangles,
                     const std::string &where);

    dem::SurfacePoint locate (const Vec3 &x) const;
    double volume () const { return enclosed; }
    /** The principal moments of inertia at unit density, along the principal axes. */
    const Vec3 &principal_moments () const { return moments; }
    /** The principal axes as columns, in the file's frame. */
    const bars::Mat3 &axes () const { return principal_axes; }
    /** Where the centroid lies in the file's frame. */
    const Vec3 &centroid () const { return centre; }
    double bounding_radius () const { return reach; }
    /** The corners and triangles, in the principal frame, facing out. */
    const std::vector<Vec3> &corners () const { return points; }
    const std::vector<std::array<std::uint32_t, 3>> &triangles () const { return faces; }

  private:
    void check_closed (const std::string &where) const;
    void move_to_principal_frame ();
    void find_pseudonormals ();

    std::vector<Vec3> points;
    std::vector<std::array<std::uint32_t, 3>> faces;
    /** Per triangle: its unit normal, its edges' pseudonormals (edge k from corner k to k + 1), its bounding sphere. */
    std::vector<Vec3> face_normal;
    std::vector<std::array<Vec3, 3>> edge_normal;
    std::vector<Vec3> sphere_centre;
    std::vector<double> sphere_radius;
    std::vector<Vec3> corner_normal;
    double enclosed = 0., reach = 0.;
    Vec3 moments, centre;
    bars::Mat3 principal_axes;
  };

  /**
   * Reads the triangles and quadrilaterals (split in two) of a gmsh mesh, format 2.2 or
   * 4.1 in ASCII, times @p scale (a mesh in mm: 1e-3). Throws base::InputError naming
   * the file and @p where on what it cannot read.
   */
  void read_gmsh_surface (const std::string &file, double scale, const std::string &where, std::vector<Vec3> &corners,
                          std::vector<std::array<std::uint32_t, 3>> &triangles);
} // namespace spall::rigid
