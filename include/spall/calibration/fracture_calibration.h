#pragma once

#include <spall/calibration/prism_failure.h>
#include <spall/calibration/specimen.h>
#include <spall/dem/cohesive_law.h>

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
   * Subsection `Fracture calibration` of a calibration file: the concrete (E, nu and
   * the micro-macro constants, from `spall calibrate elastic`), the prism, the target
   * strengths, the fixed parts of the law and the loading.
   */
  struct FractureCalibrationSettings
  {
    Specimen specimen;
    unsigned int layers = 4;
    /** Targets f_t, f_c [Pa] and G_F [J/m^2] (0: zeta stays as given). */
    double tensile_strength = 3.5e6, compressive_strength = 35e6, fracture_energy = 0.;
    /** phi_i, phi_c (contacts) and zeta (the start when G_F is a target). */
    double internal_friction_angle = 15., softening = 10.;
    FailureLoading tension, compression;
    /** Largest relative misfit of f_t, f_c (and G_F) accepted, and the most iterations. */
    double tolerance = 0.03;
    unsigned int max_iterations = 8;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
  };

  /** One iteration: the law tried and what the two tests gave with it. */
  struct FractureIteration
  {
    dem::CohesiveStrength law;
    FailureCurve tension, compression;
  };

  struct FractureCalibration
  {
    std::vector<FractureIteration> iterations;
    /** The law of the last iteration, and whether its tests met the tolerance. */
    dem::CohesiveStrength law;
    bool converged = false;
    std::size_t n_des = 0;
    double wall_time = 0.;

    const FractureIteration &last () const { return iterations.back (); }
  };

  /**
   * The identification of MODEL §2.3 (thesis §2.4.2.2, Hentz), done automatically:
   * packs the prism once; then, until f_t, f_c (and G_F) are within the tolerance,
   * runs a direct tension and a uniaxial compression to failure and updates
   * - T by a secant step in log space on f_t (f_t is nearly proportional to T);
   * - C0 through q = C0 / T by a secant step in log space on f_c / T (both strengths
   *   scale with T and C0 together: f_c = T g(q));
   * - zeta, when G_F is a target, by Rousseau's G_F ~ (1 + zeta) T^2 (eq. 2.11), G_F
   *   measured as the energy the tension dissipated per unit cross-section.
   * Runs stay in DIRECTORY/runs; progress goes to @p log.
   */
  FractureCalibration calibrate_fracture (const FractureCalibrationSettings &settings,
                                          const std::string &directory, std::ostream &log);

  /**
   * Writes DIRECTORY/fracture.prm (subsection DEM with the cohesive law, its reference
   * radius and the contact friction angle, to `include` in scenes), fracture.json,
   * iterations.csv, tension.csv and compression.csv (the last curves), atomically.
   */
  void write_fracture_calibration (const FractureCalibrationSettings &settings, const FractureCalibration &result,
                                   const std::string &directory);
} // namespace spall::calibration
