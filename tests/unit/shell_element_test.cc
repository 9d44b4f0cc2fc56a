// The Belytschko–Lin–Tsay element on its own (fem/shell_element.h): the membrane patch
// test on distorted cells, no strain from rigid motions, the stored energy against the
// work of the forces, a symmetric stiffness, and the critical step against the plate's
// membrane bound.
#include <spall/fem/shell_element.h>
#include <spall/fem/shell_plasticity.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
  using spall::base::Vec3;
  using spall::fem::ShellCellState;
  using spall::fem::ShellNodeForces;
  using spall::fem::ShellNodeMotion;
  using spall::fem::ShellSection;

  ShellSection
  steel (const double thickness)
  {
    ShellSection s;
    s.density = 7850.;
    s.youngs_modulus = 210e9;
    s.poisson_ratio = 0.3;
    s.thickness = thickness;
    return s;
  }

  ShellCellState
  fresh (const ShellSection &s)
  {
    ShellCellState state;
    state.thickness = s.thickness;
    return state;
  }

  TEST (ShellElement, MembranePatchOfDistortedCellsGivesTheUniformStressAndBalancedInnerNode)
  {
    // Four distorted cells around the inner node 4 of a 3 × 3 patch in a tilted plane,
    // a linear velocity field v = L x: every cell takes the stress C sym(L) dt, and the
    // inner node's forces cancel.
    const Vec3 e1{0.8, 0.6, 0.}, e2{-0.36, 0.48, 0.8};
    const double xy[9][2] = {{0., 0.}, {1., 0.}, {2., 0.}, {0., 1.}, {1.1, 0.9}, {2., 1.2}, {0., 2.}, {0.8, 2.}, {2., 2.}};
    std::array<Vec3, 9> node;
    for (unsigned int i = 0; i < 9; ++i)
      node[i] = xy[i][0] * e1 + xy[i][1] * e2;
    const double l11 = 1e-3, l12 = 4e-4, l21 = -2e-4, l22 = -6e-4, dt = 1e-3;
    auto velocity = [&] (const Vec3 &x) {
      const double a = dot (x, e1), b = dot (x, e2);
      return (l11 * a + l12 * b) * e1 + (l21 * a + l22 * b) * e2;
    };
    const unsigned int quad[4][4] = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}, {4, 5, 8, 7}};
    const ShellSection s = steel (0.01);
    const double c11 = s.youngs_modulus / (1. - 0.09), c12 = 0.3 * c11, g = s.shear_modulus ();
    Vec3 inner;
    for (const auto &q : quad)
      {
        ShellNodeMotion motion;
        for (unsigned int k = 0; k < 4; ++k)
          {
            motion.position[k] = node[q[k]];
            motion.velocity[k] = velocity (node[q[k]]);
          }
        ShellCellState state = fresh (s);
        ShellNodeForces f;
        spall::fem::shell_internal_forces (s, motion, dt, state, f);
        // The cell's frame has e1 along its first edge: compare invariants of the stress.
        const spall::fem::ShellFrame frame (motion.position);
        const double c = dot (frame.e1, e1), sn = dot (frame.e1, e2);
        // sym(L) in the cell's axes.
        const double sxx = l11 * c * c + (l12 + l21) * c * sn + l22 * sn * sn,
                     syy = l11 * sn * sn - (l12 + l21) * c * sn + l22 * c * c,
                     sxy2 = 2. * (l22 - l11) * c * sn + (l12 + l21) * (c * c - sn * sn);
        for (unsigned int p = 0; p < s.n_points; ++p)
          {
            EXPECT_NEAR (state.stress[p][0], dt * (c11 * sxx + c12 * syy), 1e-9 * c11 * dt * l11);
            EXPECT_NEAR (state.stress[p][1], dt * (c12 * sxx + c11 * syy), 1e-9 * c11 * dt * l11);
            EXPECT_NEAR (state.stress[p][2], dt * g * sxy2, 1e-9 * c11 * dt * l11);
          }
        for (unsigned int k = 0; k < 4; ++k)
          if (q[k] == 4)
            inner += f.force[k];
      }
    const double scale = c11 * dt * l11 * s.thickness;
    std::cout << "inner node's force " << norm (inner) / scale << " of the cells' membrane force\n";
    EXPECT_LT (norm (inner), 1e-10 * scale);
  }

  TEST (ShellElement, RigidMotionsStrainNothing)
  {
    const ShellSection s = steel (0.02);
    ShellNodeMotion motion;
    motion.position = {Vec3{0., 0., 0.}, Vec3{1., 0.1, 0.}, Vec3{1.2, 1., 0.05}, Vec3{-0.1, 0.9, 0.05}};
    const Vec3 translation{3., -1., 2.}, spin{0.4, -0.7, 1.3};
    for (unsigned int k = 0; k < 4; ++k)
      {
        motion.velocity[k] = translation + cross (spin, motion.position[k]);
        motion.angular_velocity[k] = spin;
      }
    ShellCellState state = fresh (s);
    ShellNodeForces f;
    spall::fem::shell_internal_forces (s, motion, 1e-3, state, f);
    // A rigid spin of a warped cell moves its corners off the flat frame: the
    // velocity strains are zero to the warp's order only.
    double largest = 0.;
    for (unsigned int k = 0; k < 4; ++k)
      largest = std::max ({largest, norm (f.force[k]), norm (f.moment[k])});
    ShellCellState flat_state = fresh (s);
    for (unsigned int k = 0; k < 4; ++k)
      motion.position[k].z = 0.;
    for (unsigned int k = 0; k < 4; ++k)
      motion.velocity[k] = translation + cross (spin, motion.position[k]);
    spall::fem::shell_internal_forces (s, motion, 1e-3, flat_state, f);
    double flat = 0.;
    for (unsigned int k = 0; k < 4; ++k)
      flat = std::max ({flat, norm (f.force[k]), norm (f.moment[k])});
    const double scale = s.youngs_modulus * s.thickness * 1e-3 * norm (spin);
    std::cout << "rigid motion: forces " << flat / scale << " (flat cell), " << largest / scale << " (warped)\n";
    EXPECT_LT (flat, 1e-12 * scale);
  }

  TEST (ShellElement, StoredEnergyIsTheWorkOfTheForcesAndTheStiffnessIsSymmetric)
  {
    // From a zero state the element is linear: one increment stores ½ f·(v dt), springs
    // of the hourglass control included, and K = ∂f/∂(v dt) is symmetric.
    ShellSection s = steel (0.05);
    s.hourglass = 0.1;
    ShellNodeMotion motion;
    motion.position = {Vec3{0., 0., 0.}, Vec3{0.9, -0.1, 0.}, Vec3{1.1, 1., 0.}, Vec3{0.1, 0.8, 0.}};
    std::mt19937 random (7);
    std::uniform_real_distribution<double> uniform (-1., 1.);
    for (unsigned int k = 0; k < 4; ++k)
      for (unsigned int d = 0; d < 3; ++d)
        {
          motion.velocity[k][d] = uniform (random);
          motion.angular_velocity[k][d] = uniform (random);
        }
    const double dt = 1e-6;
    ShellCellState state = fresh (s);
    ShellNodeForces f;
    spall::fem::shell_internal_forces (s, motion, dt, state, f);
    double work = 0.;
    for (unsigned int k = 0; k < 4; ++k)
      work += 0.5 * dt * (dot (f.force[k], motion.velocity[k]) + dot (f.moment[k], motion.angular_velocity[k]));
    state.thickness = s.thickness; // the energy of the state the forces came from
    const auto energy = spall::fem::shell_cell_energy (s, state, motion.position);
    std::cout << "energy " << energy.elastic << " + hourglass " << energy.hourglass << " against work " << work << "\n";
    EXPECT_GT (energy.hourglass, 0.);
    EXPECT_NEAR (energy.elastic + energy.hourglass, work, 1e-12 * work);

    double k[24][24];
    for (unsigned int j = 0; j < 24; ++j)
      {
        ShellNodeMotion unit;
        unit.position = motion.position;
        (j % 6 < 3 ? unit.velocity : unit.angular_velocity)[j / 6][j % 3] = 1.;
        ShellCellState zero = fresh (s);
        spall::fem::shell_internal_forces (s, unit, 1., zero, f);
        for (unsigned int i = 0; i < 24; ++i)
          k[i][j] = (i % 6 < 3 ? f.force : f.moment)[i / 6][i % 3];
      }
    double largest = 0., asymmetry = 0.;
    for (unsigned int i = 0; i < 24; ++i)
      for (unsigned int j = 0; j < 24; ++j)
        {
          largest = std::max (largest, std::abs (k[i][j]));
          asymmetry = std::max (asymmetry, std::abs (k[i][j] - k[j][i]));
        }
    EXPECT_LT (asymmetry, 1e-12 * largest);
  }

  TEST (ShellElement, CriticalStepOfASquareIsNearTheMembraneBound)
  {
    // A square of side h: the membrane's highest mode with lumped masses has ω = 2 c √2 / h
    // at most (the dilatation of a 1-point quadrilateral, c² = E / ρ(1 − ν²)); the
    // hourglass springs (r = 0.05) and the scaled rotational inertia stay below it.
    const double h = 0.1;
    const ShellSection s = steel (0.01);
    const std::array<Vec3, 4> square{{Vec3{0., 0., 0.}, Vec3{h, 0., 0.}, Vec3{h, h, 0.}, Vec3{0., h, 0.}}};
    const double dt = spall::fem::shell_critical_step (s, square);
    const double c = std::sqrt (s.youngs_modulus / (s.density * (1. - 0.09)));
    std::cout << "square of " << h << " m: critical step " << dt << " s, h / c = " << h / c << " s\n";
    EXPECT_GT (dt, h / (std::sqrt (2.) * c) * (1. - 1e-9));
    EXPECT_LT (dt, h / c);
  }
} // namespace

namespace
{
  TEST (ShellElement, TransverseHourglassResistsTheWPatternAndSparesTheTwist)
  {
    // w = c x y with θ = ∇w (θ_x = ∂w/∂y, θ_y = −∂w/∂x) is a plate's twist, which the
    // centre's curvatures hold: the mid-edge shear jumps vanish. The same w with no
    // rotation is the hourglass pattern: its energy is that of its linear shear,
    // κ G t A |∇ξ|² s² / 24 per direction.
    const double a = 0.4, b = 0.25, c = 0.01, dt = 1e-3;
    ShellSection s = steel (0.01);
    s.hourglass = 0.;
    s.drilling = 0.;
    ShellNodeMotion motion;
    motion.position = {Vec3{-a / 2, -b / 2, 0.}, Vec3{a / 2, -b / 2, 0.}, Vec3{a / 2, b / 2, 0.}, Vec3{-a / 2, b / 2, 0.}};
    for (unsigned int k = 0; k < 4; ++k)
      {
        const Vec3 &x = motion.position[k];
        motion.velocity[k] = {0., 0., c * x.x * x.y};
        motion.angular_velocity[k] = {c * x.x, -c * x.y, 0.};
      }
    ShellCellState twist = fresh (s);
    ShellNodeForces f;
    spall::fem::shell_internal_forces (s, motion, dt, twist, f);
    const double scale = ShellSection::shear_factor * s.shear_modulus () * s.thickness * c * a * b * dt;
    EXPECT_LT (std::abs (twist.hourglass[4]), 1e-14 * scale);
    EXPECT_LT (std::abs (twist.hourglass[5]), 1e-14 * scale);
    const double curvature_energy = spall::fem::shell_cell_energy (s, twist, motion.position).elastic;
    EXPECT_GT (curvature_energy, 0.);

    for (unsigned int k = 0; k < 4; ++k)
      motion.angular_velocity[k] = Vec3{};
    ShellCellState pattern = fresh (s);
    spall::fem::shell_internal_forces (s, motion, dt, pattern, f);
    // s_ξ = ½ Σ h_I w_I = ½ c a b over the step, |∇ξ|² = 4 / a², and alike for η.
    const double jump = 0.5 * c * a * b * dt, shear = ShellSection::shear_factor * s.shear_modulus () * s.thickness * a * b;
    const double expected = shear * (4. / (a * a) + 4. / (b * b)) * jump * jump / 24.;
    // The centre's strains see none of it: all of it is the shear's linear part, elastic.
    for (const auto &sigma : pattern.stress)
      for (const double component : sigma)
        EXPECT_LT (std::abs (component), 1e-12 * s.youngs_modulus * c * a * dt);
    const auto energy = spall::fem::shell_cell_energy (s, pattern, motion.position);
    EXPECT_NEAR (energy.elastic, expected, 1e-12 * expected);
    EXPECT_EQ (energy.hourglass, 0.) << "no hourglass control nor drilling springs here";
  }
} // namespace

namespace
{
  double
  von_mises (const std::array<double, 5> &s)
  {
    return std::sqrt (s[0] * s[0] + s[1] * s[1] - s[0] * s[1] + 3. * (s[2] * s[2] + s[3] * s[3] + s[4] * s[4]));
  }

  TEST (ShellPlasticity, PlaneStressReturnLandsOnTheHardenedYieldSurface)
  {
    // Trial stresses far outside, each component: the returned one has q = sigma_y of the
    // new plastic strain (with the Cowper-Symonds factor at its rate), the work is
    // q times the plastic strain, and the returned state is elastic.
    ShellSection s = steel (0.01);
    s.yield_stress = 250e6;
    s.hardening_modulus = 1e9;
    for (const double d : {0., 40.4})
      {
        s.cowper_symonds_d = d;
        const double rate = 100., factor = d > 0. ? 1. + std::pow (rate / d, 1. / 5.) : 1.;
        std::array<double, 5> sigma{{600e6, -150e6, 200e6, 30e6, -20e6}};
        double plastic = 0.01;
        const auto step = spall::fem::plane_stress_return (s, rate, plastic, sigma);
        const double yield = (250e6 + 1e9 * plastic) * factor;
        std::cout << "returned to " << von_mises (sigma) << " Pa against " << yield << " Pa, plastic strain +"
                  << step.plastic_strain << "\n";
        EXPECT_NEAR (von_mises (sigma), yield, 1e-9 * yield);
        EXPECT_GT (step.plastic_strain, 0.);
        EXPECT_NEAR (step.work, von_mises (sigma) * step.plastic_strain, 1e-12 * step.work);
        double again = plastic;
        const auto none = spall::fem::plane_stress_return (s, rate, again, sigma);
        EXPECT_LT (none.plastic_strain, 1e-12 * step.plastic_strain);
        EXPECT_NEAR (again, plastic, 1e-12 * plastic);
      }
  }
} // namespace
