#pragma once

#include <vector>

namespace spall::calibration
{
  /**
   * One virtual compression at stiffness ratio r = K_S / K_N: the measured Poisson's
   * ratio and the reduced modulus e = E D0 / (S_int K_N), the macroscopic modulus per
   * unit of normalised link stiffness (MODEL §2.2).
   */
  struct ElasticSample
  {
    double stiffness_ratio = 0., reduced_modulus = 0., poisson_ratio = 0.;
  };

  /** The Donzé–Hentz constants of a packing method, with the residuals of their fit. */
  struct MicroMacroFit
  {
    double alpha = 0., beta = 0., gamma = 0.;
    /** Root mean square of nu - nu_model, and of e / e_model - 1. */
    double rms_poisson = 0., rms_modulus = 0.;
  };

  /** nu(r) = (1 - r) / (alpha + r). */
  inline double
  model_poisson_ratio (const double alpha, const double r)
  {
    return (1. - r) / (alpha + r);
  }

  /** e(r) = (beta + gamma r) / (alpha + r). */
  inline double
  model_reduced_modulus (const MicroMacroFit &fit, const double r)
  {
    return (fit.beta + fit.gamma * r) / (fit.alpha + r);
  }

  /**
   * The identification of §2.4.1.2 (thesis): alpha by least squares of nu(r), which
   * depends on alpha alone; then, alpha fixed, beta and gamma by linear least squares
   * of e (alpha + r) = beta + gamma r, which fits the shape E/E0(r) (beta/gamma) and the
   * scale of E together. Needs three samples or more with distinct r.
   */
  MicroMacroFit fit_micro_macro (const std::vector<ElasticSample> &samples);
} // namespace spall::calibration
