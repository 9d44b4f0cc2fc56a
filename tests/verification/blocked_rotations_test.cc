// `DEM/Rotations = blocked` (MODEL §2.4): the DEs never turn, and an assembly is stiffer
// than with free rotations.
#include <gtest/gtest.h>

#include <algorithm>

#include "scene_runner.h"

namespace
{
  using namespace spall::testing;

  /** The tension prism at the end of its velocity ramp (still elastic). */
  SceneRun
  ramp (const std::string &name, const std::string &rotations)
  {
    std::string text = with_entry (read_scene ("tension.prm"), "End time", "1e-4");
    const auto at = text.find ("subsection DEM\n") + std::string ("subsection DEM\n").size ();
    text.insert (at, "  set Rotations = " + rotations + "\n");
    SceneRun run (name, text);
    run.run ();
    return run;
  }

  TEST (BlockedRotations, NoSpinAndAStifferAssembly)
  {
    const SceneRun free = ramp ("rotations_free", "free"), blocked = ramp ("rotations_blocked", "blocked");
    const auto spin = blocked.column ("kinetic rotational");
    EXPECT_EQ (*std::max_element (spin.begin (), spin.end ()), 0.);
    const auto free_spin = free.column ("kinetic rotational");
    EXPECT_GT (*std::max_element (free_spin.begin (), free_spin.end ()), 0.);
    // Same imposed motion: the reaction of the blocked assembly is larger (measured:
    // 1.3 % in this elastic ramp; at coordination 12 the rotations matter little
    // elastically, much more for the strength, Hentz 2003).
    const double f_free = free.column ("dem: Imposed velocity 2 reaction z").back ();
    const double f_blocked = blocked.column ("dem: Imposed velocity 2 reaction z").back ();
    std::cout << "reaction: free " << f_free << " N, blocked " << f_blocked << " N\n";
    EXPECT_GT (f_blocked, 1.005 * f_free);
  }
} // namespace
