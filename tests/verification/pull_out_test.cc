// Pull-out of a bar on three DE resolutions ([rebar], thesis §3.4.4,
// examples/rebar/pull_out.prm): the bond-slip curve measured on the bar, the mean bond
// stress F / (pi d l_b) against the free-end slip, follows the input law, whose peak is
// the fib Model Code 2010 tau_max = 2.5 sqrt(f_cm); lambda_a is thesis eq. 3.11.
// - With MODEL §4's S_int = pi R^2 the peak is tau_max times the bonded surface
//   sum(pi R^2) over the bar surface those DEs cover: a sample of the thin cylinder of
//   DEs around the bar, which eq. 3.11 makes 1 on average and which scatters with the
//   packing (+0.4 % at R = 2.5 mm, +12 % at 2 mm). The test checks that the peak follows
//   that ratio.
// - With `Bond surface = bar surface` the links share the bar's surface and the peak is
//   tau_max at every resolution, within the 10 %.
#include <spall/bond/bond_interaction.h>

#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  const double tau_max = 2.5 * std::sqrt (38.) * 1e6;

  struct PullOut
  {
    double peak_stress, slip_at_peak, lambda, surface_ratio;
    std::size_t n_links;
  };

  PullOut
  pull_out (const std::string &radius, const std::string &bond_surface)
  {
    const std::string text = with_entry (with_entry (read_scene ("../../examples/rebar/pull_out.prm"), "Radius", radius),
                                         "Bond surface", bond_surface);
    SceneRun run ("pull_out_" + radius + "_" + bond_surface.substr (0, 2), text);
    run.run ();
    const auto force = run.column ("bars: Imposed velocity reaction x");
    const auto slip = run.column ("bars: free end");
    const double diameter = 0.01, bond_length = 0.05;
    PullOut result{0., 0., 0., 0., 0};
    for (std::size_t k = 0; k < force.size (); ++k)
      if (force[k] / (M_PI * diameter * bond_length) > result.peak_stress)
        {
          result.peak_stress = force[k] / (M_PI * diameter * bond_length);
          result.slip_at_peak = slip[k];
        }
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();
    result.lambda = bond.creation_factor_used ();
    result.surface_ratio = bond.sampled_surface_ratio ();
    result.n_links = bond.bond_links ().size ();
    std::cout << "pull-out, DE radius " << radius << " m, bond surface '" << bond_surface << "': " << result.n_links
              << " bond links, lambda_a " << result.lambda << ", bonded pi R^2 " << result.surface_ratio
              << " times the bar's, peak bond stress " << result.peak_stress / 1e6 << " MPa ("
              << (result.peak_stress / tau_max - 1.) * 100. << " % of tau_max) at a free-end slip of "
              << result.slip_at_peak * 1e3 << " mm\n";
    return result;
  }

  TEST (PullOut, PeakFollowsTheBondedSurfaceOnThreeResolutions)
  {
    for (const std::string radius : {"0.003", "0.0025", "0.002"})
      {
        const PullOut result = pull_out (radius, "DE section");
        EXPECT_NEAR (result.peak_stress, tau_max * result.surface_ratio, 0.03 * tau_max) << "radius " << radius;
        EXPECT_NEAR (result.surface_ratio, 1., 0.15) << "radius " << radius; // eq. 3.11 on these packings
      }
  }

  TEST (PullOut, BarSurfaceGivesThePeakOnThreeResolutions)
  {
    // 2 and 4 mm are the resolutions whose sampled surface is furthest from the bar's.
    for (const std::string radius : {"0.003", "0.002", "0.004"})
      {
        const PullOut result = pull_out (radius, "bar surface");
        EXPECT_NEAR (result.peak_stress, tau_max, 0.1 * tau_max) << "radius " << radius;
        // The peak lies on the plateau of the law, between s1 = 1 mm and s2 = 2 mm.
        EXPECT_GT (result.slip_at_peak, 0.9e-3) << "radius " << radius;
        EXPECT_LT (result.slip_at_peak, 2.1e-3) << "radius " << radius;
      }
  }
} // namespace
