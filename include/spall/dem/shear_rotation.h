#pragma once

#include <spall/base/vec3.h>

#include <cmath>

namespace spall::dem
{
  using base::Vec3;

  /**
   * Carries a stored shear force from the contact plane of normal @p n_old into the
   * plane of normal @p n_new with the exact rotations of MODEL §2.1 (not Hart's
   * linearised update, which changes the norm under large rotations):
   *
   * 1. rotation of the plane about n_p = n_old x n_new / |.|:
   *    F1 = (F.t_old) t_new + (F.n_p) n_p, with t = n_p x n;
   * 2. twist about the new normal by @p twist_angle = ½ (w_I + w_J).n_new dt:
   *    F2 = cos(theta) F1 + sin(theta) n_new x F1.
   *
   * Both normals must be unit vectors. When they are parallel (to round-off) the first
   * rotation is the identity.
   */
  inline Vec3
  rotate_shear_force (const Vec3 &f, const Vec3 &n_old, const Vec3 &n_new,
                      const double twist_angle)
  {
    Vec3 f1 = f;
    const Vec3 axis = cross (n_old, n_new);
    const double sin_angle = norm (axis);
    if (sin_angle > 1e-15)
      {
        const Vec3 n_p = (1. / sin_angle) * axis;
        const Vec3 t_old = cross (n_p, n_old);
        const Vec3 t_new = cross (n_p, n_new);
        f1 = dot (f, t_old) * t_new + dot (f, n_p) * n_p;
      }
    if (twist_angle == 0.)
      return f1;
    return std::cos (twist_angle) * f1 + std::sin (twist_angle) * cross (n_new, f1);
  }
} // namespace spall::dem
