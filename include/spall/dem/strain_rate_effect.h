#pragma once

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  /**
   * The strain-rate effect on the local strengths (MODEL §2.5, Hentz after CEB): the
   * dynamic increase factor of T as a function of the link strain rate, which also
   * multiplies C0 up to a cap (Erzar & Forquin 2014), and the first-order low-pass
   * filter on the rate (RADIOSS) that keeps shock noise out of the softening law.
   */
  struct StrainRateEffect
  {
    /** delta of the CEB formula: 0.033 (Hentz); the thesis took 0.026 for Meppen II-4. */
    double exponent = 0.033;
    /** Cut-off frequency of the low-pass filter on the strain rate [Hz]. */
    double filter_frequency = 1e5;
    /** Largest factor on the cohesion C0 (the shear strength). */
    double shear_cap = 2.;

    /**
     * T_dyn / T_stat at the strain rate @p rate [1/s]: 1 up to 1e-6 (compression
     * included), (rate / 1e-6)^delta up to 1, then theta (rate / 1e-6)^(1/3) with
     * log10(theta) = 6 delta - 2 (the two branches meet at 1/s).
     */
    double tensile_factor (const double rate) const { return tensile_factor (rate, high_rate_coefficient ()); }

    /** theta of the branch above 1/s: 10^(6 delta - 2). */
    double high_rate_coefficient () const { return std::pow (10., 6. * exponent - 2.); }

    /** tensile_factor() with theta = @p high_rate_coefficient computed once for many links. */
    double
    tensile_factor (const double rate, const double high_rate_coefficient) const
    {
      constexpr double quasi_static = 1e-6;
      if (rate <= quasi_static)
        return 1.;
      if (rate <= 1.)
        return std::pow (rate / quasi_static, exponent);
      return high_rate_coefficient * std::cbrt (rate / quasi_static);
    }

    /** The factor on C0: the tensile one, capped. */
    double shear_factor (const double tensile) const { return std::min (tensile, shear_cap); }

    /**
     * Weight a of the new value in eps_f = a eps + (1 - a) eps_f for a step @p dt:
     * a = 2 pi f dt / (1 + 2 pi f dt), the backward-Euler discretisation of a
     * first-order filter of cut-off frequency f.
     */
    double
    filter_weight (const double dt) const
    {
      const double x = 2. * M_PI * filter_frequency * dt;
      return x / (1. + x);
    }
  };
} // namespace spall::dem
