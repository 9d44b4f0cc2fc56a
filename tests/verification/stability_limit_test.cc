// The measured stability limit of the time step factor ([study]): found by bisection
// over runs that the watchdog stops, against the exact limit of a single link and the
// power iteration's prediction for an assembly.
#include <spall/study/stability_limit.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::with_entry;

  spall::study::StabilityLimit
  limit_of (const std::string &name, const std::string &text, const double tolerance)
  {
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/" + name;
    std::filesystem::remove_all (dir);
    std::filesystem::create_directories (dir);
    const std::string path = dir + "/" + name + ".prm";
    std::ofstream (path) << text;
    std::ostringstream log;
    const auto limit = spall::study::find_stability_limit (path, dir + "/trials", tolerance, 16., log);
    std::cout << name << ":\n" << log.str ();
    return limit;
  }

  TEST (StabilityLimit, ASingleLinkIsStableUpToItsCriticalStep)
  {
    // A free DE on a link to a fixed one: central differences are stable exactly up to
    // dt = 2 / omega, which is the per-link estimate, c_stab = 1. Near the limit the
    // amplification per step is 1 + sqrt(2 (c - 1)) or more, and the run (about 170
    // steps near c = 1) shows growth above c = 1.001 to the watchdog.
    const auto limit = limit_of ("stability_oscillator", read_scene ("oscillator.prm"), 0.002);
    EXPECT_NEAR (limit.default_factor, 0.2, 1e-12);
    EXPECT_NEAR (limit.power_iteration_factor, 1., 1e-3);
    EXPECT_LE (limit.largest_stable, 1. + 1e-9);
    EXPECT_GT (limit.smallest_unstable, 1.);
    EXPECT_LT (limit.smallest_unstable, 1.005);
  }

  TEST (StabilityLimit, AnAssemblyIsStableUpToThePowerIterationsPrediction)
  {
    // 520 bonded DEs with contacts, shaken by random velocities: the stiffest mode of
    // the assembly sets the limit, which the per-link estimate does not see and the
    // power iteration predicts. The measured limit is the smallest factor the watchdog
    // stops within 2e-4 s; a mode growing slowly just above the limit may not reach it,
    // so it lies at or a little above the prediction.
    const std::string text =
      with_entry (with_entry (read_scene ("bonded_block.prm"), "Random amplitude", "0.05"), "End time", "4e-4");
    const auto limit = limit_of ("stability_block", text, 0.01);
    ASSERT_GT (limit.power_iteration_factor, 0.);
    ASSERT_GT (limit.smallest_unstable, 0.);
    EXPECT_GT (limit.measured (), 0.97 * limit.power_iteration_factor);
    EXPECT_LT (limit.measured (), 1.05 * limit.power_iteration_factor);
  }

  TEST (StabilityLimit, AnAssemblyRunsLongAtNineTenthsOfItsMeasuredLimit)
  {
    // The extremes suite's long run: 2e4 steps in CI, 1e5 with SPALL_LONG_TESTS=1, at
    // 0.9 of the block's measured limit. The run must complete and keep its energy
    // balance: measured 7.8e-7 of its energy over 2e4 steps and 1.5e-5 over 1e5. The
    // error grows faster than the step count (the contacts that close and open over the
    // long run change the assembly whose limit was measured), hence a bound of 1e-4.
    const std::string block =
      with_entry (with_entry (read_scene ("bonded_block.prm"), "Random amplitude", "0.05"), "End time", "4e-4");
    const auto limit = limit_of ("stability_block_long", block, 0.01);
    const double factor = 0.9 * limit.largest_stable;
    const double steps = std::getenv ("SPALL_LONG_TESTS") ? 1e5 : 2e4;
    std::ostringstream end_time, c;
    end_time.precision (17);
    c.precision (17);
    end_time << steps * factor * limit.smallest_critical_step;
    c << factor;
    std::string text = with_entry (with_entry (block, "End time", end_time.str ()), "Time step factor", c.str ());
    text = with_entry (with_entry (text, "Watchdog interval", "10"), "History interval", "1e-4");
    spall::testing::SceneRun run ("stability_block_long_run", text);
    run.run ();
    const double done = static_cast<double> (run.scene->integrator ().n_steps_done ());
    EXPECT_NEAR (done, steps, 1.);
    EXPECT_LT (run.scene->integrator ().watchdog ().worst_relative_error (), 1e-4);
    std::cout << done << " steps at c_stab = " << factor << " (0.9 of " << limit.largest_stable
              << "): worst relative balance error " << run.scene->integrator ().watchdog ().worst_relative_error ()
              << "\n";
  }
} // namespace
