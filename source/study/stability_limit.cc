#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/scene/scene.h>
#include <spall/study/stability_limit.h>

#include <mpi.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>

namespace spall::study
{
  namespace
  {
    /** Runs @p scene_file at @p factor (or its own factor) in @p directory. */
    StabilityTrial
    run_trial (const std::string &scene_file, const std::string &directory, const std::optional<double> factor,
               const bool estimate, StabilityLimit &limit)
    {
      // The trial of a factor tried before (a rerun of the study) starts afresh.
      if (parallel::this_rank () == 0)
        std::filesystem::remove_all (directory);
      MPI_Barrier (MPI_COMM_WORLD);
      scene::SceneOverrides overrides;
      overrides.time_step_factor = factor;
      overrides.estimate_eigenfrequency = estimate;
      overrides.periodic_checkpoints = false;
      std::ostringstream quiet;
      const scene::SceneFile file (scene_file);
      scene::Scene run (file, directory, quiet, overrides);
      StabilityTrial trial;
      const auto start = std::chrono::steady_clock::now ();
      try
        {
          run.run ();
          trial.stable = true;
        }
      catch (const base::UnstableRun &)
        {
          trial.stable = false;
        }
      trial.wall_seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
      const time::ExplicitIntegrator &stepper = run.integrator ();
      trial.steps = stepper.n_steps_done ();
      trial.factor = stepper.time_step () / stepper.smallest_critical_time_step ();
      limit.smallest_critical_step = stepper.smallest_critical_time_step ();
      if (estimate && stepper.eigenfrequency ().omega_max > 0.)
        limit.power_iteration_factor = 2. / (stepper.eigenfrequency ().omega_max * limit.smallest_critical_step);
      limit.trials.push_back (trial);
      return trial;
    }

    std::string
    trial_folder (const std::string &directory, const std::size_t k)
    {
      std::ostringstream name;
      name << directory << "/trial_" << std::setw (2) << std::setfill ('0') << k;
      return name.str ();
    }
  } // namespace

  StabilityLimit
  find_stability_limit (const std::string &scene_file, const std::string &directory, const double tolerance,
                        const double largest_factor, std::ostream &log)
  {
    base::check_input (tolerance > 0. && tolerance < 1., "--tolerance: allowed is (0, 1)");
    StabilityLimit limit;
    auto trial = [&] (const std::optional<double> factor, const bool estimate) {
      const StabilityTrial t = run_trial (scene_file, trial_folder (directory, limit.trials.size ()), factor,
                                          estimate, limit);
      if (parallel::this_rank () == 0)
        log << "  c_stab " << std::setw (10) << t.factor << ": " << (t.stable ? "stable  " : "unstable")
            << " after " << t.steps << " steps, " << t.wall_seconds << " s\n";
      return t;
    };
    const StabilityTrial first = trial (std::nullopt, true);
    limit.default_factor = first.factor;
    base::check_input (first.stable, scene_file + ": the scene is unstable at its own time step factor " +
                                       std::to_string (first.factor) + "; lower it before searching its limit");
    limit.largest_stable = first.factor;
    // Bracket: double until unstable.
    for (double c = 2. * first.factor; c <= largest_factor * (1. + 1e-12); c *= 2.)
      {
        if (!trial (c, false).stable)
          {
            limit.smallest_unstable = c;
            break;
          }
        limit.largest_stable = c;
      }
    if (limit.smallest_unstable == 0.)
      return limit; // stable up to the largest factor tried
    while (limit.smallest_unstable - limit.largest_stable > tolerance * limit.largest_stable)
      {
        const double c = 0.5 * (limit.largest_stable + limit.smallest_unstable);
        (trial (c, false).stable ? limit.largest_stable : limit.smallest_unstable) = c;
      }
    return limit;
  }

  void
  report_stability_limit (const StabilityLimit &limit, const std::string &directory, std::ostream &log)
  {
    if (parallel::this_rank () != 0)
      return;
    io::JsonObject json;
    json.set ("smallest critical dt", limit.smallest_critical_step);
    json.set ("default factor", limit.default_factor);
    json.set ("largest stable factor", limit.largest_stable);
    json.set ("smallest unstable factor", limit.smallest_unstable);
    if (limit.smallest_unstable > 0.)
      {
        json.set ("measured limit", limit.measured ());
        json.set ("margin of the default", limit.measured () / limit.default_factor);
      }
    if (limit.power_iteration_factor > 0.)
      json.set ("power iteration limit", limit.power_iteration_factor);
    io::JsonObject &trials = json.child ("trials");
    for (std::size_t k = 0; k < limit.trials.size (); ++k)
      {
        io::JsonObject &t = trials.child (std::to_string (k));
        t.set ("factor", limit.trials[k].factor);
        t.set ("stable", limit.trials[k].stable ? 1. : 0.);
        t.set ("steps", static_cast<double> (limit.trials[k].steps));
        t.set ("wall time", limit.trials[k].wall_seconds);
      }
    io::write_file_atomically (directory + "/stability.json", json.to_string () + "\n");
    log << "smallest per-link/element critical step " << limit.smallest_critical_step << " s (c_stab = 1)\n";
    if (limit.smallest_unstable > 0.)
      log << "measured stability limit: c_stab = " << limit.measured () << " (stable " << limit.largest_stable
          << ", unstable " << limit.smallest_unstable << ")\n";
    else
      log << "stable at every factor tried, up to " << limit.largest_stable << "\n";
    if (limit.power_iteration_factor > 0.)
      log << "power iteration predicts c_stab = " << limit.power_iteration_factor << "\n";
    if (limit.smallest_unstable > 0.)
      log << "the scene's c_stab = " << limit.default_factor << " is " << limit.default_factor / limit.measured ()
          << " of the measured limit (margin " << limit.measured () / limit.default_factor << ")\n";
    log << "written: " << directory << "/stability.json\n";
  }

  void
  stability_command (const std::vector<std::string> &args, std::ostream &log)
  {
    // args: study stability SCENE --output DIR [--tolerance T] [--largest-factor C]
    const std::string usage = "usage: spall study stability SCENE.prm --output DIR [--tolerance T] "
                              "[--largest-factor C]\n";
    base::check_input (args.size () >= 5 && args[3] == "--output", usage);
    double tolerance = 0.01, largest = 16.;
    for (std::size_t a = 5; a < args.size (); a += 2)
      {
        base::check_input (a + 1 < args.size () && (args[a] == "--tolerance" || args[a] == "--largest-factor"),
                           "unknown or incomplete option '" + args[a] + "'\n" + usage);
        double value = 0.;
        base::check_input (base::read_number (args[a + 1], value) && value > 0.,
                           args[a] + " '" + args[a + 1] + "': a positive number is expected\n" + usage);
        (args[a] == "--tolerance" ? tolerance : largest) = value;
      }
    const std::string &directory = args[4];
    if (parallel::this_rank () == 0)
      {
        std::filesystem::create_directories (directory);
        log << "stability limit of " << args[2] << " over its end time (tolerance " << tolerance << "):\n";
      }
    report_stability_limit (find_stability_limit (args[2], directory, tolerance, largest, log), directory, log);
  }
} // namespace spall::study
