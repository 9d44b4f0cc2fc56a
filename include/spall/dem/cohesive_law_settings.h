#pragma once

#include <spall/dem/cohesive_law.h>
#include <spall/dem/rolling_resistance.h>
#include <spall/dem/strain_rate_effect.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::dem
{
  /** Declares the entries of subsection `DEM/Cohesive law` (MODEL §2.3) in the current subsection. */
  void declare_cohesive_law_parameters (dealii::ParameterHandler &prm);

  /**
   * Reads them; with `Reference radius` set, rescales zeta from that radius to
   * @p mean_radius (rescaled_softening). Throws InputError naming @p where.
   */
  CohesiveStrength parse_cohesive_law_parameters (dealii::ParameterHandler &prm, double mean_radius,
                                                  const std::string &where);

  /** Declares the entries of subsection `DEM/Strain rate effect` (MODEL §2.5). */
  void declare_strain_rate_parameters (dealii::ParameterHandler &prm);
  StrainRateEffect parse_strain_rate_parameters (dealii::ParameterHandler &prm);

  /** Declares the entries of subsection `DEM/Rolling resistance` (MODEL §2.4). */
  void declare_rolling_resistance_parameters (dealii::ParameterHandler &prm);
  RollingResistance parse_rolling_resistance_parameters (dealii::ParameterHandler &prm);
} // namespace spall::dem
