#include <spall/study/richardson.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace spall::study
{
  namespace
  {
    /** (h1^p - h2^p)/(h2^p - h3^p), which grows with p for h1 > h2 > h3. */
    double
    step_ratio (const std::array<double, 3> &h, const double p)
    {
      return (std::pow (h[0], p) - std::pow (h[1], p)) / (std::pow (h[1], p) - std::pow (h[2], p));
    }
  } // namespace

  RichardsonEstimate
  richardson (const std::array<double, 3> &h, const std::array<double, 3> &f)
  {
    RichardsonEstimate e;
    if (!(h[0] > h[1] && h[1] > h[2] && h[2] > 0.))
      {
        e.reason = "the steps do not decrease";
        return e;
      }
    const double scale = std::max ({std::abs (f[0]), std::abs (f[1]), std::abs (f[2])});
    if (std::abs (f[1] - f[2]) <= 1e-14 * scale)
      {
        e.valid = true; // the two finest agree to round-off: converged
        e.extrapolated = f[2];
        e.order = std::numeric_limits<double>::infinity ();
        return e;
      }
    const double q = (f[0] - f[1]) / (f[1] - f[2]);
    // Below an order of 0.5 the three runs are not in the asymptotic range (the
    // extrapolation would run off far beyond them); above 20 it is round-off.
    double low = 0.5, high = 20.;
    if (q >= step_ratio (h, high))
      {
        e.valid = true; // the finest two agree far better than the coarse two: converged
        e.extrapolated = f[2];
        e.order = std::numeric_limits<double>::infinity ();
        return e;
      }
    if (!(q > step_ratio (h, low)))
      {
        e.reason = q <= 0. ? "the sequence is not monotonic"
                           : "the observed order is below 0.5: the runs are not in the asymptotic range";
        return e;
      }
    for (int k = 0; k < 200 && high - low > 1e-12 * high; ++k)
      {
        const double p = 0.5 * (low + high);
        (step_ratio (h, p) < q ? low : high) = p;
      }
    e.order = 0.5 * (low + high);
    const double c = (f[1] - f[2]) / (std::pow (h[1], e.order) - std::pow (h[2], e.order));
    e.extrapolated = f[2] - c * std::pow (h[2], e.order);
    e.valid = true;
    return e;
  }
} // namespace spall::study
