// The optional parts of the link laws: the strain-rate effect of MODEL §2.5 (CEB
// dynamic increase factor, its filter) and the rolling resistance of MODEL §2.4
// (moment on a pair of DEs, elastic then capped), against values worked out by hand.
#include <spall/dem/cohesive_links.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/rolling_resistance.h>
#include <spall/dem/strain_rate_effect.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace spall::dem;

  TEST (StrainRateEffect, CebFactorOnEachBranch)
  {
    const StrainRateEffect hentz; // delta = 0.033
    EXPECT_EQ (hentz.tensile_factor (-50.), 1.); // compression: no increase
    EXPECT_EQ (hentz.tensile_factor (1e-6), 1.);
    EXPECT_NEAR (hentz.tensile_factor (1e-2), std::pow (1e4, 0.033), 1e-14);
    // Both branches meet at 1/s: 10^(6 delta).
    EXPECT_NEAR (hentz.tensile_factor (1.), std::pow (10., 0.198), 1e-14);
    EXPECT_NEAR (hentz.tensile_factor (1. + 1e-12), std::pow (10., 0.198), 1e-11);
    // theta (rate / 1e-6)^(1/3), log10 theta = 6 delta - 2: at 100/s, 10^(0.198 - 2 + 8/3).
    EXPECT_NEAR (hentz.tensile_factor (100.), std::pow (10., 0.198 - 2. + 8. / 3.), 1e-12);
    EXPECT_EQ (hentz.shear_factor (7.3), 2.);
    EXPECT_EQ (hentz.shear_factor (1.4), 1.4);
    // Filter: a = 2 pi f dt / (1 + 2 pi f dt).
    const double x = 2. * M_PI * 1e5 * 1e-7;
    EXPECT_NEAR (hentz.filter_weight (1e-7), x / (1. + x), 1e-16);
  }

  /** Two DEs of radius 1 cm bonded at D0 = 2 cm along x, the second pushed in by @p squeeze. */
  struct BondedPair
  {
    ParticleStore p;
    CohesiveLinks links;

    BondedPair (const double squeeze, const std::optional<RollingResistance> &rolling)
    {
      p.add (0, {0., 0., 0.}, 0.01);
      p.add (1, {0.02, 0., 0.}, 0.01);
      p.set_material (2500., 1.);
      links.create (p, 1.05, MicroMacro{30e9, 0.2});
      if (rolling)
        links.set_rolling_resistance (*rolling);
      p.position[1].x -= squeeze;
    }

    /** One step of dt with the given angular velocities; returns the moment on DE 1. */
    Vec3
    step (const Vec3 &w0, const Vec3 &w1, const double dt)
    {
      p.angular_velocity[0] = w0, p.angular_velocity[1] = w1;
      p.force[0] = p.force[1] = p.moment[0] = p.moment[1] = Vec3{};
      links.add_forces (p, dt);
      return p.moment[1];
    }
  };

  TEST (RollingResistance, ElasticMomentOpposesTheRelativeRolling)
  {
    const RollingResistance law{0.8, 1e3}; // a limit far away
    BondedPair with (1e-6, law), without (1e-6, std::nullopt);
    const double k_r = law.stiffness (with.links.shear_stiffness[0], 0.01, 0.01), dt = 1e-7;
    // DE 1 rolls about y relative to DE 0 (which turns about z and about the normal x:
    // a twist, not a rolling, which the moment must ignore).
    const Vec3 w0{3., 0., 1.}, w1{3., 2., 1.};
    Vec3 difference;
    for (int n = 1; n <= 50; ++n)
      difference = with.step (w0, w1, dt) - without.step (w0, w1, dt);
    // Rolling about y at 2 rad/s, and the z parts cancel: M = -k_r (2 * 50 dt) e_y,
    // carried through the tiny twist of the plane (cos(3 * 50 dt) = 1 - 1e-9).
    const double expected = -k_r * 2. * 50. * dt;
    EXPECT_NEAR (difference.y, expected, 2e-9 * std::abs (expected));
    EXPECT_NEAR (difference.x, 0., 1e-12 * std::abs (expected));
    EXPECT_LT (std::abs (difference.z), 2e-4 * std::abs (expected)); // the twist's sin
    EXPECT_NEAR (with.links.elastic_energy (with.p) - without.links.elastic_energy (without.p),
                 0.5 * expected * expected / k_r, 1e-8 * 0.5 * expected * expected / k_r);
    EXPECT_EQ (with.links.fracture_energy (with.p) + with.links.slip_energy (), 0.);
  }

  TEST (RollingResistance, NoMomentWhenBothDEsTurnTogether)
  {
    BondedPair with (1e-6, RollingResistance{1., 1e3}), without (1e-6, std::nullopt);
    const Vec3 w{-4., 7., 2.};
    Vec3 difference;
    for (int n = 0; n < 30; ++n)
      difference = with.step (w, w, 1e-7) - without.step (w, w, 1e-7);
    EXPECT_EQ (norm (difference), 0.);
  }

  TEST (RollingResistance, CappedAtTheNormalForceAndDissipatesTheExcess)
  {
    const RollingResistance law{1., 0.05};
    BondedPair pair (1e-6, law);
    const double dt = 1e-7, w = 5.;
    const double k_r = law.stiffness (pair.links.shear_stiffness[0], 0.01, 0.01);
    // Only DE 1 turns, about z. Each step the DEs do the work ½ (|M_old| + |M_new|) w dt
    // on the rolling spring (trapezoidal); what it does not store is dissipated, so
    // work = dissipated + ½ |M|² / k_r (the linear law never slips in shear).
    const double turn = w * dt;
    double work = 0.;
    for (int n = 0; n < 2000; ++n)
      {
        const double before = norm (pair.links.rolling_moment[0]);
        pair.step ({}, {0., 0., w}, dt);
        work += 0.5 * (before + norm (pair.links.rolling_moment[0])) * turn;
      }
    const double f_n = pair.links.normal_force[0], limit = 0.05 * f_n * 0.01;
    ASSERT_GT (f_n, 0.);
    EXPECT_NEAR (norm (pair.links.rolling_moment[0]), limit, 1e-12 * limit);
    EXPECT_LT (pair.links.rolling_moment[0].z, 0.);
    ASSERT_GT (2000. * turn, 2. * limit / k_r); // well into the plastic range
    // Plastic rolling is sliding (the ledger's friction), not fracture.
    EXPECT_EQ (pair.links.fracture_energy (pair.p), 0.);
    const double dissipated = pair.links.slip_energy ();
    EXPECT_NEAR (dissipated + 0.5 * limit * limit / k_r, work, 1e-12 * work);
    // Nearly all of it at the cap: limit (turned - limit / k_r), up to ½ k_r turn² per step.
    EXPECT_NEAR (dissipated, limit * (2000. * turn - limit / k_r), 2000. * k_r * turn * turn);
  }

  TEST (RollingResistance, CriticalStepAndStiffnessActionIncludeIt)
  {
    BondedPair with (0., RollingResistance{1., 1e3}), without (0., std::nullopt);
    EXPECT_LT (with.links.critical_time_step (with.p), without.links.critical_time_step (without.p));
    // Stiffness action of a small relative rolling: the moment after one step of dt = 1.
    const double eps = 1e-9;
    std::vector<Vec3> du (2), dtheta{Vec3{}, Vec3{0., eps, 0.}}, f (2), m (2), f0 (2), m0 (2);
    with.links.add_stiffness_action (with.p, du, dtheta, f, m);
    without.links.add_stiffness_action (without.p, du, dtheta, f0, m0);
    const double k_r = RollingResistance{1., 1e3}.stiffness (with.links.shear_stiffness[0], 0.01, 0.01);
    EXPECT_NEAR ((m[1] - m0[1]).y, -k_r * eps, 1e-12 * k_r * eps);
    EXPECT_NEAR ((m[0] - m0[0]).y, k_r * eps, 1e-12 * k_r * eps);
  }
} // namespace

#include <spall/dem/wall_shape.h>

namespace
{
  using namespace spall::dem;

  void
  expect_point (const SurfacePoint &s, const double distance, const Vec3 &normal)
  {
    EXPECT_NEAR (s.distance, distance, 1e-15);
    EXPECT_NEAR (norm (s.normal - normal), 0., 1e-15);
  }

  TEST (WallShape, DistancesAndNormalsByHand)
  {
    const Vec3 c{1., 2., 3.};
    WallShape plane;
    plane.direction = {0., 1., 0.};
    expect_point (plane.locate ({5., 2.25, -7.}, c), 0.25, {0., 1., 0.});

    WallShape box;
    box.kind = WallShape::Kind::box;
    box.half_size = {0.5, 1., 2.};
    expect_point (box.locate ({1.8, 2.5, 3.}, c), 0.3, {1., 0., 0.});            // off a face
    expect_point (box.locate ({1.8, 3.4, 3.}, c), 0.5, {0.6, 0.8, 0.});          // off an edge: (0.3, 0.4)
    expect_point (box.locate ({1., 2., 4.9}, c), -0.1, {0., 0., 1.});            // inside, nearest face z
    expect_point (box.locate ({0.6, 2., 3.}, c), -0.1, {-1., 0., 0.});           // inside, nearest face -x

    WallShape roller;
    roller.kind = WallShape::Kind::cylinder;
    roller.direction = {0., 0., 1.};
    roller.radius = 0.5;
    expect_point (roller.locate ({1.6, 2.8, 40.}, c), 0.5, {0.6, 0.8, 0.});       // rho = 1
    WallShape tube = roller;
    tube.inside = true;
    tube.radius = 2.;
    expect_point (tube.locate ({1.6, 2.8, -9.}, c), 1., {-0.6, -0.8, 0.});
  }
} // namespace
