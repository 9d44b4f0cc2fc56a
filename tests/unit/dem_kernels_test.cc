// Neighbour grid, micro–macro relations, per-link critical step and stiffness action.
#include <spall/dem/cell_grid.h>
#include <spall/dem/cohesive_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/test_packings.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace
{
  using namespace spall::dem;

  TEST (CellGrid, FindsEveryPairWithinTheCellSize)
  {
    std::mt19937_64 random (1);
    std::uniform_real_distribution<double> unit (0., 1.);
    std::vector<Vec3> x (800);
    for (auto &p : x)
      p = {unit (random), unit (random), 0.3 * unit (random)};
    const double h = 0.07;
    CellGrid grid;
    grid.build (x, x.size (), h);
    std::set<std::pair<std::size_t, std::size_t>> found;
    grid.for_each_candidate_pair ([&] (std::size_t i, std::size_t j) {
      EXPECT_LT (i, j);
      if (norm (x[i] - x[j]) <= h)
        found.insert ({i, j});
    });
    std::size_t expected = 0;
    for (std::size_t i = 0; i < x.size (); ++i)
      for (std::size_t j = i + 1; j < x.size (); ++j)
        if (norm (x[i] - x[j]) <= h)
          {
            ++expected;
            EXPECT_TRUE (found.count ({i, j})) << i << " " << j;
          }
    EXPECT_EQ (found.size (), expected);
  }

  TEST (CohesiveLinks, CountedPartnersAreTheLinksCreateMakes)
  {
    // A random loose assembly with isolated DEs: the count without storing links
    // (the set-up's check of the whole zone, [mpi]) gives create()'s links per DE.
    std::mt19937_64 random (3);
    std::uniform_real_distribution<double> unit (0., 1.), radius (0.01, 0.03);
    ParticleStore p;
    for (std::uint64_t k = 0; k < 600; ++k)
      p.add (k, {unit (random), unit (random), 0.4 * unit (random)}, radius (random));
    const double lambda = 1.4;
    const std::vector<std::uint32_t> partners = CohesiveLinks::count_partners (p, lambda);
    CohesiveLinks links;
    links.create (p, lambda, MicroMacro ());
    std::size_t isolated = 0, total = 0;
    for (std::size_t i = 0; i < p.size (); ++i)
      {
        EXPECT_EQ (partners[i], p.n_initial_links[i]) << "DE " << i;
        isolated += partners[i] == 0 ? 1 : 0;
        total += partners[i];
      }
    EXPECT_EQ (total, 2 * links.size ());
    EXPECT_GT (isolated, 0u);
    EXPECT_GT (links.size (), 100u);
  }

  TEST (CohesiveLinks, HoldTheMemoryTheirLinksNeedAndNoMore)
  {
    // [perf]: the per-link arrays sized to the links, not to where push_back's doubling
    // left them; a scene without coupling keeps no weights.
    std::mt19937_64 random (5);
    std::uniform_real_distribution<double> unit (0., 1.);
    ParticleStore p;
    for (std::uint64_t k = 0; k < 3000; ++k)
      p.add (k, {unit (random), unit (random), unit (random)}, 0.04);
    CohesiveLinks links;
    links.create (p, 1.4, MicroMacro ());
    ASSERT_GT (links.size (), 1000u);
    // key, first and second; l0, K_N, K_S, F_N, max opening, strength factor, filtered
    // rate; shear force, previous normal, rolling moment; state.
    const std::size_t per_link = 8 + 4 + 4 + 7 * 8 + 3 * 24 + sizeof (LinkState);
    const auto link_bytes = [&links] {
      spall::base::MemoryAccount account;
      links.account_memory (account);
      return account.total ();
    };
    EXPECT_EQ (link_bytes (), static_cast<double> (links.size () * per_link));
    // Once more after the links are localized again, as after a redistribution.
    links.localize (p, 1.);
    EXPECT_EQ (link_bytes (), static_cast<double> (links.size () * per_link));
  }

  TEST (MicroMacro, InversionReproducesPoissonRatioAndModulus)
  {
    MicroMacro law;
    law.youngs_modulus = 25e9;
    law.poisson_ratio = 0.16;
    const double r = law.stiffness_ratio ();
    // nu = (1 - r) / (alpha + r) and E = D0/S K_N (beta + gamma r)/(alpha + r).
    EXPECT_NEAR ((1. - r) / (law.alpha + r), 0.16, 1e-15);
    const double r_i = 0.01, r_j = 0.007, d0 = 0.018;
    const double k_n = law.normal_stiffness (r_i, r_j, d0);
    const double s = M_PI * r_j * r_j;
    EXPECT_NEAR (d0 / s * k_n * (law.beta + law.gamma * r) / (law.alpha + r), 25e9, 25e9 * 1e-14);
  }

  ParticleStore
  two_spheres (const double m_ratio)
  {
    ParticleStore p;
    p.add (0, {0., 0., 0.}, 0.01);
    p.add (1, {0.02, 0., 0.}, 0.01);
    p.set_material (2500., 1.);
    p.inv_mass[1] *= m_ratio;
    p.inv_inertia[1] *= m_ratio;
    return p;
  }

  TEST (LinkKinematics, CriticalStepOfOneLink)
  {
    ParticleStore p = two_spheres (0.); // J fixed
    const LinkGeometry g = link_geometry (p, 0, 1);
    EXPECT_NEAR (norm (g.arm_i), 0.01, 1e-15);
    const double k = 1e8;
    // Normal spring: omega^2 = k / m; shear spring with rotation: k_s (1/m + R^2/J).
    EXPECT_NEAR (link_critical_time_step (p, 0, 1, g, k, 0.), 2. * std::sqrt (p.mass[0] / k), 1e-15);
    const double inv = 1. / p.mass[0] + 0.01 * 0.01 / p.inertia[0];
    EXPECT_NEAR (link_critical_time_step (p, 0, 1, g, 0., k), 2. / std::sqrt (k * inv), 1e-15);
  }

  TEST (CohesiveLinks, StiffnessActionIsTheDerivativeOfTheForces)
  {
    std::vector<Sphere> spheres = random_loose_packing (
      0.01, 3., {0, 0, 0}, {0.1, 0.1, 0.1}, [] (const Vec3 &, double) { return true; }, 60, 5);
    ParticleStore p;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      p.add (s, spheres[s].centre, spheres[s].radius);
    p.set_material (2500., 1.);
    CohesiveLinks links;
    links.create (p, 2.0, MicroMacro ());
    ASSERT_GT (links.size (), 20u);
    // Small displacement increments applied as velocities over one step dt = 1: the
    // forces after the step equal the linear stiffness action (to first order).
    std::mt19937_64 random (2);
    std::normal_distribution<double> gauss;
    const double eps = 1e-9;
    std::vector<Vec3> du (p.size ()), dtheta (p.size ()), f (p.size ()), m (p.size ());
    for (std::size_t i = 0; i < p.size (); ++i)
      {
        du[i] = eps * Vec3{gauss (random), gauss (random), gauss (random)};
        dtheta[i] = (eps / 0.01) * Vec3{gauss (random), gauss (random), gauss (random)};
        p.position[i] += du[i];
        p.velocity[i] = du[i];
        p.angular_velocity[i] = dtheta[i];
      }
    links.add_stiffness_action (p, du, dtheta, f, m);
    links.add_forces (p, 1.);
    double worst = 0., scale = 0.;
    for (std::size_t i = 0; i < p.size (); ++i)
      {
        worst = std::max ({worst, norm (p.force[i] - f[i]), norm (p.moment[i] - m[i]) / 0.01});
        scale = std::max (scale, norm (f[i]));
      }
    EXPECT_LT (worst, 1e-5 * scale);
  }
} // namespace

namespace
{
  using namespace spall::dem;

  // A broken link whose DEs flew apart beyond the ghost reach is dropped at the next
  // redistribution, on every rank alike (a rank may miss one of its DEs), and stays in
  // the count of broken links; a bonding link without one of its DEs is an error (the
  // ghost layer would be too thin). Found on an RC slab hit at 20 m/s on 2 ranks,
  // where a broken link's far DE was not a ghost any more.
  TEST (CohesiveLinks, BrokenLinksFlownApartAreDroppedAndStillCounted)
  {
    ParticleStore p;
    p.add (0, {0., 0., 0.}, 0.5);
    p.add (1, {1., 0., 0.}, 0.5);
    p.add (2, {0., 1., 0.}, 0.5);
    p.set_material (2400., 1.);
    CohesiveLinks links;
    links.create (p, 1.05, MicroMacro ());
    ASSERT_EQ (links.size (), 2u);
    std::vector<CohesiveLinks::Record> records = {links.record (0), links.record (1)};
    records[0].state = LinkState::broken; // the pair (0, 1)
    // DE 1 has flown 10 m away: beyond a reach of 3.
    p.position[1] = {10., 0., 0.};
    CohesiveLinks moved;
    moved.append (records);
    moved.localize (p, 3.);
    EXPECT_EQ (moved.size (), 1u);
    EXPECT_EQ (moved.count_states (p)[static_cast<std::size_t> (LinkState::broken)], 1u);
    EXPECT_EQ (moved.n_counted (p), 1u);
    // Without DE 2, the bonding link (0, 2) cannot be computed: refused.
    ParticleStore without;
    without.add (0, {0., 0., 0.}, 0.5);
    without.add (1, {1., 0., 0.}, 0.5);
    without.set_material (2400., 1.);
    CohesiveLinks lost;
    lost.append (records);
    EXPECT_THROW (lost.localize (without, 3.), std::runtime_error);
  }
} // namespace
