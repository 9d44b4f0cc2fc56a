#include <spall/bond/bond_slip_curve.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace spall::bond
{
  namespace
  {
    /** "point i (u = ... m, tau = ... Pa)", with all digits, for the error messages. */
    std::string
    describe (const std::vector<BondSlipPoint> &points, const std::size_t i)
    {
      std::ostringstream s;
      s.precision (17);
      s << "point " << i << " (u = " << points[i].slip << " m, tau = " << points[i].stress << " Pa)";
      return s.str ();
    }

    void
    reject (const std::string &problem)
    {
      throw std::invalid_argument ("bond-slip curve: " + problem);
    }

    /**
     * A segment may be as steep as the elastic one but not steeper; the relative slack
     * only forgives round-off in points that were computed (a straight continuation
     * of the elastic line).
     */
    constexpr double slope_tolerance = 1e-12;
  } // namespace

  BondSlipCurve::BondSlipCurve (std::vector<BondSlipPoint> points)
    : points_ (std::move (points))
  {
    if (points_.empty ())
      reject ("it needs at least one point, the elastic limit (u_0, tau_0)");
    for (std::size_t i = 0; i < points_.size (); ++i)
      if (!std::isfinite (points_[i].slip) || !std::isfinite (points_[i].stress))
        reject (describe (points_, i) + " is not finite");
    if (!(points_[0].slip > 0.))
      reject ("the first slip must be positive, " + describe (points_, 0) +
              ": it is the elastic limit that sets K_S = tau_0 S / u_0");
    if (!(points_[0].stress > 0.))
      reject ("the first stress must be positive, " + describe (points_, 0) +
              ": it is the elastic limit that sets K_S = tau_0 S / u_0");
    const double elastic = elastic_slope ();
    for (std::size_t i = 1; i < points_.size (); ++i)
      {
        if (!(points_[i].slip > points_[i - 1].slip))
          reject ("slips must increase strictly, but " + describe (points_, i) + " follows " +
                  describe (points_, i - 1));
        if (points_[i].stress < 0.)
          reject ("stresses must not be negative, " + describe (points_, i));
        const double slope =
          (points_[i].stress - points_[i - 1].stress) / (points_[i].slip - points_[i - 1].slip);
        if (slope > elastic * (1. + slope_tolerance))
          reject ("the segment from " + describe (points_, i - 1) + " to " + describe (points_, i) +
                  " is steeper than the elastic slope tau_0 / u_0; unloading and reloading use "
                  "that slope, so loading could not follow the curve there");
      }
  }

  double
  BondSlipCurve::stress (const double slip) const
  {
    const double u = std::abs (slip);
    const BondSlipPoint &first = points_.front ();
    if (u <= first.slip)
      return first.stress * (u / first.slip);
    // A handful of points: a linear search beats bisection and keeps it simple.
    for (std::size_t i = 1; i < points_.size (); ++i)
      if (u <= points_[i].slip)
        {
          const BondSlipPoint &a = points_[i - 1], &b = points_[i];
          return a.stress + (b.stress - a.stress) * ((u - a.slip) / (b.slip - a.slip));
        }
    return points_.back ().stress;
  }

  BondSlipCurve
  fib_model_code_2010_curve (const double f_cm, const double clear_rib_spacing,
                             const unsigned int n_rising_points, const double first_slip)
  {
    const double s1 = 1e-3, s2 = 2e-3, alpha = 0.4;
    if (!(f_cm > 0.) || !std::isfinite (f_cm))
      throw std::invalid_argument ("fib bond-slip curve: f_cm must be positive [Pa]");
    if (!(clear_rib_spacing > s2) || !std::isfinite (clear_rib_spacing))
      throw std::invalid_argument ("fib bond-slip curve: the clear rib spacing s3 must exceed s2 = 2 mm");
    if (!(first_slip > 0.) || !(first_slip < s1))
      throw std::invalid_argument ("fib bond-slip curve: the first slip must lie in (0, s1 = 1 mm)");
    if (n_rising_points < 2)
      throw std::invalid_argument ("fib bond-slip curve: the rising branch needs at least 2 points");

    // 2.5 sqrt(f_cm) with f_cm and tau in MPa.
    const double tau_max = 2.5 * std::sqrt (f_cm * 1e-6) * 1e6, tau_f = 0.4 * tau_max;
    std::vector<BondSlipPoint> points;
    points.reserve (n_rising_points + 2);
    const double ratio = first_slip / s1;
    for (unsigned int k = 0; k + 1 < n_rising_points; ++k)
      {
        const double s = s1 * std::pow (ratio, 1. - static_cast<double> (k) / (n_rising_points - 1));
        points.push_back ({s, tau_max * std::pow (s / s1, alpha)});
      }
    // The end of the rising branch exactly, not through pow().
    points.push_back ({s1, tau_max});
    points.push_back ({s2, tau_max});
    points.push_back ({clear_rib_spacing, tau_f});
    return BondSlipCurve (std::move (points));
  }
} // namespace spall::bond
