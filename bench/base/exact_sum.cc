// Exact-sum micro-benchmark ([mpi]): the cost of the order-independent sums the bond
// puts on bar nodes (base::ExactVec3::add) against plain adds, on 2 x 10^6 random forces
// of up to 1e3 N spread over 61 nodes (the RC beam's bar). The exact add converts each
// term times 2^60 to 128-bit units; ExactSum::units_of does it by two 64-bit halves,
// "libgcc" by static_cast<__int128> (what it replaced, the same bits): the ratio of the
// rates is what the change gave (doc/parallel.md, "What the ordered sums cost").
//
// usage: exact_sum_bench [--benchmark_filter=...]    (Google Benchmark options)
#include <spall/base/exact_sum.h>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace
{
  using spall::base::ExactVec3;
  using spall::base::Vec3;

  struct Terms
  {
    std::vector<int> node;
    std::vector<Vec3> force;
    Terms ()
    {
      std::mt19937 random (1);
      std::uniform_int_distribution<int> which (0, 60);
      std::uniform_real_distribution<double> value (-1e3, 1e3);
      for (int k = 0; k < 2000000; ++k)
        {
          node.push_back (which (random));
          force.push_back ({value (random), value (random), value (random)});
        }
    }
  };

  const Terms &
  terms ()
  {
    static const Terms t;
    return t;
  }

  /** ExactVec3 with the conversion it had before units_of. */
  struct LibgccVec3
  {
    __int128 x = 0, y = 0, z = 0;
    void
    add (const Vec3 &t)
    {
      x += static_cast<__int128> (t.x * 0x1p60);
      y += static_cast<__int128> (t.y * 0x1p60);
      z += static_cast<__int128> (t.z * 0x1p60);
    }
  };

  template <typename Sum>
  void
  sum_forces (benchmark::State &state)
  {
    const Terms &t = terms ();
    for (auto _ : state)
      {
        std::vector<Sum> sums (61);
        for (std::size_t k = 0; k < t.node.size (); ++k)
          {
            if constexpr (std::is_same_v<Sum, Vec3>)
              sums[t.node[k]] += t.force[k];
            else
              sums[t.node[k]].add (t.force[k]);
          }
        benchmark::DoNotOptimize (sums.data ());
      }
    state.counters["terms/s"] =
      benchmark::Counter (static_cast<double> (t.node.size ()), benchmark::Counter::kIsIterationInvariantRate);
  }

  BENCHMARK_TEMPLATE (sum_forces, ExactVec3)->Name ("exact (units_of)")->Unit (benchmark::kMillisecond);
  BENCHMARK_TEMPLATE (sum_forces, LibgccVec3)->Name ("exact (libgcc)")->Unit (benchmark::kMillisecond);
  BENCHMARK_TEMPLATE (sum_forces, Vec3)->Name ("plain")->Unit (benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN ();
