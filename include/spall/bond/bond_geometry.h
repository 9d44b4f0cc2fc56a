#pragma once

#include <spall/base/vec3.h>

#include <cmath>
#include <stdexcept>

namespace spall::bond
{
  using base::Vec3;

  /**
   * Where a concrete DE centre C stands relative to the beam element A–B it is bonded
   * to (MODEL §4): the bar direction e_t = (B - A)/D, D = |B - A|, the projection
   * coordinate d = (C - A)·e_t (outside [0, D] when C projects beyond the element),
   * its foot P_N = A + d e_t, the distance h = |C - P_N| and e_n = (C - P_N)/h.
   */
  struct BondKinematics
  {
    Vec3 e_t, foot, e_n;
    double length = 0., projection = 0., distance = 0.;
  };

  /**
   * Some unit vector normal to the unit vector @p e: e_n when C lies on the bar axis,
   * where the normal spring pushes straight out along any direction (the forces stay
   * balanced for every e_n normal to e_t). Crosses e with the axis of its smallest
   * component, which is never nearly parallel to it.
   */
  inline Vec3
  any_normal (const Vec3 &e)
  {
    const double ax = std::abs (e.x), ay = std::abs (e.y), az = std::abs (e.z);
    const Vec3 axis = ax <= ay && ax <= az ? Vec3{1., 0., 0.} : (ay <= az ? Vec3{0., 1., 0.} : Vec3{0., 0., 1.});
    const Vec3 n = cross (e, axis);
    return (1. / norm (n)) * n;
  }

  /** The kinematics of C against A–B; A and B must differ. */
  inline BondKinematics
  bond_kinematics (const Vec3 &a, const Vec3 &b, const Vec3 &c)
  {
    BondKinematics k;
    const Vec3 ab = b - a;
    k.length = norm (ab);
    k.e_t = (1. / k.length) * ab;
    k.projection = dot (c - a, k.e_t);
    k.foot = a + k.projection * k.e_t;
    const Vec3 n = c - k.foot;
    k.distance = norm (n);
    k.e_n = k.distance > 0. ? (1. / k.distance) * n : any_normal (k.e_t);
    return k;
  }

  /**
   * The coordinate s = s0 D / D0 of the anchor point P_S, fixed in the bar: the ratio
   * AP_S / AB is kept when the element stretches (@p s0 and @p d0 are d and D at the
   * creation of the link).
   */
  inline double
  anchor_coordinate (const BondKinematics &k, const double s0, const double d0)
  {
    // D / D0 first: exactly 1 while the element keeps its length, so the slip at rest is 0.
    return s0 * (k.length / d0);
  }

  /** The slip u_s = d - s of C along the bar past its anchor point. */
  inline double
  bond_slip (const BondKinematics &k, const double s0, const double d0)
  {
    return k.projection - anchor_coordinate (k, s0, d0);
  }

  /** Forces on the three bodies of one bond link. They sum to zero, and so do their moments. */
  struct BondForces
  {
    Vec3 on_c, on_a, on_b;
  };

  /**
   * Turns the spring forces into forces at C, A and B (MODEL §4): the normal force
   * @p f_n (> 0 pushes C away from the bar) along e_n, +F_N on C, shared by A and B in
   * the ratios (D - d)/D and d/D of the foot P_N; the tangential force @p f_s along
   * e_t, +F_S on C, shared in the ratios (D - s)/D and s/D of the anchor @p s, plus the
   * couple -(h/D) F_S e_n on A, +(h/D) F_S e_n on B that balances the moment of the
   * lever h between C and the bar. These are the exact gradients F_N ∂h/∂x and
   * F_S ∂u_s/∂x of the springs' lengths h and u_s, which a rigid motion leaves
   * unchanged: an elastic link is conservative and balanced by construction.
   */
  inline BondForces
  bond_forces (const BondKinematics &k, const double s, const double f_n, const double f_s)
  {
    const double inv_d = 1. / k.length;
    const double wa_n = (k.length - k.projection) * inv_d, wb_n = k.projection * inv_d;
    const double wa_s = (k.length - s) * inv_d, wb_s = s * inv_d;
    const double couple = k.distance * inv_d * f_s;
    BondForces f;
    f.on_c = f_n * k.e_n + f_s * k.e_t;
    f.on_a = -(wa_n * f_n + couple) * k.e_n - (wa_s * f_s) * k.e_t;
    f.on_b = (couple - wb_n * f_n) * k.e_n - (wb_s * f_s) * k.e_t;
    return f;
  }

  /**
   * lambda_a = 3.2 sqrt(R_bmin / R_a) (thesis eq. 3.11), for a bar of radius
   * @p bar_radius among DEs whose smallest radius is @p smallest_de_radius.
   */
  inline double
  bond_creation_coefficient (const double bar_radius, const double smallest_de_radius)
  {
    if (!(bar_radius > 0.) || !(smallest_de_radius > 0.))
      throw std::invalid_argument ("bond creation: the bar radius and the smallest DE radius must be positive");
    return 3.2 * std::sqrt (smallest_de_radius / bar_radius);
  }

  /**
   * D_int = lambda_a R_a: at t = 0 a DE that projects onto a bar element is bonded to
   * it when its centre lies within this distance of the bar axis.
   */
  inline double
  bond_creation_radius (const double bar_radius, const double smallest_de_radius)
  {
    return bond_creation_coefficient (bar_radius, smallest_de_radius) * bar_radius;
  }

  /**
   * The mass of the bar side of a bond spring seen from C: 1 / sum_i |∂q/∂x_i|^2 / m_i
   * over the nodes A, B, for a spring length q with ∂q/∂x_A = -(1 - w) n_1 - l n_2 and
   * ∂q/∂x_B = -w n_1 + l n_2 (n_1 ⊥ n_2): the normal spring has w = d/D, l = 0; the
   * tangential one w = s/D and lever l = h/D. For w in [0, 1] and l = 0 it is at
   * least min(m_A, m_B); the couple adds l² (1/m_A + 1/m_B) and may bring it below.
   */
  inline double
  bond_bar_mass (const double mass_a, const double mass_b, const double weight_b, const double lever = 0.)
  {
    const double wa = 1. - weight_b, l2 = lever * lever;
    return 1. / ((wa * wa + l2) / mass_a + (weight_b * weight_b + l2) / mass_b);
  }

  /**
   * Critical step 2 / omega, omega² = k (1/m_C + 1/m_bar), of a bond spring of
   * stiffness @p stiffness between a DE of mass @p de_mass and the bar side of mass
   * @p bar_mass: bond_bar_mass() exactly, or the smaller nodal mass of the element,
   * which is safe for the normal spring on its element and, for the tangential one,
   * off by sqrt(1 + 2 (h/D)²) at worst (under 1 % while h < D/10).
   */
  inline double
  bond_critical_step (const double stiffness, const double de_mass, const double bar_mass)
  {
    return 2. / std::sqrt (stiffness * (1. / de_mass + 1. / bar_mass));
  }
} // namespace spall::bond
