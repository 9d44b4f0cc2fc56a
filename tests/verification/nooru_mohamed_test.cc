// Nooru-Mohamed mixed-mode test, load path 4b (MODEL §7, thesis §2.5.2, Table 5;
// examples/nooru_mohamed): with the shear force Ps held at 5, 10 and 27.5 kN while the
// upper frame pulls, two cracks start at the inner notch tips, and their mean
// inclination grows with Ps.
#include <spall/base/text.h>
#include <spall/dem/dem_part.h>
#include <spall/scene/pack_command.h>
#include <spall/scene/scene_file.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using namespace spall;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  /** A line fitted to broken-link midpoints, and how many it has. */
  struct CrackLine
  {
    double angle_degrees = 0., y_at_tip = 0.;
    std::size_t n_links = 0, n_near_tip = 0;
  };

  /**
   * The crack of the broken links whose midpoints (initial positions, in the x-y plane)
   * lie in x in [x0, x1], y in [25, 175] mm (away from the glued bands), starting at
   * the notch tip (tip_x, 100 mm). The two cracks overlap in x near the centre of the
   * plate: each is taken over the 60 mm from its tip.
   */
  CrackLine
  crack_between (const dem::DemPart &dem, const double x0, const double x1, const double tip_x)
  {
    const auto &p = dem.store ();
    const auto &links = dem.links ();
    std::vector<std::pair<double, double>> points;
    CrackLine crack;
    for (std::size_t l = 0; l < links.size (); ++l)
      if (links.first[l] < p.n_owned && links.state[l] == dem::LinkState::broken)
        {
          const auto mid = 0.5 * (p.initial_position[links.first[l]] + p.initial_position[links.second[l]]);
          if (mid.x >= x0 && mid.x <= x1 && mid.y >= 0.025 && mid.y <= 0.175)
            points.emplace_back (mid.x, mid.y);
          crack.n_near_tip += std::hypot (mid.x - tip_x, mid.y - 0.1) < 0.01;
        }
    crack.n_links = points.size ();
    if (points.size () < 2)
      return crack;
    double mx = 0., my = 0.;
    for (const auto &[x, y] : points)
      mx += x / points.size (), my += y / points.size ();
    double sxx = 0., sxy = 0.;
    for (const auto &[x, y] : points)
      sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my);
    // Least squares of y on x: the cracks stay within 45 degrees of the x axis.
    const double slope = sxy / sxx;
    crack.angle_degrees = std::atan (slope) * 180. / M_PI;
    crack.y_at_tip = my + slope * (tip_x - mx);
    return crack;
  }

  TEST (NooruMohamed, CracksStartAtTheNotchTipsAndTurnWithTheShearForce)
  {
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/nooru_mohamed";
    std::filesystem::create_directories (dir);
    const std::string example = std::string (SPALL_TEST_DIR) + "/../../examples/nooru_mohamed/nooru_mohamed.prm";
    std::ostringstream log;
    scene::pack_scene (scene::SceneFile (example), dir + "/plate.pack", log); // once for the three runs
    std::string text = spall::testing::read_scene ("../../examples/nooru_mohamed/nooru_mohamed.prm");
    const std::string dense = "    set Type   = dense\n    set Radius = 0.0025\n";
    text.replace (text.find (dense), dense.size (), "    set Type = file\n    set File = " + dir + "/plate.pack\n");
    text = with_entry (text, "Frame interval", "0");

    std::vector<double> inclination;
    for (const double shear : {5e3, 10e3, 27.5e3})
      {
        SceneRun run ("nooru_mohamed_" + std::to_string (int (shear)),
                      with_entry (text, "Applied force", base::exact_text (shear) + ", 0, 0"));
        run.run ();
        const auto &dem = run.scene->find_part<dem::DemPart> ();
        const CrackLine left = crack_between (dem, 0.025, 0.085, 0.025), right = crack_between (dem, 0.115, 0.175, 0.175);
        const auto pn = run.column ("dem: Imposed velocity 3 reaction y");
        std::cout << "Ps = " << shear * 1e-3 << " kN: peak Pn " << *std::max_element (pn.begin (), pn.end ()) * 1e-3
                  << " kN; left crack " << left.angle_degrees << " deg (" << left.n_links << " links, "
                  << left.n_near_tip << " at the tip, y " << left.y_at_tip * 1e3 << " mm there), right crack "
                  << right.angle_degrees << " deg (" << right.n_links << " links, " << right.n_near_tip
                  << " at the tip, y " << right.y_at_tip * 1e3 << " mm there)\n";
        for (const CrackLine &c : {left, right})
          {
            EXPECT_GT (c.n_links, 50u);
            EXPECT_GE (c.n_near_tip, 3u);                 // it starts at the notch tip ...
            EXPECT_NEAR (c.y_at_tip, 0.1, 0.01);          // ... and runs from there
          }
        // Point symmetry about the centre: both cracks lean the same way.
        EXPECT_GT (left.angle_degrees * right.angle_degrees, 0.);
        inclination.push_back (0.5 * (std::abs (left.angle_degrees) + std::abs (right.angle_degrees)));
      }
    EXPECT_LT (inclination[0], inclination[1]);
    EXPECT_LT (inclination[1], inclination[2]);
  }
} // namespace
