// The cohesive links in SIMD batches (cohesive_link_batches.cc) against the per-link
// code they replace: the same forces, moments and link states, bit for bit, over a
// run in which links soften, slide, break, and turn too fast for the batch; for every
// law: linear, nonlinear, cohesion following the damage, the strain-rate effect and
// rolling resistance.
#include <spall/dem/cohesive_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/shear_rotation.h>
#include <spall/dem/test_packings.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>

namespace
{
  using namespace spall::dem;

  /** The law of a run: the nonlinear law's strengths (none: linear), and its options. */
  struct LinkLaw
  {
    std::optional<CohesiveStrength> strength;
    std::optional<StrainRateEffect> rate_effect;
    std::optional<RollingResistance> rolling;
  };

  /** A perturbed fcc block, bonded, thrown apart: links soften, slide and break. */
  struct ShakenBlock
  {
    ParticleStore p;
    CohesiveLinks links;
    double dt = 0.;

    ShakenBlock (const LinkLaw &law)
    {
      const double radius = 0.002;
      const auto spheres = lattice_packing (LatticeType::face_centred, radius, {0., 0., 0.},
                                            {0.03, 0.03, 0.03}, [] (const Vec3 &, double) { return true; });
      std::mt19937_64 random (11);
      std::uniform_real_distribution<double> jitter (-1., 1.);
      for (std::size_t k = 0; k < spheres.size (); ++k)
        p.add (k, spheres[k].centre + 1e-2 * radius * Vec3{jitter (random), jitter (random), jitter (random)},
               (1. + 0.1 * jitter (random)) * spheres[k].radius);
      p.set_material (2500., 0.74);
      MicroMacro micro_macro;
      micro_macro.youngs_modulus = 30e9;
      micro_macro.poisson_ratio = 0.2;
      links.create (p, 1.05, micro_macro);
      if (law.strength)
        links.set_strength (*law.strength);
      if (law.rate_effect)
        links.set_rate_effect (*law.rate_effect);
      if (law.rolling)
        links.set_rolling_resistance (*law.rolling);
      dt = 0.3 * links.critical_time_step (p);
      for (std::size_t i = 0; i < p.size (); ++i)
        {
          p.velocity[i] = 0.1 * Vec3{jitter (random), jitter (random), jitter (random)};
          p.angular_velocity[i] = 50. * Vec3{jitter (random), jitter (random), jitter (random)};
        }
      // A few DEs spin so fast that their links twist beyond the series in one step
      // (twist_series_limit): the batch hands those links to the per-link code.
      for (std::size_t i = 0; i < p.size (); i += 37)
        p.angular_velocity[i] = (0.05 / dt) * Vec3{0., 0., 1.};
      EXPECT_GT (links_twisted_beyond_the_series (), 20u);
      // The last DEs stand for ghosts: their links' slip work is not counted here.
      p.n_owned = p.size () - 40;
    }

    std::size_t
    links_twisted_beyond_the_series () const
    {
      std::size_t n = 0;
      for (std::size_t l = 0; l < links.size (); ++l)
        {
          const std::size_t i = links.first[l], j = links.second[l];
          const Vec3 normal = link_geometry (p, i, j).normal;
          n += std::abs (0.5 * dot (p.angular_velocity[i] + p.angular_velocity[j], normal) * dt) >=
               twist_series_limit;
        }
      return n;
    }

    /** One leapfrog step with the forces of @p batched or of the per-link code. */
    void
    step (const bool batched)
    {
      for (std::size_t i = 0; i < p.size (); ++i)
        p.force[i] = p.moment[i] = Vec3{};
      if (batched)
        links.add_forces (p, dt);
      else
        links.add_forces_link_by_link (p, dt);
      for (std::size_t i = 0; i < p.size (); ++i)
        {
          p.velocity[i] += (dt * p.inv_mass[i]) * p.force[i];
          p.angular_velocity[i] += (dt * p.inv_inertia[i]) * p.moment[i];
          p.position[i] += dt * p.velocity[i];
        }
    }
  };

  void
  expect_same_bits (const std::vector<Vec3> &a, const std::vector<Vec3> &b, const char *what)
  {
    ASSERT_EQ (a.size (), b.size ());
    for (std::size_t i = 0; i < a.size (); ++i)
      for (unsigned int d = 0; d < 3; ++d)
        ASSERT_EQ (a[i][d], b[i][d]) << what << " of DE " << i << ", component " << d;
  }

  /** Runs both codes side by side for @p steps and compares them at every step. */
  void
  expect_batches_match_link_by_link (const LinkLaw &law, const int steps)
  {
    ShakenBlock batched (law), reference (law);
    std::size_t broken = 0;
    for (int n = 0; n < steps; ++n)
      {
        batched.step (true);
        reference.step (false);
        expect_same_bits (batched.p.force, reference.p.force, "force");
        expect_same_bits (batched.p.moment, reference.p.moment, "moment");
        ASSERT_EQ (batched.links.newly_broken ().size (), reference.links.newly_broken ().size ());
        broken += batched.links.newly_broken ().size ();
      }
    expect_same_bits (batched.links.shear_force, reference.links.shear_force, "shear force");
    expect_same_bits (batched.links.rolling_moment, reference.links.rolling_moment, "rolling moment");
    EXPECT_EQ (batched.links.filtered_strain_rate, reference.links.filtered_strain_rate);
    EXPECT_EQ (batched.links.strength_factor, reference.links.strength_factor);
    EXPECT_EQ (batched.links.max_opening, reference.links.max_opening);
    EXPECT_EQ (batched.links.normal_force, reference.links.normal_force);
    EXPECT_EQ (batched.p.n_intact_links, reference.p.n_intact_links);
    EXPECT_EQ (batched.links.fracture_energy (batched.p), reference.links.fracture_energy (reference.p));
    EXPECT_EQ (batched.links.slip_energy (), reference.links.slip_energy ());
    EXPECT_EQ (batched.links.elastic_energy (batched.p), reference.links.elastic_energy (reference.p));
    if (law.strength)
      {
        // The run went through every branch of the law: elastic at first, then
        // softening, unloading on secants, sliding and breaking.
        const auto states = batched.links.count_states (batched.p);
        EXPECT_GT (states[1], 0u);
        EXPECT_GT (broken, 10u);
        EXPECT_GT (batched.links.fracture_energy (batched.p), 0.);
        EXPECT_GT (batched.links.slip_energy (), 0.);
      }
  }

  CohesiveStrength
  weak_concrete (const bool cohesion_follows_damage)
  {
    CohesiveStrength s{2.3e6, 4.5e6, std::tan (35. * M_PI / 180.), 6.};
    s.cohesion_follows_damage = cohesion_follows_damage;
    return s;
  }

  /** The largest strength factor of the links after @p steps of the shaken block. */
  double
  largest_strength_factor (const LinkLaw &law, const int steps)
  {
    ShakenBlock block (law);
    for (int n = 0; n < steps; ++n)
      block.step (true);
    return *std::max_element (block.links.strength_factor.begin (), block.links.strength_factor.end ());
  }

  /** Links of the shaken block whose rolling moment sits on its cap after @p steps. */
  std::size_t
  links_on_the_rolling_cap (const LinkLaw &law, const int steps)
  {
    ShakenBlock block (law);
    for (int n = 0; n < steps; ++n)
      block.step (true);
    const CohesiveLinks &links = block.links;
    std::size_t n = 0;
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const double cap = law.rolling->limit (links.normal_force[l], block.p.radius[links.first[l]],
                                               block.p.radius[links.second[l]]);
        n += cap > 0. && norm (links.rolling_moment[l]) > (1. - 1e-12) * cap;
      }
    return n;
  }

  /** The rate effect of MODEL §2.5, its filter fast enough to follow the block's shaking. */
  StrainRateEffect
  rate_effect ()
  {
    return StrainRateEffect{0.033, 1e7, 2.};
  }

  /** Rolling resistance with a low cap, so that rolling moments slide. */
  RollingResistance
  rolling_resistance ()
  {
    return RollingResistance{1., 0.05};
  }

  TEST (CohesiveLinkBatches, LinearLinksBitForBit)
  {
    expect_batches_match_link_by_link ({}, 100);
  }

  TEST (CohesiveLinkBatches, NonlinearLawBitForBit)
  {
    expect_batches_match_link_by_link ({weak_concrete (false), {}, {}}, 300);
  }

  TEST (CohesiveLinkBatches, CohesionFollowingTheDamageBitForBit)
  {
    expect_batches_match_link_by_link ({weak_concrete (true), {}, {}}, 300);
  }

  TEST (CohesiveLinkBatches, StrainRateEffectBitForBit)
  {
    const LinkLaw law{weak_concrete (false), rate_effect (), {}};
    // The links' rates raised their strengths: the factors are not all 1.
    EXPECT_GT (largest_strength_factor (law, 300), 1.1);
    expect_batches_match_link_by_link (law, 300);
  }

  TEST (CohesiveLinkBatches, RollingResistanceBitForBit)
  {
    expect_batches_match_link_by_link ({std::nullopt, {}, rolling_resistance ()}, 100);
    const LinkLaw law{weak_concrete (false), {}, rolling_resistance ()};
    // Rolling moments reached their cap and slid.
    EXPECT_GT (links_on_the_rolling_cap (law, 300), 10u);
    expect_batches_match_link_by_link (law, 300);
  }

  TEST (CohesiveLinkBatches, EveryOptionTogetherBitForBit)
  {
    expect_batches_match_link_by_link ({weak_concrete (true), rate_effect (), rolling_resistance ()}, 300);
  }
} // namespace
