#pragma once

#include <vector>

namespace spall::bond
{
  /** One point (u_i [m], tau_i [Pa]) of a bond–slip curve. */
  struct BondSlipPoint
  {
    double slip = 0., stress = 0.;
  };

  /**
   * The bond stress tau(u) of the tangential bond spring (MODEL §4, thesis §3.4.2): the
   * piecewise-linear curve from the origin through the user's points (u_i, tau_i), then
   * constant at the last stress, the residual friction. The first point is the elastic
   * limit: it sets K_S = tau_0 S_int / u_0. The curve is symmetric, tau(-u) = tau(u), so
   * it is evaluated at |u|.
   *
   * The constructor rejects, with a std::invalid_argument that names the point:
   * - no point, or a slip or stress that is not finite;
   * - a first point with u_0 <= 0 or tau_0 <= 0 (no elastic stiffness);
   * - slips that do not increase strictly;
   * - a negative stress;
   * - a segment steeper than the elastic slope tau_0 / u_0. TangentialBondLaw leaves the
   *   envelope only at the elastic slope, so it could not climb such a segment: loading
   *   would fall below the curve instead of following it.
   */
  class BondSlipCurve
  {
  public:
    explicit BondSlipCurve (std::vector<BondSlipPoint> points);

    /** tau(|u|): linear on each segment, tau_last beyond the last point. */
    double stress (double slip) const;

    /** The elastic point (u_0, tau_0) and its slope tau_0 / u_0 [Pa/m]. */
    double elastic_slip () const { return points_.front ().slip; }
    double elastic_stress () const { return points_.front ().stress; }
    double elastic_slope () const { return points_.front ().stress / points_.front ().slip; }

    /** tau_last, the residual friction stress. */
    double residual_stress () const { return points_.back ().stress; }

    unsigned int n_points () const { return static_cast<unsigned int> (points_.size ()); }
    const std::vector<BondSlipPoint> &points () const { return points_; }

  private:
    std::vector<BondSlipPoint> points_;
  };

  /**
   * The fib Model Code 2010 (§6.1.1.1) bond–slip curve for pull-out in good bond
   * conditions, in SI units: tau_max = 2.5 sqrt(f_cm) (MPa formula; @p f_cm is given in
   * Pa and converted), s1 = 1 mm, s2 = 2 mm, s3 = @p clear_rib_spacing, alpha = 0.4,
   * tau_f = 0.4 tau_max. The rising branch tau_max (s / s1)^alpha is sampled at
   * @p n_rising_points slips spaced geometrically from @p first_slip to s1 (the power law
   * is concave, so the finer sampling near the origin, where it bends most, keeps the
   * chords close to it); then (s2, tau_max), (s3, tau_f) and tau_f beyond.
   *
   * The power law has an infinite slope at s = 0, so the elastic point has to sit at a
   * finite slip: its secant gives K_S = tau(first_slip) S_int / first_slip. The default
   * s1 / 20 = 0.05 mm gives tau_0 = 0.30 tau_max and K_S / S_int = 6.0 tau_max / mm
   * (9.3e10 Pa/m at f_cm = 38 MPa): the elastic slip at tau_max, 0.17 mm, stays a small
   * part of s1, while a smaller first slip would raise K_S as first_slip^-0.6, hence
   * shorten the bond's critical step, to follow a part of the curve that pull-out
   * tests hardly resolve.
   * Concavity also makes every later chord flatter than the elastic one, as
   * BondSlipCurve requires.
   *
   * The default s3 = 10 mm is the clear lug spacing of the 25 mm bars on which the
   * Eligehausen–Popov–Bertero law behind the Model Code curve was calibrated; bars of
   * 8–12 mm have a smaller clear rib spacing, pass it when known. It must exceed s2.
   *
   * Throws std::invalid_argument for f_cm <= 0, s3 <= s2, first_slip outside (0, s1) or
   * fewer than 2 rising points.
   */
  BondSlipCurve fib_model_code_2010_curve (double f_cm, double clear_rib_spacing = 10e-3,
                                           unsigned int n_rising_points = 5,
                                           double first_slip = 0.05e-3);
} // namespace spall::bond
