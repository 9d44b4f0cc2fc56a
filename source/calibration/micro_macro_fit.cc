#include <spall/base/exceptions.h>
#include <spall/calibration/micro_macro_fit.h>

#include <cmath>

namespace spall::calibration
{
  namespace
  {
    double
    poisson_misfit (const std::vector<ElasticSample> &samples, const double alpha)
    {
      double sum = 0.;
      for (const auto &s : samples)
        {
          const double d = s.poisson_ratio - model_poisson_ratio (alpha, s.stiffness_ratio);
          sum += d * d;
        }
      return sum;
    }

    /**
     * Golden-section search of the alpha minimising the misfit of nu. Over a bracket
     * that holds every physical alpha the misfit has one minimum (each term is convex
     * in 1 / (alpha + r) and monotone in alpha).
     */
    double
    fit_alpha (const std::vector<ElasticSample> &samples)
    {
      const double golden = 0.5 * (std::sqrt (5.) - 1.);
      double lo = 0.05, hi = 100.;
      double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
      double fa = poisson_misfit (samples, a), fb = poisson_misfit (samples, b);
      while (hi - lo > 1e-12 * hi)
        {
          if (fa < fb)
            {
              hi = b, b = a, fb = fa;
              a = hi - golden * (hi - lo);
              fa = poisson_misfit (samples, a);
            }
          else
            {
              lo = a, a = b, fa = fb;
              b = lo + golden * (hi - lo);
              fb = poisson_misfit (samples, b);
            }
        }
      return 0.5 * (lo + hi);
    }
  } // namespace

  MicroMacroFit
  fit_micro_macro (const std::vector<ElasticSample> &samples)
  {
    base::check_input (samples.size () >= 3, "the micro-macro fit needs 3 stiffness ratios or more");
    MicroMacroFit fit;
    fit.alpha = fit_alpha (samples);

    // Linear least squares of y = beta + gamma r with y = e (alpha + r).
    double n = 0., sr = 0., srr = 0., sy = 0., sry = 0.;
    for (const auto &s : samples)
      {
        const double r = s.stiffness_ratio, y = s.reduced_modulus * (fit.alpha + r);
        n += 1., sr += r, srr += r * r, sy += y, sry += r * y;
      }
    const double determinant = n * srr - sr * sr;
    base::check_input (determinant > 1e-12 * n * n,
                       "the micro-macro fit needs at least two distinct stiffness ratios");
    fit.gamma = (n * sry - sr * sy) / determinant;
    fit.beta = (sy - fit.gamma * sr) / n;

    double sum_nu = 0., sum_e = 0.;
    for (const auto &s : samples)
      {
        const double dn = s.poisson_ratio - model_poisson_ratio (fit.alpha, s.stiffness_ratio);
        const double de = s.reduced_modulus / model_reduced_modulus (fit, s.stiffness_ratio) - 1.;
        sum_nu += dn * dn, sum_e += de * de;
      }
    fit.rms_poisson = std::sqrt (sum_nu / n);
    fit.rms_modulus = std::sqrt (sum_e / n);
    return fit;
  }
} // namespace spall::calibration
