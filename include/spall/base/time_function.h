#pragma once

#include <string>
#include <vector>

namespace spall::base
{
  /**
   * A scalar multiplier of time for loads and imposed motions. Written in scene files
   * as one of
   *   - `constant`            : 1 at every time (a Heaviside step at t = 0),
   *   - `step T0`             : 0 before T0, 1 from T0 on,
   *   - `table t0:v0, t1:v1, …` : piecewise linear through the points, constant
   *                             beyond the first and last (times strictly increasing).
   */
  class TimeFunction
  {
  public:
    TimeFunction () = default;

    /** Parses @p text; throws InputError naming @p where on a malformed text. */
    static TimeFunction parse (const std::string &text, const std::string &where);

    double value (double time) const;
    /** The integral of the function from 0 to @p time (exact: it is piecewise linear). */
    double integral (double time) const;

    /** A one-line description of the accepted syntax, for parameter documentation. */
    static std::string syntax ();

  private:
    /** An antiderivative: the integral from the first time to @p time. */
    double antiderivative (double time) const;

    std::vector<double> times{0.};
    std::vector<double> values{1.};
  };
} // namespace spall::base
