// Bars of co-rotational beam elements ([rebar], MODEL §3) against Euler–Bernoulli and
// 1D plasticity: a cantilever's static deflection, a half circle under an end moment
// (large rotations), a clamped beam's first period and energy, axial yield with
// hardening and rupture, a spinning cross of bars (momenta), the element estimate of
// the critical step against the power iteration; and the layouts (grid, cage, gmsh).
#include <spall/bars/bar_part.h>
#include <spall/base/text.h>

#include <gmsh.h>
#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  /** E I of a steel bar of 20 mm. */
  const double youngs = 210e9, diameter = 0.02, second_moment = M_PI * std::pow (diameter, 4) / 64.;

  TEST (BarCantilever, StaticTipDeflection)
  {
    SceneRun run ("bar_cantilever", read_scene ("bar_cantilever.prm"));
    run.run ();
    const double expected = 10. / (3. * youngs * second_moment); // P L^3 / (3 E I), L = 1 m
    const double tip = -run.column ("bars: tip").back ();
    std::cout << "cantilever tip " << tip * 1e3 << " mm, P L^3 / 3 E I = " << expected * 1e3 << " mm ("
              << (tip / expected - 1.) * 100. << " %)\n";
    EXPECT_NEAR (tip, expected, 1e-3 * expected);
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-9 * run.column ("external work").back ());
  }

  // An end moment M = pi E I / L bends the elastic cantilever into a half circle: the tip
  // turns by 180° and comes to rest above the clamp (thesis §3.3: the bars must stay
  // sound under large rotations). The elements, each turned by pi / n, make half of a
  // regular polygon of side L / n, whose diameter is (L / n) / sin(pi / 2n) = 2 L / pi
  // (1 + 0.10 %). (A full turn under this fixed-axis moment leaves the plane near 2 pi:
  // in 3D a moment of fixed direction is not conservative.)
  TEST (BarCantilever, EndMomentBendsItIntoAHalfCircle)
  {
    const double length = 0.2, moment = M_PI * youngs * second_moment / length;
    const unsigned int n = 20;
    std::string text = with_entry (read_scene ("bar_cantilever.prm"), "To", "0.2, 0, 0");
    text = with_entry (text, "Yield stress", "1e11"); // elastic: the test is about rotations
    text = with_entry (text, "Region", "sphere 0.2 0 0 1e-4");
    text = with_entry (text, "Force", "0, 0, 0");
    text = with_entry (text, "Time function", "table 0:0, 0.03:1");
    text = with_entry (text, "End time", "0.05");
    text = with_entry (text, "Mass damping", "3000");
    text = with_entry (text, "Point", "0.2, 0, 0");
    text = with_block (text, "Point load", "    set Moment = 0, 0, " + spall::base::exact_text (moment) + "\n");
    SceneRun run ("bar_half_circle", text);
    run.run ();
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    const spall::base::Vec3 tip = bars.positions ()[n], root = bars.positions ()[0];
    const double diameter_of_polygon = (length / n) / std::sin (M_PI / (2. * n));
    std::cout << "half circle: tip at (" << (tip.x - root.x) / length << ", " << (tip.y - root.y) / length
              << ") L from the clamp, polygon diameter " << diameter_of_polygon / length << " L; elastic energy "
              << run.column ("elastic").back () << " J (M^2 L / 2 E I = "
              << moment * moment * length / (2. * youngs * second_moment) << " J)\n";
    EXPECT_NEAR (tip.x - root.x, 0., 1e-4 * length);
    EXPECT_NEAR (tip.y - root.y, diameter_of_polygon, 1e-4 * length);
    EXPECT_NEAR (tip.z - root.z, 0., 1e-9 * length);
    EXPECT_NEAR (run.column ("elastic").back (), moment * moment * length / (2. * youngs * second_moment),
                 1e-3 * moment * moment * length / (2. * youngs * second_moment));
  }

  TEST (BarClampedBeam, FirstPeriodAndEnergy)
  {
    SceneRun run ("bar_clamped_vibration", read_scene ("bar_clamped_vibration.prm"));
    run.run ();
    const double rho = 7850., area = M_PI * diameter * diameter / 4.;
    const double expected = 2. * M_PI / (4.7300407 * 4.7300407 * std::sqrt (youngs * second_moment / (rho * area)));
    const auto vibration = spall::testing::free_vibration (run, "bars: middle", 0.006); // after the pulse
    ASSERT_GE (vibration.periods, 10u);
    std::cout << "clamped beam: first period " << vibration.period * 1e3 << " ms (Euler-Bernoulli " << expected * 1e3
              << " ms, " << (vibration.period / expected - 1.) * 100. << " %) over " << vibration.periods
              << " periods; energy drift " << vibration.energy_drift << "\n";
    EXPECT_NEAR (vibration.period, expected, 5e-3 * expected);
    EXPECT_LT (vibration.energy_drift, 1e-6);
  }

  TEST (BarClampedBeam, ElementStepIsBelowThePowerIterationStep)
  {
    std::string text = with_entry (read_scene ("bar_clamped_vibration.prm"), "End time", "1e-5");
    text = with_block (text, "Simulation", "  set Estimate eigenfrequency = true\n  set Power iterations = 3000\n");
    SceneRun run ("bar_eigen", text);
    run.run ();
    const double element = run.scene->integrator ().smallest_critical_time_step ();
    const double assembly = 2. / run.scene->integrator ().eigenfrequency ().omega_max;
    std::cout << "bar critical step: element estimate " << element << " s, power iteration " << assembly << " s\n";
    EXPECT_LE (element, assembly * (1. + 1e-6));
    EXPECT_GT (element, 0.5 * assembly);
  }

  // Axial pull of the tie test's bar: elastic E A e, then A (f_y + H e) / (1 + H / E),
  // then nothing once a fibre strain passes the rupture strain (0.05).
  TEST (BarYield, PlateauHardeningAndRupture)
  {
    SceneRun run ("bar_yield", read_scene ("bar_yield.prm"));
    run.run ();
    const double area = M_PI * 0.01 * 0.01 / 4., fy = 400e6, h = 1e9, e = 210e9;
    const auto strain = run.column ("bars: strain"), force = run.column ("bars: force"), t = run.column ("time");
    std::size_t n_checked = 0;
    for (std::size_t k = 0; k < t.size (); ++k)
      if (t[k] < 0.05)
        {
          const double expected =
            strain[k] < fy / e ? e * area * strain[k] : area * (fy + h * strain[k]) / (1. + h / e);
          EXPECT_NEAR (force[k], expected, 1e-6 * area * fy) << "at t = " << t[k];
          ++n_checked;
        }
    EXPECT_GT (n_checked, 400u);
    EXPECT_LT (std::abs (force.back ()), 1e-3 * area * fy);
    const double work = run.column ("external work").back ();
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-6 * work);
    // Once cut, what the bar received went into plasticity and rupture.
    EXPECT_NEAR (run.column ("dissipated").back (), work, 1e-3 * work);
    // Most of it in the steel's plastic work, the rest in the bar's damping (1.4 %).
    const double plastic = run.column ("dissipated: plasticity").back ();
    EXPECT_GT (plastic, 0.97 * work);
    EXPECT_NEAR (plastic + run.column ("dissipated: damping").back (), run.column ("dissipated").back (), 1e-12 * work);
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    std::cout << "yield: plateau at " << force[t.size () / 10] << " N (A f_y = " << area * fy
              << " N); after rupture " << force.back () << " N\n";
    EXPECT_GT (bars.axial_force (0), -1.);
  }

  // Two tied bars, a cross in the x-y plane, spinning about z while flying: the
  // centripetal loads are axial, so the bars stay straight; momenta are conserved to
  // round-off (the elements' forces balance in force and moment) and so is the energy.
  TEST (BarRigidMotion, SpinningCrossConservesMomentaAndStaysStraight)
  {
    const std::string text = R"(
subsection Simulation
  set End time         = 0.0126
  set Time step factor = 0.5
end
subsection Bars
  set Initial velocity         = 3, -2, 1
  set Initial angular velocity = 0, 0, 500
  set Rotation centre          = 0, 0, 0
  subsection Steel
    set Yield stress = 500e6
  end
  subsection Bar
    set From     = -0.1, 0, 0
    set To       = 0.1, 0, 0
    set Elements = 8
    set Diameter = 0.01
  end
  subsection Bar 2
    set From     = 0, -0.1, 0
    set To       = 0, 0.1, 0
    set Elements = 8
    set Diameter = 0.01
  end
end
subsection Output
  set History interval = 1e-4
end
)";
    SceneRun run ("bar_spin", text);
    run.run ();
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    ASSERT_EQ (bars.n_nodes (), 17u); // tied at the centre
    double scale = 0.;
    for (std::size_t i = 0; i < bars.n_nodes (); ++i)
      scale += bars.masses ()[i] * norm (bars.velocities ()[i]);
    auto change = [&run] (const std::string &column) {
      const auto v = run.column (column);
      double m = 0.;
      for (const double x : v)
        m = std::max (m, std::abs (x - v.front ()));
      return m;
    };
    for (const char *c : {"x", "y", "z"})
      {
        EXPECT_LT (change (std::string ("bars: momentum ") + c), 1e-12 * scale);
        EXPECT_LT (change (std::string ("bars: angular momentum ") + c),
                   1e-10 * std::abs (run.column ("bars: angular momentum z").front ()));
      }
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational"),
               el = run.column ("elastic");
    double drift = 0.;
    for (std::size_t k = 0; k < kt.size (); ++k)
      drift = std::max (drift, std::abs (kt[k] + kr[k] + el[k] - kt[0] - kr[0] - el[0]));
    EXPECT_LT (drift, 1e-6 * (kt[0] + kr[0]));
    // One revolution = 12.6 ms: each bar's nodes still lie on the line of its ends.
    double bend = 0.;
    const auto &x = bars.positions ();
    for (const auto &[first, last] : {std::pair<std::size_t, std::size_t>{0, 8}, {9, 16}})
      {
        const spall::base::Vec3 a = x[first], axis = (1. / norm (x[last] - a)) * (x[last] - a);
        for (std::size_t i = first; i <= last; ++i)
          {
            const spall::base::Vec3 r = x[i] - a;
            bend = std::max (bend, norm (r - dot (r, axis) * axis));
          }
      }
    std::cout << "spinning cross: energy drift " << drift / (kt[0] + kr[0]) << ", largest deviation from straight "
              << bend << " m\n";
    // What is left is the time discretisation of the rotation (the nodes move along
    // chords, their triads by exact rotations); curling would be of order L.
    EXPECT_LT (bend, 1e-6 * 0.2);
  }
} // namespace

namespace
{
  // The generated layouts: a slab's two tied meshes and a beam's cage, counted by hand.
  TEST (BarLayouts, GridAndCageCountsAndTies)
  {
    const std::string text = R"(
subsection Simulation
  set End time = 1e-6
end
subsection Bars
  subsection Steel
    set Yield stress = 500e6
  end
  subsection Grid
    set Lower corner = 0, 0, 0
    set Upper corner = 1, 0.6, 0.2
    set Normal       = z
    set Cover        = 0.03
    set Spacing      = 0.2
    set Diameter     = 0.012
  end
  subsection Cage
    set Lower corner    = 0, 2, 0
    set Upper corner    = 1, 2.15, 0.2
    set Axis            = x
    set Up              = z
    set Cover           = 0.02
    set Stirrup spacing = 0.1
  end
end
)";
    SceneRun run ("bar_layouts", text);
    const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
    // Grid, per face: 0.94 m in 5 spaces of 0.188 and 0.54 m in 3 of 0.18, 4 elements
    // each; 4 bars of 20 elements along x, 6 of 12 along y, 24 shared crossings.
    // Cage: 11 stirrups of 3 + 4 + 3 + 4 elements, 4 longitudinal bars of 10 spaces of
    // 2 elements, each stirrup tied at its 4 corners.
    const std::size_t grid_elements = 2 * (4 * 20 + 6 * 12), grid_nodes = 2 * (4 * 21 + 6 * 13 - 24);
    const std::size_t cage_elements = 4 * 20 + 11 * 14, cage_nodes = 4 * 21 + 11 * (14 - 4);
    EXPECT_EQ (bars.n_elements (), grid_elements + cage_elements);
    EXPECT_EQ (bars.n_nodes (), grid_nodes + cage_nodes);
    // Ties: nodes where more than two elements meet (interior crossings: 4, stirrup
    // corners on a longitudinal bar: 3 or 4).
    std::vector<unsigned int> count (bars.n_nodes (), 0);
    for (const auto &e : bars.element_nodes ())
      for (const auto n : e)
        ++count[n];
    const std::size_t tied = std::count_if (count.begin (), count.end (), [] (const unsigned int c) { return c > 2; });
    // Grid: 24 crossings per face, less the 4 corners (2 elements) = 20, times 2; cage: 44.
    EXPECT_EQ (tied, 2u * 20u + 44u);
    // Open bars begin with an element without a previous neighbour: the grid's 20 and
    // the cage's 4 longitudinal bars; the closed stirrups go round.
    std::size_t starts = 0;
    for (const auto &n : bars.element_neighbours ())
      starts += n[0] == spall::bars::BarPart::no_element ? 1 : 0;
    EXPECT_EQ (starts, 24u);
    run.run ();
    EXPECT_TRUE (run.scene->integrator ().n_steps_done () > 0);
  }
} // namespace

namespace
{
  /**
   * Writes, with the gmsh API, an L-shaped bar (physical group 1: 0.5 m along x, then
   * 0.3 m along y), a short cross bar (group 2, along y through x = 0.25) and a welded
   * cross of two bars drawn as four lines from its centre (group 3), meshed at 5 cm, as
   * a .msh file of format @p version.
   */
  std::string
  write_bar_mesh (const std::string &directory, const double version)
  {
    std::filesystem::create_directories (directory);
    const std::string path = directory + "/bars_" + std::to_string (static_cast<int> (10 * version)) + ".msh";
    gmsh::initialize (0, nullptr, false);
    gmsh::option::setNumber ("General.Terminal", 0);
    gmsh::model::add ("bars");
    const int a = gmsh::model::geo::addPoint (0, 0, 0, 0.05), b = gmsh::model::geo::addPoint (0.5, 0, 0, 0.05);
    const int c = gmsh::model::geo::addPoint (0.5, 0.3, 0, 0.05);
    const int d = gmsh::model::geo::addPoint (0.25, -0.1, 0, 0.05), e = gmsh::model::geo::addPoint (0.25, 0.1, 0, 0.05);
    const int ab = gmsh::model::geo::addLine (a, b), bc = gmsh::model::geo::addLine (b, c);
    const int de = gmsh::model::geo::addLine (d, e);
    // Group 3, apart at z = 0.5: two bars welded at their middles, as four lines.
    const int centre = gmsh::model::geo::addPoint (0.1, 0, 0.5, 0.05);
    std::vector<int> arms;
    for (const auto &[px, py] : {std::pair{0., 0.}, std::pair{0.2, 0.}, std::pair{0.1, -0.1}, std::pair{0.1, 0.1}})
      arms.push_back (gmsh::model::geo::addLine (centre, gmsh::model::geo::addPoint (px, py, 0.5, 0.05)));
    gmsh::model::geo::synchronize ();
    gmsh::model::addPhysicalGroup (1, {ab, bc}, 1);
    gmsh::model::addPhysicalGroup (1, {de}, 2);
    gmsh::model::addPhysicalGroup (1, arms, 3);
    gmsh::model::mesh::generate (1);
    gmsh::option::setNumber ("Mesh.MshFileVersion", version);
    gmsh::write (path);
    gmsh::finalize ();
    return path;
  }

  TEST (BarLayouts, GmshLinesInBothFormats)
  {
    for (const double version : {4.1, 2.2})
      {
        const std::string directory = std::string (SPALL_TEST_OUTPUT) + "/bar_mesh_file";
        const std::string path = write_bar_mesh (directory, version);
        const std::string text = R"(
subsection Simulation
  set End time = 1e-6
end
subsection Bars
  subsection Steel
    set Yield stress = 500e6
  end
  subsection Mesh file
    set File   = )" + path + R"(
    set Groups = 1: 0.012 Steel, 2: 0.006 Steel, 3: 0.01 Steel
  end
end
)";
        SceneRun run ("bar_mesh_file_" + std::to_string (static_cast<int> (10 * version)), text);
        const auto &bars = run.scene->find_part<spall::bars::BarPart> ();
        // 10 + 6 elements of the L, 4 of the cross bar, tied at (0.25, 0, 0); the welded
        // cross: 8 elements on 9 nodes, chained into two straight bars through its centre.
        EXPECT_EQ (bars.n_elements (), 28u) << "msh " << version;
        EXPECT_EQ (bars.n_nodes (), 30u) << "msh " << version;
        std::size_t thick = 0, linked_at_corner = 0, welded = 0, welded_starts = 0;
        for (std::size_t e = 0; e < bars.n_elements (); ++e)
          {
            thick += bars.element_diameter (e) == 0.012 ? 1 : 0;
            welded += bars.element_diameter (e) == 0.01 ? 1 : 0;
            welded_starts += bars.element_diameter (e) == 0.01 &&
                                 bars.element_neighbours ()[e][0] == spall::bars::BarPart::no_element
                               ? 1
                               : 0;
            // The L is one polyline: the elements on both sides of its corner are neighbours.
            const auto next = bars.element_neighbours ()[e][1];
            if (next != spall::bars::BarPart::no_element &&
                norm (bars.positions ()[bars.element_nodes ()[e][1]] - spall::base::Vec3{0.5, 0., 0.}) < 1e-9)
              ++linked_at_corner;
          }
        EXPECT_EQ (thick, 16u);
        EXPECT_EQ (linked_at_corner, 1u);
        EXPECT_EQ (welded, 8u);
        EXPECT_EQ (welded_starts, 2u);
      }
  }
} // namespace
