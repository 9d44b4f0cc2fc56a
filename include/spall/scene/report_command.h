#pragma once

#include <ostream>
#include <string>

namespace spall::scene
{
  /**
   * `spall report RUN_DIR`: a picture of a run. Runs scripts/spall_report.py with
   * Debian's python3 (its matplotlib), which writes into RUN_DIR the PNG plots of the
   * history (the energy ledger, each part's columns) and of the DEs' damage at the last
   * frame, and report.html that shows them with the summary's key figures. Throws
   * base::InputError if RUN_DIR holds no run; returns false, having said why, if the
   * script failed.
   */
  bool report_run (const std::string &directory, std::ostream &log);
} // namespace spall::scene
