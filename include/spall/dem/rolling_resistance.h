#pragma once

#include <spall/dem/radial_return.h>
#include <spall/dem/shear_rotation.h>

#include <algorithm>

namespace spall::dem
{
  /**
   * The moment transfer law of MODEL §2.4 (Iwashita & Oda 1998, in 3D Plassiard 2007):
   * a moment between two DEs opposing their relative rolling, elastic with stiffness
   * k_r = beta_r K_S R_I R_J and capped at eta_r |F_N| min(R_I, R_J).
   *
   * The rolling rotation is the relative rotation of J with respect to I in the
   * contact plane; its part about the normal (twist) is left to the shear force's
   * transport. A rigid rotation of the pair gives no rolling, so no moment.
   */
  struct RollingResistance
  {
    /** beta_r of the rolling stiffness. */
    double stiffness_coefficient = 1.;
    /** eta_r of the plastic limit. */
    double plastic_coefficient = 0.5;

    double
    stiffness (const double k_s, const double r_i, const double r_j) const
    {
      return stiffness_coefficient * k_s * r_i * r_j;
    }

    double
    limit (const double normal_force, const double r_i, const double r_j) const
    {
      return plastic_coefficient * std::abs (normal_force) * std::min (r_i, r_j);
    }
  };

  /** Rolling rotation (w_J - w_I) dt of a step with its component along @p normal removed. */
  inline Vec3
  rolling_increment (const Vec3 &w_i, const Vec3 &w_j, const Vec3 &normal, const double dt)
  {
    const Vec3 turn = dt * (w_j - w_i);
    return turn - dot (turn, normal) * normal;
  }

  /**
   * Advances the rolling moment on J (-moment on I) by one step: carried into the new
   * contact plane as the shear force is (rotate_shear_force), incremented by
   * -k_r @p increment, and returned radially to @p limit. Returns the energy dissipated
   * by the plastic rolling (radial_return).
   */
  inline double
  advance_rolling_moment (Vec3 &moment, const Vec3 &n_old, const Vec3 &n_new, const double twist,
                          const Vec3 &increment, const double k_r, const double limit)
  {
    const Vec3 carried = rotate_shear_force (moment, n_old, n_new, twist);
    moment = carried - k_r * increment;
    return radial_return (moment, carried, limit, k_r);
  }
} // namespace spall::dem
