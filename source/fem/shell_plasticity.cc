// J2 plasticity in plane stress for the shell's steel (shell_plasticity.h).
#include <spall/fem/shell_element.h>
#include <spall/fem/shell_plasticity.h>

#include <algorithm>
#include <cmath>

namespace spall::fem
{
  namespace
  {
    /** The yield stress at the equivalent plastic strain @p strain and strain rate @p rate. */
    double
    yield_stress (const ShellSection &s, const double strain, const double rate)
    {
      const double factor = s.cowper_symonds_d > 0. ? 1. + std::pow (rate / s.cowper_symonds_d, 1. / s.cowper_symonds_q) : 1.;
      return (s.yield_stress + s.hardening_modulus * strain) * factor;
    }
  } // namespace

  ShellReturn
  plane_stress_return (const ShellSection &s, const double strain_rate, double &plastic_strain,
                       std::array<double, 5> &sigma)
  {
    const double root_half = std::sqrt (0.5);
    const std::array<double, 5> a{root_half * (sigma[0] + sigma[1]), root_half * (sigma[1] - sigma[0]), sigma[2],
                                  sigma[3], sigma[4]};
    const double e = s.youngs_modulus, g = s.shear_modulus (), volumetric = e / (3. * (1. - s.poisson_ratio));
    // The von Mises stress of the return at Δγ.
    auto von_mises = [&] (const double gamma) {
      const double a1 = a[0] / (1. + volumetric * gamma), d = 1. / (1. + 2. * g * gamma);
      return std::sqrt (0.5 * a1 * a1 + d * d * (1.5 * a[1] * a[1] + 3. * (a[2] * a[2] + a[3] * a[3] + a[4] * a[4])));
    };
    auto excess = [&] (const double gamma) {
      const double q = von_mises (gamma);
      return q - yield_stress (s, plastic_strain + 2. / 3. * q * gamma, strain_rate);
    };
    ShellReturn result;
    if (excess (0.) <= 0.)
      return result;
    // excess falls with Δγ; bracket its root, then Newton with a secant slope, kept inside.
    double low = 0., high = 1. / (2. * g);
    while (excess (high) > 0.)
      high *= 2.;
    double gamma = 0.;
    for (int iteration = 0; iteration < 60 && high - low > 1e-15 * high; ++iteration)
      {
        const double f = excess (gamma), h = 1e-7 * (high - low) + 1e-30;
        (f > 0. ? low : high) = gamma;
        const double slope = (excess (gamma + h) - f) / h;
        double next = slope < 0. ? gamma - f / slope : 0.5 * (low + high);
        if (!(next > low && next < high))
          next = 0.5 * (low + high);
        if (std::abs (next - gamma) <= 1e-14 * high)
          {
            gamma = next;
            break;
          }
        gamma = next;
      }
    const double a1 = a[0] / (1. + volumetric * gamma), d = 1. / (1. + 2. * g * gamma);
    const double a2 = d * a[1];
    sigma = {root_half * (a1 - a2), root_half * (a1 + a2), d * a[2], d * a[3], d * a[4]};
    const double q = von_mises (gamma);
    result.plastic_strain = 2. / 3. * q * gamma;
    plastic_strain += result.plastic_strain;
    result.work = q * result.plastic_strain;
    result.thickness_strain = -gamma * (sigma[0] + sigma[1]) / 3.;
    return result;
  }
} // namespace spall::fem
