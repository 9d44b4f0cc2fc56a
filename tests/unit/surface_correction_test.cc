// surface_stiffness_factors (DEM/Surface stiffness correction) on a simple cubic block
// of 8 x 8 x 8 DEs, where every link is alike: a DE's affine stiffness is its number of
// links, so the factors follow by counting (interior 6 links, face 5, edge 4, corner 3).
#include <spall/dem/micro_macro.h>
#include <spall/dem/surface_correction.h>
#include <spall/dem/test_packings.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
  using namespace spall::dem;

  TEST (SurfaceCorrection, FactorsOfASimpleCubicBlockByCounting)
  {
    const double r = 0.5;
    const auto spheres = lattice_packing (LatticeType::simple_cubic, r, {0., 0., 0.}, {8., 8., 8.},
                                          [] (const Vec3 &, double) { return true; });
    ASSERT_EQ (spheres.size (), 512u);
    ParticleStore all;
    std::vector<double> depth;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      {
        all.add (s, spheres[s].centre, spheres[s].radius);
        const Vec3 &x = spheres[s].centre;
        depth.push_back (std::min ({x.x, x.y, x.z, 8. - x.x, 8. - x.y, 8. - x.z}));
      }
    CohesiveLinks links;
    links.create (all, 1.01, MicroMacro{30e9, 0.2}); // the six nearest neighbours only
    ASSERT_EQ (links.size (), 3u * 8u * 8u * 7u);
    SurfaceCorrection correction;
    correction.exponent = 0.7;
    // The bulk: the 64 DEs deeper than 2 (centres at 2.5 to 5.5), 6 links, neighbours alike.
    const auto g = surface_stiffness_factors (all, links, 0.52, depth, 2., correction);
    auto factor_at = [&] (const Vec3 &x) {
      for (std::size_t s = 0; s < spheres.size (); ++s)
        if (norm (spheres[s].centre - x) < 1e-9)
          return g[s];
      return -1.;
    };
    // Mean links over a DE and its neighbours, against 6.
    auto expected = [] (const double own_and_neighbours, const double count) {
      return std::pow (6. / (own_and_neighbours / count), 0.7);
    };
    EXPECT_DOUBLE_EQ (factor_at ({2.5, 2.5, 2.5}), 1.);
    // Next to the surface: a DE of 6 links with one face neighbour (5 links).
    EXPECT_NEAR (factor_at ({1.5, 2.5, 2.5}), expected (6. + 5. * 6. + 5., 7.), 1e-12);
    // On a face: 5 links, 4 face neighbours (5) and one inside (6).
    EXPECT_NEAR (factor_at ({0.5, 2.5, 2.5}), expected (5. + 4. * 5. + 6., 6.), 1e-12);
    // On an edge: 4 links, 2 edge neighbours (4), 2 face neighbours (5).
    EXPECT_NEAR (factor_at ({0.5, 0.5, 2.5}), expected (4. + 2. * 4. + 2. * 5., 5.), 1e-12);
    // A corner: 3 links to 3 edge DEs (4).
    EXPECT_NEAR (factor_at ({0.5, 0.5, 0.5}), expected (3. + 3. * 4., 4.), 1e-12);
    // A link's stiffness is scaled by the mean of its two DEs' factors.
    const auto k_before = links.normal_stiffness;
    links.scale_stiffnesses (g);
    for (std::size_t l = 0; l < links.size (); ++l)
      EXPECT_NEAR (links.normal_stiffness[l],
                   k_before[l] * 0.5 * (g[all.global_id[links.first[l]]] + g[all.global_id[links.second[l]]]),
                   1e-12 * k_before[l]);
  }
} // namespace
