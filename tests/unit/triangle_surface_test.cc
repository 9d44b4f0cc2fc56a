// A rigid body's shape from a gmsh surface mesh (rigid::TriangleSurface): a box written
// as a gmsh file (format 2.2, quadrilaterals; format 4.1, triangles) has the box's mass
// properties and signed distance; turned in its file it is found in its principal
// frame; an octahedron has the closed forms; open or misoriented surfaces are refused.
#include <spall/base/exceptions.h>
#include <spall/rigid/body_shape.h>
#include <spall/rigid/triangle_surface.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
  using spall::base::Vec3;
  using spall::rigid::TriangleSurface;

  std::string
  write_file (const std::string &name, const std::string &text)
  {
    const std::filesystem::path dir = std::filesystem::path (SPALL_UNIT_OUTPUT) / "triangle_surface";
    std::filesystem::create_directories (dir);
    const std::string path = (dir / name).string ();
    std::ofstream (path) << text;
    return path;
  }

  /** A box of half sides @p h centred at @p c, turned by @p turn about z, in gmsh 2.2 with quadrilaterals facing out. */
  std::string
  box_msh_2 (const Vec3 &h, const Vec3 &c, const double turn)
  {
    std::ostringstream out;
    out.precision (17);
    out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n";
    for (unsigned int k = 0; k < 8; ++k)
      {
        const Vec3 x{k & 1 ? h.x : -h.x, k & 2 ? h.y : -h.y, k & 4 ? h.z : -h.z};
        out << k + 1 << ' ' << c.x + std::cos (turn) * x.x - std::sin (turn) * x.y << ' '
            << c.y + std::sin (turn) * x.x + std::cos (turn) * x.y << ' ' << c.z + x.z << '\n';
      }
    // The faces by their corners' bits (0-based), each counter-clockwise seen from outside.
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    out << "$EndNodes\n$Elements\n6\n";
    for (int f = 0; f < 6; ++f)
      out << f + 1 << " 3 2 1 1 " << faces[f][0] + 1 << ' ' << faces[f][1] + 1 << ' ' << faces[f][2] + 1 << ' '
          << faces[f][3] + 1 << '\n';
    out << "$EndElements\n";
    return out.str ();
  }

  TriangleSurface
  read (const std::string &path, const double scale = 1.)
  {
    std::vector<Vec3> corners;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    spall::rigid::read_gmsh_surface (path, scale, "test", corners, triangles);
    return TriangleSurface (corners, triangles, "test");
  }

  TEST (TriangleSurface, AGmshBoxHasTheBoxsMassAndDistance)
  {
    const Vec3 h{0.1, 0.05, 0.025};
    const TriangleSurface mesh = read (write_file ("box.msh", box_msh_2 (1e3 * h, {300., -200., 100.}, 0.)), 1e-3);
    const auto box = spall::rigid::BodyShape::box (h);
    const auto exact = box.unit_density_properties ();
    EXPECT_NEAR (mesh.volume (), exact.volume, 1e-16);
    EXPECT_NEAR (mesh.centroid ().x, 0.3, 1e-15);
    EXPECT_NEAR (mesh.centroid ().y, -0.2, 1e-15);
    // Principal moments in increasing order here (x the longest side: the smallest moment).
    double worst = 0.;
    for (unsigned int i = 0; i < 3; ++i)
      worst = std::max (worst, std::abs (mesh.principal_moments ()[i] - exact.principal_moments[i]));
    EXPECT_LT (worst, 1e-14 * exact.principal_moments.z);
    // The signed distance and normal, at a face, an edge, a corner and inside.
    for (const Vec3 x : {Vec3{0.02, 0.01, 0.04}, Vec3{0.13, 0.07, 0.}, Vec3{-0.12, 0.06, -0.03}, Vec3{0.05, 0.01, 0.005},
                         Vec3{0.09, -0.03, 0.02}})
      {
        const auto a = mesh.locate (x), b = box.locate (x);
        EXPECT_NEAR (a.distance, b.distance, 1e-15) << x.x << ' ' << x.y << ' ' << x.z;
        EXPECT_LT (norm (a.normal - b.normal), 1e-12) << x.x << ' ' << x.y << ' ' << x.z;
      }
  }

  TEST (TriangleSurface, ATurnedBoxIsFoundInItsPrincipalFrame)
  {
    const double turn = 0.3;
    const TriangleSurface mesh = read (write_file ("turned.msh", box_msh_2 ({0.1, 0.05, 0.025}, {}, turn)));
    // Its longest side (its smallest moment) lies along (cos 0.3, sin 0.3, 0) of the file.
    const Vec3 first = mesh.axes ().column (0);
    EXPECT_NEAR (std::abs (first.x * std::cos (turn) + first.y * std::sin (turn)), 1., 1e-12);
    // And its distance is the box's in that frame.
    const auto box = spall::rigid::BodyShape::box ({0.1, 0.05, 0.025});
    const Vec3 x{0.11, -0.02, 0.01};
    EXPECT_NEAR (mesh.locate (x).distance, box.locate (x).distance, 1e-12);
  }

  TEST (TriangleSurface, AnOctahedronInFormatFourHasTheClosedForms)
  {
    // |x| + |y| + |z| <= a: V = 4 a^3 / 3, every moment V a^2 / 5; its triangles face in.
    const double a = 0.2;
    std::ostringstream out;
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 6 1 6\n2 1 0 6\n1\n2\n3\n4\n5\n6\n"
        << a << " 0 0\n" << -a << " 0 0\n0 " << a << " 0\n0 " << -a << " 0\n0 0 " << a << "\n0 0 " << -a << "\n"
        << "$EndNodes\n$Elements\n1 8 1 8\n2 1 2 8\n";
    const int faces[8][3] = {{1, 5, 3}, {3, 5, 2}, {2, 5, 4}, {4, 5, 1}, {1, 3, 6}, {3, 2, 6}, {2, 4, 6}, {4, 1, 6}};
    for (int f = 0; f < 8; ++f)
      out << f + 1 << ' ' << faces[f][0] << ' ' << faces[f][1] << ' ' << faces[f][2] << '\n';
    out << "$EndElements\n";
    const TriangleSurface mesh = read (write_file ("octahedron.msh", out.str ()));
    const double volume = 4. / 3. * a * a * a;
    EXPECT_NEAR (mesh.volume (), volume, 1e-17);
    for (unsigned int i = 0; i < 3; ++i)
      EXPECT_NEAR (mesh.principal_moments ()[i], volume * a * a / 5., 1e-18);
    EXPECT_NEAR (mesh.locate ({0., 0., 0.}).distance, -a / std::sqrt (3.), 1e-15);
    EXPECT_NEAR (mesh.locate ({0., 0., 2. * a}).distance, a, 1e-15) << "beyond a corner";
  }

  std::string
  refusal (const std::string &name, const std::string &text)
  {
    try
      {
        read (write_file (name, text));
      }
    catch (const spall::base::InputError &e)
      {
        return e.what ();
      }
    return "";
  }

  TEST (TriangleSurface, OpenOrMisorientedSurfacesAreRefused)
  {
    std::string box = box_msh_2 ({0.1, 0.1, 0.1}, {}, 0.);
    std::string open = box;
    open.replace (open.find ("$Elements\n6\n"), 12, "$Elements\n5\n");
    open.erase (open.find ("6 3 2 1 1"), open.find ("$EndElements") - open.find ("6 3 2 1 1"));
    EXPECT_NE (refusal ("open.msh", open).find ("the surface is not closed: the edge from"), std::string::npos)
      << refusal ("open.msh", open);
    std::string flipped = box;
    flipped.replace (flipped.find ("1 3 2 1 1 1 3 4 2"), 17, "1 3 2 1 1 2 4 3 1");
    EXPECT_NE (refusal ("flipped.msh", flipped).find ("the triangles are not oriented alike"), std::string::npos)
      << refusal ("flipped.msh", flipped);
    EXPECT_NE (refusal ("none.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n").find ("holds no triangle"),
               std::string::npos);
    EXPECT_NE (refusal ("binary.msh", "$MeshFormat\n4.1 1 8\n").find ("a binary gmsh file"), std::string::npos);
  }
} // namespace
