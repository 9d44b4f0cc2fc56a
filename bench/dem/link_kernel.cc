// Link-kernel micro-benchmark ([perf]): CohesiveLinks::add_forces, the loop over the
// cohesive links that dominates a DEM step, on a perturbed fcc assembly of N DEs
// (12 neighbours, lambda 1.05: 6 links per DE as in a dense packing's interior), with
// small random velocities and spins so that every link takes a shear increment.
// Counter: link updates per second ("links/s"). Each law runs twice: in the SIMD
// batches that add_forces() uses, and one link at a time (add_forces_link_by_link, the
// code the batches replaced, with the same forces bit for bit). The laws: linear,
// nonlinear (Table 4), and the nonlinear law with the impact options, the strain-rate
// effect (MODEL §2.5), rolling resistance (§2.4), and both.
//
// Also the carry of the shear force into the new contact plane, as spall does it
// (rotate_shear_force: Rodrigues' form, series for the twist's cos and sin) against
// the form it replaced (through the unit axis n_p, with a square root, a division and
// std::cos and std::sin), on the same 100,000 random forces and normals: the ratio of
// the two rates is what the change gave.
//
// usage: dem_link_kernel_bench [--benchmark_filter=...]    (Google Benchmark options)
#include <spall/dem/cohesive_links.h>
#include <spall/dem/shear_rotation.h>
#include <spall/dem/test_packings.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace
{
  using namespace spall::dem;

  /** The link law of a run. */
  enum class Law
  {
    linear,
    nonlinear,
    rate_effect,
    rolling,
    rate_effect_and_rolling
  };

  /** A perturbed fcc cube of about @p n DEs of radius 2 mm, bonded with lambda 1.05. */
  struct Assembly
  {
    ParticleStore particles;
    CohesiveLinks links;

    Assembly (const std::size_t n, const Law law)
    {
      const double radius = 0.002, side = 2. * radius * std::cbrt (static_cast<double> (n) / 1.41421356);
      const auto spheres = lattice_packing (LatticeType::face_centred, radius, {0., 0., 0.}, {side, side, side},
                                            [] (const Vec3 &, double) { return true; });
      std::mt19937_64 random (7);
      std::uniform_real_distribution<double> jitter (-1., 1.);
      for (std::size_t k = 0; k < spheres.size (); ++k)
        particles.add (k, spheres[k].centre + 1e-3 * radius * Vec3{jitter (random), jitter (random), jitter (random)},
                       spheres[k].radius);
      particles.set_material (2500., 0.74);
      for (std::size_t i = 0; i < particles.size (); ++i)
        {
          particles.velocity[i] = 0.01 * Vec3{jitter (random), jitter (random), jitter (random)};
          particles.angular_velocity[i] = 1. * Vec3{jitter (random), jitter (random), jitter (random)};
        }
      MicroMacro micro_macro;
      micro_macro.youngs_modulus = 30e9;
      micro_macro.poisson_ratio = 0.2;
      links.create (particles, 1.05, micro_macro);
      if (law != Law::linear)
        links.set_strength (CohesiveStrength{2.3e6, 4.5e6, std::tan (35. * M_PI / 180.), 6.});
      if (law == Law::rate_effect || law == Law::rate_effect_and_rolling)
        links.set_rate_effect (StrainRateEffect{});
      if (law == Law::rolling || law == Law::rate_effect_and_rolling)
        links.set_rolling_resistance (RollingResistance{});
    }

    void
    step (const double dt, const bool batched)
    {
      for (std::size_t i = 0; i < particles.size (); ++i)
        particles.force[i] = particles.moment[i] = Vec3{};
      if (batched)
        links.add_forces (particles, dt);
      else
        links.add_forces_link_by_link (particles, dt);
    }
  };

  void
  link_kernel (benchmark::State &state, const Law law, const bool batched)
  {
    Assembly a (static_cast<std::size_t> (state.range (0)), law);
    const double dt = 1e-7;
    for (auto _ : state)
      {
        a.step (dt, batched);
        benchmark::DoNotOptimize (a.particles.force.data ());
        benchmark::ClobberMemory ();
      }
    const double links = static_cast<double> (a.links.size ());
    state.counters["DEs"] = static_cast<double> (a.particles.size ());
    state.counters["links"] = links;
    state.counters["links/s"] = benchmark::Counter (links * static_cast<double> (state.iterations ()),
                                                    benchmark::Counter::kIsRate);
  }

  /** The carry of the shear force before [perf]: through n_p, std::cos and std::sin. */
  Vec3
  rotate_through_unit_axis (const Vec3 &f, const Vec3 &n_old, const Vec3 &n_new, const double twist)
  {
    Vec3 f1 = f;
    const Vec3 axis = cross (n_old, n_new);
    const double sin_angle = norm (axis);
    if (sin_angle > 1e-15)
      {
        const Vec3 n_p = (1. / sin_angle) * axis;
        f1 = dot (f, cross (n_p, n_old)) * cross (n_p, n_new) + dot (f, n_p) * n_p;
      }
    return twist == 0. ? f1 : std::cos (twist) * f1 + std::sin (twist) * cross (n_new, f1);
  }

  /** Forces in the old planes, and normals turned by at most 1e-3 rad, as in a step. */
  struct RotationCase
  {
    std::vector<Vec3> force, n_old, n_new;
    std::vector<double> twist;

    RotationCase ()
    {
      std::mt19937_64 random (3);
      std::normal_distribution<double> gauss;
      for (int k = 0; k < 100000; ++k)
        {
          Vec3 a{gauss (random), gauss (random), gauss (random)};
          a = (1. / norm (a)) * a;
          Vec3 b = a + 1e-3 * Vec3{gauss (random), gauss (random), gauss (random)};
          b = (1. / norm (b)) * b;
          Vec3 f{gauss (random), gauss (random), gauss (random)};
          n_old.push_back (a);
          n_new.push_back (b);
          force.push_back (f - dot (f, a) * a);
          twist.push_back (1e-4 * gauss (random));
        }
    }
  };

  template <Vec3 (*rotate) (const Vec3 &, const Vec3 &, const Vec3 &, double)>
  void
  shear_carry (benchmark::State &state)
  {
    static const RotationCase c;
    std::vector<Vec3> out (c.force.size ());
    for (auto _ : state)
      {
        for (std::size_t k = 0; k < out.size (); ++k)
          out[k] = rotate (c.force[k], c.n_old[k], c.n_new[k], c.twist[k]);
        benchmark::DoNotOptimize (out.data ());
      }
    state.counters["links/s"] = benchmark::Counter (static_cast<double> (out.size () * state.iterations ()),
                                                    benchmark::Counter::kIsRate);
  }
} // namespace

BENCHMARK_TEMPLATE (shear_carry, rotate_shear_force);
BENCHMARK_TEMPLATE (shear_carry, rotate_through_unit_axis);
// What add_forces() runs, the links in SIMD batches (cohesive_link_batches.cc), and the
// per-link code they replaced, which gives the same forces bit for bit.
BENCHMARK_CAPTURE (link_kernel, linear_links, Law::linear, true)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, nonlinear_links, Law::nonlinear, true)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rate_effect, Law::rate_effect, true)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rolling, Law::rolling, true)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rate_effect_and_rolling, Law::rate_effect_and_rolling, true)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, linear_links_one_by_one, Law::linear, false)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, nonlinear_links_one_by_one, Law::nonlinear, false)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rate_effect_one_by_one, Law::rate_effect, false)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rolling_one_by_one, Law::rolling, false)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_CAPTURE (link_kernel, rate_effect_and_rolling_one_by_one, Law::rate_effect_and_rolling, false)
  ->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_MAIN ();
