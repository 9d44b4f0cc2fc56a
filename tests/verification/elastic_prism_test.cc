// Elasticity of spall's dense packings (MODEL §2.2): uniaxial compression of a prism
// with the thesis's NETGEN alpha, beta, gamma gives the target E = 35 GPa and nu = 0.2.
// This checks the packing and the micro-macro relations together; the calibration of
// alpha, beta, gamma for spall's own packings ([pack], `spall calibrate elastic`) is
// still to come, so the tolerances are the thesis's 10 % on refined packings.
#include <gtest/gtest.h>

#include "scene_runner.h"

namespace
{
  TEST (ElasticPrism, DensePackingHasTheTargetModulusAndPoissonRatio)
  {
    spall::testing::SceneRun run ("elastic_prism", spall::testing::read_scene ("elastic_prism.prm"));
    run.run ();
    const auto top = run.column ("dem: ztop"), bottom = run.column ("dem: zbot");
    const auto right = run.column ("dem: xplus"), left = run.column ("dem: xminus");
    const auto force = run.column ("dem: Imposed velocity 2 reaction z");
    // Gauges: band centres 26 mm apart along z, 34 mm apart across x.
    const std::size_t last = top.size () - 1;
    const double axial = (top[last] - bottom[last]) / 0.026;
    const double lateral = (right[last] - left[last]) / 0.034;
    const double stress = -force[last] / (0.04 * 0.04);
    const double youngs = stress / -axial, poisson = -lateral / axial;
    std::cout << "axial strain " << axial << ", E = " << youngs << " Pa, nu = " << poisson << "\n";
    EXPECT_LT (axial, -1e-4); // loaded: the gauges saw the compression
    EXPECT_NEAR (youngs, 35e9, 0.1 * 35e9);
    EXPECT_NEAR (poisson, 0.2, 0.1 * 0.2);
    // Quasi-static: the modulus at half the load is the same to 1 %.
    const std::size_t half = last / 2;
    const double youngs_half = (-force[half] / (0.04 * 0.04)) / -((top[half] - bottom[half]) / 0.026);
    EXPECT_NEAR (youngs_half, youngs, 0.01 * youngs);
  }
} // namespace
