// The dense packing generator ([pack], MODEL §2): the targets for R_max/R_min = 3 on a
// box, a cylinder and an L-shaped block: compactness >= 0.58, isotropic link fabric
// (deviator < 0.05), no protrusion beyond 1 % of R_min (overlaps below 2 %), the same packing for the same
// seed, and lambda giving an interior coordination of 12.
#include <spall/dem/dense_packing.h>
#include <spall/dem/packing_report.h>
#include <spall/dem/layered_packing.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace
{
  using namespace spall;
  using base::Vec3;

  dem::PackingDomain
  box (const Vec3 &lower, const Vec3 &upper)
  {
    return {lower, upper, [=] (const Vec3 &x) { return mesh::box_signed_distance (x, lower, upper); }};
  }

  dem::PackingReport
  pack_and_report (const dem::PackingDomain &domain, const double mean_radius, const std::uint64_t seed,
                   std::vector<dem::Sphere> *out = nullptr, const bool layered = false,
                   dem::DensePackingStats *stats_out = nullptr)
  {
    dem::DensePackingSettings settings;
    settings.mean_radius = mean_radius;
    settings.seed = seed;
    dem::DensePackingStats stats;
    const auto start = std::chrono::steady_clock::now ();
    auto spheres =
      layered ? dem::layered_dense_packing (domain, settings, &stats) : dem::dense_packing (domain, settings, &stats);
    const double seconds = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    EXPECT_TRUE (stats.converged) << stats.iterations << " iterations";
    const dem::PackingReport report = dem::analyse_packing (spheres, domain, stats.volume);
    std::cout << report.text () << "; " << stats.iterations << " iterations, " << seconds << " s\n";
    if (out)
      *out = std::move (spheres);
    if (stats_out)
      *stats_out = stats;
    return report;
  }

  void
  expect_targets (const dem::PackingReport &r)
  {
    EXPECT_GE (r.compactness, 0.58);
    EXPECT_LT (r.fabric_deviator, 0.05);
    EXPECT_LE (r.max_protrusion, 0.01);
    EXPECT_LE (r.max_overlap, 0.02);
    EXPECT_NEAR (r.interior_coordination, 12., 0.05);
    EXPECT_NEAR (r.r_max / r.r_min, 3., 0.01);
  }

  TEST (DensePacking, BoxMeetsTheTargets)
  {
    expect_targets (pack_and_report (box ({0, 0, 0}, {0.1, 0.1, 0.1}), 0.004, 1));
  }

  TEST (DensePacking, CylinderMeetsTheTargets)
  {
    const dem::PackingDomain cylinder{{-0.06, -0.06, 0.}, {0.06, 0.06, 0.1}, [] (const Vec3 &x) {
                                        return mesh::capped_signed_distance (std::hypot (x.x, x.y) - 0.06,
                                                                             std::abs (x.z - 0.05) - 0.05);
                                      }};
    expect_targets (pack_and_report (cylinder, 0.004, 2));
  }

  TEST (DensePacking, LShapedBlockMeetsTheTargets)
  {
    // The box without its upper corner quarter: a re-entrant edge along z, as a scene
    // writes it.
    mesh::HostMesh host;
    const unsigned int cells[3] = {1, 1, 1};
    host.create_box ({0, 0, 0}, {0.12, 0.12, 0.06}, cells);
    const mesh::Region zone =
      mesh::Region::parse ("box 0 0 0 0.12 0.12 0.06 minus box 0.06 0.06 -1 1 1 1", "test", host);
    EXPECT_EQ (zone.signed_distance ({0.03, 0.09, 0.03}), -0.03);  // nearest: the notch face x = 0.06
    EXPECT_EQ (zone.signed_distance ({0.09, 0.09, 0.03}), 0.03);   // inside the notch
    EXPECT_NEAR (zone.signed_distance ({0.03, 0.03, 0.01}), -0.01, 1e-15); // the face z = 0
    const dem::PackingDomain l_shape{{0, 0, 0}, {0.12, 0.12, 0.06},
                                     [&zone] (const Vec3 &x) { return zone.signed_distance (x); }};
    expect_targets (pack_and_report (l_shape, 0.004, 3));
  }

  TEST (DensePacking, SameSeedSamePackingOtherSeedOtherPacking)
  {
    std::vector<dem::Sphere> a, b, c;
    const auto domain = box ({0, 0, 0}, {0.05, 0.05, 0.05});
    pack_and_report (domain, 0.004, 7, &a);
    pack_and_report (domain, 0.004, 7, &b);
    pack_and_report (domain, 0.004, 8, &c);
    ASSERT_EQ (a.size (), b.size ());
    for (std::size_t i = 0; i < a.size (); ++i)
      {
        EXPECT_EQ (a[i].centre.x, b[i].centre.x);
        EXPECT_EQ (a[i].centre.y, b[i].centre.y);
        EXPECT_EQ (a[i].centre.z, b[i].centre.z);
        EXPECT_EQ (a[i].radius, b[i].radius);
      }
    EXPECT_NE (a[0].centre.x, c[0].centre.x);
  }

  // The layered generator (layered_packing.h) on one rank: the same targets, and the same
  // figures as the whole-zone generator within what two draws differ by. The
  // compactness itself varies by about 0.01 with the draw of 3,700 radii (their mean
  // by 0.5 %), so the radii's shrink factor is compared instead: it says how near
  // jamming each relaxation got, and the layered one must get as near (measured: 0.999
  // layered, 0.9910 whole).
  TEST (LayeredDensePacking, BoxMeetsTheTargetsAndMatchesTheWholeZoneGenerator)
  {
    const auto domain = box ({0, 0, 0}, {0.2, 0.1, 0.1});
    dem::DensePackingStats layered_stats, whole_stats;
    const dem::PackingReport layered = pack_and_report (domain, 0.004, 1, nullptr, true, &layered_stats);
    const dem::PackingReport whole = pack_and_report (domain, 0.004, 1, nullptr, false, &whole_stats);
    expect_targets (layered);
    EXPECT_GE (layered_stats.radius_scale, whole_stats.radius_scale - 0.002);
    EXPECT_NEAR (layered.lambda, whole.lambda, 0.015 * whole.lambda);
    EXPECT_NEAR (static_cast<double> (layered.count), static_cast<double> (whole.count), 0.01 * whole.count);
    EXPECT_NEAR (layered_stats.volume, whole_stats.volume, 1e-3 * whole_stats.volume);
  }

  TEST (LayeredDensePacking, LShapedBlockMeetsTheTargets)
  {
    mesh::HostMesh host;
    const unsigned int cells[3] = {1, 1, 1};
    host.create_box ({0, 0, 0}, {0.16, 0.16, 0.06}, cells);
    const mesh::Region zone =
      mesh::Region::parse ("box 0 0 0 0.16 0.16 0.06 minus box 0.08 0.08 -1 1 1 1", "test", host);
    const dem::PackingDomain l_shape{{0, 0, 0}, {0.16, 0.16, 0.06},
                                     [&zone] (const Vec3 &x) { return zone.signed_distance (x); }};
    expect_targets (pack_and_report (l_shape, 0.004, 3, nullptr, true));
  }
} // namespace
