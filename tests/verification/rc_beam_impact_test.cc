// A free RC beam hit at midspan by a rigid block ([rebar], thesis §3.3.3.3,
// examples/rebar/rc_beam_impact.prm): it flies off vibrating; no bond link breaks, the
// energy balance closes, and the bar follows the concrete around it, its ends included
// (the curling of thesis §3.2 would leave them behind).
#include <spall/bars/bar_part.h>
#include <spall/bond/bond_interaction.h>
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;

  TEST (RcBeamImpact, BarFollowsTheConcreteAndNothingBreaks)
  {
    SceneRun run ("rc_beam_impact", read_scene ("../../examples/rebar/rc_beam_impact.prm"));
    run.run ();
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();
    for (const auto &link : bond.bond_links ())
      {
        EXPECT_FALSE (link.detached);
        EXPECT_FALSE (link.normal.broken);
      }
    const double work = run.column ("external work").back ();
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-4 * work);

    // Each bar node against the mean displacement of the DEs within 6 mm of it.
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    const auto &p = dem.store ();
    const auto displacements = run.column ("bars: bar middle");
    double largest = 0., worst = 0.;
    for (std::size_t n = 0; n < bars.n_nodes (); ++n)
      {
        // The initial node: the bar's nodes are evenly spaced from x = 5 mm to 295 mm.
        const spall::base::Vec3 x0{0.005 + 0.29 * n / (bars.n_nodes () - 1.), 0.015, 0.015};
        spall::base::Vec3 mean;
        double count = 0.;
        for (std::size_t i = 0; i < p.n_owned; ++i)
          if (norm (p.initial_position[i] - x0) < 0.006)
            {
              mean += p.position[i] - p.initial_position[i];
              count += 1.;
            }
        ASSERT_GT (count, 0.);
        mean *= 1. / count;
        const spall::base::Vec3 u = bars.positions ()[n] - x0;
        largest = std::max (largest, norm (u));
        worst = std::max (worst, norm (u - mean));
      }
    std::cout << "RC beam impact: largest bar displacement " << largest * 1e3 << " mm, worst gap to the concrete "
              << "around it " << worst * 1e3 << " mm; largest slip "
              << std::max_element (bond.bond_links ().begin (), bond.bond_links ().end (),
                                   [] (const auto &a, const auto &b) {
                                     return a.tangential.max_slip < b.tangential.max_slip;
                                   })->tangential.max_slip
              << " m\n";
    EXPECT_GT (largest, 1e-3);
    EXPECT_LT (worst, 0.01 * largest);
  }
} // namespace
