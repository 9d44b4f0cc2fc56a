#pragma once

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::scene
{
  /** Subsection `Output`: where and how often results are written. */
  struct OutputSettings
  {
    std::string directory;
    /** Simulated time between two VTU frames; 0: first and last step only. */
    double frame_interval = 0.;
    /** Simulated time between two history.csv lines; 0: every step. */
    double history_interval = 0.;
    /** Draw the run at its end (scene::report_run). */
    bool report = false;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm);
  };
} // namespace spall::scene
