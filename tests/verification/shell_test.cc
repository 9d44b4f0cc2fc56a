// The shell ([shell]) against SHELLS.md A3: a simply supported plate's first frequency
// (NAFEMS), the large-deflection cantilever (elastica), the Scordelis-Lo roof, a steel
// strip pulled past yield (J2 in plane stress), each with its energy balance.
#include <spall/fem/shell_part.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_entry;

  /** The largest |energy balance error| of a run over @p scale. */
  double
  worst_balance (const SceneRun &run, const double scale)
  {
    return spall::testing::largest_magnitude (run, "energy balance error") / scale;
  }

  /** The plate's first frequency with @p n × @p n cells, started in its first mode's velocity. */
  double
  plate_frequency (const unsigned int n, double &energy_drift)
  {
    const std::string cells = std::to_string (n) + ", " + std::to_string (n);
    SceneRun run ("shell_plate_" + std::to_string (n),
                  with_entry (read_scene ("shell_plate_vibration.prm"), "Subdivisions", cells));
    auto &shell = run.scene->find_part<spall::fem::ShellPart> ();
    // w = V sin(pi x / a) sin(pi y / a), and the rotations of its normal (theta = (dw/dy, -dw/dx)).
    const double a = 10., k = M_PI / a, speed = 1e-3;
    for (std::size_t i = 0; i < shell.owned_nodes ().size (); ++i)
      {
        const auto &x = shell.owned_nodes ()[i];
        const double sx = std::sin (k * x.x), sy = std::sin (k * x.y), cx = std::cos (k * x.x), cy = std::cos (k * x.y);
        const double value[6] = {0., 0., speed * sx * sy, speed * k * sx * cy, -speed * k * cx * sy, 0.};
        shell.velocities ()[i] = value[shell.owned_components ()[i]];
      }
    run.run ();
    const auto vibration = spall::testing::free_vibration (run, "shell: centre", 0.);
    EXPECT_GE (vibration.periods, 2u);
    energy_drift = vibration.energy_drift;
    return 1. / vibration.period;
  }

  TEST (Shell, SimplySupportedPlateHasNafemsFirstFrequency)
  {
    // f_11 = 2.377 Hz (SHELLS.md A3); measured 2.3062 Hz (-3.0 %) on 8 x 8, 2.3584 Hz
    // (-0.78 %) on 16 x 16, 2.3712 Hz (-0.24 %) on 32 x 32: second order, from below.
    const double reference = 2.377;
    double drift_coarse = 0., drift = 0.;
    const double coarse = plate_frequency (16, drift_coarse), fine = plate_frequency (32, drift);
    std::cout << "plate's first frequency: " << coarse << " Hz (16 x 16), " << fine << " Hz (32 x 32) against " << reference
              << "; energy varies by " << drift << "\n";
    EXPECT_NEAR (fine, reference, 0.005 * reference);
    EXPECT_LT (std::abs (fine - reference), std::abs (coarse - reference));
    EXPECT_LT (drift, 1e-3);
  }

  TEST (Shell, LargeDeflectionCantileverFollowsTheElastica)
  {
    // P L^2 / EI = 4: w / L = 0.670, u / L = -0.329 (SHELLS.md A3); measured 0.66985 and
    // -0.32875 on 20 x 2 cells.
    SceneRun run ("shell_cantilever", read_scene ("shell_cantilever.prm"));
    run.run ();
    const double length = 10., u = run.column ("shell: tip u").back () / length,
                 w = run.column ("shell: tip w").back () / length;
    std::cout << "cantilever's tip: w / L = " << w << ", u / L = " << u << "\n";
    EXPECT_NEAR (w, 0.670, 0.003);
    EXPECT_NEAR (u, -0.329, 0.003);
    const double rest = run.column ("kinetic translational").back () + run.column ("kinetic rotational").back ();
    EXPECT_LT (rest, 1e-9 * run.column ("elastic").back ()) << "the relaxation has come to rest";
    // The rate-form element on rotations of 75 degrees: measured 3.5e-5.
    const double balance = worst_balance (run, run.column ("external work").back ());
    std::cout << "energy balance error " << balance << " of the work\n";
    EXPECT_LT (balance, 1e-3);
  }

  TEST (Shell, ScordelisLoRoofSagsAsMacNealAndHarder)
  {
    // 0.3024 at the middle of a free edge (linear theory; the weight is 1e-4 of 90 per unit
    // area). Measured 0.30571 on 16 x 16 cells, 0.30207 on 32 x 32, 0.30143 on 64 x 64 (an FE_Q(2)
    // volume of 16 x 16 x 1 cells gives 0.3011).
    SceneRun run ("shell_scordelis_lo", read_scene ("shell_scordelis_lo.prm"));
    run.run ();
    const double w = -run.column ("shell: free edge w").back () / 1e-4;
    std::cout << "Scordelis-Lo roof: " << w << " against 0.3024\n";
    EXPECT_NEAR (w, 0.3024, 0.005 * 0.3024);
    // Linear at rest: the stored energy is half the work of the weight.
    const double work = run.column ("external work").back (), stored = run.column ("elastic").back ();
    EXPECT_NEAR (2. * stored / work, 1., 1e-3);
    const double hourglass = run.column ("shell: hourglass energy").back ();
    std::cout << "hourglass and drilling springs hold " << hourglass / stored << " of the stored energy\n";
    EXPECT_LT (hourglass, 0.1 * stored);
  }

  TEST (Shell, SteelStripYieldsAndHardensAsUniaxialPlasticity)
  {
    // sigma = (sigma_0 + H eps) / (1 + H / E) on the current section, the width shrinking
    // by nu eps_e + eps_p / 2 (plastic flow keeps the volume), the plastic work
    // V (sigma_0 eps_p + H eps_p^2 / 2).
    SceneRun run ("shell_strip_tension", read_scene ("shell_strip_tension.prm"));
    run.run ();
    const double e = 210e9, nu = 0.3, yield = 250e6, h = 2e9, length = 1., width = 0.1, thickness = 0.01;
    const double strain = run.column ("shell: end x").back () / length;
    const double stress = (yield + h * strain) / (1. + h / e), elastic = stress / e, plastic = strain - elastic;
    const double lateral = 2. * run.column ("shell: width y").back () / width;
    const double area = width * thickness * (1. + lateral) * (1. + lateral);
    const double force = -run.column ("shell: Imposed velocity reaction x").back ();
    std::cout << "strip at " << strain << " of strain: " << force / area << " Pa against " << stress
              << "; lateral strain " << lateral << " against " << -(nu * elastic + 0.5 * plastic) << "\n";
    EXPECT_NEAR (force / area, stress, 0.01 * stress);
    EXPECT_NEAR (lateral, -(nu * elastic + 0.5 * plastic), 0.05 * (nu * elastic + 0.5 * plastic));
    const double work = run.column ("dissipated: plasticity").back (),
                 expected = length * width * thickness * (yield * plastic + 0.5 * h * plastic * plastic);
    std::cout << "plastic work " << work << " J against " << expected << " J\n";
    EXPECT_NEAR (work, expected, 0.02 * expected);
    const double balance = worst_balance (run, run.column ("external work").back ());
    std::cout << "energy balance error " << balance << " of the work\n";
    EXPECT_LT (balance, 1e-3);
  }
} // namespace
