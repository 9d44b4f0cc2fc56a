// The fracture calibration and what it gives ([fracture], MODEL §2.3): `spall calibrate
// fracture` reaches f_t and f_c for the thesis's Brazilian-test concrete and reproduces
// the shipped law; uniaxial tension and compression on a prism of another seed peak
// within 10 % of the targets and soften after; the tensile peak converges as the
// loading rate decreases.
#include <spall/calibration/fracture_calibration.h>
#include <spall/calibration/prism_failure.h>
#include <spall/scene/scene_file.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using namespace spall;

  const std::string source_dir = std::string (SPALL_TEST_DIR) + "/../..";

  /** The value of `set ENTRY = value` in the shipped law prm/calibration/table4_fracture.prm. */
  double
  shipped (const std::string &entry)
  {
    const std::string text = spall::testing::read_scene ("../../prm/calibration/table4_fracture.prm");
    std::smatch m;
    if (!std::regex_search (text, m, std::regex ("set " + entry + " *= *([-+0-9.eE]+)")))
      throw std::logic_error ("no " + entry);
    return std::stod (m[1]);
  }

  dem::CohesiveStrength
  shipped_law ()
  {
    dem::CohesiveStrength law;
    law.tensile_strength = shipped ("Tensile strength");
    law.cohesion = shipped ("Cohesion");
    law.tan_friction = std::tan (shipped ("Internal friction angle") * M_PI / 180.);
    law.softening = shipped ("Softening coefficient");
    return law;
  }

  calibration::FractureCalibrationSettings
  shipped_settings ()
  {
    const scene::SceneFile file (source_dir + "/prm/calibration/fracture.prm");
    dealii::ParameterHandler prm;
    calibration::FractureCalibrationSettings::declare_parameters (prm);
    file.parse_into (prm);
    calibration::FractureCalibrationSettings settings;
    settings.parse_parameters (prm, "fracture.prm");
    return settings;
  }

  TEST (FractureCalibration, ReachesTheTargetsAndReproducesTheShippedLaw)
  {
    const auto settings = shipped_settings ();
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/fracture_calibration";
    std::ostringstream log;
    const auto result = calibration::calibrate_fracture (settings, dir, log);
    std::cout << log.str ();
    ASSERT_TRUE (result.converged);
    EXPECT_NEAR (result.last ().tension.peak_stress, 3.3e6, 0.03 * 3.3e6);
    EXPECT_NEAR (result.last ().compression.peak_stress, 35e6, 0.03 * 35e6);
    // A re-calibration that drifts from the shipped law (a change in the law, the
    // packing or the loading) must be shipped anew.
    EXPECT_NEAR (result.law.tensile_strength, shipped ("Tensile strength"), 1e-3 * result.law.tensile_strength);
    EXPECT_NEAR (result.law.cohesion, shipped ("Cohesion"), 1e-3 * result.law.cohesion);
  }

  /** An example scene of examples/uniaxial with its include made absolute. */
  std::string
  uniaxial_scene (const std::string &name)
  {
    std::string text = spall::testing::read_scene ("../../examples/uniaxial/" + name);
    const std::string include = "include ../../prm/";
    return text.replace (text.find (include), include.size (), "include " + source_dir + "/prm/");
  }

  /** Peak of the stress (reaction / section, along the loading) and its mean over the last quarter. */
  std::pair<double, double>
  peak_and_tail (const spall::testing::SceneRun &run, const double sign)
  {
    const auto force = run.column ("dem: Imposed velocity 2 reaction z");
    double peak = 0., tail = 0.;
    const std::size_t from = 3 * force.size () / 4;
    for (std::size_t k = 0; k < force.size (); ++k)
      {
        const double stress = sign * force[k] / (0.04 * 0.04);
        peak = std::max (peak, stress);
        if (k >= from)
          tail += stress / static_cast<double> (force.size () - from);
      }
    return {peak, tail};
  }

  TEST (Uniaxial, CalibratedLawOnAnotherSeedPeaksAtTheTargets)
  {
    spall::testing::SceneRun tension ("uniaxial_tension", uniaxial_scene ("tension.prm"));
    tension.run ();
    const auto [f_t, tail_t] = peak_and_tail (tension, 1.);
    spall::testing::SceneRun compression ("uniaxial_compression", uniaxial_scene ("compression.prm"));
    compression.run ();
    const auto [f_c, tail_c] = peak_and_tail (compression, -1.);
    std::cout << "seed 2: f_t = " << f_t * 1e-6 << " MPa (tail " << tail_t * 1e-6 << "), f_c = " << f_c * 1e-6
              << " MPa (tail " << tail_c * 1e-6 << ")\n";
    EXPECT_NEAR (f_t, 3.3e6, 0.1 * 3.3e6);
    EXPECT_NEAR (f_c, 35e6, 0.1 * 35e6);
    // Softening: after the peak the prism has lost its strength.
    EXPECT_LT (std::abs (tail_t), 0.2 * f_t);
    EXPECT_LT (std::abs (tail_c), 0.1 * f_c);
  }

  TEST (Uniaxial, TensilePeakConvergesAsTheLoadingRateDecreases)
  {
    auto settings = shipped_settings ();
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/rate_study";
    std::filesystem::create_directories (dir);
    std::ostringstream log;
    settings.specimen.pack (dir, "prism.pack", log);
    std::vector<double> peaks;
    for (const double rate : {4.8, 2.4, 1.2, 0.6, 0.3})
      {
        calibration::FailureLoading loading = settings.tension;
        loading.strain_rate = rate;
        const double peak_strain = 3.3e6 / 25e9;
        loading.final_strain = 1.5 * peak_strain; // past the peak is enough
        // The ramp takes a fifth of the time to the peak, so that the peak comes at the rate.
        loading.ramp_transits = 0.2 * peak_strain / rate / settings.specimen.transit_time ();
        const auto curve = calibration::load_prism_to_failure (settings.specimen, shipped_law (), loading,
                                                               "prism.pack", dir, "rate_" + std::to_string (rate));
        peaks.push_back (curve.peak_stress);
        std::cout << "strain rate " << rate << " /s: f_t = " << curve.peak_stress * 1e-6 << " MPa ("
                  << curve.wall_time << " s)\n";
      }
    // Each halving of the rate changes the peak less; 0.6 /s (the calibration's) is
    // within 1 % of 0.3 /s.
    for (std::size_t k = 2; k < peaks.size (); ++k)
      EXPECT_LT (std::abs (peaks[k] - peaks[k - 1]), std::abs (peaks[k - 1] - peaks[k - 2]) + 0.002 * peaks[k]);
    EXPECT_NEAR (peaks[3], peaks[4], 0.01 * peaks[4]);
  }
} // namespace
