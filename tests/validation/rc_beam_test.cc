// Clamped RC beam in free vibration at validation resolution ([rebar], thesis
// §3.3.3.2; label validation, about 8 minutes on one core). The first
// period within 6 % of the homogenised Euler–Bernoulli value (thesis +5.9 %), and the
// energy kept without damping.
#include <gtest/gtest.h>

#include <cmath>

#include "../verification/scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;

  /** Zero crossings, both ways, of @p z smoothed over @p window seconds, after @p from. */
  std::vector<double>
  smoothed_crossings (const std::vector<double> &t, const std::vector<double> &z, const double window,
                      const double from)
  {
    const double step = t[1] - t[0];
    const auto half = static_cast<std::size_t> (0.5 * window / step);
    std::vector<double> smooth (z.size (), 0.);
    for (std::size_t k = half; k + half < z.size (); ++k)
      {
        for (std::size_t j = k - half; j <= k + half; ++j)
          smooth[k] += z[j];
        smooth[k] /= static_cast<double> (2 * half + 1);
      }
    std::vector<double> crossings;
    for (std::size_t k = half + 1; k + half < z.size (); ++k)
      if (t[k] > from && (smooth[k - 1] < 0.) != (smooth[k] < 0.))
        crossings.push_back (t[k - 1] - smooth[k - 1] * (t[k] - t[k - 1]) / (smooth[k] - smooth[k - 1]));
    return crossings;
  }

  TEST (RcBeamValidation, ClampedFirstPeriodWithinSixPerCent)
  {
    SceneRun run ("rc_beam_vibration_fine", read_scene ("rc_beam_vibration_fine.prm"));
    run.run ();
    // The homogenised section: 30 x 30 mm of concrete around a Ø8 steel bar.
    const double h = 0.03, d = 0.008, length = 0.6;
    const double i_steel = M_PI * std::pow (d, 4) / 64., a_steel = M_PI * d * d / 4.;
    const double bending = 30e9 * (std::pow (h, 4) / 12. - i_steel) + 210e9 * i_steel;
    const double line_mass = 2400. * (h * h - a_steel) + 7850. * a_steel;
    const double expected =
      2. * M_PI / (4.7300407 * 4.7300407 * std::sqrt (bending / (line_mass * std::pow (length, 4))));
    const auto t = run.column ("time"), z = run.column ("dem: midspan");
    // Averaged over 0.3 ms, a tenth of the period, the higher modes leave the crossings.
    const std::vector<double> crossings = smoothed_crossings (t, z, 3e-4, 3e-4);
    ASSERT_GE (crossings.size (), 4u);
    const double period = 2. * (crossings.back () - crossings.front ()) / static_cast<double> (crossings.size () - 1);
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational"),
               el = run.column ("elastic");
    double e_min = 1e300, e_max = 0.;
    for (std::size_t k = 0; k < t.size (); ++k)
      if (t[k] > 2e-4) // after the pulse
        {
          e_min = std::min (e_min, kt[k] + kr[k] + el[k]);
          e_max = std::max (e_max, kt[k] + kr[k] + el[k]);
        }
    std::cout << "RC beam (14 DEs across, L/h = 20): first period " << period * 1e3 << " ms against "
              << expected * 1e3 << " ms (" << (period / expected - 1.) * 100. << " %) from "
              << crossings.size () << " crossings; energy drift " << (e_max - e_min) / e_max << "\n";
    EXPECT_NEAR (period, expected, 0.06 * expected);
    EXPECT_LT (e_max - e_min, 5e-3 * e_max);
  }
} // namespace
