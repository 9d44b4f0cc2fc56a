// Rigid walls (`DEM/Wall`, [fracture]): a bonded block thrown obliquely at a fixed
// frictional wall bounces off; the impulse of the wall force equals the change of
// momentum (central differences make it exact), and the energy ledger closes with the
// friction dissipated. A moving wall's work is what it gives the DEs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using namespace spall::testing;

  double
  worst_energy_drift (const SceneRun &run)
  {
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational");
    const auto el = run.column ("elastic"), diss = run.column ("dissipated"), work = run.column ("external work");
    const double e0 = kt[0] + kr[0] + el[0] + diss[0] - work[0];
    double worst = 0.;
    for (std::size_t row = 0; row < kt.size (); ++row)
      worst = std::max (worst, std::abs (kt[row] + kr[row] + el[row] + diss[row] - work[row] - e0));
    return worst;
  }

  TEST (Wall, ObliqueBounceConservesImpulseAndEnergy)
  {
    SceneRun run ("wall_impact", read_scene ("wall_impact.prm"));
    run.run ();
    const auto t = run.column ("time");
    const auto px = run.column ("dem: momentum x"), py = run.column ("dem: momentum y");
    const auto fx = run.column ("dem: Wall force x"), fy = run.column ("dem: Wall force y");
    // p^{n+1/2} - p^{n-1/2} = dt F^n, with F^n on the DEs = -(their force on the wall).
    double impulse_x = 0., impulse_y = 0.;
    for (std::size_t row = 1; row < t.size (); ++row)
      {
        impulse_x -= (t[row] - t[row - 1]) * fx[row];
        impulse_y -= (t[row] - t[row - 1]) * fy[row];
      }
    const double scale = std::abs (px[0]);
    std::cout << "momentum x " << px[0] << " -> " << px.back () << ", y " << py[0] << " -> " << py.back ()
              << "; wall impulse " << impulse_x << ", " << impulse_y << "\n";
    EXPECT_GT (px.back (), 0.2 * scale);  // bounced off
    EXPECT_LT (px.back (), scale);        // not faster than it came
    EXPECT_LT (py.back (), py[0]);         // friction slowed the sliding
    EXPECT_NEAR (px.back () - px[0], impulse_x, 1e-9 * scale);
    EXPECT_NEAR (py.back () - py[0], impulse_y, 1e-9 * scale);

    const double dissipated = run.column ("dissipated").back ();
    const double e0 = run.column ("kinetic translational")[0];
    EXPECT_GT (dissipated, 1e-3 * e0); // friction worked
    EXPECT_LT (worst_energy_drift (run), 1e-2 * e0); // [fracture]: the balance closes to 1 %
  }

  TEST (Wall, MovingWallGivesItsWorkToTheBlock)
  {
    // The block at rest, the wall coming at 1 m/s.
    std::string text = with_entry (read_scene ("wall_impact.prm"), "Velocity", "0, 0, 0");
    const auto at = text.find ("set Friction angle");
    text.insert (at, "set Velocity = 1, 0, 0\n    ");
    SceneRun run ("wall_push", text);
    run.run ();
    const double work = run.column ("external work").back ();
    const double kinetic = run.column ("kinetic translational").back () + run.column ("kinetic rotational").back ();
    const double displacement = run.column ("dem: Wall displacement").back ();
    std::cout << "wall moved " << displacement << " m, work " << work << " J, kinetic " << kinetic << " J\n";
    EXPECT_NEAR (displacement, run.column ("time").back () * 1., 1e-12);
    EXPECT_GT (work, 0.);
    EXPECT_GT (run.column ("dem: momentum x").back (), 0.); // pushed along +x
    EXPECT_LT (worst_energy_drift (run), 1e-2 * work);
  }
} // namespace
