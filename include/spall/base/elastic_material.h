#pragma once

#include <cmath>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::base
{
  /**
   * Isotropic linear elasticity (MODEL §5): density, Young's modulus, Poisson's ratio.
   * The scene's concrete (subsection `Concrete`) is one, read once and used by the DEs
   * and the FE far field alike; an FE solid of another material reads its own.
   */
  struct ElasticMaterial
  {
    double density = 2400., youngs_modulus = 30e9, poisson_ratio = 0.2;

    /** Declares `Density`, `Young's modulus` and `Poisson's ratio` in the current subsection, of @p what. */
    static void declare_parameters (dealii::ParameterHandler &prm, const std::string &what);
    void parse_parameters (const dealii::ParameterHandler &prm);

    double lame_lambda () const
    {
      return youngs_modulus * poisson_ratio / ((1. + poisson_ratio) * (1. - 2. * poisson_ratio));
    }
    double shear_modulus () const { return youngs_modulus / (2. * (1. + poisson_ratio)); }
    /** Speed of the compression (P) wave in the bulk, sqrt((lambda + 2 mu) / rho). */
    double p_wave_speed () const { return std::sqrt ((lame_lambda () + 2. * shear_modulus ()) / density); }
    /** Speed of a compression wave in a thin bar, sqrt(E / rho). */
    double bar_wave_speed () const { return std::sqrt (youngs_modulus / density); }
  };
} // namespace spall::base
