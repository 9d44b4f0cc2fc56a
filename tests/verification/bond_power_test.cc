// The bond joins the power iteration ([design], tests/verification/bond_single_link.prm):
// its springs K = k g g^T between a DE and a bar (g the gradient of the spring's length
// at C, A and B) add to the parts' stiffness, so the largest eigenfrequency of the
// assembly is at least that of the parts alone and at least each spring's own
// two-body frequency, 2 / dt of its critical step: for positive semi-definite A, B,
// lambda_max(A + B) >= lambda_max(A) and >= k g^T M^{-1} g.
#include <spall/bond/bond_interaction.h>

#include <gtest/gtest.h>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;

  double
  omega_max (SceneRun &run)
  {
    run.run ();
    return run.scene->integrator ().eigenfrequency ().omega_max;
  }

  TEST (BondPowerIteration, SeesTheSpringsBetweenTheParts)
  {
    const std::string scene = read_scene ("bond_single_link.prm");
    SceneRun bonded ("bond_power_bonded", scene);
    const double link_step = bonded.scene->find_part<spall::bond::BondInteraction> ().critical_time_step ();
    const double with_bond = omega_max (bonded);
    const std::string unbonded_text = scene.substr (0, scene.find ("subsection Bond"));
    SceneRun unbonded ("bond_power_unbonded", unbonded_text);
    const double without_bond = omega_max (unbonded);
    // Measured: 572,749 rad/s with the bond, 558,974 without, 2/dt of the link 571,817.
    EXPECT_GT (with_bond, without_bond * (1. + 1e-3));
    EXPECT_GE (with_bond, (1. - 1e-3) * 2. / link_step);
  }
} // namespace
