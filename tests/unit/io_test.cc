#include <spall/io/history_writer.h>
#include <spall/io/json_writer.h>
#include <spall/io/frame_series.h>
#include <spall/io/vtu_writer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace spall::io::internal
{
  // Defined in vtu_writer.cc, kept out of the public header.
  std::string base64_encode (const std::string &bytes);
} // namespace spall::io::internal

namespace
{
  namespace fs = std::filesystem;
  using namespace spall;

  /** A fresh directory per test, removed afterwards. */
  class IoTest : public ::testing::Test
  {
  protected:
    void
    SetUp () override
    {
      const auto *info = ::testing::UnitTest::GetInstance ()->current_test_info ();
      // The random suffix keeps concurrent runs of the suite apart.
      dir = fs::temp_directory_path () / ("spall_io_test_" + std::string (info->name ()) +
                                          "_" + std::to_string (std::random_device {}()));
      fs::remove_all (dir);
      fs::create_directories (dir);
    }
    void
    TearDown () override
    {
      fs::remove_all (dir);
    }
    std::string
    path (const std::string &name) const
    {
      return (dir / name).string ();
    }
    fs::path dir;
  };

  std::string
  read_text (const std::string &filename)
  {
    std::ifstream in (filename, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf ();
    return s.str ();
  }

  /** The only unnamed array: the point coordinates. */
  const std::string points_array = "<DataArray type=\"Float64\" NumberOfComponents=\"3\"";

  /** Independent of the writer's encoder: a plain table-lookup decoder. */
  std::string
  base64_decode (const std::string &text)
  {
    const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::uint32_t buffer = 0;
    int n_bits = 0;
    for (const char c : text)
      {
        if (c == '=')
          break;
        const std::size_t v = alphabet.find (c);
        if (v == std::string::npos)
          throw std::runtime_error ("bad base64 character");
        buffer = (buffer << 6) | static_cast<std::uint32_t> (v);
        n_bits += 6;
        if (n_bits >= 8)
          {
            n_bits -= 8;
            out += static_cast<char> ((buffer >> n_bits) & 0xff);
          }
      }
    return out;
  }

  /** The base64 text of the DataArray whose opening tag contains @p marker. */
  std::string
  payload_after (const std::string &xml, const std::string &marker)
  {
    const std::size_t at = xml.find (marker);
    if (at == std::string::npos)
      throw std::runtime_error ("no " + marker);
    const std::size_t begin = xml.find ('>', at) + 1, end = xml.find ("</DataArray>", begin);
    std::string text = xml.substr (begin, end - begin);
    text.erase (0, text.find_first_not_of (" \n"));
    text.erase (text.find_last_not_of (" \n") + 1);
    return text;
  }

  std::size_t
  count (const std::string &text, const std::string &what)
  {
    std::size_t n = 0;
    for (std::size_t at = text.find (what); at != std::string::npos;
         at = text.find (what, at + 1))
      ++n;
    return n;
  }

  io::PointsAndLines
  small_grid ()
  {
    io::PointsAndLines grid;
    grid.points = {{0., 0., 0.}, {1., 2., 3.}, {0.1, -1. / 3., 1e-300}};
    grid.lines = {{0, 2}};
    grid.point_data.push_back ({"radius", 1, {0.5, 0.25, 0.125}});
    grid.point_data.push_back ({"velocity", 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}});
    grid.cell_data.push_back ({"strain", 1, {0., 0., 0., 0.01}});
    return grid;
  }
} // namespace

TEST_F (IoTest, VtuStructure)
{
  io::write_vtu (path ("a.vtu"), small_grid ());
  const std::string xml = read_text (path ("a.vtu"));
  EXPECT_FALSE (fs::exists (path ("a.vtu.tmp")));
  EXPECT_EQ (xml.rfind ("<?xml", 0), 0u);
  EXPECT_NE (xml.find ("type=\"UnstructuredGrid\""), std::string::npos);
  EXPECT_NE (xml.find ("header_type=\"UInt32\""), std::string::npos);
  EXPECT_NE (xml.find ("NumberOfPoints=\"3\""), std::string::npos);
  EXPECT_NE (xml.find ("NumberOfCells=\"4\""), std::string::npos);
  for (const char *name : {"radius", "velocity", "strain", "connectivity", "offsets", "types"})
    EXPECT_NE (xml.find ("Name=\"" + std::string (name) + "\""), std::string::npos) << name;
  EXPECT_EQ (count (xml, "<DataArray"), 7u);
  EXPECT_EQ (count (xml, "</DataArray>"), 7u);
  EXPECT_LT (xml.find ("<PointData>"), xml.find ("</PointData>"));
  EXPECT_LT (xml.find ("</CellData>"), xml.find ("<Points>"));
  EXPECT_NE (xml.find ("</VTKFile>"), std::string::npos);
}

TEST_F (IoTest, VtuPointsDecodeExactly)
{
  const io::PointsAndLines grid = small_grid ();
  io::write_vtu (path ("a.vtu"), grid);
  const std::string xml = read_text (path ("a.vtu"));
  const std::string bytes = base64_decode (payload_after (xml, points_array));
  ASSERT_EQ (bytes.size (), 4 + 9 * sizeof (double));
  std::uint32_t n_bytes;
  std::memcpy (&n_bytes, bytes.data (), 4);
  EXPECT_EQ (n_bytes, 9 * sizeof (double));
  double xyz[9];
  std::memcpy (xyz, bytes.data () + 4, sizeof (xyz));
  for (unsigned int p = 0; p < 3; ++p)
    for (unsigned int d = 0; d < 3; ++d)
      EXPECT_EQ (xyz[3 * p + d], grid.points[p][d]) << p << " " << d;
}

TEST_F (IoTest, VtuCells)
{
  io::write_vtu (path ("a.vtu"), small_grid ());
  const std::string xml = read_text (path ("a.vtu"));
  const auto int64s = [&] (const std::string &name) {
    const std::string bytes = base64_decode (payload_after (xml, "Name=\"" + name + "\""));
    std::vector<std::int64_t> v ((bytes.size () - 4) / 8);
    std::memcpy (v.data (), bytes.data () + 4, v.size () * 8);
    return v;
  };
  EXPECT_EQ (int64s ("connectivity"), (std::vector<std::int64_t> {0, 1, 2, 0, 2}));
  EXPECT_EQ (int64s ("offsets"), (std::vector<std::int64_t> {1, 2, 3, 5}));
  EXPECT_EQ (base64_decode (payload_after (xml, "Name=\"types\"")).substr (4),
             std::string ("\x01\x01\x01\x03"));
}

TEST_F (IoTest, VtuEmptyAndChecks)
{
  io::write_vtu (path ("empty.vtu"), io::PointsAndLines ());
  const std::string xml = read_text (path ("empty.vtu"));
  EXPECT_NE (xml.find ("NumberOfPoints=\"0\" NumberOfCells=\"0\""), std::string::npos);
  EXPECT_EQ (base64_decode (payload_after (xml, points_array)), std::string (4, '\0'));

  io::PointsAndLines lines_only = small_grid ();
  lines_only.with_vertex_cells = false;
  lines_only.cell_data.clear ();
  io::write_vtu (path ("lines.vtu"), lines_only);
  EXPECT_NE (read_text (path ("lines.vtu")).find ("NumberOfCells=\"1\""), std::string::npos);

  io::PointsAndLines bad = small_grid ();
  bad.point_data[1].values.pop_back ();
  EXPECT_THROW (io::write_vtu (path ("bad.vtu"), bad), std::runtime_error);
  bad = small_grid ();
  bad.lines.push_back ({1, 3});
  EXPECT_THROW (io::write_vtu (path ("bad.vtu"), bad), std::runtime_error);
}

TEST_F (IoTest, Base64RoundTrip)
{
  EXPECT_EQ (io::internal::base64_encode ("Man"), "TWFu");
  EXPECT_EQ (io::internal::base64_encode ("Ma"), "TWE=");
  EXPECT_EQ (io::internal::base64_encode ("M"), "TQ==");
  for (std::size_t n = 0; n <= 10; ++n)
    {
      std::string bytes;
      for (std::size_t i = 0; i < n; ++i)
        bytes += static_cast<char> ((37 * i + 250) & 0xff); // crosses 0xff and 0x00
      const std::string text = io::internal::base64_encode (bytes);
      EXPECT_EQ (text.size (), (n + 2) / 3 * 4) << n;
      EXPECT_EQ (base64_decode (text), bytes) << n;
    }
}

TEST_F (IoTest, Pvtu)
{
  io::write_pvtu (path ("a.pvtu"), {"a_0.vtu", "a_1.vtu"}, small_grid ());
  const std::string xml = read_text (path ("a.pvtu"));
  EXPECT_NE (xml.find ("type=\"PUnstructuredGrid\""), std::string::npos);
  EXPECT_NE (xml.find ("<PDataArray type=\"Float64\" Name=\"velocity\" "
                       "NumberOfComponents=\"3\"/>"),
             std::string::npos);
  EXPECT_LT (xml.find ("<PCellData>"), xml.find ("Name=\"strain\""));
  EXPECT_NE (xml.find ("<PPoints>"), std::string::npos);
  EXPECT_NE (xml.find ("<Piece Source=\"a_0.vtu\"/>"), std::string::npos);
  EXPECT_NE (xml.find ("<Piece Source=\"a_1.vtu\"/>"), std::string::npos);
}

TEST_F (IoTest, PvdAfterTwoAdds)
{
  io::FrameSeries frames ("run");
  EXPECT_EQ (frames.frame_name (12), "run_00012");
  frames.record (dir.string (), 0., "out_0.pvtu");
  frames.record (dir.string (), 0.1, "out_1.pvtu");
  const std::string xml = read_text (path ("run.pvd"));
  EXPECT_NE (xml.find ("type=\"Collection\""), std::string::npos);
  EXPECT_EQ (count (xml, "<DataSet"), 2u);
  EXPECT_NE (xml.find ("timestep=\"0\" group=\"\" part=\"0\" file=\"out_0.pvtu\""),
             std::string::npos);
  EXPECT_NE (xml.find ("timestep=\"0.10000000000000001\" group=\"\" part=\"0\" "
                       "file=\"out_1.pvtu\""),
             std::string::npos);
  EXPECT_LT (xml.find ("out_0.pvtu"), xml.find ("out_1.pvtu"));
  EXPECT_FALSE (fs::exists (path ("run.pvd.tmp")));
}

TEST_F (IoTest, HistoryRoundTripIsBitExact)
{
  const std::vector<std::vector<double>> rows = {
    {0., 0.1, 1. / 3.},
    {1e-300, -2.5e17, std::numeric_limits<double>::denorm_min ()},
    {std::nextafter (1., 2.), -0., std::numeric_limits<double>::max ()}};
  {
    io::HistoryWriter writer (path ("history.csv"), {"time", "energy", "force"});
    for (const auto &row : rows)
      writer.write_row (row);
    EXPECT_THROW (writer.write_row ({1., 2.}), std::runtime_error);
  }
  EXPECT_EQ (read_text (path ("history.csv")).substr (0, 18), "time,energy,force\n");
  const io::History history = io::read_history (path ("history.csv"));
  EXPECT_EQ (history.columns, (std::vector<std::string> {"time", "energy", "force"}));
  ASSERT_EQ (history.rows.size (), rows.size ());
  for (std::size_t r = 0; r < rows.size (); ++r)
    for (std::size_t c = 0; c < 3; ++c)
      {
        std::uint64_t a, b;
        std::memcpy (&a, &rows[r][c], 8);
        std::memcpy (&b, &history.rows[r][c], 8);
        EXPECT_EQ (a, b) << r << " " << c;
      }
  EXPECT_EQ (history.column ("energy"), (std::vector<double> {0.1, -2.5e17, -0.}));
}

TEST_F (IoTest, HistoryErrorsNameTheFile)
{
  const std::string missing = path ("no/such/dir/history.csv");
  try
    {
      io::HistoryWriter writer (missing, {"t"});
      FAIL () << "no exception";
    }
  catch (const std::runtime_error &e)
    {
      EXPECT_NE (std::string (e.what ()).find (missing), std::string::npos);
    }
  {
    io::HistoryWriter writer (path ("h.csv"), {"t", "e"});
    try
      {
        writer.write_row ({1.});
        FAIL () << "no exception";
      }
    catch (const std::runtime_error &e)
      {
        EXPECT_NE (std::string (e.what ()).find (path ("h.csv")), std::string::npos);
      }
  }
  const io::History history = io::read_history (path ("h.csv"));
  try
    {
      history.column ("x");
      FAIL () << "no exception";
    }
  catch (const std::runtime_error &e)
    {
      const std::string what = e.what ();
      EXPECT_NE (what.find ("'x'"), std::string::npos) << what;
      EXPECT_NE (what.find ("t, e"), std::string::npos) << what;
    }
  EXPECT_THROW (io::read_history (missing), std::runtime_error);
}

TEST_F (IoTest, JsonEscapingOrderAndNull)
{
  io::JsonObject json;
  json.set ("zeta", 1.);
  json.set ("alpha", "quote\" back\\ tab\t nl\n bell\x07");
  io::JsonObject &run = json.child ("run");
  json.child ("other").set ("ok", true); // may reallocate storage: run must stay valid
  json.child ("third");
  run.set ("nan", std::nan (""));
  run.set ("inf", -std::numeric_limits<double>::infinity ());
  run.set ("third", 0.1);
  json.set ("zeta", 2.); // replaced in place, keeps its position
  EXPECT_EQ (json.to_string (), "{\n"
                                "  \"zeta\": 2,\n"
                                "  \"alpha\": \"quote\\\" back\\\\ tab\\t nl\\n bell\\u0007\",\n"
                                "  \"run\": {\n"
                                "    \"nan\": null,\n"
                                "    \"inf\": null,\n"
                                "    \"third\": 0.10000000000000001\n"
                                "  },\n"
                                "  \"other\": {\n"
                                "    \"ok\": true\n"
                                "  },\n"
                                "  \"third\": {}\n"
                                "}");
}

TEST_F (IoTest, JsonChildIsReusedAndCopiesAreDeep)
{
  io::JsonObject json;
  json.child ("a").set ("x", 1.);
  json.child ("a").set ("y", false);
  io::JsonObject copy = json;
  copy.child ("a").set ("x", 5.);
  EXPECT_EQ (json.to_string (), "{\n  \"a\": {\n    \"x\": 1,\n    \"y\": false\n  }\n}");
  EXPECT_NE (copy.to_string ().find ("\"x\": 5"), std::string::npos);
}
