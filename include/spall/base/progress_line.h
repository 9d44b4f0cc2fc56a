#pragma once

#include <chrono>
#include <ostream>

namespace spall::base
{
  /**
   * The progress line printed on rank 0: simulated time, step, dt, percentage and an
   * ETA from the wall-clock rate so far. Printed at most every @p interval seconds of
   * wall time so that it costs nothing in a fast loop.
   */
  class ProgressLine
  {
  public:
    ProgressLine (std::ostream &out, bool active, double interval_seconds);

    /** Prints a line if the interval has passed (or if @p force). */
    void update (double time, double end_time, unsigned long step, double dt, bool force = false);

  private:
    std::ostream &out;
    bool active;
    double interval;
    std::chrono::steady_clock::time_point start, last;
  };
} // namespace spall::base
