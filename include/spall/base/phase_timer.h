#pragma once

#include <chrono>
#include <map>
#include <string>

namespace spall::base
{
  /**
   * Wall-time accumulated by named phase of the step ("links", "integrate", "output",
   * ...). Cheap enough to wrap every phase of every step: one steady_clock read at
   * each end.
   */
  class PhaseTimer
  {
  public:
    /** Adds the time since @p start to @p phase. */
    void add (const std::string &phase, std::chrono::steady_clock::time_point start);

    /** Seconds per phase, in first-use order is not kept: sorted by name. */
    const std::map<std::string, double> &seconds () const { return totals; }

    double total () const;

  private:
    std::map<std::string, double> totals;
  };

  /** Times a scope into one phase of a PhaseTimer. */
  class ScopedPhase
  {
  public:
    ScopedPhase (PhaseTimer &timer, const char *phase)
      : timer (timer), phase (phase), start (std::chrono::steady_clock::now ())
    {}
    ~ScopedPhase () { timer.add (phase, start); }
    ScopedPhase (const ScopedPhase &) = delete;
    ScopedPhase &operator= (const ScopedPhase &) = delete;

  private:
    PhaseTimer &timer;
    const char *phase;
    std::chrono::steady_clock::time_point start;
  };
} // namespace spall::base
