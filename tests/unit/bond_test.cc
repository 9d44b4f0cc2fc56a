// The steel–concrete bond link of MODEL §4: the three-body kinematics and forces
// (balance, gradients, rigid motions), the normal and tangential laws along cyclic
// paths against values worked out by hand, the energies, the multipoint bond–slip
// curve with its fib Model Code 2010 default, and the input errors.
#include <spall/bond/bond_geometry.h>
#include <spall/bond/bond_laws.h>
#include <spall/bond/bond_slip_curve.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace
{
  using namespace spall::bond;
  using spall::base::Vec3;

  Vec3
  random_vector (std::mt19937_64 &rng, const double lo, const double hi)
  {
    std::uniform_real_distribution<double> u (lo, hi);
    return {u (rng), u (rng), u (rng)};
  }

  Vec3
  unit (const Vec3 &v)
  {
    return (1. / norm (v)) * v;
  }

  /** A unit vector normal to the unit vector @p e, at random. */
  Vec3
  random_normal (std::mt19937_64 &rng, const Vec3 &e)
  {
    for (;;)
      {
        const Vec3 n = cross (e, random_vector (rng, -1., 1.));
        if (norm (n) > 0.1)
          return unit (n);
      }
  }

  /** Rodrigues' rotation of @p v by @p angle about the unit @p axis. */
  Vec3
  rotate (const Vec3 &v, const Vec3 &axis, const double angle)
  {
    const double c = std::cos (angle), s = std::sin (angle);
    return c * v + s * cross (axis, v) + ((1. - c) * dot (axis, v)) * axis;
  }

  double
  largest_norm (const Vec3 &a, const Vec3 &b, const Vec3 &c)
  {
    return std::max ({norm (a), norm (b), norm (c)});
  }

  void
  expect_balanced (const Vec3 &a, const Vec3 &b, const Vec3 &c, const BondForces &f, const std::string &what)
  {
    const double force_scale = largest_norm (f.on_a, f.on_b, f.on_c);
    const double length_scale = largest_norm (a, b, c);
    const Vec3 sum = f.on_a + f.on_b + f.on_c;
    const Vec3 moment = cross (a, f.on_a) + cross (b, f.on_b) + cross (c, f.on_c);
    EXPECT_LE (norm (sum), 1e-12 * force_scale) << what;
    EXPECT_LE (norm (moment), 1e-12 * force_scale * length_scale) << what;
  }

  TEST (BondGeometry, ForcesAndMomentsBalanceForAnyConfiguration)
  {
    std::mt19937_64 rng (20240611);
    std::uniform_real_distribution<double> unit_interval (0., 1.), force (-1e4, 1e4);
    for (unsigned int n = 0; n < 5000; ++n)
      {
        const Vec3 a = random_vector (rng, -1., 1.), b = random_vector (rng, -1., 1.);
        const double length = norm (b - a);
        if (length < 1e-3)
          continue;
        const Vec3 e_t = unit (b - a), e_n = random_normal (rng, e_t);
        // d and s anywhere in [-D/2, 3D/2], h from 1e-10 D to D.
        const double d = length * (2. * unit_interval (rng) - 0.5);
        const double s = length * (2. * unit_interval (rng) - 0.5);
        const double h = length * std::pow (10., -10. * unit_interval (rng));
        const Vec3 c = a + d * e_t + h * e_n;
        const BondKinematics k = bond_kinematics (a, b, c);
        EXPECT_NEAR (k.length, length, 1e-13 * length);
        EXPECT_NEAR (k.projection, d, 1e-13 * (length + std::abs (d)));
        EXPECT_NEAR (k.distance, h, 1e-13 * (length + std::abs (d)));
        EXPECT_NEAR (norm (k.e_n), 1., 1e-14);
        expect_balanced (a, b, c, bond_forces (k, s, force (rng), force (rng)), "configuration " + std::to_string (n));
      }
  }

  TEST (BondGeometry, CentreOnTheBarAxis)
  {
    const Vec3 a{0.1, 0.2, -0.3}, b{0.7, 0.2, -0.3}, c{0.3, 0.2, -0.3};
    const BondKinematics k = bond_kinematics (a, b, c);
    EXPECT_EQ (k.distance, 0.);
    EXPECT_NEAR (norm (k.e_n), 1., 1e-15);
    EXPECT_NEAR (dot (k.e_n, k.e_t), 0., 1e-15);
    const BondForces f = bond_forces (k, 0.25, 300., -200.);
    EXPECT_TRUE (std::isfinite (norm (f.on_a)) && std::isfinite (norm (f.on_b)));
    EXPECT_NEAR (dot (f.on_c, k.e_n), 300., 1e-12);
    expect_balanced (a, b, c, f, "C on the axis");
  }

  // The forces are F_N dh/dx and F_S du_s/dx: the springs are conservative.
  TEST (BondGeometry, ForcesAreTheGradientsOfTheSpringLengths)
  {
    std::mt19937_64 rng (7);
    std::uniform_real_distribution<double> unit_interval (0., 1.);
    for (unsigned int n = 0; n < 200; ++n)
      {
        Vec3 x[3] = {random_vector (rng, -1., 1.), random_vector (rng, -1., 1.), {}};
        const double length = norm (x[1] - x[0]);
        if (length < 0.2)
          continue;
        const Vec3 e_t = unit (x[1] - x[0]);
        x[2] = x[0] + (length * (2. * unit_interval (rng) - 0.5)) * e_t +
               (length * (0.05 + unit_interval (rng))) * random_normal (rng, e_t);
        const double d0 = length * (0.8 + 0.4 * unit_interval (rng)), s0 = d0 * unit_interval (rng);
        const BondKinematics k = bond_kinematics (x[0], x[1], x[2]);
        const double s = anchor_coordinate (k, s0, d0);
        const BondForces normal = bond_forces (k, s, 1., 0.), tangential = bond_forces (k, s, 0., 1.);
        const Vec3 *normal_on[3] = {&normal.on_a, &normal.on_b, &normal.on_c};
        const Vec3 *tangential_on[3] = {&tangential.on_a, &tangential.on_b, &tangential.on_c};
        const double eps = 1e-6;
        for (unsigned int body = 0; body < 3; ++body)
          for (unsigned int dim = 0; dim < 3; ++dim)
            {
              Vec3 plus[3] = {x[0], x[1], x[2]}, minus[3] = {x[0], x[1], x[2]};
              plus[body][dim] += eps;
              minus[body][dim] -= eps;
              const BondKinematics kp = bond_kinematics (plus[0], plus[1], plus[2]);
              const BondKinematics km = bond_kinematics (minus[0], minus[1], minus[2]);
              const double dh = (kp.distance - km.distance) / (2. * eps);
              const double du = (bond_slip (kp, s0, d0) - bond_slip (km, s0, d0)) / (2. * eps);
              EXPECT_NEAR ((*normal_on[body])[dim], dh, 1e-6) << "normal, body " << body << ", dim " << dim;
              EXPECT_NEAR ((*tangential_on[body])[dim], du, 1e-6) << "tangential, body " << body << ", dim " << dim;
            }
      }
  }

  TEST (BondGeometry, RigidMotionsKeepDistanceAndSlip)
  {
    std::mt19937_64 rng (11);
    std::uniform_real_distribution<double> unit_interval (0., 1.);
    for (unsigned int n = 0; n < 2000; ++n)
      {
        const Vec3 a = random_vector (rng, -1., 1.), b = random_vector (rng, -1., 1.);
        if (norm (b - a) < 1e-2)
          continue;
        const Vec3 c = a + (2. * unit_interval (rng) - 0.5) * (b - a) +
                       (std::pow (10., -6. * unit_interval (rng)) * norm (b - a)) *
                         random_normal (rng, unit (b - a));
        const BondKinematics k0 = bond_kinematics (a, b, c);
        const double h0 = k0.distance, d0 = k0.length, s0 = k0.projection;

        const Vec3 axis = unit (random_vector (rng, -1., 1.)), shift = random_vector (rng, -10., 10.);
        const double angle = M_PI * (2. * unit_interval (rng) - 1.);
        const Vec3 a1 = rotate (a, axis, angle) + shift, b1 = rotate (b, axis, angle) + shift,
                   c1 = rotate (c, axis, angle) + shift;
        const BondKinematics k = bond_kinematics (a1, b1, c1);
        const double scale = largest_norm (a1, b1, c1) + largest_norm (a, b, c);
        EXPECT_NEAR (k.distance, h0, 1e-12 * scale) << "motion " << n;
        EXPECT_NEAR (bond_slip (k, s0, d0), 0., 1e-12 * scale) << "motion " << n;

        // Stretching the element with C carried at the same fraction of it: no slip.
        const double stretch = 0.5 + unit_interval (rng);
        const Vec3 b2 = a1 + stretch * (b1 - a1);
        const Vec3 c2 = a1 + (stretch * s0) * k.e_t + h0 * k.e_n;
        EXPECT_NEAR (bond_slip (bond_kinematics (a1, b2, c2), s0, d0), 0., 1e-12 * scale) << "stretch " << n;
      }
  }

  TEST (BondGeometry, CreationRadiusAndCriticalStep)
  {
    // R_a = 6 mm, R_bmin = 1.5 mm: lambda_a = 3.2 * 0.5.
    EXPECT_NEAR (bond_creation_coefficient (6e-3, 1.5e-3), 1.6, 1e-15);
    EXPECT_NEAR (bond_creation_radius (6e-3, 1.5e-3), 9.6e-3, 1e-17);
    EXPECT_THROW (bond_creation_radius (0., 1e-3), std::invalid_argument);
    EXPECT_THROW (bond_creation_radius (1e-3, -1e-3), std::invalid_argument);

    EXPECT_NEAR (bond_critical_step (1e8, 1e-3, 1e-2), 2. / std::sqrt (1e8 * 1100.), 1e-18);
    EXPECT_NEAR (bond_bar_mass (2., 3., 0.), 2., 1e-15);
    EXPECT_NEAR (bond_bar_mass (2., 3., 1.), 3., 1e-15);
    EXPECT_NEAR (bond_bar_mass (2., 2., 0.5), 4., 1e-15);
    // Lever h/D = 0.5 at mid-element: 1 / ((0.25 + 0.25) / 2 * 2) = 2.
    EXPECT_NEAR (bond_bar_mass (2., 2., 0.5, 0.5), 2., 1e-15);
    for (double w = 0.; w <= 1.; w += 0.125)
      EXPECT_GE (bond_bar_mass (2., 3., w), 2. * (1. - 1e-15));
  }

  // ---- normal law ------------------------------------------------------------------
  // E = 30 GPa, T_N = 6 MPa, zeta = 10 (CEA beam), R_j = 5 mm, h0 = 10 mm: K_N = E S / h0,
  // peak P = T_N S at delta_e = T_N h0 / E = 2 µm, rupture at 22 µm; the softening
  // line is P (1 - (x - 2 µm) / 20 µm).

  struct NormalPath
  {
    explicit NormalPath (const NormalBondSettings &settings = NormalBondSettings ())
      : law (settings)
    {}

    NormalBondLaw law;
    double surface = interaction_surface (5e-3);
    double k_n = law.stiffness (surface, 1e-2);
    double peak = 6e6 * surface;
    NormalBondState state;
    double opening_um = 0.;

    /**
     * Walks from the last opening to @p to [µm] in steps of 0.25 µm, so that every
     * change of branch falls on a step and the trapezoid rule integrates the work exactly.
     */
    double
    go (const double to)
    {
      const double from = opening_um;
      const int n = std::max (1, static_cast<int> (std::lround (std::abs (to - from) / 0.25)));
      double f = 0.;
      for (int i = 1; i <= n; ++i)
        f = law.update ((from + (to - from) * i / n) * 1e-6, k_n, surface, state);
      opening_um = to;
      return f;
    }
  };

  TEST (BondNormalLaw, CyclicOpeningOnEveryBranch)
  {
    NormalPath p;
    const double P = p.peak, K = p.k_n, tol = 1e-12 * P;
    EXPECT_NEAR (K, 30e9 * M_PI * 25e-6 / 1e-2, 1e-12 * K);
    EXPECT_NEAR (K * 2e-6, P, tol); // delta_e = 2 µm

    EXPECT_NEAR (p.go (-3.), 3e-6 * K, tol) << "compression";
    EXPECT_NEAR (p.go (1.), -1e-6 * K, tol) << "elastic tension";
    EXPECT_NEAR (p.go (2.), -P, tol) << "peak";
    EXPECT_NEAR (p.law.damage (K, p.surface, p.state), 0., 1e-12);
    EXPECT_NEAR (p.go (4.), -0.9 * P, tol) << "softening";
    EXPECT_NEAR (p.go (7.), -0.75 * P, tol) << "softening";
    EXPECT_NEAR (p.law.damage (K, p.surface, p.state), 1. - 0.75 * P / (7e-6 * K), 1e-12);
    EXPECT_NEAR (p.go (3.5), -0.375 * P, tol) << "secant unloading";
    EXPECT_NEAR (p.go (0.), 0., tol) << "secant unloading to the origin";
    // Dissipated: the envelope up to 7 µm minus the secant triangle, ½ (P 7 - 0.75 P 2) µm.
    EXPECT_NEAR (p.law.dissipated_energy (K, p.state), 2.75e-6 * P, 1e-12 * 2.75e-6 * P);
    EXPECT_NEAR (p.go (-2.), 2e-6 * K, tol) << "crack closure, full stiffness";
    EXPECT_NEAR (p.law.elastic_energy (K, p.state), 0.5 * K * 4e-12, 1e-12 * K * 4e-12);
    EXPECT_NEAR (p.law.dissipated_energy (K, p.state), 2.75e-6 * P, 1e-12 * 2.75e-6 * P);
    EXPECT_NEAR (p.go (5.), -0.75 * P * 5. / 7., tol) << "secant reloading";
    EXPECT_NEAR (p.go (7.), -0.75 * P, tol) << "back on the envelope";
    EXPECT_NEAR (p.go (12.), -0.5 * P, tol) << "softening again";
    EXPECT_NEAR (p.go (17.), -0.25 * P, tol) << "softening again";
    EXPECT_FALSE (p.state.broken);
    // 22 µm is the rupture point up to round-off: the force is 0 on either side of it.
    EXPECT_NEAR (p.go (22.), 0., tol) << "rupture";
    EXPECT_NEAR (p.go (22.5), 0., tol) << "broken";
    EXPECT_TRUE (p.state.broken);
    EXPECT_NEAR (p.go (30.), 0., tol) << "broken, open";
    EXPECT_NEAR (p.go (5.), 0., tol) << "broken, open";
    EXPECT_NEAR (p.go (-1.), 1e-6 * K, tol) << "unilateral contact";
    EXPECT_NEAR (p.go (0.5), 0., tol) << "contact released";
    EXPECT_NEAR (p.go (3.), 0., tol) << "broken, open";
    EXPECT_EQ (p.law.damage (K, p.surface, p.state), 1.);
    // Everything the softening triangle held, ½ P (1 + zeta) delta_e = 11 P µm.
    EXPECT_NEAR (p.law.elastic_energy (K, p.state), 0., 1e-30);
    EXPECT_NEAR (p.state.work, 11e-6 * P, 1e-12 * 11e-6 * P);
    EXPECT_NEAR (p.law.dissipated_energy (K, p.state), 11e-6 * P, 1e-12 * 11e-6 * P);
  }

  TEST (BondNormalLaw, CompressiveLimitIsPerfectlyPlastic)
  {
    NormalBondSettings settings;
    settings.compressive_strength = 9e6; // cap 1.5 P, reached at 3 µm of closure
    NormalPath p (settings);
    const double P = p.peak, tol = 1e-12 * P;
    EXPECT_NEAR (p.go (-2.), P, tol) << "elastic compression";
    EXPECT_NEAR (p.go (-3.), 1.5 * P, tol) << "at the cap";
    EXPECT_NEAR (p.go (-5.), 1.5 * P, tol) << "plastic flow";
    EXPECT_NEAR (p.state.plastic_closure, -2e-6, 1e-18);
    EXPECT_NEAR (p.go (-4.), P, tol) << "elastic unloading";
    EXPECT_NEAR (p.go (-2.), 0., tol) << "shifted origin";
    EXPECT_NEAR (p.go (0.), -P, tol) << "tension from the shifted origin, peak";
    EXPECT_NEAR (p.go (-2.), 0., tol);
    // The plastic work 1.5 P * 2 µm.
    EXPECT_NEAR (p.law.dissipated_energy (p.k_n, p.state), 3e-6 * P, 1e-12 * 3e-6 * P);
  }

  // ---- tangential law --------------------------------------------------------------
  // Curve (0.05 mm, 5 MPa) elastic, (0.5 mm, 8 MPa) hardening, (2 mm, 2 MPa) softening,
  // 2 MPa residual; S = 1e-4 m^2: K_S = 1e7 N/m, forces 500, 800, 200 N.

  const std::vector<BondSlipPoint> test_points = {{50e-6, 5e6}, {500e-6, 8e6}, {2000e-6, 2e6}};

  TEST (BondTangentialLaw, CyclicSlipAgainstTheHandPath)
  {
    const TangentialBondLaw law{BondSlipCurve (test_points)};
    const double surface = 1e-4, k_s = law.stiffness (surface);
    EXPECT_NEAR (k_s, 1e7, 1e-8);

    // (slip [µm], F_S [N]) where the path turns or changes branch, F_S linear in
    // between: 633.3 N = S tau(250 µm) on the hardening line, 600 N = S tau(1000 µm)
    // on the softening one.
    const double f250 = 1e-4 * (5e6 + 3e6 * 200. / 450.), f1000 = 600.;
    const std::vector<std::pair<double, double>> hand = {
      {0., 0.},          {30., -300.},   {50., -500.},      // elastic
      {250., -f250},                                        // hardening
      {200., -f250 + 500.},                                 // elastic unloading
      {250., -f250},                                        // reloading to the envelope
      {500., -800.},                                        // hardening to the peak
      {1000., -f1000},                                      // softening
      {880., f1000},     {800., f1000},                     // reversal, backward sliding
      {920., -f1000},    {1000., -f1000},                   // reloading, sliding forward
      {2000., -200.},    {2500., -200.},                    // softening, residual
      {2460., 200.},     {2400., 200.},                     // reversal in the residual phase
      {2440., -200.},    {2600., -200.}};                   // and back

    TangentialBondState state;
    double hand_work = 0., last_dissipated = 0.;
    for (std::size_t j = 1; j < hand.size (); ++j)
      {
        const auto [u0, f0] = hand[j - 1];
        const auto [u1, f1] = hand[j];
        hand_work -= 0.5 * (f0 + f1) * (u1 - u0) * 1e-6;
        const int n = static_cast<int> (std::lround (std::abs (u1 - u0)));
        for (int i = 1; i <= n; ++i)
          {
            const double u = u0 + (u1 - u0) * i / n;
            const double expected = f0 + (f1 - f0) * i / n;
            const double f = law.update (u * 1e-6, surface, state);
            ASSERT_NEAR (f, expected, 1e-12 * 800.) << "slip " << u << " µm on leg " << j;
            const double dissipated = law.dissipated_energy (surface, state);
            ASSERT_GE (dissipated, last_dissipated - 1e-12 * std::abs (hand_work)) << "slip " << u << " µm";
            last_dissipated = dissipated;
          }
      }
    EXPECT_NEAR (state.max_slip, 2600e-6, 1e-18);
    EXPECT_NEAR (state.work, hand_work, 1e-12 * hand_work);
    const double elastic = law.elastic_energy (surface, state);
    EXPECT_NEAR (elastic, 200. * 200. / (2. * k_s), 1e-15);
    EXPECT_NEAR (elastic + law.dissipated_energy (surface, state), hand_work, 1e-12 * hand_work);
  }

  /**
   * From sliding forward at -tau_r S, the slip reverses in steps @p du: the force
   * climbs monotonically to +tau_r S, in at least 2 tau_r S / (K_S du) - 1 steps.
   */
  void
  check_residual_reversal (const double du)
  {
    const TangentialBondLaw law{BondSlipCurve (test_points)};
    const double surface = 1e-4, k_s = law.stiffness (surface), residual = 200.;
    TangentialBondState state;
    for (double u = 0.; u < 3e-3; u += 1e-6)
      law.update (u, surface, state);
    ASSERT_NEAR (state.force, -residual, 1e-12 * residual);
    double u = state.slip, previous = state.force;
    unsigned int n_steps = 0;
    bool reached = false;
    for (unsigned int i = 0; i < 2000; ++i)
      {
        u -= du;
        const double f = law.update (u, surface, state);
        ASSERT_GE (f, previous) << "force went back at step " << i;
        ASSERT_LE (f, residual * (1. + 1e-12));
        previous = f;
        if (!reached)
          ++n_steps;
        if (f >= residual * (1. - 1e-12))
          reached = true;
      }
    EXPECT_TRUE (reached);
    EXPECT_GE (n_steps + 1e-9, 2. * residual / (k_s * du) - 1.) << "du = " << du;
    EXPECT_NEAR (state.force, residual, 1e-12 * residual);
  }

  TEST (BondTangentialLaw, ResidualReversalAlongTheElasticSlope)
  {
    check_residual_reversal (1e-6);
    check_residual_reversal (0.7e-6);
    check_residual_reversal (0.13e-6);
  }

  TEST (BondTangentialLaw, SinglePointCurveIsElasticPerfectlyPlastic)
  {
    const TangentialBondLaw law{BondSlipCurve ({{1e-4, 3e6}})};
    const double surface = 2e-4; // K_S = 6e6 N/m, cap 600 N
    TangentialBondState state;
    double u_um = 0.;
    // In steps of 1 µm, on which the elastic limit (100 µm) and the return to the cap
    // after the reversal (100 µm) fall.
    const auto go = [&] (const double to) {
      const int n = static_cast<int> (std::lround (std::abs (to - u_um)));
      for (int i = 1; i <= n; ++i)
        law.update ((u_um + (to - u_um) * i / n) * 1e-6, surface, state);
      u_um = to;
      return state.force;
    };
    EXPECT_NEAR (go (50.), -300., 1e-10);
    EXPECT_NEAR (go (300.), -600., 1e-10);
    EXPECT_NEAR (go (250.), -300., 1e-10);
    EXPECT_NEAR (go (100.), 600., 1e-10);
    EXPECT_NEAR (go (-500.), 600., 1e-10);
    // 600 N over 200 µm of plastic slip forward and 600 µm backward; 600 N elastic left.
    EXPECT_NEAR (law.dissipated_energy (surface, state), 600. * 800e-6, 1e-12 * 0.48);
    EXPECT_NEAR (law.elastic_energy (surface, state), 600. * 600. / 1.2e7, 1e-15);
  }

  // ---- curves ----------------------------------------------------------------------

  TEST (BondSlipCurve, PiecewiseLinearWithResidualFriction)
  {
    const BondSlipCurve curve (test_points);
    EXPECT_EQ (curve.n_points (), 3u);
    EXPECT_NEAR (curve.stress (0.), 0., 1e-9);
    EXPECT_NEAR (curve.stress (25e-6), 2.5e6, 1e-6);
    EXPECT_NEAR (curve.stress (-25e-6), 2.5e6, 1e-6);
    EXPECT_NEAR (curve.stress (50e-6), 5e6, 1e-6);
    EXPECT_NEAR (curve.stress (275e-6), 6.5e6, 1e-6);
    EXPECT_NEAR (curve.stress (1250e-6), 5e6, 1e-6);
    EXPECT_NEAR (curve.stress (2000e-6), 2e6, 1e-6);
    EXPECT_NEAR (curve.stress (1.), 2e6, 1e-6);
    EXPECT_NEAR (curve.elastic_slope (), 1e11, 1e-3);
    EXPECT_EQ (curve.residual_stress (), 2e6);
  }

  TEST (BondSlipCurve, FibModelCode2010)
  {
    const double f_cm = 38e6, tau_max = 2.5 * std::sqrt (38.) * 1e6, tol = 1e-12 * tau_max;
    const BondSlipCurve curve = fib_model_code_2010_curve (f_cm);
    EXPECT_EQ (curve.n_points (), 7u);
    EXPECT_NEAR (curve.elastic_slip (), 0.05e-3, 1e-18);
    EXPECT_NEAR (curve.elastic_stress (), tau_max * std::pow (0.05, 0.4), tol);
    EXPECT_NEAR (curve.stress (1e-3), tau_max, tol) << "s1";
    EXPECT_NEAR (curve.stress (1.5e-3), tau_max, tol) << "plateau";
    EXPECT_NEAR (curve.stress (2e-3), tau_max, tol) << "s2";
    EXPECT_NEAR (curve.stress (6e-3), 0.7 * tau_max, tol) << "halfway down";
    EXPECT_NEAR (curve.stress (10e-3), 0.4 * tau_max, tol) << "s3";
    EXPECT_NEAR (curve.stress (30e-3), 0.4 * tau_max, tol) << "beyond";
    // The rising points lie on tau_max (s/s1)^0.4, the chords within 3 % below it.
    for (const BondSlipPoint &p : curve.points ())
      if (p.slip <= 1e-3)
        {
          EXPECT_NEAR (p.stress, tau_max * std::pow (p.slip / 1e-3, 0.4), tol);
        }
    for (double s = 0.06e-3; s < 1e-3; s *= 1.1)
      {
        const double exact = tau_max * std::pow (s / 1e-3, 0.4);
        EXPECT_LE (curve.stress (s), exact * (1. + 1e-12));
        EXPECT_GE (curve.stress (s), 0.97 * exact);
      }

    const BondSlipCurve other = fib_model_code_2010_curve (25e6, 6e-3, 8);
    EXPECT_EQ (other.n_points (), 10u);
    EXPECT_NEAR (other.stress (6e-3), 0.4 * 12.5e6, 1e-6);
    EXPECT_NEAR (other.stress (4e-3), 0.7 * 12.5e6, 1e-6);
  }

  // ---- input errors ----------------------------------------------------------------

  void
  expect_invalid (const std::function<void ()> &f, const std::string &needle)
  {
    try
      {
        f ();
        ADD_FAILURE () << "no exception, expected one about: " << needle;
      }
    catch (const std::invalid_argument &e)
      {
        EXPECT_NE (std::string (e.what ()).find (needle), std::string::npos) << e.what ();
      }
  }

  TEST (BondSlipCurve, RejectsBadPoints)
  {
    const auto curve = [] (std::vector<BondSlipPoint> points) {
      return [points] () { BondSlipCurve c (points); };
    };
    expect_invalid (curve ({}), "at least one point");
    expect_invalid (curve ({{1e-4, 1e6}, {1e-4, 2e6}}), "increase strictly");
    expect_invalid (curve ({{2e-4, 1e6}, {3e-4, 1e6}, {2.5e-4, 1e6}}), "point 2");
    expect_invalid (curve ({{0., 1e6}}), "first slip must be positive");
    expect_invalid (curve ({{-1e-4, 1e6}}), "first slip must be positive");
    expect_invalid (curve ({{1e-4, 0.}}), "first stress must be positive");
    expect_invalid (curve ({{1e-4, -1e6}}), "first stress must be positive");
    expect_invalid (curve ({{1e-4, 1e6}, {2e-4, -1.}}), "must not be negative");
    expect_invalid (curve ({{1e-4, 1e6}, {2e-4, 3e6}}), "steeper than the elastic slope");
    expect_invalid (curve ({{1e-4, 1e6}, {std::numeric_limits<double>::quiet_NaN (), 3e6}}), "not finite");

    expect_invalid ([] { fib_model_code_2010_curve (0.); }, "f_cm");
    expect_invalid ([] { fib_model_code_2010_curve (30e6, 2e-3); }, "clear rib spacing");
    expect_invalid ([] { fib_model_code_2010_curve (30e6, 10e-3, 1); }, "at least 2 points");
    expect_invalid ([] { fib_model_code_2010_curve (30e6, 10e-3, 5, 1e-3); }, "first slip");

    NormalBondSettings s;
    s.softening = 0.;
    expect_invalid ([s] { NormalBondLaw law (s); }, "zeta");
    s = NormalBondSettings ();
    s.young_modulus = -1.;
    expect_invalid ([s] { NormalBondLaw law (s); }, "modulus");
    s = NormalBondSettings ();
    s.compressive_strength = 0.;
    expect_invalid ([s] { NormalBondLaw law (s); }, "C_N");
    expect_invalid ([] { NormalBondLaw ().stiffness (1e-4, 0.); }, "h0");
  }
} // namespace
