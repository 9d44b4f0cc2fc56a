#pragma once

#include <spall/study/sweep_plan.h>

#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace spall::study
{
  /** A run of a sweep once it ended. */
  struct SweepRun
  {
    SweepPoint point;
    /** summary.json's status (completed, unstable), or "failed" (see NAME.log). */
    std::string status;
    int exit_status = 0;
    /** Of the whole process (set-up included), and the peak resident memory of its ranks. */
    double wall_seconds = 0., peak_memory = 0.;
    /** One per --result; NaN unless completed. */
    std::vector<double> results;
    /** Taken from an earlier study in the same folder (same scene text, settings, ranks). */
    bool reused = false;

    bool completed () const { return status == "completed"; }
  };

  /** A study stopped by SIGTERM or SIGINT: its runs were told to checkpoint and stop. */
  struct StudyInterrupted : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /**
   * Runs every point of the grid as `spall run` child processes, @p options.jobs at
   * once, in DIR/run_NNN (log DIR/run_NNN.log). The first run goes alone: its peak
   * memory bounds how many more fit in the memory available. A point whose run ended
   * in an earlier study (completed or unstable) with the same scene text, settings
   * and ranks (DIR/run_NNN.key) is not run again. Each point's settings are checked
   * before anything runs. @p executable is the spall program. On SIGTERM or SIGINT the
   * running runs are terminated (they write their checkpoints) and StudyInterrupted
   * is thrown.
   */
  std::vector<SweepRun> run_sweep (const SweepOptions &options, const std::string &executable, std::ostream &log);
} // namespace spall::study
