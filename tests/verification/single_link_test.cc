// One cohesive link driven through tension, softening, unloading, compression,
// reloading and rupture by an imposed velocity (MODEL §2.3, [fracture]): at every step
// the force on the DE equals the law replayed on the measured elongations, to 1e-12,
// and the energy dissipated closes the balance with the work of the support.
#include <spall/dem/cohesive_law.h>
#include <spall/base/text.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/strain_rate_effect.h>

#include <gtest/gtest.h>

#include <iostream>

#include <algorithm>
#include <cmath>

#include "scene_runner.h"

namespace
{
  // A row of five lattice DEs with the middle one removed: A-B, bonded, driven (A
  // clamped, B moved along x); C-D, bonded and free, only sets the time step.
  const char *scene = R"(
subsection Simulation
  set End time = 1.3e-3
end
subsection Mesh
  set Upper corner = 0.05, 0.01, 0.01
end
subsection Concrete
  set Young's modulus = 30e9
  set Poisson's ratio = 0.2
end
subsection DEM
  set Zone                    = all minus box 0.02 -1 -1 0.03 1 1
  set Interaction coefficient = 1.05
  set Contacts                = true
  subsection Packing
    set Type   = simple cubic
    set Radius = 0.005
  end
  subsection Cohesive law
    set Tensile strength      = 3e6
    set Cohesion              = 6e6
    set Softening coefficient = 4
  end
  subsection Imposed velocity
    set Region = box -1 -1 -1 0.01 1 1
  end
  subsection Imposed velocity 2
    # out to 2.5e-6 m (2.5 delta_e), back to -1e-6 m, then out to rupture (5 delta_e)
    set Region        = box 0.01 -1 -1 0.02 1 1
    set Velocity      = 0.01, 0, 0
    set Time function = table 0:1, 2.5e-4:1, 2.5001e-4:-1, 6e-4:-1, 6.0001e-4:1
  end
  subsection Probe
    set Name      = A x
    set Region    = box -1 -1 -1 0.01 1 1
    set Quantity  = position
  end
  subsection Probe 2
    set Name      = B x
    set Region    = box 0.01 -1 -1 0.02 1 1
    set Quantity  = position
  end
  subsection Probe 3
    set Name      = B force
    set Region    = box 0.01 -1 -1 0.02 1 1
    set Quantity  = force
  end
end
subsection Output
  set History interval = 0
end
)";

  TEST (SingleLink, ForceFollowsTheLawOnEveryBranch)
  {
    spall::testing::SceneRun run ("single_link", scene);
    run.run ();
    const auto a = run.column ("dem: A x"), b = run.column ("dem: B x"), force = run.column ("dem: B force");
    const double d0 = b[0] - a[0], radius = 0.005;
    const double k_n = spall::dem::MicroMacro{30e9, 0.2}.normal_stiffness (radius, radius, d0);
    const double surface = M_PI * radius * radius;
    spall::dem::CohesiveStrength strength;
    strength.tensile_strength = 3e6;
    strength.softening = 4.;
    const double peak = surface * strength.tensile_strength, elastic_limit = peak / k_n;

    spall::dem::CohesiveState state;
    double widest = 0., narrowest = 0., worst = 0.;
    bool softened = false, unloaded_on_secant = false;
    for (std::size_t row = 0; row < force.size (); ++row)
      {
        const double delta = (b[row] - a[row]) - d0;
        const bool damaged_before = state.max_opening > 0.;
        const double expected = spall::dem::cohesive_normal_force (delta, k_n, surface, strength, state);
        worst = std::max (worst, std::abs (force[row] - expected));
        widest = std::max (widest, delta), narrowest = std::min (narrowest, delta);
        softened |= state.max_opening > 0. && !state.broken;
        unloaded_on_secant |= damaged_before && delta > 0. && delta < state.max_opening;
      }
    std::cout << "peak " << peak << " N at " << elastic_limit << " m; path " << narrowest / elastic_limit
              << " .. " << widest / elastic_limit << " delta_e; worst force error " << worst << " N\n";
    EXPECT_LT (worst, 1e-12 * peak);
    // Every branch was visited: softening, secant, compression, rupture.
    EXPECT_TRUE (softened);
    EXPECT_TRUE (unloaded_on_secant);
    EXPECT_LT (narrowest, -0.5 * elastic_limit);
    EXPECT_TRUE (state.broken);
    EXPECT_GT (widest, 5. * elastic_limit);
    EXPECT_EQ (force.back (), 0.);

    // Energy: the support's work ends in the damage of the link (the triangle
    // ½ S T (1 + zeta) delta_e); the free pair C-D stays at rest.
    const double dissipated = run.column ("dissipated").back ();
    EXPECT_NEAR (dissipated, 0.5 * peak * 5. * elastic_limit, 1e-12 * peak * elastic_limit);
    const double work = run.column ("external work").back ();
    EXPECT_NEAR (work, dissipated, 0.01 * dissipated);
    // All of it is the link's fracture.
    EXPECT_NEAR (run.column ("dissipated: fracture").back (), dissipated, 1e-12 * dissipated);
  }
} // namespace

namespace
{
  /**
   * The single-link scene with B pulled out at a constant speed @p speed [m/s] and the
   * strain-rate effect on, filter cut-off @p cutoff [Hz].
   */
  std::string
  pulled_at (const double speed, const double cutoff, const double end_time)
  {
    using spall::testing::with_entry;
    std::string text = with_entry (scene, "Time function", "constant");
    text = with_entry (text, "Velocity", spall::base::exact_text (speed) + ", 0, 0");
    text = with_entry (text, "End time", spall::base::exact_text (end_time));
    const std::string rate = "  subsection Strain rate effect\n    set Filter frequency = " +
                             spall::base::exact_text (cutoff) + "\n  end\n";
    return text.insert (text.find ("  subsection Imposed velocity\n"), rate);
  }

  /**
   * Replays the law with T and C0 scaled by the dynamic increase factor of the filtered
   * rate, which for a constant rate V / D0 from the first step is V / D0 (1 - (1 - a)^n)
   * after n steps; returns the worst force error and the peak tension.
   */
  std::pair<double, double>
  replay_with_rate (const spall::testing::SceneRun &run, const double speed, const double cutoff)
  {
    const auto a = run.column ("dem: A x"), b = run.column ("dem: B x"), force = run.column ("dem: B force");
    const auto time = run.column ("time");
    const double d0 = b[0] - a[0], radius = 0.005, dt = time[1] - time[0];
    const double k_n = spall::dem::MicroMacro{30e9, 0.2}.normal_stiffness (radius, radius, d0);
    const double surface = M_PI * radius * radius;
    spall::dem::StrainRateEffect effect;
    effect.filter_frequency = cutoff;
    const double weight = effect.filter_weight (dt);
    spall::dem::CohesiveState state;
    double worst = 0., peak = 0., factor = 1.;
    for (std::size_t row = 1; row < force.size (); ++row)
      {
        spall::dem::CohesiveStrength strength;
        strength.tensile_strength = 3e6;
        strength.softening = 4.;
        if (state.max_opening <= 0.) // frozen once the link softens
          factor = effect.tensile_factor (speed / d0 * (1. - std::pow (1. - weight, static_cast<double> (row))));
        strength.tensile_strength *= factor;
        const double delta = (b[row] - a[row]) - d0;
        const double expected = spall::dem::cohesive_normal_force (delta, k_n, surface, strength, state);
        worst = std::max (worst, std::abs (force[row] - expected));
        peak = std::max (peak, -force[row]); // B is pulled back in tension
      }
    return {worst, peak};
  }

  TEST (SingleLink, StrainRateRaisesTheTensileStrength)
  {
    // 1 mm/s on D0 = 1 cm: 0.1 /s, DIF (1e5)^0.033 = 1.462; the filter settles in microseconds.
    const double radius = 0.005, peak_static = M_PI * radius * radius * 3e6;
    spall::testing::SceneRun slow ("single_link_rate_slow", pulled_at (1e-3, 1e5, 2.5e-3));
    slow.run ();
    const auto [worst, peak] = replay_with_rate (slow, 1e-3, 1e5);
    const double dif = spall::dem::StrainRateEffect{}.tensile_factor (0.1);
    std::cout << "0.1/s: peak " << peak / peak_static << " T S (DIF " << dif << "), replay error " << worst << " N\n";
    // The rate is a difference of lengths of 1 cm over one step's 1e-10 m: its round-off
    // (1e-8 relative) reaches the force through the DIF's exponent.
    EXPECT_LT (worst, 1e-9 * peak_static * dif);
    EXPECT_NEAR (peak / peak_static, dif, 2e-3 * dif);
    EXPECT_GT (slow.column ("dem: intact links").back (), 0.); // not broken yet
  }

  TEST (SingleLink, FilteredStrainRateLagsAShock)
  {
    // 0.2 m/s: 20 /s, DIF 4.28; a filter at 20 kHz still lags over the 20 us to the peak,
    // so the peak stays a little below S T DIF (and the replay follows the lag exactly).
    const double radius = 0.005, peak_static = M_PI * radius * radius * 3e6;
    spall::testing::SceneRun fast ("single_link_rate_fast", pulled_at (0.2, 2e4, 6e-5));
    fast.run ();
    const auto [worst, peak] = replay_with_rate (fast, 0.2, 2e4);
    std::cout << "20/s, filtered at 20 kHz: peak " << peak / peak_static << " T S, replay error " << worst
              << " N\n";
    const double dif = spall::dem::StrainRateEffect{}.tensile_factor (20.);
    EXPECT_LT (worst, 1e-9 * peak_static * dif);
    EXPECT_LT (peak, dif * peak_static);
    EXPECT_GT (peak, 0.9 * dif * peak_static);
  }
} // namespace
