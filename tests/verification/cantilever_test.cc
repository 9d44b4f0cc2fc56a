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
    const auto vibration = spall::testing::free_vibration (run, "solid: tip", 0.02); // after the pulse
    ASSERT_GE (vibration.periods, 19u);
    std::cout << "first period " << vibration.period * 1e3 << " ms (Euler-Bernoulli " << euler_bernoulli * 1e3
              << " ms, " << (vibration.period / euler_bernoulli - 1.) * 100. << " %) over " << vibration.periods
              << " periods; energy drift " << vibration.energy_drift << "\n";
    EXPECT_NEAR (vibration.period, euler_bernoulli, 0.02 * euler_bernoulli);
    EXPECT_LT (vibration.energy_drift, 1e-3);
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

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;

  // Mass-proportional Rayleigh damping alpha = 2 zeta omega_1 with zeta = 1 %: the tip's
  // peaks decay by the logarithmic decrement 2 pi zeta / sqrt(1 - zeta^2), and the energy
  // the damping takes closes the balance.
  TEST (Cantilever, RayleighDampingGivesTheDecrement)
  {
    const double e = 30e9, rho = 2400., h = 0.05, zeta = 0.01;
    const double omega = 1.87510407 * 1.87510407 * std::sqrt (e * h * h / (12. * rho));
    std::string text = spall::testing::with_entry (read_scene ("cantilever.prm"), "End time", "0.4");
    text = with_block (text, "Solid", "  set Rayleigh alpha = " + std::to_string (2. * zeta * omega) + "\n");
    SceneRun run ("cantilever_damped", text);
    run.run ();
    const auto t = run.column ("time"), tip = run.column ("solid: tip");
    std::vector<double> peaks; // the largest |tip| of each downward swing after the pulse
    for (std::size_t k = 1; k + 1 < t.size (); ++k)
      if (t[k] > 0.02 && tip[k] < tip[k - 1] && tip[k] <= tip[k + 1] && tip[k] < 0.)
        peaks.push_back (-tip[k]);
    ASSERT_GE (peaks.size (), 10u);
    const double decrement = std::log (peaks.front () / peaks.back ()) / static_cast<double> (peaks.size () - 1);
    const double expected = 2. * M_PI * zeta / std::sqrt (1. - zeta * zeta);
    const double work = run.column ("external work").back (), lost = run.column ("dissipated").back ();
    std::cout << "logarithmic decrement " << decrement << " over " << peaks.size () - 1 << " periods (expected "
              << expected << "); damping took " << lost / work * 100. << " % of the pulse's work, balance error "
              << run.column ("energy balance error").back () << " J\n";
    EXPECT_NEAR (decrement, expected, 0.05 * expected);
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-3 * work);
  }
} // namespace

namespace
{
  // Stiffness-proportional damping beta K shortens the stable step to
  // 2 / omega (sqrt(1 + xi^2) - xi), xi = beta omega / 2; at c_stab 0.9 of it the run
  // stays stable and the damping only takes energy.
  TEST (Cantilever, StiffnessDampingShortensTheStep)
  {
    using spall::testing::read_scene;
    using spall::testing::SceneRun;
    using spall::testing::with_block;
    using spall::testing::with_entry;
    const std::string undamped = with_entry (read_scene ("cantilever.prm"), "End time", "0.01");
    SceneRun reference ("cantilever_step", undamped);
    const double dt0 = reference.scene->find_part<spall::fem::SolidPart> ().critical_time_step ();
    const double beta = 2e-6, xi = 0.5 * beta * 2. / dt0;
    SceneRun run ("cantilever_beta", with_block (undamped, "Solid", "  set Rayleigh beta = 2e-6\n"));
    run.run ();
    const double dt = run.scene->integrator ().smallest_critical_time_step ();
    std::cout << "critical step " << dt0 << " s undamped, " << dt << " s with beta = 2e-6 (xi = " << xi << ")\n";
    EXPECT_NEAR (dt, dt0 * (std::sqrt (1. + xi * xi) - xi), 1e-12 * dt0);
    const auto lost = run.column ("dissipated");
    EXPECT_GT (lost.back (), 0.);
    for (std::size_t k = 1; k < lost.size (); ++k)
      EXPECT_GE (lost[k], lost[k - 1] - 1e-12 * lost.back ());
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-3 * run.column ("external work").back ());
  }
} // namespace
