#pragma once

#include <array>
#include <string>

namespace spall::study
{
  /**
   * Richardson extrapolation of a result f computed at three steps h1 > h2 > h3 > 0
   * (coarse to fine), assuming f(h) = f* + C h^p: the observed order p solves
   * (f1 - f2)/(f2 - f3) = (h1^p - h2^p)/(h2^p - h3^p), which needs the three to
   * converge monotonically at an order of 0.5 or more (above 20 the finest two agree
   * to round-off: f* = f3, order infinite); f* is the extrapolated value, and
   * |f3 - f*| estimates the error of the finest run.
   */
  struct RichardsonEstimate
  {
    bool valid = false;
    double extrapolated = 0., order = 0.;
    /** Why it is not valid ("not monotonic", ...). */
    std::string reason;
  };

  RichardsonEstimate richardson (const std::array<double, 3> &h, const std::array<double, 3> &f);
} // namespace spall::study
