// Stability at the extremes ([study]), each case asserting a measured bound:
// - a rigid sphere hits a bonded, breakable block at 5, 50, 250 and 500 m/s;
// - the block thrown at 250 m/s onto a held rigid body and onto an FE slab: no DE
//   passes through the face;
// - tens of revolutions of a bonded assembly;
// - contact and rolling stiffnesses from 1e-3 to 1e3 of the links';
// - R_max/R_min from 1.5 to 5.
// The case of c_stab at 0.9 of the measured limit is in stability_limit_test.cc.
// SPALL_LONG_TESTS=1 makes the rotation and the radius-ratio runs ten times longer.
#include <spall/base/text.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using namespace spall::testing;

  const spall::dem::DemPart &
  dem_of (const SceneRun &run)
  {
    return run.scene->find_part<spall::dem::DemPart> ();
  }

  bool
  long_tests ()
  {
    const char *v = std::getenv ("SPALL_LONG_TESTS");
    return v != nullptr && std::string (v) == "1";
  }

  std::string
  text_of (const double x)
  {
    return spall::base::exact_text (x);
  }

  /**
   * Largest energy gain over the run, (mechanical + dissipated) - (initial + external
   * work), positive only, over the largest energy received (initial + work).
   */
  double
  relative_energy_gain (const SceneRun &run)
  {
    const auto error = run.column ("energy balance error"), work = run.column ("external work");
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational"),
               el = run.column ("elastic");
    const double e0 = kt[0] + kr[0] + el[0];
    double gain = 0., received = e0;
    for (std::size_t row = 0; row < error.size (); ++row)
      {
        gain = std::max (gain, error[row]);
        received = std::max (received, e0 + work[row]);
      }
    return gain / received;
  }

  /** Largest |E(t) - E(0)| of mechanical energy plus dissipated, over E(0) (no external work). */
  double
  relative_drift (const SceneRun &run)
  {
    const auto error = run.column ("energy balance error"), kt = run.column ("kinetic translational"),
               kr = run.column ("kinetic rotational"), el = run.column ("elastic");
    double drift = 0.;
    for (const double e : error)
      drift = std::max (drift, std::abs (e));
    return drift / (kt[0] + kr[0] + el[0]);
  }

  /** The breakable bonded block: bonded_block.prm with the cohesive law of concrete (Table 4). */
  std::string
  breakable_block ()
  {
    return with_block (read_scene ("bonded_block.prm"), "DEM",
                       "  subsection Cohesive law\n    set Tensile strength = 2.3e6\n    set Cohesion = 4.5e6\n"
                       "    set Internal friction angle = 35\n    set Softening coefficient = 6\n  end\n");
  }

  // -------------------------------------------------------------------------------
  // A rigid sphere (R = 10 mm, imposed velocity, friction 20 degrees) hits the top face
  // of the breakable block at V; the run lasts until the sphere has gone 8 mm or
  // 1 ms. The watchdog checks every step.
  // Bounds: no NaN and the run completes; the energy never exceeds what the run
  // received by more than 1e-3 of it; the largest speed of a DE at the end, once it has
  // left the sphere, stays below 2 V (the rebound of a free body off a wall moving at V)
  // times 1.25 (a DE squeezed between others may be shot out faster).
  // -------------------------------------------------------------------------------
  class SphereImpact : public ::testing::TestWithParam<double>
  {
  };

  TEST_P (SphereImpact, EnergyBoundedNoNanNoDeFasterThanTheRebound)
  {
    const double v = GetParam(), radius = 0.01, travel = std::min (0.008, v * 1e-3);
    std::string text = breakable_block ();
    text = with_entry (text, "End time", text_of (travel / v));
    text = with_block (text, "DEM",
                       "  subsection Wall\n    set Shape = sphere\n    set Point = 0.027, 0.027, " +
                         text_of (0.054 + radius + 1e-4) + "\n    set Radius = " + text_of (radius) +
                         "\n    set Velocity = 0, 0, " + text_of (-v) + "\n    set Friction angle = 20\n  end\n");
    SceneRun run ("sphere_impact_" + std::to_string (static_cast<int> (v)), text);
    run.run ();
    const auto &p = dem_of (run).store ();
    double fastest = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        ASSERT_TRUE (std::isfinite (norm (p.position[i])) && std::isfinite (norm (p.velocity[i])));
        fastest = std::max (fastest, norm (p.velocity[i]));
      }
    const double gain = relative_energy_gain (run);
    const double broken = 1. - run.column ("dem: intact links").back () / run.column ("dem: intact links")[0];
    std::cout << "V = " << v << " m/s: " << run.scene->integrator ().n_steps_done () << " steps, fastest DE "
              << fastest / v << " V, energy gain " << gain << " of the energy received, links broken or damaged "
              << broken << "\n";
    EXPECT_GT (broken, 0.); // it does break
    EXPECT_LT (gain, 1e-3);
    EXPECT_LT (fastest, 2.5 * v);
  }

  INSTANTIATE_TEST_SUITE_P (Extremes, SphereImpact, ::testing::Values (5., 50., 250., 500.));

  /** The block of a run thrown onto a face at height @p face: checks that no DE went through it. */
  void
  expect_no_de_through (const SceneRun &run, const double face, const std::string &what)
  {
    const auto &p = dem_of (run).store ();
    double smallest = 1e300, lowest = 1e300;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        smallest = std::min (smallest, p.radius[i]);
        lowest = std::min (lowest, p.position[i].z - face);
      }
    const auto depth = run.column ("contact: Contact penetration");
    const double deepest = *std::max_element (depth.begin (), depth.end ());
    const double gain = relative_energy_gain (run);
    std::cout << "250 m/s on " << what << ": deepest overlap " << deepest / smallest << " of the smallest radius, "
              << "lowest centre " << lowest << " m above the face (at " << face << " m) at the end, energy gain "
              << gain << "\n";
    EXPECT_LT (deepest, smallest);
    EXPECT_GT (lowest, 0.);
    EXPECT_LT (gain, 1e-3);
  }

  // -------------------------------------------------------------------------------
  // The breakable block thrown at 250 m/s onto the face of a held rigid box (a rigid
  // body, friction 0.45, [impact]) for 8 mm of travel. Bounds: no DE ever goes deeper
  // into the box than the smallest radius, and none lies behind its face at the end
  // (the contact's stiffness is in the step: a DE stops within v dt_crit / 2); the
  // energy never exceeds what the run received by more than 1e-3 of it.
  // -------------------------------------------------------------------------------
  TEST (Extremes, NoDePassesThroughARigidFaceAt250MetresPerSecond)
  {
    const double v = 250., face = -0.0005;
    std::string text = with_entry (with_entry (breakable_block (), "End time", text_of (0.008 / v)), "Velocity",
                                   "0, 0, " + text_of (-v));
    text += "subsection Rigid body\n set Shape = box\n set Half size = 1, 1, 0.05\n set Position = 0.027, 0.027, " +
            text_of (face - 0.05) + "\n set Imposed components = x, y, z\n set Rotation = imposed\nend\n"
            "subsection Contact\n set Parts = DEM, Rigid body\nend\n";
    SceneRun run ("block_on_rigid_face", text);
    run.run ();
    expect_no_de_through (run, face, "a rigid face");
  }

  // -------------------------------------------------------------------------------
  // The same block at 250 m/s onto an FE concrete slab (5.4 x 5.4 x 2.7 cm, 2 x 2 x 1
  // hexahedra held at its bottom, the host mesh's cells above it void), friction 0.45:
  // the DEs against the slab's top facets ([impact]), for 8 mm of travel. Bounds: no
  // DE ever goes deeper into a facet than the smallest radius, none lies below the
  // lowest point of the deflected face at the end; the energy as above.
  // -------------------------------------------------------------------------------
  TEST (Extremes, NoDePassesThroughAnFeFaceAt250MetresPerSecond)
  {
    const double v = 250.;
    std::string text = with_entry (with_entry (breakable_block (), "End time", text_of (0.008 / v)), "Velocity",
                                   "0, 0, " + text_of (-v));
    text = with_entry (with_entry (text, "Lower corner", "0, 0, -0.027"), "Subdivisions", "2, 2, 3");
    text = with_block (text, "DEM", "  set Zone = box -1 -1 0.0035 1 1 1\n");
    text += "subsection Solid\n set Region = box -1 -1 -1 1 1 0\n subsection Imposed velocity\n"
            "  set Region = box -1 -1 -1 1 1 -0.0269\n end\nend\n"
            "subsection Contact\n set Parts = DEM, Solid\nend\n";
    SceneRun run ("block_on_fe_face", text);
    run.run ();
    // The face's lowest point, deflected: the top nodes' smallest displacement.
    const auto &solid = run.scene->find_part<spall::fem::SolidPart> ();
    const std::vector<spall::base::Vec3> node = solid.owned_dof_nodes ();
    const std::vector<unsigned int> component = solid.owned_components ();
    double face = 0.;
    for (std::size_t i = 0; i < node.size (); ++i)
      if (component[i] == 2 && node[i].z == 0.)
        face = std::min (face, solid.displacement_vector ().local_element (i));
    expect_no_de_through (run, face, "an FE face");
  }

  // -------------------------------------------------------------------------------
  // Revolutions of a bonded assembly (a 2.7 cm cube of about 70 DEs, no contacts) about
  // an oblique axis at 8000 rad/s, whose centripetal stretch is that of the 5.4 cm
  // block of rigid_motion_test.cc at 4000 rad/s: 30 revolutions (300 with
  // SPALL_LONG_TESTS=1). No link changes state; momenta and energy are conserved.
  // -------------------------------------------------------------------------------
  TEST (Extremes, TensOfRevolutionsOfABondedAssembly)
  {
    const double revolutions = long_tests () ? 300. : 30.;
    const double omega = 8000., s = std::sqrt (14.);
    std::ostringstream w;
    w.precision (17);
    w << omega / s << ", " << 2. * omega / s << ", " << 3. * omega / s;
    std::string text = read_scene ("bonded_block.prm");
    text = with_entry (text, "Upper corner", "0.027, 0.027, 0.027");
    text = with_entry (text, "Maximum number of DEs", "70");
    text = with_entry (text, "Subdivisions", "1, 1, 1");
    text = with_entry (text, "Angular velocity", w.str ());
    text = with_entry (text, "Rotation centre", "0.0135, 0.0135, 0.0135");
    text = with_entry (text, "Contacts", "false");
    text = with_entry (text, "End time", text_of (revolutions * 2. * M_PI / omega));
    text = with_entry (text, "History interval", text_of (2. * M_PI / omega / 20.));
    SceneRun run ("many_revolutions", text);
    run.run ();
    const auto intact = run.column ("dem: intact links");
    ASSERT_GE (dem_of (run).store ().n_owned, 50U);
    EXPECT_EQ (intact.back (), intact.front ());
    double momentum_scale = 0.;
    const auto &p = dem_of (run).store ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      momentum_scale += p.mass[i] * norm (p.velocity[i]);
    double worst_p = 0., worst_l = 0.;
    const auto lx = run.column ("dem: angular momentum x"), ly = run.column ("dem: angular momentum y"),
               lz = run.column ("dem: angular momentum z");
    const double l0 = std::sqrt (lx[0] * lx[0] + ly[0] * ly[0] + lz[0] * lz[0]);
    for (const char *c : {"x", "y", "z"})
      {
        const auto pc = run.column (std::string ("dem: momentum ") + c);
        const auto lc = run.column (std::string ("dem: angular momentum ") + c);
        for (std::size_t row = 0; row < pc.size (); ++row)
          {
            worst_p = std::max (worst_p, std::abs (pc[row] - pc[0]) / momentum_scale);
            worst_l = std::max (worst_l, std::abs (lc[row] - lc[0]) / l0);
          }
      }
    const double drift = relative_drift (run);
    std::cout << revolutions << " revolutions, " << run.scene->integrator ().n_steps_done () << " steps, "
              << p.n_owned << " DEs: momentum change " << worst_p << ", angular momentum change " << worst_l
              << ", energy drift " << drift << "\n";
    EXPECT_LT (worst_p, 1e-10);
    EXPECT_LT (worst_l, 1e-10);
    EXPECT_LT (drift, 1e-5);
  }

  // -------------------------------------------------------------------------------
  // Wall contact stiffness from 1e-3 to 1e3 of the links' (a rubber pad to a steel
  // anvil): the block of wall_impact.prm, cut to a 2.7 cm cube of about 70 DEs, bounces
  // off at the default c_stab = 0.2, the step following the stiffest contact. Bounds:
  // the balance closes to 2 % of the initial energy (the friction work of the wall,
  // integrated by the trapezoid rule, is what leaves it open: 1 % at a factor of 1,
  // wall_test.cc), the block comes back no faster than it came, and above 1 the step
  // is the wall's 2 sqrt(m / (factor K_w)): sqrt(factor) dt / dt_links in [1, 1.5].
  // -------------------------------------------------------------------------------
  class WallStiffness : public ::testing::TestWithParam<double>
  {
  };

  std::string
  small_bouncing_block ()
  {
    std::string text = read_scene ("wall_impact.prm");
    text = with_entry (text, "Upper corner", "0.027, 0.027, 0.027");
    text = with_entry (text, "Subdivisions", "1, 1, 1");
    return with_entry (text, "Maximum number of DEs", "70");
  }

  TEST_P (WallStiffness, BounceStaysBalancedAndTheStepFollows)
  {
    const double factor = GetParam ();
    std::string text = small_bouncing_block ();
    text = with_entry (text, "Friction angle", "30\n    set Stiffness factor = " + text_of (factor));
    // A soft pad needs time: the contact lasts about sqrt(1/factor) longer.
    text = with_entry (text, "End time", text_of (factor < 1. ? 1.5e-3 * std::sqrt (1. / factor) : 1.5e-3));
    text = with_entry (text, "History interval", factor < 1. ? "1e-6" : "0");
    SceneRun run ("wall_stiffness_" + text_of (factor), text);
    const double dt = dem_of (run).critical_time_step ();
    run.run ();
    const auto px = run.column ("dem: momentum x");
    const double drift = relative_drift (run);
    SceneRun reference ("wall_stiffness_reference", small_bouncing_block ());
    const double dt_ratio = dt / dem_of (reference).critical_time_step ();
    std::cout << "wall stiffness factor " << factor << ": dt " << dt_ratio << " of the links' (sqrt(factor) dt "
              << std::sqrt (factor) * dt_ratio << "), " << run.scene->integrator ().n_steps_done ()
              << " steps, momentum x " << px[0] << " -> " << px.back () << ", balance " << drift << " of E0\n";
    EXPECT_GT (px.back (), 0.2 * std::abs (px[0])); // bounced off
    EXPECT_LT (px.back (), std::abs (px[0]));
    EXPECT_LT (drift, 2e-2);
    if (factor > 1.)
      {
        EXPECT_GE (std::sqrt (factor) * dt_ratio, 1.);
        EXPECT_LE (std::sqrt (factor) * dt_ratio, 1.5);
      }
  }

  INSTANTIATE_TEST_SUITE_P (Extremes, WallStiffness, ::testing::Values (1e-3, 1e-1, 1e1, 1e3));

  // -------------------------------------------------------------------------------
  // Rolling stiffness beta_r from 1e-3 to 1e3 (MODEL 2.4): the block with random
  // velocities runs 5000 steps at c_stab = 0.2, the step shortened by the rolling
  // springs; the energy (elastic rolling included) drifts by less than 1e-3.
  // -------------------------------------------------------------------------------
  class RollingStiffness : public ::testing::TestWithParam<double>
  {
  };

  TEST_P (RollingStiffness, RandomVelocitiesStayBalanced)
  {
    const double beta = GetParam ();
    std::string text = with_entry (read_scene ("bonded_block.prm"), "Random amplitude", "1.0");
    text = with_entry (text, "Contacts", "false");
    text = with_block (text, "DEM",
                       "  subsection Rolling resistance\n    set Stiffness coefficient = " + text_of (beta) +
                         "\n    set Plastic coefficient = 1000\n  end\n");
    SceneRun probe ("rolling_probe_" + text_of (beta), text);
    const double dt = 0.2 * dem_of (probe).critical_time_step ();
    SceneRun run ("rolling_" + text_of (beta), with_entry (text, "End time", text_of (5000.5 * dt)));
    run.run ();
    const double drift = relative_drift (run);
    std::cout << "rolling stiffness " << beta << ": dt " << dt << ", drift " << drift << "\n";
    EXPECT_LT (drift, 1e-3);
  }

  INSTANTIATE_TEST_SUITE_P (Extremes, RollingStiffness, ::testing::Values (1e-3, 1., 1e3));

  // -------------------------------------------------------------------------------
  // R_max/R_min from 1.5 to 5 (random loose packing, lambda = 3): random velocities,
  // 5000 steps (5e4 with SPALL_LONG_TESTS=1) at c_stab = 0.2. The step follows the
  // smallest DE; the energy drifts by less than 1e-3 of the initial.
  // -------------------------------------------------------------------------------
  class RadiusRatio : public ::testing::TestWithParam<double>
  {
  };

  TEST_P (RadiusRatio, RandomVelocitiesStayBalanced)
  {
    const double ratio = GetParam (), steps = long_tests () ? 5e4 : 5e3;
    std::string text = with_entry (read_scene ("bonded_block.prm"), "Random amplitude", "1.0");
    text = with_entry (text, "Radius ratio", text_of (ratio));
    SceneRun probe ("radius_ratio_probe_" + text_of (ratio), text);
    const double dt = 0.2 * dem_of (probe).critical_time_step ();
    SceneRun run ("radius_ratio_" + text_of (ratio), with_entry (text, "End time", text_of ((steps + 0.5) * dt)));
    run.run ();
    const auto &p = dem_of (run).store ();
    const double r_min = *std::min_element (p.radius.begin (), p.radius.begin () + p.n_owned);
    const double r_max = *std::max_element (p.radius.begin (), p.radius.begin () + p.n_owned);
    const double drift = relative_drift (run);
    std::cout << "R_max/R_min " << r_max / r_min << " (asked " << ratio << "), " << p.n_owned << " DEs, dt " << dt
              << ", drift over " << steps << " steps " << drift << "\n";
    EXPECT_GT (r_max / r_min, 0.8 * ratio);
    EXPECT_LT (drift, 1e-3);
  }

  INSTANTIATE_TEST_SUITE_P (Extremes, RadiusRatio, ::testing::Values (1.5, 3., 5.));
} // namespace
