#include <spall/base/phase_timer.h>

namespace spall::base
{
  void
  PhaseTimer::add (const char *phase, const std::chrono::steady_clock::time_point start)
  {
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    const auto entry = totals.find (phase);
    if (entry != totals.end ())
      entry->second += seconds;
    else
      totals.emplace (phase, seconds);
  }

  double
  PhaseTimer::seconds (const char *phase) const
  {
    const auto entry = totals.find (phase);
    return entry != totals.end () ? entry->second : 0.;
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
