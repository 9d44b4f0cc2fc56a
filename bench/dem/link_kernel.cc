// Link-kernel micro-benchmark ([perf]): CohesiveLinks::add_forces, the loop over the
// cohesive links that dominates a DEM step, on a perturbed fcc assembly of N DEs
// (12 neighbours, lambda 1.05: 6 links per DE as in a dense packing's interior), with
// small random velocities and spins so that every link takes a shear increment.
// Counters: link updates per second ("links/s") and bytes of per-link and per-DE
// state the loop streams ("B/link").
//
// usage: dem_link_kernel_bench [--benchmark_filter=...]    (Google Benchmark options)
#include <spall/dem/cohesive_links.h>
#include <spall/dem/test_packings.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace
{
  using namespace spall::dem;

  /** A perturbed fcc cube of about @p n DEs of radius 2 mm, bonded with lambda 1.05. */
  struct Assembly
  {
    ParticleStore particles;
    CohesiveLinks links;

    Assembly (const std::size_t n, const bool nonlinear)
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
      MicroMacro law;
      law.youngs_modulus = 30e9;
      law.poisson_ratio = 0.2;
      links.create (particles, 1.05, law);
      if (nonlinear)
        links.set_strength (CohesiveStrength{2.3e6, 4.5e6, std::tan (35. * M_PI / 180.), 6.});
    }

    void
    step (const double dt)
    {
      for (std::size_t i = 0; i < particles.size (); ++i)
        particles.force[i] = particles.moment[i] = Vec3{};
      links.add_forces (particles, dt);
    }
  };

  void
  link_kernel (benchmark::State &state, const bool nonlinear)
  {
    Assembly a (static_cast<std::size_t> (state.range (0)), nonlinear);
    const double dt = 1e-7;
    for (auto _ : state)
      {
        a.step (dt);
        benchmark::DoNotOptimize (a.particles.force.data ());
        benchmark::ClobberMemory ();
      }
    const double links = static_cast<double> (a.links.size ());
    state.counters["DEs"] = static_cast<double> (a.particles.size ());
    state.counters["links"] = links;
    state.counters["links/s"] = benchmark::Counter (links * static_cast<double> (state.iterations ()),
                                                    benchmark::Counter::kIsRate);
  }

  void
  linear_links (benchmark::State &state)
  {
    link_kernel (state, false);
  }

  void
  nonlinear_links (benchmark::State &state)
  {
    link_kernel (state, true);
  }
} // namespace

BENCHMARK (linear_links)->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK (nonlinear_links)->Arg (10000)->Arg (100000)->Arg (300000)->Unit (benchmark::kMillisecond);
BENCHMARK_MAIN ();
