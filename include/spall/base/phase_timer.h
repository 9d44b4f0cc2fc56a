#pragma once

#include <chrono>
#include <functional>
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
    /**
     * Adds the time since @p start to @p phase. Looked up by the C string, so that a
     * step allocates nothing once its phases exist.
     */
    void add (const char *phase, std::chrono::steady_clock::time_point start);

    /** Seconds per phase, sorted by name. */
    const std::map<std::string, double, std::less<>> &seconds () const { return totals; }

    /** Seconds of @p phase, 0 if it never ran. */
    double seconds (const char *phase) const;

    double total () const;

  private:
    std::map<std::string, double, std::less<>> totals;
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
