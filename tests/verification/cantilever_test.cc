// Finite elements in free vibration ([fem], tests/verification/cantilever.prm): the
// slender cantilever's first period from the zero crossings of its tip over 20 periods
// is within 2 % of Euler-Bernoulli's, and its energy stays constant to 0.1 % once the
// pulse is over. The element estimate of the critical step is safe: the power iteration
// over the whole assembly finds a largest frequency below the largest element's.
#include <spall/fem/solid_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  TEST (Cantilever, FirstPeriodAndEnergyOverTwentyPeriods)
  {
    SceneRun run ("cantilever", read_scene ("cantilever.prm"));
    run.run ();
    const double e = 30e9, rho = 2400., h = 0.05, length = 1.;
    const double euler_bernoulli =
      2. * M_PI / (1.87510407 * 1.87510407 * std::sqrt (e * h * h / (12. * rho * std::pow (length, 4))));
    const auto t = run.column ("time"), tip = run.column ("solid: tip");
    const auto kinetic = run.column ("kinetic translational"), elastic = run.column ("elastic");
    std::vector<double> crossings;
    double e_min = 1e300, e_max = 0.;
    for (std::size_t k = 1; k < t.size (); ++k)
      if (t[k] > 0.02) // after the pulse
        {
          if (tip[k - 1] < 0. && tip[k] >= 0.)
            crossings.push_back (t[k - 1] - tip[k - 1] * (t[k] - t[k - 1]) / (tip[k] - tip[k - 1]));
          e_min = std::min (e_min, kinetic[k] + elastic[k]);
          e_max = std::max (e_max, kinetic[k] + elastic[k]);
        }
    ASSERT_GE (crossings.size (), 20u);
    const double period = (crossings.back () - crossings.front ()) / static_cast<double> (crossings.size () - 1);
    std::cout << "first period " << period * 1e3 << " ms (Euler-Bernoulli " << euler_bernoulli * 1e3 << " ms, "
              << (period / euler_bernoulli - 1.) * 100. << " %) over " << crossings.size () - 1
              << " periods; energy drift " << (e_max - e_min) / e_max << "\n";
    EXPECT_NEAR (period, euler_bernoulli, 0.02 * euler_bernoulli);
    EXPECT_LT (e_max - e_min, 1e-3 * e_max);
  }

  TEST (Cantilever, ElementStepIsBelowThePowerIterationStep)
  {
    std::string text = with_entry (read_scene ("cantilever.prm"), "End time", "1e-5");
    text = with_block (text, "Simulation", "  set Estimate eigenfrequency = true\n  set Power iterations = 2000\n");
    SceneRun run ("cantilever_eigen", text);
    run.run ();
    const double element = run.scene->integrator ().smallest_critical_time_step ();
    const double assembly = 2. / run.scene->integrator ().eigenfrequency ().omega_max;
    std::cout << "critical step: element estimate " << element << " s, power iteration " << assembly << " s\n";
    EXPECT_LE (element, assembly * (1. + 1e-6));
    EXPECT_GT (element, 0.5 * assembly); // and not uselessly cautious
  }
} // namespace
