// Rigid walls (`DEM/Wall`, [fracture]): a bonded block thrown obliquely at a fixed
// frictional wall bounces off; the impulse of the wall force equals the change of
// momentum (central differences make it exact), and the energy ledger closes with the
// friction dissipated. A moving wall's work is what it gives the DEs.
#include <spall/base/text.h>
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <iostream>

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

  /**
   * The bounce of wall_impact.prm with its wall's Point and Normal lines replaced by
   * @p shape; @p flat: the block meets a flat face and bounces back along x.
   */
  void
  check_bounce (const std::string &name, const std::string &shape, const bool flat = true)
  {
    std::string text = read_scene ("wall_impact.prm");
    if (!shape.empty ())
      {
        const auto at = text.find ("    set Point");
        text.replace (at, text.find ('\n', text.find ("    set Normal")) + 1 - at, shape);
      }
    SceneRun run (name, text);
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
    if (flat)
      {
        EXPECT_GT (px.back (), 0.2 * scale); // bounced off
        EXPECT_LT (px.back (), scale);       // not faster than it came
        EXPECT_LT (py.back (), py[0]);       // friction slowed the sliding
      }
    else // deflected
      EXPECT_GT (std::hypot (px.back () - px[0], py.back () - py[0]), 0.2 * scale);
    EXPECT_NEAR (px.back () - px[0], impulse_x, 1e-9 * scale);
    EXPECT_NEAR (py.back () - py[0], impulse_y, 1e-9 * scale);

    const double dissipated = run.column ("dissipated").back ();
    const double e0 = run.column ("kinetic translational")[0];
    EXPECT_GT (dissipated, 1e-3 * e0); // friction worked
    EXPECT_NEAR (run.column ("dissipated: friction").back (), dissipated, 1e-12 * dissipated); // all of it
    EXPECT_LT (worst_energy_drift (run), 1e-2 * e0); // [fracture]: the balance closes to 1 %
  }

  TEST (Wall, ObliqueBounceConservesImpulseAndEnergy)
  {
    check_bounce ("wall_impact", "");
  }

  // The same block thrown at a rigid box whose face is where the plane was.
  TEST (Wall, BounceOffABox)
  {
    check_bounce ("wall_impact_box", "    set Shape     = box\n"
                                     "    set Point     = -0.0505, 0.027, 0.027\n"
                                     "    set Half size = 0.05, 0.1, 0.1\n");
  }

  // ... at a rigid cylinder (axis z) whose nearest line is where the plane was ...
  TEST (Wall, BounceOffACylinder)
  {
    check_bounce ("wall_impact_cylinder", "    set Shape  = cylinder\n"
                                          "    set Point  = -0.0505, 0.027, 0\n"
                                          "    set Axis   = 0, 0, 1\n"
                                          "    set Radius = 0.05\n");
  }

  // ... and inside a tube (axis z through the block's centre), 0.3 mm wider than the
  // block's farthest DE.
  TEST (Wall, BounceInsideATube)
  {
    const SceneRun block ("wall_impact_tube_probe", read_scene ("wall_impact.prm"));
    const auto &p = block.scene->find_part<spall::dem::DemPart> ().store ();
    double reach = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      reach = std::max (reach, std::hypot (p.position[i].x - 0.027, p.position[i].y - 0.027) + p.radius[i]);
    check_bounce ("wall_impact_tube", "    set Shape  = cylinder\n"
                                      "    set Point  = 0.027, 0.027, 0\n"
                                      "    set Axis   = 0, 0, 1\n"
                                      "    set Radius = " + spall::base::exact_text (reach + 3e-4) + "\n"
                                      "    set Side   = inside\n",
                  false);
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

    // The same motion as a displacement history D f(t), f a ramp from 0 to 1 over the
    // run: the same wall, the same forces.
    std::string by_displacement = with_entry (read_scene ("wall_impact.prm"), "Velocity", "0, 0, 0");
    const double end = run.column ("time").back ();
    by_displacement.insert (by_displacement.find ("set Friction angle"),
                            "set Motion        = displacement\n    set Displacement  = " +
                              spall::base::exact_text (end) + ", 0, 0\n    set Time function = table 0:0, " +
                              spall::base::exact_text (end) + ":1\n    ");
    SceneRun history ("wall_push_displacement", by_displacement);
    history.run ();
    const auto f = run.column ("dem: Wall force x"), g = history.column ("dem: Wall force x");
    ASSERT_EQ (f.size (), g.size ());
    double worst = 0., scale = 0.;
    for (std::size_t k = 0; k < f.size (); ++k)
      worst = std::max (worst, std::abs (f[k] - g[k])), scale = std::max (scale, std::abs (f[k]));
    EXPECT_LT (worst, 1e-9 * scale);
    EXPECT_NEAR (history.column ("dem: Wall displacement").back (), end, 1e-12);
  }
} // namespace
