// Rigid motions of a bonded random assembly (MODEL §2.1 invariants, thesis §3.2.2):
// translation gives no link force; ten revolutions about an oblique axis conserve
// momenta and energy and stretch links only by the centripetal load.
#include <spall/base/text.h>
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include "scene_runner.h"

#include <algorithm>
#include <cmath>

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  const spall::dem::DemPart &
  dem_of (const SceneRun &run)
  {
    return run.scene->find_part<spall::dem::DemPart> ();
  }

  double
  max_abs_change (const std::vector<double> &v)
  {
    double m = 0.;
    for (const double x : v)
      m = std::max (m, std::abs (x - v.front ()));
    return m;
  }

  /**
   * Largest |E(t) - E(0)| over the history of the mechanical energy plus the energy
   * dissipated (by contact friction and plastic rolling: with rolling resistance the
   * cap eta_r |F_N| min(R_I, R_J) is small in links near zero force), and E(0).
   */
  std::pair<double, double>
  energy_drift (const SceneRun &run)
  {
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational"),
               el = run.column ("elastic"), lost = run.column ("dissipated");
    const double e0 = kt[0] + kr[0] + el[0];
    double drift = 0.;
    for (std::size_t n = 0; n < kt.size (); ++n)
      drift = std::max (drift, std::abs (kt[n] + kr[n] + el[n] + lost[n] - e0));
    return {drift, e0};
  }

  TEST (RigidMotion, TranslationGivesNoLinkForce)
  {
    SceneRun run ("rigid_translation",
                  with_entry (read_scene ("bonded_block.prm"), "Velocity", "13.1, -7.3, 4.9"));
    run.run ();
    const auto &dem = dem_of (run);
    ASSERT_GE (dem.store ().n_owned, 500u);
    const auto &k_n = dem.links ().normal_stiffness;
    const double scale = *std::max_element (k_n.begin (), k_n.end ()) * dem.store ().mean_radius ();
    const auto force = run.column ("dem: max link force");
    EXPECT_GT (run.history.rows.size (), 100u);
    EXPECT_LT (*std::max_element (force.begin (), force.end ()), 1e-9 * scale);
  }

  const char *rolling_resistance = "  subsection Rolling resistance\n    set Plastic coefficient = 1000\n  end\n";

  /** @p revolutions about an oblique axis of bonded_block.prm with @p block added to DEM. */
  void
  check_revolutions (const std::string &name, const double revolutions, const std::string &block)
  {
    // omega = 4000 rad/s about (1, 2, 3)/sqrt(14) through the centre of the cube.
    const double omega = 4000., s = std::sqrt (14.);
    const double wx = omega / s, wy = 2. * omega / s, wz = 3. * omega / s;
    const double end_time = revolutions * 2. * M_PI / omega;
    std::ostringstream w;
    w.precision (17);
    w << wx << ", " << wy << ", " << wz;
    std::string text = with_entry (read_scene ("bonded_block.prm"), "Angular velocity", w.str ());
    text = with_entry (text, "End time", std::to_string (end_time));
    text = with_entry (text, "History interval", "1e-5");
    // The test is about the cohesive links; a loosely held boundary DE may swing into a
    // neighbour and its frictional contact would dissipate energy.
    text = with_entry (text, "Contacts", "false");
    // A strain gauge across the block, whose ends turn with it.
    const std::string gauge_probe = "  subsection Probe\n    set Name = gauge\n    set Quantity = strain\n"
                              "    set Region = box 0 0 0 0.02 0.054 0.054\n"
                              "    set Second region = box 0.034 0 0 0.054 0.054 0.054\n  end\n";
    SceneRun run (name, with_block (text, "DEM", gauge_probe + block));
    run.run ();
    const auto &dem = dem_of (run);
    const auto &p = dem.store ();

    // No link changes state.
    const auto intact = run.column ("dem: intact links");
    EXPECT_EQ (max_abs_change (intact), 0.);
    EXPECT_EQ (intact.front (), static_cast<double> (dem.links ().size ()));

    // Linear momentum (zero) against the momentum scale sum m |v|; angular momentum
    // (orbital + spin) relative to its own norm.
    double momentum_scale = 0., arm = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        const spall::base::Vec3 r = p.initial_position[i] - spall::base::Vec3{0.027, 0.027, 0.027};
        const spall::base::Vec3 axis{1. / s, 2. / s, 3. / s};
        const double off_axis = norm (r - dot (r, axis) * axis);
        momentum_scale += p.mass[i] * omega * off_axis;
        arm = std::max (arm, off_axis);
      }
    for (const char *c : {"x", "y", "z"})
      EXPECT_LT (max_abs_change (run.column (std::string ("dem: momentum ") + c)), 1e-10 * momentum_scale);
    const double l0 = std::sqrt (std::pow (run.column ("dem: angular momentum x")[0], 2) +
                                 std::pow (run.column ("dem: angular momentum y")[0], 2) +
                                 std::pow (run.column ("dem: angular momentum z")[0], 2));
    for (const char *c : {"x", "y", "z"})
      EXPECT_LT (max_abs_change (run.column (std::string ("dem: angular momentum ") + c)), 1e-10 * l0);

    // Total energy constant.
    const auto [drift, e0] = energy_drift (run);
    EXPECT_LT (drift, 1e-6 * e0);

    // Distances change only by the centripetal elastic stretch, of the order of
    // rho_eff omega^2 L^2 / E (rho_eff = rho / compactness, L the largest distance to
    // the axis): the largest link strain lies between 1 % and 100 % of that scale.
    const double stretch_scale = 2500. / 0.3 * omega * omega * arm * arm / 30e9;
    const auto strain = run.column ("dem: max link strain");
    const double max_strain = *std::max_element (strain.begin (), strain.end ());
    EXPECT_LT (max_strain, stretch_scale);
    EXPECT_GT (max_strain, 0.01 * stretch_scale);
    // The gauge measures the distance of its ends, not a component: it sees the stretch
    // only, while its ends go round (a component would swing by its whole length).
    const auto gauge = run.column ("dem: gauge");
    for (const double e : gauge)
      EXPECT_LT (std::abs (e), stretch_scale);
    std::cout << name << ": max link strain " << max_strain << " = " << max_strain / stretch_scale
              << " rho omega^2 L^2 / E; energy drift " << drift / e0 << "\n";
  }

  TEST (RigidMotion, TenRevolutionsAboutAnObliqueAxis)
  {
    check_revolutions ("rigid_rotation", 10., "");
  }

  // A rigid rotation gives no relative rolling; the moments only damp the DEs' spin
  // oscillations (their plastic part enters the energy balance). Three revolutions: the
  // rolling stiffness shortens the step.
  TEST (RigidMotion, RevolutionsWithRollingResistance)
  {
    check_revolutions ("rigid_rotation_rolling", 3., rolling_resistance);
  }

  /** 10^4 steps at c_stab = 0.2 of bonded_block.prm with random velocities, @p block added to DEM. */
  void
  check_energy_drift (const std::string &name, const std::string &block)
  {
    std::string text = with_entry (read_scene ("bonded_block.prm"), "Random amplitude", "1.0");
    text = with_block (text, "DEM", block);
    text = with_entry (text, "History interval", "1e-6");
    SceneRun probe (name + "_probe", text);
    // 10^4 steps at c_stab = 0.2.
    const double dt = 0.2 * dem_of (probe).critical_time_step ();
    SceneRun run (name, with_entry (text, "End time", spall::base::exact_text (1.0001e4 * dt)));
    run.run ();
    ASSERT_GE (run.scene->integrator ().n_steps_done (), 10000u);
    const auto [drift, e0] = energy_drift (run);
    std::cout << name << ": energy drift over " << run.scene->integrator ().n_steps_done ()
              << " steps: " << drift / e0 << " of the initial energy\n";
    EXPECT_LT (drift, 1e-3 * e0);
  }

  TEST (ElasticBlock, EnergyDriftWithRandomVelocities)
  {
    check_energy_drift ("energy_drift", "");
  }

  // The elastic rolling moments store energy ½ |M|² / k_r and shorten the critical step.
  TEST (ElasticBlock, EnergyDriftWithRollingResistance)
  {
    check_energy_drift ("energy_drift_rolling", rolling_resistance);
  }
} // namespace
