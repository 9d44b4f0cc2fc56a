// Direct tension of a dense prism to rupture with the nonlinear cohesive law (MODEL
// §2.3, [fracture]): a peak, softening after it, broken links, and an energy ledger
// that closes to 1 % of the external work with the damage and friction it dissipates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  TEST (Tension, PeakSofteningAndClosedEnergyBalance)
  {
    spall::testing::SceneRun run ("tension", spall::testing::read_scene ("tension.prm"));
    run.run ();
    const auto force = run.column ("dem: Imposed velocity 2 reaction z");
    std::vector<double> stress (force.size ());
    std::transform (force.begin (), force.end (), stress.begin (), [] (double f) { return f / (0.04 * 0.04); });
    const auto peak = std::max_element (stress.begin (), stress.end ());
    std::cout << "peak stress " << *peak * 1e-6 << " MPa at row " << peak - stress.begin () << " of "
              << stress.size () << ", final " << stress.back () * 1e-6 << " MPa\n";
    // The macroscopic strength follows the local one, T = 3 MPa: the thesis's sets give
    // f_t / T from 1.17 to 1.43 (MODEL §2.3 table); spall calibrate fracture fits T.
    EXPECT_GT (*peak, 0.5 * 3e6);
    EXPECT_LT (*peak, 2. * 3e6);
    EXPECT_LT (stress.back (), 0.2 * *peak); // softening: the strength is lost after the peak
    EXPECT_LT (peak - stress.begin (), static_cast<long> (stress.size ()) - 5);

    const auto work = run.column ("external work"), dissipated = run.column ("dissipated");
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational");
    const auto elastic = run.column ("elastic");
    double worst = 0.;
    for (std::size_t row = 0; row < work.size (); ++row)
      worst = std::max (worst, std::abs (kt[row] + kr[row] + elastic[row] + dissipated[row] - work[row]));
    std::cout << "external work " << work.back () << " J, dissipated " << dissipated.back ()
              << " J, worst balance error " << worst << " J\n";
    EXPECT_GT (dissipated.back (), 0.5 * work.back ()); // most of the work went into cracking
    EXPECT_LT (worst, 0.01 * work.back ());
  }
} // namespace
