// The DEs on a shell ([shell], [impact]): a block of DEs dropped on a free plate of
// shells, on either side, keeps the momentum of the two and the energy. The tube crushed
// by a rigid mass, in self-contact, is tests/validation/shell_tube_crush_test.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  /** The momentum of the DEs and the plate off the block's, over its own, and the energy error over the impact's, at worst. */
  void
  expect_momentum_and_energy_kept (const SceneRun &run)
  {
    const double p0 = run.column ("dem: momentum z").front ();
    for (const char axis : {'x', 'y', 'z'})
      {
        const double worst = spall::testing::worst_momentum_offset (run, {"dem", "shell"}, axis, axis == 'z' ? p0 : 0.);
        std::cout << "momentum " << axis << ": off by " << worst / std::abs (p0) << " of the block's at most\n";
        EXPECT_LT (worst, 1e-11 * std::abs (p0)) << axis;
      }
    const double worst = spall::testing::largest_magnitude (run, "energy balance error");
    const double incident = run.column ("kinetic translational").front ();
    // The penalty springs open and close within steps on the plate's light nodes
    // (measured: 1.1e-3 of the impact's at c = 0.2 from either side, the two runs each other's mirror;
    // 1.5e-4 on the FE slab's heavier nodes, face_contact_test.cc).
    std::cout << "largest energy error " << worst / incident << " of the impact's\n";
    EXPECT_LT (worst, 2e-3 * incident);
  }

  TEST (ShellContact, DeBlockOnAShellPlateKeepsMomentumAndEnergy)
  {
    SceneRun run ("de_block_on_shell", read_scene ("de_block_on_shell.prm"));
    run.run ();
    const auto contacts = run.column ("contact: Contact contacts");
    EXPECT_GT (*std::max_element (contacts.begin (), contacts.end ()), 30.) << "the block's bottom layer lands";
    expect_momentum_and_energy_kept (run);
    EXPECT_LT (run.column ("shell: momentum z").back (), 0.) << "and pushes the plate down";
  }

  TEST (ShellContact, DeBlockUnderAShellPlatePushesItUp)
  {
    // The plate's other side: the same block under it, thrown up (its top layer's DEs
    // reach z = 32 mm, the plate's lower side is 1 mm above them).
    std::string scene = with_entry (read_scene ("de_block_on_shell.prm"), "Corner", "0, 0, 0.034");
    scene = with_entry (scene, "Velocity", "0, 0, 5");
    SceneRun run ("de_block_under_shell", scene);
    run.run ();
    const auto contacts = run.column ("contact: Contact contacts");
    EXPECT_GT (*std::max_element (contacts.begin (), contacts.end ()), 30.) << "the block's top layer lands";
    expect_momentum_and_energy_kept (run);
    EXPECT_GT (run.column ("shell: momentum z").back (), 0.) << "and pushes the plate up";
  }
} // namespace
