#pragma once

#include <spall/base/vec3.h>

#include <cmath>

namespace spall::dem
{
  using base::Vec3;

  /** Below this twist angle [rad] cos_sin() takes the series (twist_series). */
  constexpr double twist_series_limit = 1e-2;

  /**
   * cos and sin of @p angle by their series to the 8th and 9th order: exact to round-off
   * below twist_series_limit, and several times cheaper than std::cos and std::sin. The
   * coefficients are products by constant reciprocals, since a division costs as much
   * as the rest.
   */
  inline void
  twist_series (const double angle, double &c, double &s)
  {
    const double a2 = angle * angle;
    c = 1. - 0.5 * a2 * (1. - a2 * (1. / 12.) * (1. - a2 * (1. / 30.)));
    s = angle * (1. - a2 * (1. / 6.) * (1. - a2 * (1. / 20.) * (1. - a2 * (1. / 42.))));
  }

  /**
   * cos and sin of @p angle; by the series below twist_series_limit (every twist of a
   * stable step), else by std::cos and std::sin.
   */
  inline void
  cos_sin (const double angle, double &c, double &s)
  {
    if (std::abs (angle) < twist_series_limit)
      {
        twist_series (angle, c, s);
        return;
      }
    c = std::cos (angle);
    s = std::sin (angle);
  }

  /** Normals whose cosine is above this are carried in Rodrigues' form. */
  constexpr double rodrigues_cosine_limit = -0.5;

  /**
   * Step 1 of rotate_shear_force() in Rodrigues' form, for normals with
   * n_old.n_new = @p c > rodrigues_cosine_limit and @p axis = n_old x n_new.
   */
  inline Vec3
  carry_in_rodrigues_form (const Vec3 &f, const Vec3 &n_old, const Vec3 &axis, const double c)
  {
    const Vec3 in_plane = f - dot (f, n_old) * n_old;
    return c * in_plane + cross (axis, in_plane) + (dot (axis, in_plane) / (1. + c)) * axis;
  }

  /** Step 2 of rotate_shear_force(): @p f turned about @p n by the angle of cos @p c, sin @p s. */
  inline Vec3
  twist_about (const Vec3 &f, const Vec3 &n, const double c, const double s)
  {
    return c * f + s * cross (n, f);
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
    if (c > rodrigues_cosine_limit)
      f1 = carry_in_rodrigues_form (f, n_old, axis, c);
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
    return twist_about (f1, n_new, cos_twist, sin_twist);
  }
} // namespace spall::dem
