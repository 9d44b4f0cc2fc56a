#pragma once

#include <spall/calibration/micro_macro_fit.h>
#include <spall/calibration/prism_compression.h>
#include <spall/calibration/specimen.h>

#include <ostream>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::calibration
{
  /**
   * Subsection `Elastic calibration` of a calibration file: the target concrete, the
   * prism and its resolution, the stiffness ratios of the sweep and the loading.
   */
  struct ElasticCalibrationSettings
  {
    Specimen specimen;
    /** "Layers" across the smallest side; the mean radius is that side / (5 layers). */
    unsigned int layers = 4;
    std::vector<double> stiffness_ratios;
    double axial_strain = 2e-4;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
  };

  /** One point of the sweep: the compression at ratio r and its reduced sample. */
  struct SweepPoint
  {
    double stiffness_ratio = 0.;
    CompressionResult compression;
    ElasticSample sample;
  };

  /** Everything a calibration measured and identified. */
  struct ElasticCalibration
  {
    std::vector<SweepPoint> sweep;
    /** The fit of the sweep, and the final constants after the scale on E. */
    MicroMacroFit fit, constants;
    /** Factor on beta and gamma from the check run: E measured / E target. */
    double scale = 1.;
    /** The compression at the target E, nu with the fitted constants, and with the final ones. */
    CompressionResult check, verification;
    std::size_t n_des = 0;
    double lambda = 0., compactness = 0., wall_time = 0.;
  };

  /**
   * The identification of MODEL §2.2 (thesis §2.4.1.2) on spall's own packings:
   * packs the prism once (file DIRECTORY/prism.pack); compresses it at each stiffness
   * ratio r, with links set by the thesis's NETGEN constants and nu = (1 - r) /
   * (3.9 + r) so that K_S / K_N = r; fits alpha, beta, gamma (micro_macro_fit.h);
   * compresses it at the target E, nu with them and scales beta, gamma so that E is
   * hit (the thesis's last step); compresses it once more to verify. Each run's scene
   * and output stay in DIRECTORY/runs. Progress goes to @p log.
   */
  ElasticCalibration calibrate_elastic (const ElasticCalibrationSettings &settings,
                                        const std::string &directory, std::ostream &log);

  /**
   * Writes DIRECTORY/calibration.prm (subsection Concrete with the constants, for
   * `include` in scenes), calibration.json (every number), sweep.csv (the simulated
   * points) and curves.csv (the fitted curves E/E0(r), nu(r)), all atomically.
   */
  void write_calibration (const ElasticCalibrationSettings &settings, const ElasticCalibration &result,
                          const std::string &directory);
} // namespace spall::calibration
