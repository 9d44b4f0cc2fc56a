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
    // Below an order of 0.5 the three runs are not in the asymptotic range (the
    // extrapolation would run off far beyond them); above 20, or when the two finest
    // agree to round-off, the finest is converged.
    double low = 0.5, high = 20.;
    const double scale = std::max ({std::abs (f[0]), std::abs (f[1]), std::abs (f[2])});
    const bool round_off = std::abs (f[1] - f[2]) <= 1e-14 * scale;
    const double q = round_off ? 0. : (f[0] - f[1]) / (f[1] - f[2]);
    if (round_off || q >= step_ratio (h, high))
      {
        e.valid = true;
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
