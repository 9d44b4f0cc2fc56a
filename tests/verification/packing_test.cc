// Dense packings in scenes ([pack]): `spall pack` writes a packing file that a scene
// reads back exactly, with the lambda (interior coordination 12) and the compactness
// that 'auto' takes; the DEs are bonded with that lambda.
#include <spall/dem/dem_part.h>
#include <spall/dem/zone_packing.h>
#include <spall/base/exceptions.h>
#include <spall/scene/pack_command.h>

#include <gtest/gtest.h>

#include "scene_runner.h"

namespace
{
  using namespace spall;

  TEST (PackingFile, RoundTripIsExactAndBadLinesAreNamed)
  {
    dem::ZonePacking packing;
    packing.spheres = {{{0.1, 1. / 3., -2e-7}, 0.002}, {{M_PI, 0., 1e10}, 1. / 7.}};
    packing.lambda = 1.3612345678901234;
    packing.compactness = 0.61;
    const std::string path = std::string (SPALL_TEST_OUTPUT) + "/round_trip.pack";
    std::filesystem::create_directories (SPALL_TEST_OUTPUT);
    dem::write_packing_file (path, packing);
    const dem::ZonePacking back = dem::read_packing_file (path);
    ASSERT_EQ (back.spheres.size (), 2u);
    for (std::size_t i = 0; i < 2; ++i)
      {
        EXPECT_EQ (back.spheres[i].centre.x, packing.spheres[i].centre.x);
        EXPECT_EQ (back.spheres[i].centre.y, packing.spheres[i].centre.y);
        EXPECT_EQ (back.spheres[i].centre.z, packing.spheres[i].centre.z);
        EXPECT_EQ (back.spheres[i].radius, packing.spheres[i].radius);
      }
    EXPECT_EQ (*back.lambda, *packing.lambda);
    EXPECT_EQ (*back.compactness, *packing.compactness);
    // Read as one rank's piece (the test runs on one): the same, with ids in order.
    const dem::ZonePacking piece = dem::read_packing_file_piece (path);
    EXPECT_TRUE (piece.in_pieces);
    ASSERT_EQ (piece.spheres.size (), 2u);
    EXPECT_EQ (piece.ids, (std::vector<std::uint64_t>{0, 1}));
    EXPECT_EQ (piece.spheres[1].centre.z, packing.spheres[1].centre.z);
    EXPECT_EQ (*piece.lambda, *packing.lambda);

    // The last header value counts, by either reader; a bad line is named.
    std::ofstream (path) << "# lambda 1.2\n0 0 0 0.1\n# lambda 1.4\n0 0 1 -0.1\n";
    for (const bool in_pieces : {false, true})
      try
        {
          in_pieces ? dem::read_packing_file_piece (path) : dem::read_packing_file (path);
          ADD_FAILURE () << "a negative radius was accepted";
        }
      catch (const spall::base::InputError &e)
        {
          EXPECT_NE (std::string (e.what ()).find (path + "', line 4"), std::string::npos) << e.what ();
        }
    std::ofstream (path) << "# lambda 1.2\n0 0 0 0.1\n# lambda 1.4\n0 0 1 0.1";
    EXPECT_EQ (*dem::read_packing_file (path).lambda, 1.4);
    const dem::ZonePacking unterminated = dem::read_packing_file_piece (path);
    EXPECT_EQ (*unterminated.lambda, 1.4);
    EXPECT_EQ (unterminated.spheres.size (), 2u) << "the last line, without a newline, was lost";
  }

  TEST (PackingFile, SceneReadsBackWhatSpallPackWrote)
  {
    const std::string l_block = std::string (SPALL_TEST_DIR) + "/../../examples/packing/l_block.prm";
    const std::string pack = std::string (SPALL_TEST_OUTPUT) + "/l_block.pack";
    std::filesystem::create_directories (SPALL_TEST_OUTPUT);
    std::ostringstream log;
    scene::pack_scene (scene::SceneFile (l_block), pack, log);
    const dem::ZonePacking written = dem::read_packing_file (pack);

    std::string text = spall::testing::read_scene ("../../examples/packing/l_block.prm");
    text = spall::testing::with_entry (text, "Type  ", "file\n    set File = " + pack);
    spall::testing::SceneRun run ("packing_from_file", text);
    const auto &dem_part = run.scene->find_part<dem::DemPart> ();
    const dem::ParticleStore &p = dem_part.store ();
    // Same spheres in the same order (ids), none dropped: every DE has links at lambda.
    ASSERT_EQ (p.n_owned, written.spheres.size ());
    for (std::size_t i = 0; i < p.n_owned; ++i)
      EXPECT_EQ (p.position[i].x, written.spheres[p.global_id[i]].centre.x);
    // The bonds are those of lambda: every link within lambda (R_I + R_J).
    const dem::CohesiveLinks &links = dem_part.links ();
    double longest = 0.;
    for (std::size_t l = 0; l < links.size (); ++l)
      longest = std::max (longest, links.initial_distance[l] /
                                     (p.radius[links.first[l]] + p.radius[links.second[l]]));
    EXPECT_LE (longest, *written.lambda);
    EXPECT_GT (longest, *written.lambda - 0.01);
    EXPECT_GT (*written.lambda, 1.2);
    EXPECT_LT (*written.lambda, 1.5);
    std::cout << log.str ();
  }
} // namespace

namespace
{
  TEST (PackingFile, CylinderMeshIsPackedWhole)
  {
    // An unrefined cylinder mesh: its vertices span only +-R/sqrt(2) across, the
    // packing must still fill the true cylinder (volume pi R^2 L within 1 %).
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/cylinder_pack";
    std::filesystem::create_directories (dir);
    const std::string scene = dir + "/cylinder.prm";
    std::ofstream (scene) << "subsection Mesh\n set Shape = cylinder\n set Cylinder radius = 0.05\n"
                             " set Cylinder length = 0.1\nend\nsubsection DEM\n subsection Packing\n"
                             "  set Type = dense\n  set Radius = 0.005\n end\nend\n";
    std::ostringstream log;
    spall::scene::pack_scene (spall::scene::SceneFile (scene), dir + "/cylinder.pack", log);
    std::ifstream in (dir + "/cylinder.pack.json");
    const std::string json ((std::istreambuf_iterator<char> (in)), std::istreambuf_iterator<char> ());
    const auto at = json.find ("\"volume\": ");
    ASSERT_NE (at, std::string::npos) << json;
    const double volume = std::stod (json.substr (at + 10));
    EXPECT_NEAR (volume, M_PI * 0.05 * 0.05 * 0.1, 0.01 * M_PI * 0.05 * 0.05 * 0.1);
    const dem::ZonePacking packing = dem::read_packing_file (dir + "/cylinder.pack");
    double widest = 0.;
    for (const auto &s : packing.spheres)
      widest = std::max (widest, std::hypot (s.centre.x, s.centre.y) + s.radius);
    EXPECT_GT (widest, 0.049); // DEs reach the curved surface
    EXPECT_LE (widest, 0.05 + 0.01 * 0.0025);
  }
} // namespace
