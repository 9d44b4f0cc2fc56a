// Tie test ([rebar], thesis §3.4.6, examples/rebar/tie_test.prm): a 50 x 50 x 300 mm
// concrete prism pulled by its Ø10 bar. Before cracking it is as stiff as the
// homogenised section with the bond's compliance (shear lag); the concrete then cracks
// across at a finite number of regularly spaced places, within the Eurocode 2 / fib
// range of spacings; at the end the force is the bar's yield force 400 MPa A = 31.4 kN.
// A tie 1 m long (tie_long_elastic.prm) has a middle where the bond has handed over
// the force: there it is the homogenised section, F = (E_c A_c + E_s A_s) eps.
#include <spall/bond/bond_interaction.h>
#include <spall/dem/dem_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;

  const double prism = 0.3, side = 0.05, bar_diameter = 0.01, free_length = 0.01;

  /**
   * The centres of the transverse cracks: runs of planes x = const where more than half
   * the DE links that cross the plane (at their initial positions) are broken.
   */
  std::vector<double>
  crack_positions (const spall::dem::DemPart &dem)
  {
    const auto &links = dem.links ();
    const auto &x0 = dem.store ().initial_position;
    std::vector<double> cracks;
    double run_start = -1.;
    const double step = 1e-3;
    for (double x = 0.005; x < prism - 0.005; x += step)
      {
        std::size_t crossing = 0, broken = 0;
        for (std::size_t l = 0; l < links.size (); ++l)
          {
            const double a = x0[links.first[l]].x, b = x0[links.second[l]].x;
            if (std::min (a, b) < x && x < std::max (a, b))
              {
                ++crossing;
                broken += links.state[l] == spall::dem::LinkState::broken ? 1 : 0;
              }
          }
        const bool cracked = crossing > 0 && 2 * broken > crossing;
        if (cracked && run_start < 0.)
          run_start = x;
        if (!cracked && run_start >= 0.)
          {
            cracks.push_back (0.5 * (run_start + x - step));
            run_start = -1.;
          }
      }
    return cracks;
  }

  TEST (TieTest, StiffnessCracksAndYieldPlateau)
  {
    SceneRun run ("tie_test", read_scene ("../../examples/rebar/tie_test.prm"));
    run.run ();
    const auto force = run.column ("bars: Imposed velocity 2 reaction x");
    const auto left = run.column ("bars: left end"), right = run.column ("bars: right end");
    const double bar_area = M_PI * bar_diameter * bar_diameter / 4., concrete_area = side * side - bar_area;
    const double e_c = 30e9, e_s = 210e9, yield_force = 400e6 * bar_area;

    // Stiffness before the first crack: the slope of F against the bar ends' separation
    // up to half the peak of that phase, against the homogenised prism and the free bar ends.
    std::size_t peak = 0;
    while (peak + 1 < force.size () && force[peak + 1] >= force[peak])
      ++peak;
    double sum_fu = 0., sum_uu = 0.;
    for (std::size_t k = 0; k <= peak; ++k)
      if (force[k] < 0.5 * force[peak])
        {
          const double u = right[k] - left[k];
          sum_fu += force[k] * u;
          sum_uu += u * u;
        }
    const double stiffness = sum_fu / sum_uu;
    const double ea_s = e_s * bar_area, ea_c = e_c * concrete_area;
    const double homogenised = 1. / (prism / (ea_s + ea_c) + 2. * free_length / ea_s);
    // The bond is not perfect: the bar hands its force to the concrete over a transfer
    // length 1/beta, beta² = k (1/E_s A_s + 1/E_c A_c), k = K_S per unit length of bar
    // = (tau_1 / u_1) pi d (the elastic slope of the bond-slip law on the bar's surface).
    // Shear lag gives the bar's elongation F / E_s A_s (L - a (L - (2/beta) tanh(beta L/2))),
    // a = E_c A_c / (E_s A_s + E_c A_c): the reference here; perfect bond (beta -> inf)
    // is the homogenised prism.
    const auto &bond = run.scene->find_part<spall::bond::BondInteraction> ();
    const double k = bond.tangential_slope () * M_PI * bar_diameter;
    const double beta = std::sqrt (k * (1. / ea_s + 1. / ea_c)), a = ea_c / (ea_s + ea_c);
    const double shear_lag =
      1. / ((prism - a * (prism - 2. / beta * std::tanh (0.5 * beta * prism))) / ea_s + 2. * free_length / ea_s);

    // Cracks and their spacing against the estimates for this section (cover c = 20 mm,
    // rho = A_s / A_c): Eurocode 2 s_r,max = 3.4 c + 0.425 k1 k2 phi / rho (k1 = 0.8,
    // k2 = 1), fib MC2010 s_r,max = 2 (c + phi f_ctm / (4 tau_bms rho)), tau_bms = 1.8 f_ctm;
    // mean spacings lie between half and all of s_r,max.
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    const std::vector<double> cracks = crack_positions (dem);
    const double cover = 0.5 * side - 0.5 * bar_diameter, rho = bar_area / concrete_area;
    const double ec2 = 3.4 * cover + 0.425 * 0.8 * bar_diameter / rho;
    const double fib = 2. * (cover + bar_diameter / (4. * 1.8 * rho));
    double mean_spacing = 0.;
    if (cracks.size () > 1)
      mean_spacing = (cracks.back () - cracks.front ()) / static_cast<double> (cracks.size () - 1);

    // The final force: the mean over the last fifth of the run.
    double plateau = 0.;
    const std::size_t from = force.size () * 4 / 5;
    for (std::size_t k = from; k < force.size (); ++k)
      plateau += force[k] / static_cast<double> (force.size () - from);

    std::cout << "tie test: stiffness " << stiffness << " N/m (shear lag " << shear_lag << ", "
              << (stiffness / shear_lag - 1.) * 100. << " %; perfect bond, the homogenised prism: " << homogenised
              << "); first crack at " << force[peak] << " N; "
              << cracks.size () << " cracks at";
    for (const double x : cracks)
      std::cout << " " << x * 1e3;
    std::cout << " mm, mean spacing " << mean_spacing * 1e3 << " mm (range " << 0.5 * std::min (ec2, fib) * 1e3
              << " .. " << std::max (ec2, fib) * 1e3 << " mm); final force " << plateau << " N (yield "
              << yield_force << " N, " << (plateau / yield_force - 1.) * 100. << " %)\n";
    EXPECT_NEAR (stiffness, shear_lag, 0.05 * shear_lag);
    EXPECT_GE (cracks.size (), 2u);
    EXPECT_LE (cracks.size (), 6u);
    // Regularly spaced: no gap between neighbouring cracks twice another.
    double widest = 0., narrowest = 1e300;
    for (std::size_t c = 1; c < cracks.size (); ++c)
      {
        widest = std::max (widest, cracks[c] - cracks[c - 1]);
        narrowest = std::min (narrowest, cracks[c] - cracks[c - 1]);
      }
    EXPECT_LT (widest, 2. * narrowest);
    EXPECT_GE (mean_spacing, 0.5 * std::min (ec2, fib));
    EXPECT_LE (mean_spacing, std::max (ec2, fib));
    EXPECT_NEAR (plateau, yield_force, 0.03 * yield_force);
  }

  /** Least-squares slope through the origin of @p y against @p x, over samples from @p first on. */
  double
  slope (const std::vector<double> &y, const std::vector<double> &x, const std::size_t first)
  {
    double xy = 0., xx = 0.;
    for (std::size_t k = first; k < x.size (); ++k)
      {
        xy += x[k] * y[k];
        xx += x[k] * x[k];
      }
    return xy / xx;
  }

  TEST (TieTest, HomogenisedStiffnessWhereTheBondHasTransferredTheForce)
  {
    // The end-to-end stiffness above cannot be the homogenised E A / L for any bond: near
    // the ends the bar carries the force alone, over the transfer length (68 mm for the
    // fib law's first slope) and over the spread of the force into the section. In the
    // middle of a tie long enough (the bar's excess force falls as 1/cosh(beta L/2):
    // 0.1 % at 1 m) bar and concrete strain together, and the gauge length L_g there has
    // the homogenised stiffness (E_c A_c + E_s A_s) / L_g. Gauges: two 10 mm bands of
    // DEs 100 mm apart for the concrete (an extensometer), two bar nodes for the steel.
    SceneRun run ("tie_long_elastic", read_scene ("tie_long_elastic.prm"));
    run.run ();
    const auto time = run.column ("time");
    const auto pull_right = run.column ("bars: Imposed velocity 2 reaction x");
    const auto pull_left = run.column ("bars: Imposed velocity reaction x");
    const auto band_left = run.column ("dem: gauge left"), band_right = run.column ("dem: gauge right");
    const auto node_left = run.column ("bars: node left"), node_right = run.column ("bars: node right");
    const double gauge = run.column ("dem: gauge right at")[0] - run.column ("dem: gauge left at")[0];
    std::vector<double> force (time.size ()), concrete (time.size ()), steel (time.size ());
    for (std::size_t k = 0; k < time.size (); ++k)
      {
        force[k] = 0.5 * (pull_right[k] - pull_left[k]);
        concrete[k] = (band_right[k] - band_left[k]) / gauge;
        steel[k] = (node_right[k] - node_left[k]) / 0.1;
      }
    // After the 0.5 ms ramp of the end velocities (1.7 wave transits of the tie).
    const std::size_t first = static_cast<std::size_t> (std::lower_bound (time.begin (), time.end (), 0.5e-3) -
                                                        time.begin ());
    const double bar_area = M_PI * bar_diameter * bar_diameter / 4.;
    const double homogenised = 210e9 * bar_area + 30e9 * (side * side - bar_area);
    const double by_concrete = slope (force, concrete, first), by_steel = slope (force, steel, first);
    const double strain_ratio = slope (steel, concrete, first);
    std::cout << "long tie: F / eps over the middle 100 mm: concrete gauge " << by_concrete << " N ("
              << (by_concrete / homogenised - 1.) * 100. << " %), bar " << by_steel << " N ("
              << (by_steel / homogenised - 1.) * 100. << " %) against E_c A_c + E_s A_s = " << homogenised
              << " N; bar over concrete strain " << strain_ratio << "; the DE concrete's modulus there "
              << (by_concrete - 210e9 * bar_area * strain_ratio) / (30e9 * (side * side - bar_area)) * 30.
              << " GPa\n";
    EXPECT_NEAR (by_concrete, homogenised, 0.05 * homogenised);
    EXPECT_NEAR (by_steel, homogenised, 0.05 * homogenised);
    EXPECT_NEAR (strain_ratio, 1., 0.03);
  }
} // namespace
