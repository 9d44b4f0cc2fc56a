// Exact rotation of the stored shear force (MODEL §2.1, thesis §3.3.4).
#include <spall/dem/shear_rotation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
  using spall::base::Vec3;
  using spall::dem::rotate_shear_force;

  TEST (ShearRotation, HartWorkedExampleKeepsNormAndPlane)
  {
    // n from (1,1,0)/sqrt2 to (-1,1,0)/sqrt2 with F = f(1,-1,0) in the old plane. Hart's
    // linearised update F - F x (n_old x n_new) gives (2f, 0, 0), |F| = 2f; the exact
    // rotation by 90 degrees about z gives f(1, 1, 0).
    const double f = 3.7, s = 1. / std::sqrt (2.);
    const Vec3 n_old{s, s, 0.}, n_new{-s, s, 0.}, force{f, -f, 0.};
    const Vec3 linearised = force - cross (force, cross (n_old, n_new));
    EXPECT_NEAR (norm (linearised), 2. * f, 1e-14 * f);

    const Vec3 rotated = rotate_shear_force (force, n_old, n_new, 0.);
    EXPECT_NEAR (norm (rotated), std::sqrt (2.) * f, 1e-14 * f);
    EXPECT_NEAR (dot (rotated, n_new), 0., 1e-14 * f);
    EXPECT_NEAR (rotated.x, f, 1e-14 * f);
    EXPECT_NEAR (rotated.y, f, 1e-14 * f);
    EXPECT_NEAR (rotated.z, 0., 1e-14 * f);
  }

  TEST (ShearRotation, TwistTurnsAboutTheNormal)
  {
    const Vec3 n{0., 0., 1.}, force{2., 0., 0.};
    const Vec3 twisted = rotate_shear_force (force, n, n, 0.5 * M_PI);
    EXPECT_NEAR (twisted.x, 0., 1e-15);
    EXPECT_NEAR (twisted.y, 2., 1e-15);
    EXPECT_NEAR (twisted.z, 0., 1e-15);
  }

  TEST (ShearRotation, RandomRotationsPreserveNormAndPlane)
  {
    std::mt19937_64 random (7);
    std::normal_distribution<double> gauss;
    for (int trial = 0; trial < 1000; ++trial)
      {
        Vec3 a{gauss (random), gauss (random), gauss (random)};
        Vec3 b{gauss (random), gauss (random), gauss (random)};
        a *= 1. / norm (a);
        b *= 1. / norm (b);
        Vec3 force{gauss (random), gauss (random), gauss (random)};
        force -= dot (force, a) * a;
        const Vec3 r = rotate_shear_force (force, a, b, gauss (random));
        EXPECT_NEAR (norm (r), norm (force), 1e-14 * norm (force));
        EXPECT_NEAR (dot (r, b), 0., 1e-14 * norm (force));
      }
  }

  TEST (ShearRotation, ParallelNormalsLeaveTheForce)
  {
    const Vec3 n{0., 1., 0.}, force{1., 0., -2.};
    const Vec3 r = rotate_shear_force (force, n, n, 0.);
    EXPECT_EQ (r.x, force.x);
    EXPECT_EQ (r.z, force.z);
  }
} // namespace
