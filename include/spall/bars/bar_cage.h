#pragma once

#include <spall/bars/bar_layout.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bars
{
  /**
   * Subsection `Bars/Cage [N]`: the cage of a rectangular beam. The concrete is the box
   * [`Lower corner`, `Upper corner`] along `Axis`, `Up` its section's vertical. Closed
   * rectangular stirrups, their axes at `Cover` from the faces, stand at the spacing
   * nearest to `Stirrup spacing` from cover to cover along the beam; `Bottom bars` and
   * `Top bars` longitudinal bars run along their bottom and top sides, at the corners
   * and evenly between. A longitudinal bar's axis passes through the stirrups' axes, so
   * the two share a node there and are tied (a simplification of the real offset of
   * half the two diameters).
   */
  struct BarCage
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    /** The bars of the cage, named after @p name. */
    static std::vector<BarPolyline> parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                                      const std::string &where);
  };
} // namespace spall::bars
