// RC beams at validation resolution ([rebar], label validation):
// - clamped, in free vibration (thesis §3.3.3.2, about 8 minutes on one core): the
//   first period within 6 % of the homogenised Euler–Bernoulli value (thesis +5.9 %),
//   and the energy kept without damping;
// - simply supported, under a static midspan load (thesis §3.3.3.1, examples/rebar/
//   rc_beam_static.prm, 2.5 minutes): the deflection within 3 % of F L^3 / (48 E I) with
//   the homogenised section (thesis +1.5 %).
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <gtest/gtest.h>

#include <algorithm>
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

  struct SineFit
  {
    double mean = 0., amplitude = 0., period = 0., rms_misfit = 1e300;
  };

  /**
   * z = a + b cos(w t) + c sin(w t) through the samples after @p from, by linear least
   * squares for each period from @p shortest to @p longest (steps of 1e-3 of it): the
   * best one.
   */
  SineFit
  fit_sine (const std::vector<double> &t, const std::vector<double> &z, const double from, const double shortest,
            const double longest)
  {
    SineFit best;
    for (double period = shortest; period <= longest; period *= 1.001)
      {
        const double w = 2. * M_PI / period;
        // Normal equations of the three unknowns.
        dealii::FullMatrix<double> normal (3, 3);
        dealii::Vector<double> rhs (3), x (3);
        std::size_t n = 0;
        for (std::size_t k = 0; k < t.size (); ++k)
          if (t[k] >= from)
            {
              const double f[3] = {1., std::cos (w * t[k]), std::sin (w * t[k])};
              for (unsigned int i = 0; i < 3; ++i)
                {
                  rhs[i] += f[i] * z[k];
                  for (unsigned int j = 0; j < 3; ++j)
                    normal (i, j) += f[i] * f[j];
                }
              ++n;
            }
        normal.gauss_jordan ();
        normal.vmult (x, rhs);
        double misfit = 0.;
        for (std::size_t k = 0; k < t.size (); ++k)
          if (t[k] >= from)
            {
              const double e = z[k] - x[0] - x[1] * std::cos (w * t[k]) - x[2] * std::sin (w * t[k]);
              misfit += e * e;
            }
        misfit = std::sqrt (misfit / static_cast<double> (n));
        if (misfit < best.rms_misfit)
          best = {x[0], std::hypot (x[1], x[2]), period, misfit};
      }
    return best;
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

  TEST (RcBeamValidation, SimplySupportedStaticDeflectionWithinThreePerCent)
  {
    // The example includes the surface correction's constants by a path relative to it.
    std::string text = read_scene ("../../examples/rebar/rc_beam_static.prm");
    const std::string include = "include ../../prm/";
    text.replace (text.find (include), include.size (), "include " + std::string (SPALL_TEST_DIR) + "/../../prm/");
    SceneRun run ("rc_beam_static", text);
    run.run ();
    const double h = 0.03, d = 0.008, force = 200.;
    const double i_steel = M_PI * std::pow (d, 4) / 64.;
    const double bending = 30e9 * (std::pow (h, 4) / 12. - i_steel) + 210e9 * i_steel;
    // The span between the supports' DEs (their mean x).
    const double span = run.column ("dem: right support")[0] - run.column ("dem: left support")[0];
    const double expected = force * std::pow (span, 3) / (48. * bending);
    // Shear adds F L / (4 kappa G A) = 0.8 % at L/h = 19.3 (Timoshenko, kappa = 5/6).
    const double with_shear = expected + force * span / (4. * 5. / 6. * 12.5e9 * h * h);
    // Once the load is on (7 ms): the static deflection and the first mode's oscillation
    // about it, z = a + b cos(w t) + c sin(w t) fitted by least squares, w scanned.
    const auto t = run.column ("time"), z = run.column ("dem: midspan");
    const SineFit fit = fit_sine (t, z, 7.5e-3, 4e-3, 12e-3);
    const double deflection = -fit.mean;
    // The simply supported first period 2 pi / (pi^2 sqrt(E I / (rho S L^4))).
    const double a_steel = M_PI * d * d / 4., line_mass = 2400. * (h * h - a_steel) + 7850. * a_steel;
    const double period = 2. * M_PI / (M_PI * M_PI * std::sqrt (bending / (line_mass * std::pow (span, 4))));
    std::cout << "RC beam (10 DEs across, span " << span * 1e3 << " mm, surface correction): midspan deflection "
              << deflection * 1e3 << " mm against F L^3 / 48 EI = " << expected * 1e3 << " mm ("
              << (deflection / expected - 1.) * 100. << " %; with shear " << with_shear * 1e3 << " mm, "
              << (deflection / with_shear - 1.) * 100. << " %); oscillation about it of " << fit.amplitude / deflection * 100.
              << " % with a period of " << fit.period * 1e3 << " ms (homogenised " << period * 1e3 << " ms), rms misfit "
              << fit.rms_misfit / deflection * 100. << " %\n";
    EXPECT_NEAR (deflection, expected, 0.03 * expected);
    // The fit holds: one mode is left, whose period is the beam's.
    EXPECT_LT (fit.rms_misfit, 0.005 * deflection);
    EXPECT_NEAR (fit.period, period, 0.06 * period);
  }
} // namespace
