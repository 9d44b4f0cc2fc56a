#pragma once

#include <spall/dem/cohesive_law.h>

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
} // namespace spall::dem
