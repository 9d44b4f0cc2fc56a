#pragma once

#include <spall/bond/bond_laws.h>
#include <spall/bond/bond_slip_curve.h>

#include <optional>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bond
{
  /**
   * Subsection `Bond` (MODEL §4): the steel–concrete bond between the DEs and the bars.
   * Its presence in a scene with `DEM` and `Bars` creates the bond links; without it the
   * bars pass through the concrete untied.
   */
  struct BondSettings
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    /** Parses the subsection; @p where names it in errors. */
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    NormalBondSettings normal;
    /** The tangential bond–slip curve: given points, or the fib Model Code 2010's. */
    std::optional<BondSlipCurve> curve;
    /** lambda_a of the creation distance D_int = lambda_a R_a; empty: thesis eq. 3.11. */
    std::optional<double> creation_factor;
    /** `Bond surface = bar surface`: the links share the bar's surface (bar_surface.h); else pi R^2 each. */
    bool share_bar_surface = false;
    /** Viscous damping ratio xi of both springs (0: none). */
    double damping_ratio = 0.;
    /** The links in the output (`Write links`). */
    bool write_links = true;
  };
} // namespace spall::bond
