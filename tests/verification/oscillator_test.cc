// One-DOF oscillator, Heaviside load (MODEL §1, thesis §3.4.5.3): the central-difference
// period error and the discrete solution u_n = F/k (1 - cos(omega_s t_n)).
#include <spall/base/exceptions.h>
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "scene_runner.h"

#include <cmath>

namespace
{
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  struct Oscillator
  {
    double k, m, force = 1000.;
    double omega () const { return std::sqrt (k / m); }
  };

  Oscillator
  properties (const SceneRun &run)
  {
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    EXPECT_EQ (dem.store ().n_owned, 2u);
    EXPECT_EQ (dem.links ().size (), 1u);
    return {dem.links ().normal_stiffness[0], dem.store ().mass[1]};
  }

  std::string
  exact (const double x)
  {
    std::ostringstream s;
    s.precision (17);
    s << x;
    return s.str ();
  }

  std::string
  scene_for (const unsigned int steps_per_period, const double periods)
  {
    std::string text = spall::testing::read_scene ("oscillator.prm");
    // The period of this scene is about 2.9e-5 s; the tests measure the number of
    // periods actually simulated from k and m of the built scene.
    text = with_entry (text, "Time step factor", exact (M_PI / steps_per_period));
    return with_entry (text, "End time", exact (periods * 3e-5));
  }

  /** Period of the simulated signal from the three-term recurrence of a sampled cosine. */
  double
  measured_cos_omega_dt (const std::vector<double> &w)
  {
    double num = 0., den = 0.;
    for (std::size_t n = 1; n + 1 < w.size (); ++n)
      {
        num += w[n] * (w[n + 1] + w[n - 1]);
        den += 2. * w[n] * w[n];
      }
    return num / den;
  }

  class PeriodError : public ::testing::TestWithParam<std::pair<unsigned int, double>>
  {};

  TEST_P (PeriodError, MatchesExactCentralDifferenceValue)
  {
    const auto [n_steps, expected_percent] = GetParam ();
    SceneRun run ("oscillator_N" + std::to_string (n_steps), scene_for (n_steps, 60.));
    run.run ();
    const Oscillator osc = properties (run);
    const double dt = run.scene->integrator ().time_step ();
    ASSERT_NEAR (osc.omega () * dt, 2. * M_PI / n_steps, 1e-12);

    const auto t = run.column ("time");
    const auto u = run.column ("dem: u");
    const double periods = t.back () * osc.omega () / (2. * M_PI);
    ASSERT_GE (periods, 50.);

    // Every step equals the discrete solution with the half-step start.
    const double static_u = osc.force / osc.k;
    const double omega_s = std::acos (1. - 0.5 * std::pow (osc.omega () * dt, 2)) / dt;
    double worst = 0.;
    std::vector<double> w (u.size ());
    for (std::size_t n = 0; n < u.size (); ++n)
      {
        worst = std::max (worst, std::abs (u[n] - static_u * (1. - std::cos (omega_s * t[n]))));
        w[n] = u[n] - static_u;
      }
    EXPECT_LT (worst, 1e-6 * static_u);

    // Period error measured on the simulated signal over all the periods.
    const double measured_omega_s = std::acos (measured_cos_omega_dt (w)) / dt;
    const double error_percent = 100. * (osc.omega () / measured_omega_s - 1.);
    std::cout << "oscillator N = " << n_steps << ": period error " << error_percent
              << " %, worst |u_n - discrete solution| = " << worst / static_u << " F/k over "
              << periods << " periods\n";
    EXPECT_NEAR (error_percent, expected_percent, 0.05)
      << "N = " << n_steps << ", measured over " << periods << " periods";
  }

  INSTANTIATE_TEST_SUITE_P (StepsPerPeriod, PeriodError,
                            ::testing::Values (std::make_pair (4u, -13.1), std::make_pair (6u, -4.98),
                                               std::make_pair (10u, -1.69), std::make_pair (14u, -0.85),
                                               std::make_pair (20u, -0.41)));

  TEST (Oscillator, ThreeStepsPerPeriodIsStoppedByTheWatchdog)
  {
    SceneRun run ("oscillator_N3", scene_for (3, 60.));
    try
      {
        run.run ();
        FAIL () << "the unstable run was not stopped";
      }
    catch (const spall::base::UnstableRun &e)
      {
        const std::string message = e.what ();
        EXPECT_NE (message.find ("unstable at step"), std::string::npos) << message;
        EXPECT_NE (message.find ("c_stab = 1.047"), std::string::npos) << message;
        EXPECT_NE (message.find ("t = "), std::string::npos) << message;
        // The state it stopped at is kept for inspection: one more frame and a checkpoint.
        const std::string dir = run.scene->output_directory ();
        EXPECT_NE (message.find (dir + "/checkpoint_unstable"), std::string::npos) << message;
        EXPECT_TRUE (std::filesystem::exists (dir + "/checkpoint_unstable/header.bin"));
        EXPECT_TRUE (std::filesystem::exists (dir + "/particles_00001.pvtu")) << message;
        std::ifstream summary (dir + "/summary.json");
        const std::string text ((std::istreambuf_iterator<char> (summary)), std::istreambuf_iterator<char> ());
        EXPECT_NE (text.find ("\"status\": \"unstable\""), std::string::npos) << text;
      }
  }

  TEST (Oscillator, TimeStepFactorAboveOneIsRefusedUnlessAllowed)
  {
    const std::string text =
      with_entry (scene_for (3, 1.), "Allow unstable time step", "false");
    try
      {
        SceneRun run ("oscillator_refused", text);
        FAIL () << "c_stab > 1 was accepted";
      }
    catch (const spall::base::InputError &e)
      {
        EXPECT_NE (std::string (e.what ()).find ("'Time step factor'"), std::string::npos);
      }
  }

  TEST (Oscillator, PowerIterationFindsTheLinkFrequency)
  {
    const std::string text = with_entry (scene_for (20, 1.), "Estimate eigenfrequency", "true");
    SceneRun run ("oscillator_power", text);
    run.run ();
    const Oscillator osc = properties (run);
    // The free DE's fastest mode is the normal spring (the shear mode with rotation has
    // omega^2 = K_S (1/m + R^2/J) = 0.64 k/m for nu = 0.2): omega_max = sqrt(k/m).
    EXPECT_NEAR (run.scene->integrator ().eigenfrequency ().omega_max / osc.omega (), 1., 1e-3);
  }
} // namespace
