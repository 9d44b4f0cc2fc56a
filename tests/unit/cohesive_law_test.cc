// The nonlinear cohesive law of MODEL §2.3 along a cyclic path, against values worked
// out by hand: K_N = 1e7 N/m, S = 1e-4 m^2, T = 3 MPa (peak S T = 300 N at
// delta_e = 3e-5 m), zeta = 4 (rupture at 1.5e-4 m, softening slope 2.5e6 N/m).
#include <spall/dem/cohesive_law.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace spall::dem;

  const double k_n = 1e7, surface = 1e-4;

  CohesiveStrength
  strength ()
  {
    CohesiveStrength s;
    s.tensile_strength = 3e6;
    s.cohesion = 6e6;
    s.tan_friction = std::tan (15. * M_PI / 180.);
    s.softening = 4.;
    return s;
  }

  void
  expect_force (const double delta, const double expected, CohesiveState &state, const char *branch)
  {
    const double f = cohesive_normal_force (delta, k_n, surface, strength (), state);
    EXPECT_NEAR (f, expected, 1e-12 * std::max (1., std::abs (expected))) << branch << " at " << delta;
  }

  TEST (CohesiveLaw, NormalForceAlongACyclicPath)
  {
    CohesiveState state;
    expect_force (1e-5, -100., state, "elastic tension");
    expect_force (-2e-5, 200., state, "elastic compression");
    expect_force (3e-5, -300., state, "peak");
    EXPECT_EQ (state.max_opening, 0.);
    expect_force (6e-5, -225., state, "softening: 300 - 2.5e6 * 3e-5");
    EXPECT_EQ (state.max_opening, 6e-5);
    expect_force (3e-5, -112.5, state, "secant unloading: 225 / 6e-5 * 3e-5");
    expect_force (-1e-5, 100., state, "closure in compression: full K_N");
    expect_force (6e-5, -225., state, "secant reloading back to the envelope");
    EXPECT_NEAR (cohesive_damage (k_n, surface, strength (), state), 1. - 225. / (k_n * 6e-5), 1e-12);
    expect_force (1.2e-4, -75., state, "softening: 300 - 2.5e6 * 9e-5");
    expect_force (1.5e-4, 0., state, "end of softening at (1 + zeta) delta_e");
    expect_force (1.6e-4, 0., state, "rupture beyond it");
    EXPECT_TRUE (state.broken);
    expect_force (-1e-5, 0., state, "broken for good (contacts take over)");
    EXPECT_EQ (cohesive_damage (k_n, surface, strength (), state), 1.);
  }

  TEST (CohesiveLaw, ShearForceIsCappedByMohrCoulomb)
  {
    const CohesiveStrength s = strength ();
    const double capacity = 100. * s.tan_friction + 600.; // F_N = 100 N in compression
    spall::base::Vec3 f = cohesive_shear_force ({1000., 0., 0.}, 100., surface, s);
    EXPECT_NEAR (f.x, capacity, 1e-12 * capacity);
    EXPECT_EQ (f.y, 0.);
    f = cohesive_shear_force ({300., 400., 0.}, 100., surface, s); // |F| = 500 < capacity
    EXPECT_EQ (f.x, 300.);
    EXPECT_EQ (f.y, 400.);
    // In tension the capacity drops: 600 - 300 tan(15 deg); the direction is kept.
    const double in_tension = 600. - 300. * s.tan_friction;
    f = cohesive_shear_force ({0., 600., 800.}, -300., surface, s);
    EXPECT_NEAR (std::hypot (f.y, f.z), in_tension, 1e-12 * in_tension);
    EXPECT_NEAR (f.z / f.y, 800. / 600., 1e-14);
    // Strong tension: no shear capacity at all.
    CohesiveStrength weak = s;
    weak.tan_friction = 2.;
    weak.cohesion = 1e6; // S C0 = 100 N < 300 N x 2
    f = cohesive_shear_force ({10., 0., 0.}, -300., surface, weak);
    EXPECT_EQ (f.x, 0.);
  }

  TEST (CohesiveLaw, DissipatedEnergyIsTheAreaOfTheEnvelopeAboveTheSecant)
  {
    CohesiveState state;
    cohesive_normal_force (6e-5, k_n, surface, strength (), state);
    // Envelope 0.5 * 300 * 3e-5 + 3e-5 * (300 + 225) / 2, minus 0.5 * 225 * 6e-5 stored.
    EXPECT_NEAR (cohesive_dissipated_energy (k_n, surface, strength (), state), 0.012375 - 0.00675, 1e-15);
    cohesive_normal_force (2e-4, k_n, surface, strength (), state);
    EXPECT_NEAR (cohesive_dissipated_energy (k_n, surface, strength (), state), 0.5 * 300. * 1.5e-4, 1e-15);
  }

  TEST (CohesiveLaw, SofteningRescaledToTheRadiusKeepsTheFractureEnergy)
  {
    // The thesis's example (Rousseau): zeta = 5 on the fine assembly, 2 on one with
    // twice its mean radius.
    EXPECT_NEAR (rescaled_softening (5., 0.001, 0.002), 2., 1e-15);
    for (const double r : {0.5e-3, 1.3e-3, 4e-3})
      EXPECT_NEAR ((1. + rescaled_softening (10., 2e-3, r)) * r, 11. * 2e-3, 1e-15);
  }
} // namespace
