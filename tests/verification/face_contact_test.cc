// The contact of the DEs with the FE solid's faces ([impact]): a bonded DE block
// dropped on a free FE slab keeps the momentum of the two to round-off and the energy
// to the step's error; a DE slides down an FE face under tilted gravity at
// the rates of Coulomb friction, across the facets it starts between.
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  
  TEST (Contact, DeBlockOnAnFeSlabKeepsMomentumAndEnergy)
  {
    SceneRun run ("de_block_on_fe_slab", read_scene ("de_block_on_fe_slab.prm"));
    run.run ();
    const auto contacts = run.column ("contact: Contact contacts");
    EXPECT_GT (*std::max_element (contacts.begin (), contacts.end ()), 30.) << "the block's bottom layer lands";
    EXPECT_EQ (contacts.back (), 0.) << "and leaves";
    const double p0 = run.column ("dem: momentum z").front ();
    for (const char axis : {'x', 'y', 'z'})
      {
        const double worst = spall::testing::worst_momentum_offset (run, {"dem", "solid"}, axis, axis == 'z' ? p0 : 0.);
        // The solid's internal forces sum to zero only to round-off, step after step.
        std::cout << "momentum " << axis << ": off by " << worst / std::abs (p0) << " of the block's at most\n";
        EXPECT_LT (worst, 1e-11 * std::abs (p0)) << axis;
      }
    EXPECT_LT (run.column ("solid: momentum z").back (), p0) << "the slab took more than the block brought: it rebounds";
    // The penalty springs open and close within steps (measured: 1.5e-4 of the impact's
    // energy at most at c = 0.2, 6.9e-3 at 0.4, 2.1e-2 at 0.8).
    const double worst = spall::testing::largest_magnitude (run, "energy balance error");
    const double incident = run.column ("kinetic translational").front ();
    std::cout << "largest energy error " << worst / incident << " of the impact's\n";
    EXPECT_LT (worst, 1e-3 * incident);
  }

  TEST (Contact, APressureOnAFaceAgainstTheVoidPushesTheSlab)
  {
    // The slab of de_block_on_fe_slab.prm alone, free, a pressure on its top face (against
    // the void cells above it): its momentum grows at p A.
    const double p = 1e5, area = 0.04 * 0.04;
    SceneRun run ("pressure_on_a_void_face",
                  "subsection Simulation\n set End time = 1e-4\nend\nsubsection Mesh\n set Upper corner = 0.04, 0.04, 0.04\n"
                  " set Subdivisions = 4, 4, 4\nend\nsubsection Solid\n set Region = box -1 -1 -1 1 1 0.01\n"
                  " subsection Surface load\n  set Region = box -1 -1 0.009 1 1 0.011\n  set Pressure = 1e5\n end\nend\n"
                  "subsection Output\n set History interval = 0\n set Frame interval = 0\nend\n");
    run.run ();
    const auto t = run.column ("time"), pz = run.column ("solid: momentum z");
    const double dt = t[1] - t[0];
    std::cout << "pressure on the void face: momentum " << pz.back () << " against -p A t = " << -p * area * t.back ()
              << " (one step's impulse " << p * area * dt << ")\n";
    EXPECT_NEAR (pz.back (), -p * area * t.back (), p * area * dt);
    EXPECT_LT (pz.back (), -0.9 * p * area * t.back ());
  }

  TEST (Contact, DeSlidesDownAnFeFaceAtTheCoulombRate)
  {
    SceneRun run ("de_on_fe_incline", read_scene ("de_on_fe_incline.prm"));
    run.run ();
    const double g = 9.81, sine = 0.5, cosine = std::sqrt (0.75), R = 0.002, mu = 0.1;
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    const auto t = run.column ("time"), px = run.column ("dem: momentum x");
    const std::size_t from = t.size () / 4;
    const double a = (px.back () - px[from]) / (t.back () - t[from]) / p.mass[0];
    const double spin = p.angular_velocity[0].y, spin_expected = 5. * mu * g * cosine / (2. * R) * t.back ();
    const double scale = run.column ("kinetic translational").back () + run.column ("dissipated: friction").back ();
    std::cout << "on an FE face: a = " << a << " m/s^2 against g (sin - mu cos) = " << g * (sine - mu * cosine)
              << "; spin " << spin << " rad/s against " << spin_expected << "; ledger "
              << run.column ("energy balance error").back () / scale << " of its energy\n";
    EXPECT_NEAR (a, g * (sine - mu * cosine), 0.01 * g * (sine - mu * cosine));
    EXPECT_NEAR (spin, spin_expected, 0.01 * spin_expected);
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-6 * scale) << "friction booked in the ledger";
  }
} // namespace
