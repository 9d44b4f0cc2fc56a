#pragma once

#include <spall/base/vec3.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  using base::Vec3;

  /** Where a DE centre is with respect to a rigid surface: signed distance and unit normal. */
  struct SurfacePoint
  {
    /** Distance from the surface to the centre, negative once the centre is past it. */
    double distance;
    /** Unit normal of the surface there, towards the side the DEs stay on. */
    Vec3 normal;
  };

  /**
   * The geometry of a rigid wall (RigidWall), relative to its reference point c, which
   * moves with the wall:
   * - plane: through c, DEs on the side of `direction` (its unit normal);
   * - box: a rigid block, axis-aligned, centre c, half sides `half_size`, DEs outside
   *   (an impactor, a support);
   * - cylinder: of infinite length, axis `direction` through c, radius `radius`; the
   *   DEs outside it (a roller, a bar) or inside it (a confining tube);
   * - sphere: centre c, radius `radius`, the DEs outside (a projectile, a falling rock).
   */
  struct WallShape
  {
    enum class Kind
    {
      plane,
      box,
      cylinder,
      sphere
    };
    Kind kind = Kind::plane;
    Vec3 direction{0., 0., 1.};
    Vec3 half_size{};
    double radius = 0.;
    bool inside = false;

    /** Where the centre @p x is, the wall's reference point being at @p c. */
    SurfacePoint
    locate (const Vec3 &x, const Vec3 &c) const
    {
      const Vec3 q = x - c;
      switch (kind)
        {
          case Kind::plane:
            return {dot (q, direction), direction};
          case Kind::box:
            return locate_in_box (q);
          case Kind::cylinder:
            {
              const Vec3 radial = q - dot (q, direction) * direction;
              const double rho = norm (radial);
              // On the axis any radial direction will do: take one normal to the axis.
              const Vec3 out = rho > 0. ? (1. / rho) * radial : any_normal_to (direction);
              return inside ? SurfacePoint{radius - rho, -1. * out} : SurfacePoint{rho - radius, out};
            }
          case Kind::sphere:
            {
              const double rho = norm (q);
              return {rho - radius, rho > 0. ? (1. / rho) * q : direction};
            }
        }
      return {0., direction};
    }

  private:
    SurfacePoint
    locate_in_box (const Vec3 &q) const
    {
      Vec3 nearest;
      for (unsigned int d = 0; d < 3; ++d)
        nearest[d] = std::clamp (q[d], -half_size[d], half_size[d]);
      const Vec3 gap = q - nearest;
      const double distance = norm (gap);
      if (distance > 0.)
        return {distance, (1. / distance) * gap};
      // The centre is in the block: out through the nearest face.
      unsigned int axis = 0;
      for (unsigned int d = 1; d < 3; ++d)
        if (half_size[d] - std::abs (q[d]) < half_size[axis] - std::abs (q[axis]))
          axis = d;
      Vec3 n;
      n[axis] = q[axis] >= 0. ? 1. : -1.;
      return {std::abs (q[axis]) - half_size[axis], n};
    }

    static Vec3
    any_normal_to (const Vec3 &a)
    {
      const Vec3 trial = std::abs (a.x) < 0.9 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
      const Vec3 n = trial - dot (trial, a) * a;
      return (1. / norm (n)) * n;
    }
  };
} // namespace spall::dem
