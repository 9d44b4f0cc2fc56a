// Large slip of a DE along a bar of 5 elements ([rebar], thesis §3.4.3.3,
// bond_large_slip.prm): the normal spring hands over to the next element, the link
// detaches beyond the neighbours of its element, and at every step the force the DEs'
// support feels is the force the bar's supports feel, up to the bar's own inertia.
#include <spall/bond/bond_interaction.h>

#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  const spall::bond::BondInteraction &
  bond_of (const SceneRun &run)
  {
    return run.scene->find_part<spall::bond::BondInteraction> ();
  }

  /** x of the driven DEs at time t: at rest, a ramp to 10 m/s over 0.1 ms, then 10 m/s. */
  double
  de_x (const double t)
  {
    const double ramp = 1e-4, v = 10.;
    return 0.005 + (t < ramp ? 0.5 * v * t * t / ramp : v * (t - 0.5 * ramp));
  }

  TEST (BondLargeSlip, NormalSpringMovesToTheNextElement)
  {
    SceneRun run ("bond_large_slip_half", with_entry (read_scene ("bond_large_slip.prm"), "End time", "1e-3"));
    run.run ();
    const auto &links = bond_of (run).bond_links ();
    ASSERT_EQ (links.size (), 1u);
    EXPECT_EQ (links[0].element, 2u);       // the middle element, x in [0, 10 mm]
    EXPECT_EQ (links[0].normal_element, 3u); // x in [10, 20 mm] at x = 14.5 mm
    EXPECT_FALSE (links[0].detached);
    EXPECT_NEAR (links[0].h0, 0.006, 1e-12);
    // The slip has gone through the whole bond-slip curve: its largest slip is the DE's travel.
    EXPECT_NEAR (links[0].tangential.max_slip, de_x (1e-3) - 0.005, 1e-4);
  }

  TEST (BondLargeSlip, DetachesBeyondTheNeighboursAndBalances)
  {
    SceneRun run ("bond_large_slip", read_scene ("bond_large_slip.prm"));
    run.run ();
    const auto &links = bond_of (run).bond_links ();
    ASSERT_EQ (links.size (), 1u);
    EXPECT_TRUE (links[0].detached);
    // The link's slip and detachment hold all the dissipated energy.
    const double dissipated = run.column ("dissipated").back ();
    EXPECT_GT (dissipated, 0.);
    EXPECT_NEAR (run.column ("dissipated: bond").back (), dissipated, 1e-12 * dissipated);
    const auto t = run.column ("time");
    const auto de = run.column ("dem: Imposed velocity reaction x");
    const auto bar = run.column ("bars: Imposed velocity reaction x");
    const auto momentum = run.column ("bars: momentum x");
    // Detached: the first row from which the DEs' support feels nothing (the bar goes on
    // vibrating, the DEs move on at their imposed velocity).
    std::size_t detached = t.size ();
    for (std::size_t k = t.size (); k-- > 1;)
      if (de[k] == 0. && de[k - 1] != 0.)
        {
          detached = k;
          break;
        }
    ASSERT_LT (detached, t.size ());
    const double dt = t[1] - t[0];
    std::cout << "large slip: detached at x = " << de_x (t[detached]) * 1e3 << " mm (the neighbour ends at 20 mm)\n";
    EXPECT_NEAR (de_x (t[detached]), 0.02, 2. * 10. * dt);
    // Balance: the DEs' reaction plus the bar's equals the change of the bar's momentum
    // (the DEs' momentum is constant once their ramp is over).
    double largest = 0., worst = 0.;
    for (std::size_t k = 1; k + 1 < detached; ++k)
      if (t[k] > 2e-4)
      {
        const double inertia = (momentum[k + 1] - momentum[k - 1]) / (t[k + 1] - t[k - 1]);
        largest = std::max (largest, std::abs (de[k]));
        worst = std::max (worst, std::abs (de[k] + bar[k] - inertia));
      }
    std::cout << "large slip: largest force " << largest << " N, worst imbalance " << worst << " N\n";
    EXPECT_GT (largest, 100.);
    EXPECT_LT (worst, 1e-2 * largest);
  }
} // namespace
