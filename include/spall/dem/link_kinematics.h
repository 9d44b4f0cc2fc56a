#pragma once

#include <spall/dem/particle_store.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  /**
   * The geometry of a link between DEs I and J at the current positions (MODEL §2.1):
   * unit normal n from I to J, centre distance D, and the lever arms from each centre to
   * the contact point C, mid-way between the two surfaces on the centre line.
   */
  struct LinkGeometry
  {
    Vec3 normal;
    double distance;
    /** x_C - x_I and x_C - x_J. */
    Vec3 arm_i, arm_j;
  };

  /** The geometry from the centre-to-centre vector @p d (x_J - x_I) and the radii. */
  inline LinkGeometry
  link_geometry (const Vec3 &d, const double r_i, const double r_j)
  {
    LinkGeometry g;
    g.distance = norm (d);
    g.normal = (1. / g.distance) * d;
    const double to_contact = r_i + 0.5 * (g.distance - r_i - r_j);
    g.arm_i = to_contact * g.normal;
    g.arm_j = (to_contact - g.distance) * g.normal;
    return g;
  }

  inline LinkGeometry
  link_geometry (const ParticleStore &p, const std::size_t i, const std::size_t j)
  {
    return link_geometry (p.position[j] - p.position[i], p.radius[i], p.radius[j]);
  }

  /**
   * Tangential velocity of J relative to I at the contact point over the last step,
   * evaluated on the mid-step geometry and returned in the plane of the current normal.
   *
   * The velocities v^{n-1/2} moved the DEs from x^{n-1} to x^n, so they belong to the
   * middle of that step: measured against the geometry at x^n, a rigid rotation shows
   * a spurious tangential velocity ½ dt (w·d) w_perp whose shear increments add up in
   * the rotating frame and pump energy into the links. On the mid-step chord
   * d_mid = ½ (d^n + d^{n-1}) the spurious part is O((w dt)^2) smaller.
   */
  inline Vec3
  tangential_velocity (const Vec3 &dv, const Vec3 &w_i, const Vec3 &w_j, const double r_i, const double r_j,
                       const LinkGeometry &g, const double dt)
  {
    const Vec3 d_mid = g.distance * g.normal - (0.5 * dt) * dv;
    const double distance_mid = norm (d_mid);
    const Vec3 n_mid = (1. / distance_mid) * d_mid;
    const Vec3 arm_i = (r_i + 0.5 * (distance_mid - r_i - r_j)) * n_mid;
    const Vec3 arm_j = arm_i - d_mid;
    const Vec3 v_c = dv + cross (w_j, arm_j) - cross (w_i, arm_i);
    const Vec3 v_t = v_c - dot (v_c, n_mid) * n_mid;
    return v_t - dot (v_t, g.normal) * g.normal;
  }

  /** The same for DEs I = @p i and J = @p j of @p p (dv = v_J - v_I). */
  inline Vec3
  tangential_velocity (const ParticleStore &p, const std::size_t i, const std::size_t j,
                       const LinkGeometry &g, const double dt)
  {
    return tangential_velocity (p.velocity[j] - p.velocity[i], p.angular_velocity[i], p.angular_velocity[j],
                                p.radius[i], p.radius[j], g, dt);
  }

  /** Adds the link force @p f (acting on J at C, -f on I) and its moments. */
  inline void
  apply_link_force (ParticleStore &p, const std::size_t i, const std::size_t j,
                    const LinkGeometry &g, const Vec3 &f)
  {
    p.force[j] += f;
    p.force[i] -= f;
    p.moment[i] -= cross (g.arm_i, f);
    p.moment[j] += cross (g.arm_j, f);
  }

  /**
   * Critical step of one link (MODEL §1): 2 / omega with omega^2 = k / m_eff for the
   * normal spring (translations) and for the shear spring, whose effective inverse mass
   * at C includes the rotations (arm^2 / J). Imposed DEs have inverse masses 0.
   */
  inline double
  link_critical_time_step (const ParticleStore &p, const std::size_t i, const std::size_t j,
                           const LinkGeometry &g, const double k_n, const double k_s,
                           const double k_rolling = 0.)
  {
    const double inv_m = p.inv_mass[i] + p.inv_mass[j];
    const double inv_m_shear = inv_m + norm_square (g.arm_i) * p.inv_inertia[i] +
                               norm_square (g.arm_j) * p.inv_inertia[j];
    // The rolling stiffness acts on the same rotations as the shear one: adding the
    // two bounds the frequency of the coupled mode from above.
    const double omega_square =
      std::max (k_n * inv_m, k_s * inv_m_shear + k_rolling * (p.inv_inertia[i] + p.inv_inertia[j]));
    return omega_square > 0. ? 2. / std::sqrt (omega_square) : 1e300;
  }
} // namespace spall::dem
