#pragma once

#include <spall/calibration/specimen.h>

#include <string>

namespace spall::calibration
{
  /** E and nu measured by a virtual uniaxial compression, at full and at half load. */
  struct CompressionResult
  {
    double youngs_modulus = 0., poisson_ratio = 0.;
    double youngs_modulus_half = 0., poisson_ratio_half = 0.;
    double axial_strain = 0., wall_time = 0.;

    /** Relative change of E between half and full load: 0 when quasi-static. */
    double quasi_static_error () const;
  };

  /**
   * Uniaxial compression of @p specimen along z (MODEL §2.2, thesis §2.4.1.2): the DEs
   * of a band 1.5 R thick at the bottom are clamped, those of the top band move down
   * with a velocity ramped from 0 over the first half of the loading time and constant
   * after, to a nominal strain @p axial_strain. Strain gauges on the middle of the
   * prism (mean displacement and mean position of DE bands 3 R wide: two across z at
   * 30-37.5 % and 62.5-70 % of the height, two on each pair of side faces over the
   * middle quarter) give the axial and lateral strains; the stress is the reaction of
   * the top band over the cross-section. nu averages the two lateral directions.
   * Runs in @p directory as scene @p name.
   */
  CompressionResult compress_prism (const Specimen &specimen, const std::string &packing_file,
                                    const std::string &directory, const std::string &name,
                                    double axial_strain = 2e-4);
} // namespace spall::calibration
