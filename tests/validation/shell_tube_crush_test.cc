// A steel tube crushed axially by a rigid mass ([shell], [impact], SHELLS.md A3): its
// mean crushing force against Abramowicz-Jones', its fold length against Alexander's,
// the hourglass springs' share, its folds lying on each other through the self-contact.
// Five minutes on one core: label validation, started first beside the short tests.
#include <spall/fem/shell_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <vector>

#include "../verification/scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;

  /** ∫ F dδ / δ over the platen's stroke δ (trapezoids over the history's rows). */
  double
  mean_crushing_force (const SceneRun &run, double &stroke)
  {
    const auto z = run.column ("rigid: Rigid body z"), force = run.column ("contact: Contact force z");
    double work = 0.;
    for (std::size_t k = 1; k < z.size (); ++k)
      work += 0.5 * (force[k] + force[k - 1]) * (z[k - 1] - z[k]);
    stroke = z.front () - z.back ();
    return work / stroke;
  }

  /**
   * The half wavelength H of the folds: the median distance, in the tube's reference
   * length, from an outer crest of a fold to the next inner one or back (the rings of
   * nodes gone furthest out and in, each ring's radius the mean of its nodes'), between
   * neighbouring extremes of the radius that have both folded (off the radius by more
   * than 3 %). The median: the folds at the ends are held by the platen and the clamp.
   * @p n_folds gets the number of half waves.
   */
  double
  fold_length (spall::fem::ShellPart &shell, const double radius, unsigned int &n_folds)
  {
    const auto &u = shell.displacement_vector ();
    std::map<std::array<double, 3>, std::array<double, 2>> at_node; // reference position: displaced x, y
    for (std::size_t i = 0; i < shell.owned_nodes ().size (); ++i)
      {
        const auto &x = shell.owned_nodes ()[i];
        const unsigned int c = shell.owned_components ()[i];
        if (c < 2)
          at_node[{{x.x, x.y, x.z}}][c] = (c == 0 ? x.x : x.y) + u.local_element (i);
      }
    std::map<long, std::pair<double, unsigned int>> radius_at; // reference z in micrometres: Σ r, count
    for (const auto &[x, xy] : at_node)
      {
        auto &r = radius_at[std::lround (x[2] * 1e6)];
        r.first += std::hypot (xy[0], xy[1]);
        r.second += 1;
      }
    std::vector<std::pair<double, double>> profile;
    for (const auto &[z, r] : radius_at)
      profile.emplace_back (1e-6 * static_cast<double> (z), r.first / r.second);
    // The extremes: z, +1 (out) or -1 (in), and whether folded.
    struct Extreme
    {
      double z;
      int side;
      bool folded;
    };
    std::vector<Extreme> extremes;
    for (std::size_t k = 1; k + 1 < profile.size (); ++k)
      {
        const double r = profile[k].second, below = profile[k - 1].second, above = profile[k + 1].second;
        const bool folded = std::abs (r - radius) > 0.03 * radius;
        if (r >= below && r > above)
          extremes.push_back ({profile[k].first, 1, folded});
        else if (r <= below && r < above)
          extremes.push_back ({profile[k].first, -1, folded});
      }
    std::vector<double> half_waves;
    for (std::size_t k = 1; k < extremes.size (); ++k)
      if (extremes[k].folded && extremes[k - 1].folded && extremes[k].side != extremes[k - 1].side)
        half_waves.push_back (extremes[k].z - extremes[k - 1].z);
    n_folds = static_cast<unsigned int> (half_waves.size ());
    if (half_waves.empty ())
      return 0.;
    std::sort (half_waves.begin (), half_waves.end ());
    const std::size_t middle = half_waves.size () / 2;
    return half_waves.size () % 2 ? half_waves[middle] : 0.5 * (half_waves[middle - 1] + half_waves[middle]);
  }

  TEST (ShellContact, TubeCrushedByAMassFoldsAsAbramowiczJonesAndAlexander)
  {
    SceneRun run ("shell_tube_crush", read_scene ("shell_tube_crush.prm"));
    run.run ();
    const double sigma_0 = 300e6, R = 0.02, h = 0.0015, M_0 = sigma_0 * h * h / 4.;
    const double abramowicz_jones =
      M_0 * (25.23 * std::sqrt (2. * R / h) + 15.09) / (0.86 - 0.568 * std::sqrt (h / (2. * R)));
    const double alexander = 1.347 * std::sqrt (R * h);
    double stroke = 0.;
    const double mean = mean_crushing_force (run, stroke);
    unsigned int half_waves = 0;
    const double fold = fold_length (run.scene->find_part<spall::fem::ShellPart> (), R, half_waves);
    // The springs' share of the internal energy (stored and plastic work), at its largest
    // once the tube has taken a percent of what it ends with.
    const auto hourglass_energy = run.column ("shell: hourglass energy"), elastic = run.column ("elastic"),
               plastic = run.column ("dissipated: plasticity"), error = run.column ("energy balance error");
    const double internal = elastic.back () + plastic.back ();
    double hourglass = 0., worst_error = 0.;
    for (std::size_t row = 0; row < elastic.size (); ++row)
      {
        if (elastic[row] + plastic[row] > 0.01 * internal)
          hourglass = std::max (hourglass, hourglass_energy[row] / (elastic[row] + plastic[row]));
        worst_error = std::max (worst_error, std::abs (error[row]));
      }
    const auto overlap = run.column ("contact: Contact 2 penetration"), folds = run.column ("contact: Contact 2 contacts");
    const double deepest = *std::max_element (overlap.begin (), overlap.end ());
    std::cout << "tube crushed by " << stroke * 1e3 << " mm: mean force " << mean << " N against Abramowicz-Jones' "
              << abramowicz_jones << "; fold " << fold * 1e3 << " mm (" << half_waves << " half waves) against Alexander's "
              << alexander * 1e3 << " mm; hourglass " << hourglass << " of the internal energy at most; energy error "
              << worst_error / plastic.back () << " of the plastic work; folds in "
              << "contact at " << *std::max_element (folds.begin (), folds.end ()) << " nodes, deepest "
              << deepest / h << " of the thickness\n";
    EXPECT_GT (stroke, 0.03);
    EXPECT_NEAR (mean, abramowicz_jones, 0.2 * abramowicz_jones);
    EXPECT_GE (half_waves, 2u);
    EXPECT_NEAR (fold, alexander, 0.2 * alexander);
    EXPECT_LT (hourglass, 0.1);
    // Measured 6.9 % (84 J of 1212 J, 0.34 % of the run's 25 kJ): half of it in one
    // event at 2.78 ms, when the top ring leaves the platen and plastic work appears
    // that no force did (shell.md, "A tube crushed by a rigid mass"): not understood yet.
    EXPECT_LT (worst_error, 0.1 * plastic.back ());
    EXPECT_GT (*std::max_element (folds.begin (), folds.end ()), 0.) << "the folds touch";
    EXPECT_LT (deepest, 0.1 * h) << "and do not pass through each other";
  }

} // namespace
