#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace spall::study
{
  /** One run of a scene at a time step factor. */
  struct StabilityTrial
  {
    double factor = 0.;
    bool stable = false;
    /** The step at which the watchdog stopped it (unstable), or the steps run. */
    unsigned long steps = 0;
    double wall_seconds = 0.;
  };

  /**
   * The largest stable time step factor of a scene over its end time, measured
   * ([study]): the scene is run at its own factor (with the power iteration on), then at
   * doubled factors until the watchdog stops it, then by bisection until the bracket is
   * narrower than the tolerance (relative). Factors are in units of the smallest
   * per-link and per-element critical step, so 1 is the per-link estimate itself.
   */
  struct StabilityLimit
  {
    std::vector<StabilityTrial> trials;
    double default_factor = 0., largest_stable = 0., smallest_unstable = 0.;
    /** 2 / (omega_max dt_crit): the limit the power iteration predicts (0 if none). */
    double power_iteration_factor = 0.;
    double smallest_critical_step = 0.;

    /** The measured limit, the middle of the final bracket. */
    double measured () const { return 0.5 * (largest_stable + smallest_unstable); }
  };

  /**
   * Runs the trials of @p scene_file in subfolders of @p directory (each trial's output
   * is kept: the last frame of an unstable one shows where it diverged). Factors above
   * @p largest_factor are not tried: a scene still stable there reports
   * smallest_unstable = 0. One process, any number of ranks.
   */
  StabilityLimit find_stability_limit (const std::string &scene_file, const std::string &directory,
                                       double tolerance, double largest_factor, std::ostream &log);

  /** DIR/stability.json and a table on @p log (rank 0 writes). */
  void report_stability_limit (const StabilityLimit &limit, const std::string &directory, std::ostream &log);

  /** `spall study stability SCENE.prm --output DIR [--tolerance T]`. */
  void stability_command (const std::vector<std::string> &args, std::ostream &log);
} // namespace spall::study
