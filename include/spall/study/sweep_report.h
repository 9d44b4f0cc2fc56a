#pragma once

#include <spall/study/richardson.h>
#include <spall/study/sweep_runner.h>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace spall::study
{
  /** One result over the runs of a sweep, against its reference. */
  struct ResultAnalysis
  {
    std::optional<double> reference;
    /** "given", or "finest run (run_004)". */
    std::string reference_source;
    /** (value - reference)/|reference| per run (absolute when the reference is 0); NaN if unknown. */
    std::vector<double> errors;
    /** Over the three finest runs of a one-parameter sweep of numbers; see richardson(). */
    RichardsonEstimate richardson;
    /** Errors against the Richardson value, as above. */
    std::vector<double> richardson_errors;
  };

  /** The reference of each result (--reference, else the finest run) and the Richardson estimate. */
  std::vector<ResultAnalysis> analyse_sweep (const SweepOptions &options, const std::vector<SweepRun> &runs);

  /** DIR/study.csv, DIR/study.json, one DIR/result_N.svg per result, and a table on @p log. */
  void write_sweep_report (const SweepOptions &options, const std::vector<SweepRun> &runs,
                           const std::vector<ResultAnalysis> &analyses, std::ostream &log);

  /** `spall study sweep ...` (no MPI: the runs are child processes); @p executable is spall. */
  void sweep_command (const std::vector<std::string> &args, const std::string &executable, std::ostream &log);
} // namespace spall::study
