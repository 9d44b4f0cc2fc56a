#pragma once

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  /**
   * Donzé–Hentz micro–macro relations (MODEL §2.2): link stiffnesses from the
   * macroscopic Young's modulus E and Poisson's ratio nu. alpha, beta, gamma depend on
   * the packing method; the defaults are those `spall calibrate elastic` identifies
   * for spall's dense packings with R_max / R_min = 3 and lambda for a coordination of
   * 12 (prm/calibration/dense_packing.prm, doc/packing.md).
   */
  struct MicroMacro
  {
    double youngs_modulus = 30e9;
    double poisson_ratio = 0.2;
    double alpha = 3.695;
    double beta = 2.959;
    double gamma = 4.546;

    /** The thesis's constants for SpherePadder++ packings of NETGEN meshes (MODEL §2.2). */
    static MicroMacro netgen (const double youngs_modulus, const double poisson_ratio)
    {
      return {youngs_modulus, poisson_ratio, 3.9, 3.03125, 4.8115};
    }

    /** r = K_S / K_N = (1 - alpha nu) / (1 + nu). */
    double stiffness_ratio () const
    {
      return (1. - alpha * poisson_ratio) / (1. + poisson_ratio);
    }

    /** S_int = min(pi R_I^2, pi R_J^2). */
    static double interaction_surface (const double r_i, const double r_j)
    {
      const double r = std::min (r_i, r_j);
      return M_PI * r * r;
    }

    /** K_N = E S_int / D0 (alpha + r) / (beta + gamma r). */
    double normal_stiffness (const double r_i, const double r_j, const double d0) const
    {
      const double r = stiffness_ratio ();
      return youngs_modulus * interaction_surface (r_i, r_j) / d0 * (alpha + r) /
             (beta + gamma * r);
    }
  };
} // namespace spall::dem
