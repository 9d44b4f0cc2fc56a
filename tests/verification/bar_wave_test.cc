// A long bar of finite elements hit at one end ([fem], tests/verification/bar_wave.prm):
// behind the front, the mid-length displacement grows as V (t - x / c) with the 1D wave
// speed c = sqrt(E / rho) and the particle velocity V, the support pushes rho c V A,
// and the energy ledger closes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scene_runner.h"

namespace
{
  TEST (BarWave, FrontArrivesAtTheBarSpeed)
  {
    spall::testing::SceneRun run ("bar_wave", spall::testing::read_scene ("bar_wave.prm"));
    run.run ();
    const double c = std::sqrt (30e9 / 2400.), x = 0.5, area = 0.02 * 0.02;
    const auto t = run.column ("time"), u = run.column ("solid: middle");
    // Least squares line u = V (t - t0) over the rows 40 us behind the front, before
    // the reflection from the free end returns (3 x / c).
    double n = 0., mt = 0., mu = 0.;
    for (std::size_t k = 0; k < t.size (); ++k)
      if (t[k] > x / c + 40e-6)
        n += 1., mt += t[k], mu += u[k];
    mt /= n, mu /= n;
    double stt = 0., stu = 0.;
    for (std::size_t k = 0; k < t.size (); ++k)
      if (t[k] > x / c + 40e-6)
        stt += (t[k] - mt) * (t[k] - mt), stu += (t[k] - mt) * (u[k] - mu);
    const double slope = stu / stt, arrival = mt - mu / slope;
    const double reaction = run.column ("solid: Imposed velocity reaction x").back ();
    std::cout << "wave speed " << x / arrival << " m/s (c = " << c << "), particle velocity " << slope
              << " m/s, support force " << reaction << " N (rho c V A = " << 2400. * c * area << ")\n";
    EXPECT_NEAR (x / arrival, c, 0.01 * c);
    EXPECT_NEAR (slope, 1., 0.01);
    EXPECT_NEAR (reaction, 2400. * c * area, 0.01 * 2400. * c * area);
    const double work = run.column ("external work").back ();
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-9 * work);

    // The last DataOut frame names every field of the solid.
    std::ifstream pvtu (run.scene->output_directory () + "/solid_00001.pvtu");
    ASSERT_TRUE (pvtu.good ());
    std::ostringstream text;
    text << pvtu.rdbuf ();
    for (const char *field : {"displacement", "velocity", "strain_xx", "stress_xy", "von_Mises_stress"})
      EXPECT_NE (text.str ().find (std::string ("Name=\"") + field + "\""), std::string::npos) << field;
  }
} // namespace

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  // The same bar, free, under a pressure step of 1 MPa on its end x = 0 (a surface load):
  // the matter behind the front moves at p / (rho c), and the pressure's work is in the
  // balance.
  TEST (BarWave, PressureStepDrivesTheBarAtPOverRhoC)
  {
    std::string text = read_scene ("bar_wave.prm");
    const auto from = text.find ("  subsection Imposed velocity\n");
    text.erase (from, text.find ("  end\n", from) + 6 - from);
    text = with_block (text, "Solid", "  subsection Surface load\n"
                                      "    set Region   = box -1 -1 -1 1e-6 1 1\n"
                                      "    set Pressure = 1e6\n"
                                      "  end\n"
                                      "  subsection Probe 2\n"
                                      "    set Name     = middle velocity\n"
                                      "    set Region   = box 0.499 -1 -1 0.501 1 1\n"
                                      "    set Quantity = velocity\n"
                                      "  end\n");
    SceneRun run ("bar_pressure", text);
    run.run ();
    const double c = std::sqrt (30e9 / 2400.), expected = 1e6 / (2400. * c);
    const auto t = run.column ("time"), velocity = run.column ("solid: middle velocity");
    double mean = 0., n = 0.;
    for (std::size_t k = 0; k < t.size (); ++k)
      if (t[k] > 0.5 / c + 40e-6)
        mean += velocity[k], n += 1.;
    mean /= n;
    const double work = run.column ("external work").back ();
    std::cout << "particle velocity behind the front " << mean << " m/s (p / (rho c) = " << expected
              << "); pressure work " << work << " J, balance error " << run.column ("energy balance error").back ()
              << " J\n";
    EXPECT_NEAR (mean, expected, 0.01 * expected);
    EXPECT_GT (work, 0.);
    EXPECT_LT (std::abs (run.column ("energy balance error").back ()), 1e-6 * work);
  }
} // namespace
