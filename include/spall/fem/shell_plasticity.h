#pragma once

#include <array>

namespace spall::fem
{
  struct ShellSection;

  /**
   * J2 plasticity in plane stress (σ_zz = 0) with linear isotropic hardening and optional
   * Cowper–Symonds rate dependence, for the steel of a shell (SHELLS.md A1.4): the yield
   * stress σ_y = (σ_0 + H ε̄_p) (1 + (ε̇ / D)^(1/q)), ε̇ the point's equivalent strain rate.
   * The return is Simo and Taylor's for plane stress: in the basis a = ((σ_xx + σ_yy)/√2,
   * (σ_yy − σ_xx)/√2, σ_xy, σ_yz, σ_zx) the elastic map is diagonal, the returned stress is
   * a_1 / (1 + E Δγ / (3 (1 − ν))) and a_k / (1 + 2 G Δγ) for the others, and Δγ solves
   * q(Δγ) = σ_y(ε̄_p + ⅔ q Δγ) by Newton's method, q² = ½ a_1² + 3/2 a_2² + 3 (a_3² + a_4² + a_5²)
   * the von Mises stress. The transverse shears take part as the in-plane one.
   */
  struct ShellReturn
  {
    /** The equivalent plastic strain increment and the plastic work per unit volume. */
    double plastic_strain = 0., work = 0.;
    /** The plastic normal strain through the thickness, −Δγ (σ_xx + σ_yy) / 3. */
    double thickness_strain = 0.;
  };

  /**
   * Returns the trial stress @p sigma (xx, yy, xy, yz, zx) to the yield surface of the
   * section's steel when it lies outside, at the equivalent plastic strain @p plastic_strain
   * (updated) and equivalent strain rate @p strain_rate [1/s]; nothing when elastic.
   */
  ShellReturn plane_stress_return (const ShellSection &section, double strain_rate, double &plastic_strain,
                                   std::array<double, 5> &sigma);
} // namespace spall::fem
