#include <spall/base/progress_line.h>

#include <cstdio>

namespace spall::base
{
  ProgressLine::ProgressLine (std::ostream &out, const bool active, const double interval_seconds)
    : out (out), active (active), interval (interval_seconds),
      start (std::chrono::steady_clock::now ()), last (start)
  {}

  void
  ProgressLine::update (const double time, const double end_time, const unsigned long step,
                        const double dt, const bool force)
  {
    if (!active)
      return;
    const auto now = std::chrono::steady_clock::now ();
    if (!force && std::chrono::duration<double> (now - last).count () < interval)
      return;
    last = now;
    const double elapsed = std::chrono::duration<double> (now - start).count ();
    const double fraction = end_time > 0. ? time / end_time : 1.;
    const double eta = fraction > 0. ? elapsed * (1. - fraction) / fraction : 0.;
    char line[200];
    std::snprintf (line, sizeof line,
                   "t = %.6e s  step %lu  dt = %.3e s  %5.1f %%  wall %.1f s  ETA %.1f s", time,
                   step, dt, 100. * fraction, elapsed, eta);
    out << line << std::endl;
  }
} // namespace spall::base
