// Rigid motions of a reinforced-concrete cube ([rebar], thesis §3.2, §3.3.2.3): the DEs,
// one bar and the bond links between them. In translation no link carries a force; in
// rotation nothing is damaged, the momenta of the DEs and the bar together are
// conserved, and the bar stays straight, where Rousseau's two-body bond (§3.2) made the
// bars curl up.
#include <spall/bars/bar_part.h>
#include <spall/bond/bond_interaction.h>
#include <spall/dem/dem_part.h>
#include <spall/base/text.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  /** The cube of rc_cube.prm moving at @p velocity and spinning at @p omega about its centre. */
  std::string
  moving_cube (const std::string &velocity, const std::string &omega)
  {
    std::string text = read_scene ("rc_cube.prm");
    for (const char *entry : {"Velocity", "Initial velocity"})
      text = with_entry (text, entry, velocity);
    for (const char *entry : {"Angular velocity", "Initial angular velocity"})
      text = with_entry (text, entry, omega);
    return text;
  }

  /** The largest bond force, normal or tangential, over the links. */
  double
  largest_bond_force (const SceneRun &run)
  {
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();
    double f = 0.;
    for (const auto &link : bond.bond_links ())
      f = std::max ({f, std::abs (link.normal.force), std::abs (link.tangential.force)});
    return f;
  }

  TEST (RcCube, TranslationGivesNoForce)
  {
    SceneRun run ("rc_cube_translation", moving_cube ("13.1, -7.3, 4.9", "0, 0, 0"));
    run.run ();
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();
    ASSERT_GE (bond.bond_links ().size (), 10u);
    // The link scale: K_N R of the stiffest bond spring.
    double scale = 0.;
    for (const auto &link : bond.bond_links ())
      scale = std::max (scale, link.k_n * std::sqrt (link.surface / M_PI));
    const auto dem_force = run.column ("dem: max link force");
    std::cout << "RC cube in translation: largest bond force " << largest_bond_force (run) / scale
              << " of K_N R, largest DE link force "
              << *std::max_element (dem_force.begin (), dem_force.end ()) / scale << "\n";
    EXPECT_LT (largest_bond_force (run), 1e-9 * scale);
    EXPECT_LT (*std::max_element (dem_force.begin (), dem_force.end ()), 1e-9 * scale);
  }

  TEST (RcCube, RotationConservesMomentaAndKeepsTheBarStraight)
  {
    // A quarter of a turn at 700 rad/s about (1, 2, 3) / sqrt(14), through the centre:
    // slow enough that the centripetal stress (rho omega² r², 0.3 MPa at the corners)
    // leaves the bond springs elastic. At 4000 rad/s (9 MPa) they crack, as they should.
    const double omega = 700., s = std::sqrt (14.);
    std::string text = moving_cube ("0, 0, 0", spall::base::exact_text (omega / s) + ", " +
                                                 spall::base::exact_text (2. * omega / s) + ", " +
                                                 spall::base::exact_text (3. * omega / s));
    text = with_entry (text, "End time", spall::base::exact_text (0.25 * 2. * M_PI / omega));
    text = with_entry (text, "History interval", "1e-5");
    SceneRun run ("rc_cube_rotation", text);
    run.run ();
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();

    // Nothing damaged: DE links intact, bond springs elastic.
    const auto intact = run.column ("dem: intact links");
    EXPECT_EQ (intact.back (), intact.front ());
    // The slips stay within the elastic slip u_e (0.05 mm) of the bond-slip law.
    double largest_slip = 0.;
    for (const auto &link : bond.bond_links ())
      {
        EXPECT_EQ (link.normal.max_opening, 0.);
        EXPECT_FALSE (link.detached);
        largest_slip = std::max (largest_slip, link.tangential.max_slip);
      }
    EXPECT_LT (largest_slip, 0.1 * 0.05e-3);

    // Angular momentum of DEs and bar together, against its norm.
    std::vector<double> total[3];
    const char *axes[3] = {"x", "y", "z"};
    for (unsigned int d = 0; d < 3; ++d)
      {
        const auto a = run.column (std::string ("dem: angular momentum ") + axes[d]);
        const auto b = run.column (std::string ("bars: angular momentum ") + axes[d]);
        for (std::size_t k = 0; k < a.size (); ++k)
          total[d].push_back (a[k] + b[k]);
      }
    const double l0 = std::sqrt (total[0][0] * total[0][0] + total[1][0] * total[1][0] + total[2][0] * total[2][0]);
    double worst = 0.;
    for (unsigned int d = 0; d < 3; ++d)
      for (const double l : total[d])
        worst = std::max (worst, std::abs (l - total[d][0]));
    EXPECT_LT (worst, 1e-10 * l0);

    // The bar's nodes on the line of its ends: the centripetal strain of the concrete,
    // rho omega² L² / E (1e-4 here), bends it by a fraction of that times its length;
    // curling would be of order L.
    const auto &x = bars.positions ();
    const spall::base::Vec3 a = x.front (), axis = (1. / norm (x.back () - a)) * (x.back () - a);
    double bend = 0.;
    for (const auto &p : x)
      bend = std::max (bend, norm ((p - a) - dot (p - a, axis) * axis));
    const double length = 0.05;
    std::cout << "RC cube, a quarter turn: angular momentum change " << worst / l0 << " of its norm; bar "
              << bend / length << " L off straight; " << dem.store ().n_owned << " DEs, "
              << bond.bond_links ().size () << " bond links, largest slip " << largest_slip << " m\n";
    EXPECT_LT (bend, 1e-4 * length);
  }
} // namespace

namespace
{
  // Bond damping (xi = 5 %) on the RC cube with random DE velocities: the dampers take a
  // quarter of the energy in 1 ms, and the ledger counts it. Their work is closed with
  // the mean of the rates before and after each velocity update, as the kinetic energy
  // is counted (the t = 0 forces from the half-step start).
  TEST (RcCube, BondDampingEntersTheEnergyBalance)
  {
    std::string text = with_entry (read_scene ("rc_cube.prm"), "End time", "1e-3");
    text = spall::testing::with_block (text, "Initial velocity", "    set Random amplitude = 2\n");
    text = spall::testing::with_block (text, "Bond", "  set Damping ratio = 0.05\n");
    SceneRun run ("rc_cube_damping", text);
    run.run ();
    const auto t = run.column ("time"), balance = run.column ("energy balance error"),
               lost = run.column ("dissipated"), kt = run.column ("kinetic translational"),
               kr = run.column ("kinetic rotational");
    const double e0 = kt.front () + kr.front ();
    std::size_t early = 0;
    while (t[early] < 1e-4)
      ++early;
    std::cout << "bond damping: dissipated " << lost.back () / e0 << " of the initial energy; balance error "
              << balance.back () / e0 << " of it, changing by " << (balance.back () - balance[early]) / lost.back ()
              << " of the dissipated after 0.1 ms\n";
    EXPECT_GT (lost.back (), 0.1 * e0);
    EXPECT_LT (std::abs (balance.back ()), 1e-4 * e0);
    EXPECT_LT (std::abs (balance.back () - balance[early]), 5e-5 * lost.back ());
  }
} // namespace
