// Elastic calibration of spall's dense packings (MODEL §2.2, [pack]): the identification
// on a 4-layer prism, then, with the identified constants and no re-identification,
// refined prisms, other seeds and pure shear reproduce E, nu and G (thesis Tables 2–3,
// §2.4.1.3).
#include <spall/calibration/cube_shear.h>
#include <spall/calibration/elastic_calibration.h>
#include <spall/scene/scene_file.h>

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "scene_runner.h"

namespace
{
  using namespace spall;
  using namespace spall::calibration;

  const double target_e = 35e9, target_nu = 0.2;

  std::string
  output (const std::string &name)
  {
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/" + name;
    std::filesystem::remove_all (dir);
    std::filesystem::create_directories (dir);
    return dir;
  }

  /** The prism of prm/calibration/elastic.prm at @p layers, with the default (shipped) constants. */
  Specimen
  prism (const unsigned int layers, const unsigned int seed = 1)
  {
    Specimen s;
    s.law = dem::MicroMacro{target_e, target_nu};
    s.radius = 0.04 / (5. * layers);
    s.seed = seed;
    return s;
  }

  CompressionResult
  compress (const Specimen &specimen, const std::string &name)
  {
    const std::string dir = output (name);
    std::ostringstream log;
    specimen.pack (dir, "specimen.pack", log);
    const CompressionResult c = compress_prism (specimen, "specimen.pack", dir, "compression");
    std::cout << name << ": E = " << c.youngs_modulus << " (" << (c.youngs_modulus / target_e - 1.) * 100.
              << " %), nu = " << c.poisson_ratio << " (" << (c.poisson_ratio / target_nu - 1.) * 100.
              << " %), " << c.wall_time << " s\n";
    EXPECT_LT (c.quasi_static_error (), 0.01) << "not quasi-static";
    return c;
  }

  /** The shipped calibration input prm/calibration/@p name, as `spall calibrate elastic` reads it. */
  ElasticCalibrationSettings
  shipped_input (const std::string &name)
  {
    const std::string input = std::string (SPALL_TEST_DIR) + "/../../prm/calibration/" + name;
    dealii::ParameterHandler prm;
    ElasticCalibrationSettings::declare_parameters (prm);
    scene::SceneFile (input).parse_into (prm);
    ElasticCalibrationSettings settings;
    settings.parse_parameters (prm, input);
    return settings;
  }

  TEST (ElasticCalibration, FourLayerPrismIdentifiesTheShippedConstants)
  {
    const ElasticCalibrationSettings settings = shipped_input ("elastic.prm");
    ASSERT_EQ (settings.layers, 4u);
    ASSERT_EQ (settings.specimen.radius, prism (4).radius);
    std::ostringstream log;
    const ElasticCalibration c = calibrate_elastic (settings, output ("calibration"), log);
    std::cout << log.str ();
    for (const auto &point : c.sweep)
      EXPECT_LT (point.compression.quasi_static_error (), 0.01) << "r = " << point.stiffness_ratio;
    // The Donze-Hentz forms fit the sweep: nu to 0.01, E to 2 % rms.
    EXPECT_LT (c.fit.rms_poisson, 0.01);
    EXPECT_LT (c.fit.rms_modulus, 0.02);
    // The scale on E is a small correction of the linear fit.
    EXPECT_NEAR (c.scale, 1., 0.03);
    // With the final constants the 4-layer prism hits E to 0.5 % and nu to 5 %.
    EXPECT_NEAR (c.verification.youngs_modulus, target_e, 0.005 * target_e);
    EXPECT_NEAR (c.verification.poisson_ratio, target_nu, 0.05 * target_nu);
    // The scene defaults are these constants (to their 4 digits): re-run
    // `spall calibrate elastic prm/calibration/elastic.prm` and update them if this fails.
    const dem::MicroMacro defaults;
    EXPECT_NEAR (c.constants.alpha, defaults.alpha, 1e-3 * defaults.alpha);
    EXPECT_NEAR (c.constants.beta, defaults.beta, 1e-3 * defaults.beta);
    EXPECT_NEAR (c.constants.gamma, defaults.gamma, 1e-3 * defaults.gamma);
  }

  /** Thesis Tables 2-3: up to 9 layers (about 10 times the DEs), E and nu within 10 %. */
  class RefinedPrism : public ::testing::TestWithParam<unsigned int>
  {};

  TEST_P (RefinedPrism, KeepsEAndNuWithoutReidentification)
  {
    const unsigned int layers = GetParam ();
    const CompressionResult c = compress (prism (layers), "refined_" + std::to_string (layers));
    EXPECT_NEAR (c.youngs_modulus, target_e, 0.1 * target_e);
    EXPECT_NEAR (c.poisson_ratio, target_nu, 0.1 * target_nu);
  }

  INSTANTIATE_TEST_SUITE_P (Layers, RefinedPrism, ::testing::Values (6u, 9u));
  // The whole series of doc/packing.md (opt-in: --gtest_also_run_disabled_tests).
  INSTANTIATE_TEST_SUITE_P (DISABLED_OtherLayers, RefinedPrism, ::testing::Values (5u, 7u, 8u));

  TEST (ElasticCalibration, OtherSeedsGiveEWithinThreePercent)
  {
    // At 6 layers (6,400 DEs). At 4 layers (1,900 DEs) the sample-to-sample scatter of
    // E is about 2 % and three seeds spread over 4.3 % (doc/packing.md).
    std::vector<double> moduli;
    for (const unsigned int seed : {1u, 2u, 3u})
      moduli.push_back (compress (prism (6, seed), "seed_" + std::to_string (seed)).youngs_modulus);
    const auto [low, high] = std::minmax_element (moduli.begin (), moduli.end ());
    EXPECT_LT (*high / *low - 1., 0.03);
  }

  TEST (ElasticCalibration, PureShearGivesGFromEAndNu)
  {
    // A 60 mm cube at the 4-layer radius (2 mm): its core (the middle 30 mm) holds
    // about 400 DEs.
    Specimen cube = prism (4);
    cube.size = {0.06, 0.06, 0.06};
    const std::string dir = output ("shear");
    std::ostringstream log;
    cube.pack (dir, "specimen.pack", log);
    const ShearResult s = shear_cube (cube, "specimen.pack", dir, "shear");
    const double expected = target_e / (2. * (1. + target_nu));
    std::cout << "G = " << s.shear_modulus << " (" << (s.shear_modulus / expected - 1.) * 100.
              << " %), at half load " << s.shear_modulus_half << "; core: G = " << s.core_shear_modulus
              << " (" << (s.core_shear_modulus / expected - 1.) * 100. << " %), gamma = " << s.core_shear_strain
              << "; " << s.wall_time << " s\n";
    EXPECT_NEAR (s.shear_strain, 2e-4, 1e-3 * 2e-4); // to the last step's time
    EXPECT_NEAR (s.core_shear_strain, s.shear_strain, 0.2 * s.shear_strain); // the core follows
    EXPECT_NEAR (s.shear_modulus, expected, 0.1 * expected);
    EXPECT_NEAR (s.shear_modulus_half, s.shear_modulus, 0.01 * s.shear_modulus);
  }

  /** The value of the line `set ENTRY = value` in the shipped file prm/calibration/@p name. */
  double
  shipped_value (const std::string &name, const std::string &entry)
  {
    std::ifstream in (std::string (SPALL_TEST_DIR) + "/../../prm/calibration/" + name);
    std::string line;
    while (std::getline (in, line))
      if (line.find ("set " + entry) != std::string::npos)
        return std::stod (line.substr (line.find ('=') + 1));
    throw std::logic_error (name + " has no entry " + entry);
  }

  TEST (SurfaceCorrection, IdentifiesItsShippedConstantsAndEDoesNotGrowWithTheResolution)
  {
    // The calibration with the correction.
    const ElasticCalibrationSettings settings = shipped_input ("elastic_surface.prm");
    ASSERT_GT (settings.specimen.surface_correction, 0.);
    std::ostringstream log;
    const ElasticCalibration c = calibrate_elastic (settings, output ("surface_calibration"), log);
    EXPECT_NEAR (c.verification.youngs_modulus, target_e, 0.005 * target_e);
    EXPECT_NEAR (c.verification.poisson_ratio, target_nu, 0.05 * target_nu);
    // prm/calibration/dense_packing_surface.prm holds these constants: re-run the
    // calibration and replace it if this fails.
    const std::string shipped = "dense_packing_surface.prm";
    EXPECT_EQ (shipped_value (shipped, "Surface stiffness correction"), settings.specimen.surface_correction);
    EXPECT_NEAR (c.constants.alpha, shipped_value (shipped, "Micro-macro alpha"), 1e-3 * c.constants.alpha);
    EXPECT_NEAR (c.constants.beta, shipped_value (shipped, "Micro-macro beta"), 1e-3 * c.constants.beta);
    EXPECT_NEAR (c.constants.gamma, shipped_value (shipped, "Micro-macro gamma"), 1e-3 * c.constants.gamma);
    // Without the correction E grows by 3.2 % at 6 layers and 4.4 % at 9 (the surface
    // layer thins); with it, the prisms of 6 and 9 layers keep the 4-layer E.
    for (const unsigned int layers : {6u, 9u})
      {
        Specimen refined = prism (layers);
        refined.law.alpha = c.constants.alpha;
        refined.law.beta = c.constants.beta;
        refined.law.gamma = c.constants.gamma;
        refined.surface_correction = settings.specimen.surface_correction;
        const CompressionResult r = compress (refined, "surface_refined_" + std::to_string (layers));
        EXPECT_NEAR (r.youngs_modulus, target_e, 0.015 * target_e) << layers << " layers";
        EXPECT_NEAR (r.poisson_ratio, target_nu, 0.05 * target_nu) << layers << " layers";
      }
  }
} // namespace
