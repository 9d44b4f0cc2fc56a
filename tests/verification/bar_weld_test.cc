// Bar nodes welded to the FE solid (`Tie`, [rebar]): a cantilever of beam elements
// welded into a steel block bends as one clamped at the block's face (static deflection
// and first period against Euler–Bernoulli), its energy ledger closes, and block and bar
// translate together without a force.
#include <spall/bars/bar_part.h>
#include <spall/tie/bar_solid_tie.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  const double youngs = 210e9, diameter = 0.02, second_moment = M_PI * std::pow (diameter, 4) / 64.;

  double
  largest_abs (const std::vector<double> &values)
  {
    double largest = 0.;
    for (const double v : values)
      largest = std::max (largest, std::abs (v));
    return largest;
  }

  TEST (BarWeldedToSolid, StaticTipDeflection)
  {
    SceneRun run ("bar_welded_cantilever", read_scene ("bar_welded_cantilever.prm"));
    run.run ();
    // P L^3 / 3 E I, L = 1 m from the block's face; the block's compliance under the
    // root moment adds about 2e-4 of it.
    const double expected = 10. / (3. * youngs * second_moment);
    const double tip = -run.column ("bars: tip").back ();
    const double error = std::abs (run.column ("energy balance error").back ()),
                 worst = largest_abs (run.column ("energy balance error"));
    const auto &tie = run.scene->find_part<spall::tie::BarSolidTie> ();
    std::cout << "welded cantilever: tip " << tip * 1e3 << " mm (P L^3 / 3 E I = " << expected * 1e3 << " mm, "
              << (tip / expected - 1.) * 100. << " %); force on the block " << tie.force_on_solid ()[1]
              << " N; balance error " << error << " J at the end, worst " << worst << " J of "
              << run.column ("external work").back () << " J\n";
    EXPECT_NEAR (tip, expected, 2e-3 * expected);
    // The block takes the tip force.
    EXPECT_NEAR (tie.force_on_solid ()[1], -10., 1e-6);
    EXPECT_LT (error, 1e-9 * run.column ("external work").back ());
    EXPECT_LT (worst, 1e-4 * run.column ("external work").back ());
  }

  TEST (BarWeldedToSolid, FirstPeriodAsClampedAndEnergyKept)
  {
    // No damping; a tip pulse of half a first period, then 9 periods of free swing.
    std::string text = with_entry (read_scene ("bar_welded_cantilever.prm"), "Mass damping", "0");
    text = with_entry (text, "Rayleigh alpha", "0");
    text = with_entry (text, "Time function", "table 0:0, 0.01727:1, 0.03455:0");
    text = with_entry (text, "End time", "0.7");
    SceneRun run ("bar_welded_vibration", text);
    run.run ();
    const double rho = 7850., area = M_PI * diameter * diameter / 4.;
    const double expected = 2. * M_PI / (1.8751041 * 1.8751041 * std::sqrt (youngs * second_moment / (rho * area)));
    const auto vibration = spall::testing::free_vibration (run, "bars: tip", 0.035); // after the pulse
    ASSERT_GE (vibration.periods, 7u);
    std::cout << "welded cantilever: first period " << vibration.period * 1e3 << " ms (clamped Euler-Bernoulli "
              << expected * 1e3 << " ms, " << (vibration.period / expected - 1.) * 100. << " %) over "
              << vibration.periods << " periods; energy drift " << vibration.energy_drift << "\n";
    EXPECT_NEAR (vibration.period, expected, 5e-3 * expected);
    EXPECT_LT (vibration.energy_drift, 1e-5);
  }

  TEST (BarWeldedToSolid, BlockAndBarTranslateTogether)
  {
    // No support, no load: block and bar start at V and keep it, unstrained.
    std::string text = read_scene ("bar_welded_cantilever.prm");
    const std::string support = "  subsection Imposed velocity\n    set Region = box -1 -1 -1 -0.099999 1 1\n  end\n";
    text.replace (text.find (support), support.size (), "  set Initial velocity = 1, -2, 3\n");
    text = with_entry (text, "Force", "0, 0, 0");
    text = with_entry (text, "Mass damping", "0");
    text = with_entry (text, "Rayleigh alpha", "0");
    text = with_entry (text, "End time", "0.01");
    text = with_block (text, "Bars", "  set Initial velocity = 1, -2, 3\n");
    SceneRun run ("bar_welded_translation", text);
    run.run ();
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    double worst_velocity = 0., worst_force = 0.;
    for (std::size_t i = 0; i < bars.n_nodes (); ++i)
      worst_velocity = std::max (worst_velocity, spall::base::norm (bars.velocities ()[i] - spall::base::Vec3{1., -2., 3.}));
    for (std::size_t e = 0; e < bars.n_elements (); ++e)
      worst_force = std::max (worst_force, std::abs (bars.axial_force (e)));
    const auto kt = run.column ("kinetic translational");
    std::cout << "welded translation: worst node velocity error " << worst_velocity << " m/s, axial force "
              << worst_force << " N, kinetic energy " << kt.front () << " .. " << kt.back () << " J\n";
    // Round-off only: the FE block's K u of a uniform u is zero to ~1e-16 E h.
    const double axial_stiffness = youngs * M_PI * diameter * diameter / 4.;
    EXPECT_LT (worst_velocity, 1e-9 * std::sqrt (14.));
    EXPECT_LT (worst_force, 1e-12 * axial_stiffness);
    EXPECT_NEAR (kt.back (), kt[1], 1e-9 * kt[1]);
  }
} // namespace
