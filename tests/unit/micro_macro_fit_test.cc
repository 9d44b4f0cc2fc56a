// The identification of alpha, beta, gamma (MODEL §2.2) from virtual compressions.
#include <spall/base/exceptions.h>
#include <spall/calibration/micro_macro_fit.h>

#include <gtest/gtest.h>

namespace
{
  using namespace spall::calibration;

  std::vector<ElasticSample>
  samples_of (const MicroMacroFit &truth, const std::vector<double> &ratios)
  {
    std::vector<ElasticSample> samples;
    for (const double r : ratios)
      samples.push_back ({r, model_reduced_modulus (truth, r), model_poisson_ratio (truth.alpha, r)});
    return samples;
  }

  TEST (MicroMacroFit, RecoversTheConstantsOfExactSamples)
  {
    for (const MicroMacroFit truth : {MicroMacroFit{3.9, 3.03125, 4.8115}, MicroMacroFit{2.2, 1.5, 7.}})
      {
        const MicroMacroFit fit = fit_micro_macro (samples_of (truth, {0., 0.1, 0.3, 0.6, 1.}));
        EXPECT_NEAR (fit.alpha, truth.alpha, 1e-9 * truth.alpha);
        EXPECT_NEAR (fit.beta, truth.beta, 1e-8 * truth.beta);
        EXPECT_NEAR (fit.gamma, truth.gamma, 1e-8 * truth.gamma);
        EXPECT_LT (fit.rms_poisson, 1e-10);
        EXPECT_LT (fit.rms_modulus, 1e-9);
      }
  }

  TEST (MicroMacroFit, ScattersLittleUnderNoiseAndReportsTheMisfit)
  {
    const MicroMacroFit truth{3.6, 2.8, 4.5};
    auto samples = samples_of (truth, {0., 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.});
    // +-1 % alternating on E, +-0.003 on nu: the measurement scatter of a 2000-DE prism.
    for (std::size_t k = 0; k < samples.size (); ++k)
      {
        const double sign = k % 2 ? 1. : -1.;
        samples[k].reduced_modulus *= 1. + 0.01 * sign;
        samples[k].poisson_ratio += 0.003 * sign;
      }
    const MicroMacroFit fit = fit_micro_macro (samples);
    EXPECT_NEAR (fit.alpha, truth.alpha, 0.1 * truth.alpha);
    EXPECT_NEAR (model_reduced_modulus (fit, 0.2), model_reduced_modulus (truth, 0.2),
                 0.02 * model_reduced_modulus (truth, 0.2));
    EXPECT_NEAR (fit.rms_modulus, 0.01, 0.005);
    EXPECT_NEAR (fit.rms_poisson, 0.003, 0.0015);
  }

  TEST (MicroMacroFit, NeedsThreeDistinctRatios)
  {
    EXPECT_THROW (fit_micro_macro (samples_of ({3.9, 3., 4.8}, {0., 1.})), spall::base::InputError);
    EXPECT_THROW (fit_micro_macro ({{0.5, 1., 0.1}, {0.5, 1., 0.1}, {0.5, 1., 0.1}}), spall::base::InputError);
  }
} // namespace
