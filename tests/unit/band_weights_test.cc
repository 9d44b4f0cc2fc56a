// The coupling band's weights ([coupling], COUPLING §1): the band follows only the
// surface the DEM zone shares with the rest of the mesh.
#include <spall/base/exceptions.h>
#include <spall/coupling/band_weights.h>
#include <spall/mesh/host_mesh.h>

#include <gtest/gtest.h>

namespace
{
  using spall::base::Vec3;
  using spall::coupling::BandWeights;
  using spall::coupling::WeightShape;

  struct Box
  {
    spall::mesh::HostMesh mesh;
    Box (const Vec3 &upper)
    {
      const unsigned int n[3] = {2, 1, 1};
      mesh.create_box ({0., 0., 0.}, upper, n);
    }
  };

  TEST (BandWeights, FollowTheSharedFaceOnly)
  {
    // The zone x < 1 of a 2 x 1 x 1 bar: its faces at y, z = 0, 1 and x = 0 are the
    // body's free faces, so only x = 1 bounds the band (W = 0.2).
    Box box ({2., 1., 1.});
    const auto zone = spall::mesh::Region::parse ("box -1 -1 -1 1 2 2", "test", box.mesh);
    const BandWeights linear (zone, {0., 0., 0.}, {2., 1., 1.}, 0.2, WeightShape::linear, 0.01, 0., "test");
    const BandWeights cubic (zone, {0., 0., 0.}, {2., 1., 1.}, 0.2, WeightShape::cubic, 0.01, 0., "test");
    EXPECT_DOUBLE_EQ (linear.dem ({0.9, 0.5, 0.5}), 0.5);
    EXPECT_DOUBLE_EQ (linear.dem ({0.85, 0.5, 0.5}), 0.75);
    EXPECT_DOUBLE_EQ (cubic.dem ({0.85, 0.5, 0.5}), 1. - 3. / 16. + 2. / 64.);
    EXPECT_DOUBLE_EQ (cubic.dem ({0.9, 0.5, 0.5}), 0.5);
    // Next to the free faces, deep in the zone: the core.
    EXPECT_DOUBLE_EQ (linear.dem ({0.01, 0.001, 0.999}), 1.);
    EXPECT_FALSE (linear.in_band ({0.5, 0.001, 0.5}));
    // Beyond the shared face: the solid's alone.
    EXPECT_DOUBLE_EQ (linear.dem ({1.5, 0.5, 0.5}), 0.);
    EXPECT_DOUBLE_EQ (linear.fe ({1.5, 0.5, 0.5}), 1.);
    EXPECT_TRUE (linear.in_band ({0.9, 0.2, 0.7}));
  }

  TEST (BandWeights, InsetMovesTheOuterEdgeIn)
  {
    Box box ({2., 1., 1.});
    const auto zone = spall::mesh::Region::parse ("box -1 -1 -1 1 2 2", "test", box.mesh);
    const BandWeights weights (zone, {0., 0., 0.}, {2., 1., 1.}, 0.2, WeightShape::linear, 0.01, 0.05, "test");
    EXPECT_DOUBLE_EQ (weights.dem ({0.96, 0.5, 0.5}), 0.);
    EXPECT_NEAR (weights.dem ({0.85, 0.5, 0.5}), 0.5, 1e-15);
    EXPECT_DOUBLE_EQ (weights.dem ({0.75, 0.5, 0.5}), 1.);
  }

  TEST (BandWeights, CylinderThroughASlabHasNoCaps)
  {
    // An impact zone through the slab's thickness: its caps lie on the slab's faces.
    Box box ({1., 1., 0.2});
    const auto zone = spall::mesh::Region::parse ("cylinder 0.5 0.5 0 0.5 0.5 0.2 0.3", "test", box.mesh);
    const BandWeights weights (zone, {0., 0., 0.}, {1., 1., 0.2}, 0.1, WeightShape::linear, 0.01, 0., "test");
    EXPECT_DOUBLE_EQ (weights.dem ({0.5, 0.5, 0.001}), 1.);
    EXPECT_NEAR (weights.dem ({0.75, 0.5, 0.001}), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ (weights.dem ({0.9, 0.5, 0.1}), 0.);
  }

  TEST (BandWeights, ConstantIsHalfInsideTheBand)
  {
    Box box ({2., 1., 1.});
    const auto zone = spall::mesh::Region::parse ("box -1 -1 -1 1 2 2", "test", box.mesh);
    const BandWeights weights (zone, {0., 0., 0.}, {2., 1., 1.}, 0.2, WeightShape::constant, 0.01, 0., "test");
    EXPECT_DOUBLE_EQ (weights.dem ({0.85, 0.5, 0.5}), 0.5);
    EXPECT_DOUBLE_EQ (weights.dem ({0.7, 0.5, 0.5}), 1.);
    EXPECT_DOUBLE_EQ (weights.dem ({1.2, 0.5, 0.5}), 0.);
  }

  TEST (BandWeights, RefuseAZoneWithoutSurface)
  {
    Box box ({2., 1., 1.});
    const auto zone = spall::mesh::Region::parse ("box 0 0 0 1 1 1 minus sphere 0.5 0.5 0.5 0.1", "test", box.mesh);
    EXPECT_THROW (BandWeights (zone, {0., 0., 0.}, {2., 1., 1.}, 0.2, WeightShape::linear, 0.01, 0., "test"),
                  spall::base::InputError);
  }
} // namespace
