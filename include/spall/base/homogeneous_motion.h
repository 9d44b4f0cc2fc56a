#pragma once

#include <spall/base/vec3.h>

namespace spall::base
{
  /**
   * A homogeneous initial motion of a body: a translation V, a rigid rotation W about
   * a centre c and principal strain rates D along x, y and z about the same centre,
   *
   *   v(x) = V + W × (x − c) + D ∘ (x − c),
   *
   * the motions whose exact response a patch test or a momentum check knows (a uniform
   * strain rate, a spinning body). Every part that takes an initial velocity field takes
   * this one, so that a body made of several parts starts as one.
   */
  struct HomogeneousMotion
  {
    Vec3 velocity, angular_velocity, strain_rate, centre;

    Vec3
    at (const Vec3 &x) const
    {
      const Vec3 r = x - centre;
      return velocity + cross (angular_velocity, r) + Vec3{strain_rate.x * r.x, strain_rate.y * r.y, strain_rate.z * r.z};
    }
  };
} // namespace spall::base
