// Brazilian test with the thesis's Table 4 parameters (MODEL §2.3, §7; [fracture]):
// the splitting stress 2 P / (pi D L) at the peak, and the macro-crack along the
// loaded diameter (examples/brazilian/brazilian.prm); the energy balance (kinetic +
// elastic + dissipated by damage and friction = work of the platens) closes to 1 %.
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using namespace spall;

  TEST (Brazilian, SplittingStressAndCrackAlongTheLoadedDiameter)
  {
    spall::testing::SceneRun run ("brazilian", spall::testing::read_scene ("../../examples/brazilian/brazilian.prm"));
    run.run ();
    const double diameter = 0.06, length = 0.03;
    const auto force = run.column ("dem: Wall 2 force z");
    double peak = 0.;
    for (const double f : force)
      peak = std::max (peak, 2. * std::abs (f) / (M_PI * diameter * length));
    const auto &dem = run.scene->find_part<dem::DemPart> ();
    const auto &p = dem.store ();
    const auto &links = dem.links ();
    std::size_t broken = 0, in_band = 0;
    for (std::size_t l = 0; l < links.size (); ++l)
      if (links.first[l] < p.n_owned && links.state[l] == dem::LinkState::broken)
        {
          ++broken;
          const double x = 0.5 * (p.initial_position[links.first[l]].x + p.initial_position[links.second[l]].x);
          in_band += std::abs (x) <= 0.15 * diameter;
        }
    const double fraction = broken > 0 ? double (in_band) / broken : 0.;
    std::cout << "peak splitting stress " << peak * 1e-6 << " MPa; " << broken << " broken links, "
              << fraction * 100. << " % within 0.15 D of the loaded diameter\n";
    const auto work = run.column ("external work"), error = run.column ("energy balance error");
    double worst = 0.;
    for (const double e : error)
      worst = std::max (worst, std::abs (e));
    std::cout << "energy balance: worst error " << worst / work.back () * 100. << " % of the platens' work "
              << work.back () << " J, of which " << run.column ("dissipated").back () / work.back () * 100.
              << " % dissipated\n";
    EXPECT_LT (worst, 0.01 * work.back ());
    EXPECT_NEAR (peak, 3.3e6, 0.1 * 3.3e6);
    EXPECT_GT (broken, 100u);
    EXPECT_GE (fraction, 0.7);
  }
} // namespace
