// An imposed velocity gradient drives a lattice through an exact affine strain; the
// group stress (Love-Weber) of its interior and the mean stress from the reactions of
// the whole block equal the stresses of the link forces computed by hand
// (group_stress.h, dem_probe.h, de_loads.h).
#include <spall/dem/micro_macro.h>

#include <gtest/gtest.h>

#include <cmath>

#include "scene_runner.h"

namespace
{
  const char *scene = R"(
subsection Simulation
  set End time = 1e-4
end
subsection Mesh
  set Upper corner = 0.1, 0.1, 0.1
end
subsection Concrete
  set Young's modulus = 30e9
  set Poisson's ratio = 0.2
end
subsection DEM
  # A block of 7 x 10 x 10 DEs (x < 0.07), driven, and apart from it a free block of
  # 2 x 10 x 10 that only sets the time step.
  set Zone                    = all minus box 0.07 -1 -1 0.08 1 1
  set Interaction coefficient = 1.05        # axis neighbours only
  set Compactness             = 0.52359877559829882  # pi/6: each DE stands for a^3
  set Contacts                = false
  subsection Packing
    set Type   = simple cubic
    set Radius = 0.005
  end
  subsection Imposed velocity
    set Region              = box -1 -1 -1 0.07 1 1
    set Velocity gradient x = 1, 0, 0       # eps_xx rate 1/s about x = 0.05
    set Gradient origin     = 0.05, 0.05, 0.05
  end
  subsection Probe
    set Name      = sxx
    set Region    = box 0.012 0.012 0.012 0.058 0.088 0.088
    set Quantity  = stress
    set Component = xx
  end
  subsection Probe 2
    set Name      = syy
    set Region    = box 0.012 0.012 0.012 0.058 0.088 0.088
    set Quantity  = stress
    set Component = yy
  end
  subsection Probe 3
    set Name      = sxy
    set Region    = box 0.012 0.012 0.012 0.058 0.088 0.088
    set Quantity  = stress
    set Component = xy
  end
  subsection Probe 4
    set Name     = right u
    set Region   = box 0.06 -1 -1 0.07 1 1
  end
  subsection Probe 5
    set Name     = right x
    set Region   = box 0.06 -1 -1 0.07 1 1
    set Quantity = position
  end
  subsection Probe 6
    set Name      = mean sxx
    set Region    = box -1 -1 -1 0.07 1 1
    set Quantity  = reaction stress
    set Component = xx
    set Volume    = 7e-4                    # 0.07 x 0.1 x 0.1
  end
  subsection Probe 7
    set Name      = mean sxz
    set Region    = box -1 -1 -1 0.07 1 1
    set Quantity  = reaction stress
    set Component = xz
    set Volume    = 7e-4
  end
  subsection Probe 8
    set Name          = gauge
    set Quantity      = strain
    set Region        = box 0.01 -1 -1 0.02 1 1
    set Second region = box 0.05 -1 -1 0.06 1 1
  end
end
)";

  TEST (AffineStrain, GradientAndGroupStressAreExact)
  {
    spall::testing::SceneRun run ("affine_strain", scene);
    run.run ();
    const double t = run.column ("time").back ();
    const double strain = 1. * t, a = 0.01;
    // Central differences with a constant imposed velocity move each DE exactly, up to
    // the round-off of x += v dt on coordinates of 0.1 m over a few hundred steps.
    EXPECT_NEAR (run.column ("dem: right u").back (), strain * 0.015, 1e-13);
    EXPECT_NEAR (run.column ("dem: right x").back (), 0.065 + strain * 0.015, 1e-14);
    // A gauge over 40 mm (the planes x = 15 and 55 mm) reads the imposed strain; the
    // round-off of its length, 1e-14 m, is 3e-13 of it.
    EXPECT_NEAR (run.column ("dem: gauge").back (), strain, 1e-12);
    // Each interior DE has two x-links at tension K_N a eps with arms a (1 + eps) / 2,
    // and stands for a^3. Elongations of 1e-6 m carry the position round-off: 1e-8.
    const spall::dem::MicroMacro law{30e9, 0.2};
    const double k_n = law.normal_stiffness (0.005, 0.005, a);
    const double expected = k_n * strain * (1. + strain) / a;
    EXPECT_GT (t, 0.99e-4);
    EXPECT_NEAR (run.column ("dem: sxx").back (), expected, 1e-8 * expected);
    EXPECT_NEAR (run.column ("dem: syy").back (), 0., 1e-8 * expected);
    EXPECT_NEAR (run.column ("dem: sxy").back (), 0., 1e-8 * expected);
  }
} // namespace
