#pragma once

#include <spall/calibration/specimen.h>

#include <string>

namespace spall::calibration
{
  /** Shear moduli measured by a virtual pure-shear test. */
  struct ShearResult
  {
    /** From the mean stress of the cube and the imposed strain, at full and half load. */
    double shear_modulus = 0., shear_modulus_half = 0., shear_strain = 0.;
    /** From the stress and the strain measured in the core. */
    double core_shear_modulus = 0., core_shear_strain = 0.;
    double wall_time = 0.;
  };

  /**
   * Pure shear of @p specimen in the x-z plane (thesis §2.4.1.3). The DEs of a skin
   * 1.5 R thick on all six faces follow the affine field u = (gamma/2) (z - z_c, 0,
   * x - x_c) about the centre c (imposed velocity with a gradient, ramped as in the
   * compression), so the corners are in pure shear too, the role of the thesis's
   * diagonal cuts; the interior is free. The shear modulus is tau / gamma with:
   * - tau the mean stress xz of the whole cube from the reactions of the skin (the
   *   mean stress theorem, probe `reaction stress`) and gamma the imposed strain (the
   *   mean strain of a body is set by its boundary displacement): the cube's
   *   structural modulus, as the compression's E is the prism's;
   * - and, for comparison, tau the Love–Weber stress of the core (the DEs farther than
   *   a quarter of the smallest side from the faces, over the core box's volume) and
   *   gamma = du_x/dz + du_z/dx from gauge bands in that core.
   * Runs in @p directory as scene @p name.
   */
  ShearResult shear_cube (const Specimen &specimen, const std::string &packing_file,
                          const std::string &directory, const std::string &name,
                          double shear_strain = 2e-4);
} // namespace spall::calibration
