// The Riera load ([impact], MODEL §5): a soft missile crushing on the DEs of a block
// (riera_block.prm), its force against the closed form on a held block, its impulse,
// and a block that gives way.
#include <spall/projectile/riera_load.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  const double mu = 100., length = 1., v0 = 100., mass = mu * length;
  const std::string held = "  subsection Imposed velocity\n    set Region = box -1 -1 -1 0.08 1 1\n  end\n";

  TEST (Riera, OnAHeldTargetTheForceIsTheClosedForm)
  {
    // No crushing force: the missile crushes at v0, F = mu v0^2 until x = L.
    SceneRun flux ("riera_flux", with_entry (with_block (read_scene ("riera_block.prm"), "DEM", held), "Crushing force",
                                             "0:0"));
    flux.run ();
    const auto t = flux.column ("time"), f = flux.column ("riera: Riera load force"),
               x = flux.column ("riera: Riera load crushed length");
    double worst = 0.;
    for (std::size_t row = 1; row < t.size (); ++row)
      if (x[row] < length)
        worst = std::max ({worst, std::abs (f[row] - mu * v0 * v0) / (mu * v0 * v0), std::abs (x[row] - v0 * t[row])});
    const double impulse = flux.column ("riera: Riera load impulse").back (), dt = t[1] - t[0];
    std::cout << "flux only: F off mu v0^2 by " << worst << "; impulse " << impulse << " N s against M v0 = " << mass * v0
              << " (one step is " << dt * mu * v0 * v0 << " N s)\n";
    EXPECT_LT (worst, 1e-12);
    EXPECT_NEAR (impulse, mass * v0, dt * mu * v0 * v0);

    // With P_c: v^2 = v0^2 + 2 (P_c / mu) ln(1 - x / L) on a uniform missile; the
    // integration's error is O(dt^2) (7.4e-6 at the scene's c = 0.3), so c = 0.1.
    SceneRun crush ("riera_crush", with_entry (with_block (read_scene ("riera_block.prm"), "DEM", held),
                                               "Time step factor", "0.1"));
    crush.run ();
    const double p_c = 1e5;
    const auto fc = crush.column ("riera: Riera load force"), xc = crush.column ("riera: Riera load crushed length");
    double worst_crush = 0.;
    std::size_t rows = 0;
    for (std::size_t row = 1; row < fc.size (); ++row)
      if (fc[row] > 0.)
        {
          const double exact = p_c + mu * v0 * v0 + 2. * p_c * std::log (1. - xc[row] / length);
          worst_crush = std::max (worst_crush, std::abs (fc[row] - exact) / exact);
          ++rows;
        }
    const double stop = crush.column ("riera: Riera load crushed length").back ();
    std::cout << "with crushing: F off the closed form by " << worst_crush << " over " << rows
              << " steps; crushed " << stop << " m against " << length * (1. - std::exp (-mu * v0 * v0 / (2. * p_c)))
              << "; impulse " << crush.column ("riera: Riera load impulse").back () << " N s\n";
    EXPECT_LT (worst_crush, 1e-6);
    EXPECT_NEAR (stop, length * (1. - std::exp (-mu * v0 * v0 / (2. * p_c))), 1e-4);
    EXPECT_NEAR (crush.column ("riera: Riera load impulse").back (), mass * v0, 1e-3 * mass * v0);
  }

  TEST (Riera, AFreeTargetGivesWayAndTakesTheImpulse)
  {
    SceneRun held_run ("riera_held", with_block (read_scene ("riera_block.prm"), "DEM", held));
    held_run.run ();
    SceneRun free_run ("riera_free", read_scene ("riera_block.prm"));
    free_run.run ();
    const double v_held = held_run.column ("riera: Riera load velocity").back ();
    const double v_free = free_run.column ("riera: Riera load velocity").back ();
    const double impulse = free_run.column ("riera: Riera load impulse").back ();
    const double pz = free_run.column ("dem: momentum z").back ();
    const double energy = 0.5 * mass * v0 * v0, error = free_run.column ("energy balance error").back ();
    std::cout << "missile at the end: " << v_free << " m/s on the free block, " << v_held
              << " on the held one; block momentum " << pz << " against the impulse " << -impulse
              << "; energy balance " << error / energy << " of the missile's\n";
    EXPECT_GT (v_free, v_held + 1.);
    EXPECT_NEAR (pz, -impulse, 1e-12 * std::abs (impulse));
    // The block's own links, stretched and turned far, close the ledger to the step's error.
    EXPECT_LT (std::abs (error), 1e-7 * energy);
  }
} // namespace
