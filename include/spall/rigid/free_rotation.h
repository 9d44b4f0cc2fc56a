#pragma once

#include <spall/bars/rotation.h>
#include <spall/base/vec3.h>

#include <cmath>

namespace spall::rigid
{
  using base::Vec3;
  // The unit quaternions of the bar nodes: one implementation of rotations in spall.
  using bars::Quaternion;

  inline Quaternion
  conjugate (const Quaternion &q)
  {
    return {q.w, -1. * q.v};
  }

  /** The angular velocity in space R J^{-1} R^T L of a body at @p q with principal moments @p J, momentum @p L. */
  inline Vec3
  angular_velocity (const Quaternion &q, const Vec3 &J, const Vec3 &L)
  {
    const Vec3 l = bars::rotate (conjugate (q), L);
    return bars::rotate (q, Vec3{l.x / J.x, l.y / J.y, l.z / J.z});
  }

  /** ½ L_a · J^{-1} L_b in the body's frame at @p q: the kinetic energy of spin, staggered where a ≠ b. */
  inline double
  spin_energy (const Quaternion &q, const Vec3 &J, const Vec3 &L_a, const Vec3 &L_b)
  {
    const Vec3 a = bars::rotate (conjugate (q), L_a), b = bars::rotate (conjugate (q), L_b);
    return 0.5 * (a.x * b.x / J.x + a.y * b.y / J.y + a.z * b.z / J.z);
  }

  /**
   * The orientation @p q (body to space) of a torque-free body after a time @p h, its
   * angular momentum @p L fixed in space, its principal moments @p J. The spin energy
   * splits as H = |L|²/(2 J_a) + c_b l_b²/2 + c_c l_c²/2 with c = 1/J − 1/J_a, l the
   * body components of L; the first part, a rotation about L at |L|/J_a, commutes with
   * the others (|L|² is invariant), and each of those is a rotation about one body axis
   * at c l, its l fixed. Each flow is exact, so L stays fixed to round-off; with
   * J_a and J_b the two closest moments, c_b = 0 for a body of revolution, a sphere or any
   * symmetric top, whose motion is then exact (precession and spin); for three distinct
   * moments the Strang splitting b(h/2) c(h) b(h/2) makes the energy's error O(h²) and
   * bounded (a symplectic map).
   */
  inline Quaternion
  advance_free_rotation (const Quaternion &q, const Vec3 &L, const Vec3 &J, const double h)
  {
    // The reference axis: one of the two closest moments.
    unsigned int a = 0, b = 1, c = 2;
    const double d01 = std::abs (J[0] - J[1]), d12 = std::abs (J[1] - J[2]), d02 = std::abs (J[0] - J[2]);
    if (d12 < d01 && d12 <= d02)
      a = 1, b = 2, c = 0;
    else if (d02 < d01 && d02 < d12)
      a = 0, b = 2, c = 1;
    auto about_body_axis = [&L, &J, a] (const Quaternion &p, const unsigned int k, const double time) {
      const double coefficient = 1. / J[k] - 1. / J[a];
      if (coefficient == 0.)
        return p;
      const Vec3 l = bars::rotate (conjugate (p), L);
      Vec3 phi;
      phi[k] = coefficient * l[k] * time;
      return bars::normalised (p * bars::quaternion_from_rotation_vector (phi));
    };
    Quaternion p = bars::normalised (bars::quaternion_from_rotation_vector ((h / J[a]) * L) * q);
    p = about_body_axis (p, b, 0.5 * h);
    p = about_body_axis (p, c, h);
    return about_body_axis (p, b, 0.5 * h);
  }
} // namespace spall::rigid
