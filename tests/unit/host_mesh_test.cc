// Host mesh: generated box and cylinder, gmsh import, regions.
#include <spall/base/exceptions.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
  using spall::mesh::HostMesh;
  using spall::mesh::Region;

  TEST (HostMesh, CylinderAlongY)
  {
    HostMesh mesh;
    mesh.create_cylinder ({1., 2., 3.}, 1, 0.5, 2., 1);
    EXPECT_TRUE (mesh.contains ({1.3, 2.9, 3.}));
    EXPECT_FALSE (mesh.contains ({1.6, 2., 3.}));
    EXPECT_FALSE (mesh.contains ({1., 3.1, 3.}));
    EXPECT_TRUE (mesh.contains_sphere ({1., 2., 3.}, 0.49));
    EXPECT_FALSE (mesh.contains_sphere ({1.3, 2., 3.}, 0.3));
    EXPECT_NEAR (mesh.lower_corner ().y, 1., 1e-12);
    EXPECT_NEAR (mesh.upper_corner ().y, 3., 1e-12);
    EXPECT_GT (mesh.triangulation ().n_global_active_cells (), 10u);
  }

  TEST (HostMesh, GmshImportGivesMaterialIds)
  {
    // Two unit hexahedra side by side along x, physical volumes 7 and 9 (msh 2.2).
    const auto path = std::filesystem::temp_directory_path () / "spall_two_hexes.msh";
    std::ofstream (path) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n12\n"
                            "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n"
                            "9 2 0 0\n10 2 1 0\n11 2 0 1\n12 2 1 1\n$EndNodes\n$Elements\n2\n"
                            "1 5 2 7 1 1 2 3 4 5 6 7 8\n2 5 2 9 2 2 9 10 3 6 11 12 7\n$EndElements\n";
    HostMesh mesh;
    mesh.read_gmsh (path.string (), 0);
    EXPECT_EQ (mesh.material_id_at ({0.5, 0.5, 0.5}), 7);
    EXPECT_EQ (mesh.material_id_at ({1.5, 0.5, 0.5}), 9);
    EXPECT_EQ (mesh.material_id_at ({2.5, 0.5, 0.5}), -1);
    const Region r = Region::parse ("material 9", "test", mesh);
    EXPECT_TRUE (r.contains ({1.7, 0.2, 0.9}));
    EXPECT_FALSE (r.contains ({0.7, 0.2, 0.9}));
    EXPECT_THROW (mesh.read_gmsh ("/nonexistent.msh", 0), spall::base::InputError);
  }

  TEST (Region, ShapesAndSyntaxErrors)
  {
    HostMesh mesh;
    const unsigned int n[3] = {1, 1, 1};
    mesh.create_box ({0., 0., 0.}, {1., 1., 1.}, n);
    EXPECT_TRUE (Region::parse ("box 0 0 0 0.5 0.5 0.5", "t", mesh).contains ({0.2, 0.2, 0.2}));
    EXPECT_FALSE (Region::parse ("sphere 0 0 0 0.1", "t", mesh).contains ({0.2, 0.2, 0.2}));
    const Region c = Region::parse ("cylinder 0 0 0 0 0 1 0.3", "t", mesh);
    EXPECT_TRUE (c.contains ({0.2, 0.2, 0.9}));
    EXPECT_FALSE (c.contains ({0.2, 0.2, 1.1}));
    EXPECT_FALSE (c.contains ({0.25, 0.25, 0.5}));
    for (const char *bad : {"box 0 0 0 1 1", "ball 0 0 0 1", "sphere 0 0 x 1", "box 1 1 1 0 0 0"})
      EXPECT_THROW (Region::parse (bad, "t", mesh), spall::base::InputError) << bad;
  }
} // namespace
