#pragma once

#include <spall/calibration/specimen.h>
#include <spall/dem/cohesive_law.h>

#include <string>
#include <vector>

namespace spall::calibration
{
  /** Direction of a test to failure along the prism's axis z. */
  enum class Loading
  {
    tension,
    compression
  };

  /** What a test to failure measured: the stress-strain curve and its peak. */
  struct FailureCurve
  {
    /** Nominal strain (platen displacement / height) and stress (reaction / section), both positive. */
    std::vector<double> strain, stress;
    double peak_stress = 0., peak_strain = 0.;
    /** Energy dissipated (damage and friction) at the end, and that over the cross-section. */
    double dissipated = 0., dissipated_per_area = 0.;
    double wall_time = 0.;

    /** Final stress over the peak: small when the specimen softened after it. */
    double residual_ratio () const { return peak_stress > 0. ? stress.back () / peak_stress : 0.; }
  };

  /** Loading of a test to failure: strain rate, final strain and ramp. */
  struct FailureLoading
  {
    Loading direction = Loading::tension;
    /** Nominal strain rate after the ramp [1/s]. */
    double strain_rate = 0.6;
    /** Nominal strain at the end of the run. */
    double final_strain = 5e-4;
    /** The platen's velocity ramps up over this many wave transits. */
    double ramp_transits = 5.;
  };

  /**
   * Direct tension or uniaxial compression of @p specimen (contacts as it says) to
   * failure with the nonlinear cohesive law @p law (MODEL §2.3, thesis §2.4.2.2): the
   * DEs of a band 1.5 R thick at the bottom are clamped, those of the top band move
   * along z at the loading's strain rate after a ramp. Stress from the reaction of the
   * top band; strain nominal. Runs in @p directory as scene @p name, with @p packing_file.
   */
  FailureCurve load_prism_to_failure (const Specimen &specimen, const dem::CohesiveStrength &law,
                                      const FailureLoading &loading, const std::string &packing_file,
                                      const std::string &directory, const std::string &name);

  /** The cohesive law as a scene's `subsection Cohesive law`, indented for DEM. */
  std::string cohesive_law_text (const dem::CohesiveStrength &law);
} // namespace spall::calibration
