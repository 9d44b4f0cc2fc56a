// Imposed velocities with free components (force-controlled platens, [fracture]): half
// of a bonded block made a platen, free along x, y, z under a constant force P, pulls the
// other half along. P is the only external force: the platen's reaction is P at every
// step, the block's momentum grows by P per unit time to round-off, and the work of P
// is in the energy balance; with z imposed instead, the platen stays put along z and
// moves as one along x.
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using namespace spall::testing;

  SceneRun
  pushed_block (const std::string &name, const std::string &free)
  {
    const std::string platen = "  subsection Imposed velocity\n"
                               "    set Region          = box -1 -1 -1 0.027 1 1\n"
                               "    set Free components = " + free + "\n"
                               "    set Applied force   = 3, -2, 0\n"
                               "  end\n";
    SceneRun run (name, with_block (read_scene ("bonded_block.prm"), "DEM", platen));
    run.run ();
    return run;
  }

  TEST (Platen, ForceControlMovesTheGroupByNewtonsLaw)
  {
    const SceneRun run = pushed_block ("platen_free", "x, y, z");
    const auto t = run.column ("time");
    const double force[3] = {3., -2., 0.};
    const char *axes[3] = {"x", "y", "z"};
    for (unsigned int c = 0; c < 3; ++c)
      {
        const auto reaction = run.column (std::string ("dem: Imposed velocity reaction ") + axes[c]);
        const auto momentum = run.column (std::string ("dem: momentum ") + axes[c]);
        for (std::size_t row = 1; row < t.size (); ++row)
          EXPECT_NEAR (reaction[row], force[c], 1e-9) << axes[c] << " at row " << row;
        const double slope = (momentum.back () - momentum[1]) / (t.back () - t[1]);
        EXPECT_NEAR (slope, force[c], 1e-9) << axes[c];
      }
    const auto work = run.column ("external work"), error = run.column ("energy balance error");
    double worst = 0.;
    for (const double e : error)
      worst = std::max (worst, std::abs (e));
    std::cout << "work of P " << work.back () << " J, worst balance error " << worst << " J\n";
    EXPECT_GT (work.back (), 0.);
    EXPECT_LT (worst, 1e-3 * work.back ());
  }

  TEST (Platen, ImposedComponentsStayImposed)
  {
    const SceneRun run = pushed_block ("platen_xy", "x, y");
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    std::size_t n_platen = 0;
    double moved_x = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.motion_group[i] >= 0)
        {
          ++n_platen;
          EXPECT_EQ (p.position[i].z, p.initial_position[i].z); // imposed: at rest
          moved_x = p.position[i].x - p.initial_position[i].x;  // free: one motion
        }
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.motion_group[i] >= 0)
        {
          EXPECT_NEAR (p.position[i].x - p.initial_position[i].x, moved_x, 1e-15);
        }
    EXPECT_GT (n_platen, 100u);
    EXPECT_GT (moved_x, 0.);
    const auto px = run.column ("dem: momentum x"), t = run.column ("time");
    EXPECT_NEAR ((px.back () - px[1]) / (t.back () - t[1]), 3., 1e-9);
  }
} // namespace
