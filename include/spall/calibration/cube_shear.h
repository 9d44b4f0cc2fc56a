#pragma once

#include <spall/calibration/specimen.h>

#include <string>

namespace spall::calibration
{
  /** Shear modulus measured by a virtual pure-shear test, at full and at half load. */
  struct ShearResult
  {
    double shear_modulus = 0., shear_modulus_half = 0., shear_strain = 0., wall_time = 0.;
  };

  /**
   * Pure shear of @p specimen in the x-z plane (thesis §2.4.1.3). The DEs of a skin
   * 1.5 R thick on all six faces follow the affine field u = (gamma/2) (z - z_c, 0,
   * x - x_c) about the centre c (imposed velocity with a gradient, ramped as in the
   * compression), so the corners are in pure shear too, the role of the thesis's
   * diagonal cuts. The interior is free. tau is the mean stress xz of the DEs farther
   * than a quarter of the smallest side from the faces (Love–Weber, group_stress.h),
   * gamma = du_x/dz + du_z/dx from the mean displacements and positions of DE bands in
   * that core; G = tau / gamma. Runs in @p directory as scene @p name.
   */
  ShearResult shear_cube (const Specimen &specimen, const std::string &packing_file,
                          const std::string &directory, const std::string &name,
                          double shear_strain = 2e-4);
} // namespace spall::calibration
