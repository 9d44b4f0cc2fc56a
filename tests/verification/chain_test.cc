// Bonded linear chain: the pulse front travels at a sqrt(k/m).
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include "scene_runner.h"

#include <cmath>

namespace
{
  /** First time the column reaches @p level, linearly interpolated between rows. */
  double
  arrival_time (const std::vector<double> &t, const std::vector<double> &v, const double level)
  {
    for (std::size_t n = 1; n < v.size (); ++n)
      if (v[n] >= level)
        return t[n - 1] + (t[n] - t[n - 1]) * (level - v[n - 1]) / (v[n] - v[n - 1]);
    return NAN;
  }

  TEST (Chain, PulseSpeedIsSpacingTimesSqrtKOverM)
  {
    spall::testing::SceneRun run ("chain", spall::testing::read_scene ("chain.prm"));
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    ASSERT_EQ (dem.store ().n_owned, 100u);
    ASSERT_EQ (dem.links ().size (), 99u);
    run.run ();
    const double k = dem.links ().normal_stiffness[0], m = dem.store ().mass[1];
    const double a = 0.02, c = a * std::sqrt (k / m);
    // Velocities are recorded at half steps.
    auto t = run.column ("time");
    const double dt = run.scene->integrator ().time_step ();
    for (double &x : t)
      x += 0.5 * dt;
    // In a discrete chain the step front spreads as an Airy function whose argument
    // vanishes where v = V/3: that level travels at the long-wave speed.
    const double level = 0.1 / 3.;
    const double t20 = arrival_time (t, run.column ("dem: v20"), level);
    const double t60 = arrival_time (t, run.column ("dem: v60"), level);
    const double speed = 40. * a / (t60 - t20);
    std::cout << "chain: front speed " << speed << " m/s, a sqrt(k/m) = " << c << " m/s\n";
    EXPECT_NEAR (speed / c, 1., 0.02);
  }
} // namespace
