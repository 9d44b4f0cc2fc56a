#include <spall/base/phase_timer.h>

namespace spall::base
{
  void
  PhaseTimer::add (const std::string &phase, const std::chrono::steady_clock::time_point start)
  {
    totals[phase] +=
      std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  }

  double
  PhaseTimer::total () const
  {
    double sum = 0.;
    for (const auto &[name, seconds] : totals)
      sum += seconds;
    return sum;
  }
} // namespace spall::base
