#pragma once

#include <spall/base/vec3.h>

#include <cmath>

namespace spall::dem
{
  using base::Vec3;

  /**
   * cos and sin of @p angle; below 1e-2 rad (every twist of a stable step) by their
   * series to the 8th and 9th order, exact to round-off and several times cheaper than
   * std::cos and std::sin, which the link loop would otherwise call for every link.
   */
  inline void
  cos_sin (const double angle, double &c, double &s)
  {
    if (std::abs (angle) < 1e-2)
      {
        const double a2 = angle * angle;
        c = 1. - 0.5 * a2 * (1. - a2 / 12. * (1. - a2 / 30.));
        s = angle * (1. - a2 / 6. * (1. - a2 / 20. * (1. - a2 / 42.)));
        return;
      }
    c = std::cos (angle);
    s = std::sin (angle);
  }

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
   * Both normals must be unit vectors. Step 1 is the smallest rotation taking n_old to
   * n_new applied to the part of F in the old plane; for normals less than 120 degrees
   * apart (every step of a run) it is written in Rodrigues' form with a = n_old x n_new,
   * c = n_old.n_new: R v = c v + a x v + (a.v)/(1 + c) a, with no square root and no
   * special case for parallel normals; beyond, through n_p (and F unchanged when the
   * normal is reversed exactly).
   */
  inline Vec3
  rotate_shear_force (const Vec3 &f, const Vec3 &n_old, const Vec3 &n_new, const double twist_angle)
  {
    const Vec3 axis = cross (n_old, n_new);
    const double c = dot (n_old, n_new);
    Vec3 f1;
    if (c > -0.5)
      {
        const Vec3 in_plane = f - dot (f, n_old) * n_old;
        f1 = c * in_plane + cross (axis, in_plane) + (dot (axis, in_plane) / (1. + c)) * axis;
      }
    else if (norm (axis) > 1e-15)
      {
        const Vec3 n_p = (1. / norm (axis)) * axis;
        f1 = dot (f, cross (n_p, n_old)) * cross (n_p, n_new) + dot (f, n_p) * n_p;
      }
    else
      f1 = f; // reversed normal: no plane of rotation to carry it through
    if (twist_angle == 0.)
      return f1;
    double cos_twist, sin_twist;
    cos_sin (twist_angle, cos_twist, sin_twist);
    return cos_twist * f1 + sin_twist * cross (n_new, f1);
  }
} // namespace spall::dem
