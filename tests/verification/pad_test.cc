// The crushable pad ([impact], MODEL §5): a rigid block striking DEs through the CEA
// beam's honeycomb (pad_block.prm) stops after the crush length E_k / (sigma_y A), rebounds
// with the pad's elastic energy, and trades its momentum with a free target exactly.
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

  const double mass = 10., v0 = 10., area = 0.01, thickness = 0.05, young = 45e9, yield = 4.8e6;

  TEST (Pad, ARigidMassStopsAfterTheCrushLength)
  {
    SceneRun run ("pad_held", with_block (read_scene ("pad_block.prm"), "DEM",
                                          "  subsection Imposed velocity\n    set Region = box -1 -1 -1 0.08 1 1\n  end\n"));
    run.run ();
    const double kinetic = 0.5 * mass * v0 * v0, crush = run.column ("pad: Pad crush").back ();
    const double rebound = run.column ("rigid: Rigid body velocity z").back ();
    // The pad's elastic energy at the yield force, given back: (sigma_y A)^2 / (2 E A / t).
    const double elastic = yield * area * yield * area / (2. * young * area / thickness);
    const double error = run.column ("energy balance error").back ();
    std::cout << "crush " << crush << " m against E_k / (sigma_y A) = " << kinetic / (yield * area) << "; rebound "
              << rebound << " m/s against " << std::sqrt (2. * elastic / mass) << "; ledger " << error / kinetic
              << " of E_k\n";
    EXPECT_NEAR (crush, kinetic / (yield * area), 0.02 * kinetic / (yield * area));
    EXPECT_NEAR (rebound, std::sqrt (2. * elastic / mass), 0.05 * std::sqrt (2. * elastic / mass));
    EXPECT_LT (std::abs (error), 1e-9 * kinetic);
  }

  TEST (Pad, AFreeTargetTakesTheBodysMomentum)
  {
    SceneRun run ("pad_free", read_scene ("pad_block.prm"));
    run.run ();
    const double body = mass * run.column ("rigid: Rigid body velocity z").back ();
    const double des = run.column ("dem: momentum z").back ();
    std::cout << "momentum: body " << body << ", DEs " << des << ", sum " << body + des << " against " << -mass * v0
              << "; the pad crushed " << run.column ("pad: Pad crush").back () << " m\n";
    EXPECT_NEAR (body + des, -mass * v0, 1e-12 * mass * v0);
    EXPECT_LT (run.column ("pad: Pad crush").back (), 0.5 * mass * v0 * v0 / (yield * area)) << "the target gives way";
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-7 * 0.5 * mass * v0 * v0);
  }
} // namespace
