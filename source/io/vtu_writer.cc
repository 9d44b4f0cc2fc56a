#include <spall/io/vtu_writer.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace spall::io
{
  namespace internal
  {
    /**
     * Standard base64 (RFC 4648, with '=' padding). Not in the header: only the VTK
     * writer and its unit test (which declares it) need it.
     */
    std::string
    base64_encode (const std::string &bytes)
    {
      static const char alphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
      std::string out;
      out.reserve ((bytes.size () + 2) / 3 * 4);
      std::size_t i = 0;
      for (; i + 3 <= bytes.size (); i += 3)
        {
          const std::uint32_t triple = (std::uint32_t (std::uint8_t (bytes[i])) << 16) |
                                       (std::uint32_t (std::uint8_t (bytes[i + 1])) << 8) |
                                       std::uint32_t (std::uint8_t (bytes[i + 2]));
          for (int shift = 18; shift >= 0; shift -= 6)
            out += alphabet[(triple >> shift) & 0x3f];
        }
      const std::size_t rest = bytes.size () - i;
      if (rest > 0)
        {
          std::uint32_t triple = std::uint32_t (std::uint8_t (bytes[i])) << 16;
          if (rest == 2)
            triple |= std::uint32_t (std::uint8_t (bytes[i + 1])) << 8;
          out += alphabet[(triple >> 18) & 0x3f];
          out += alphabet[(triple >> 12) & 0x3f];
          out += rest == 2 ? alphabet[(triple >> 6) & 0x3f] : '=';
          out += '=';
        }
      return out;
    }
  } // namespace internal

  namespace
  {
    /** The data are written in the machine's byte order, which the file declares. */
    const char *
    byte_order ()
    {
      const std::uint16_t one = 1;
      unsigned char first;
      std::memcpy (&first, &one, 1);
      return first == 1 ? "LittleEndian" : "BigEndian";
    }

    std::string
    xml_escape (const std::string &text)
    {
      std::string out;
      for (const char c : text)
        switch (c)
          {
          case '&': out += "&amp;"; break;
          case '<': out += "&lt;"; break;
          case '>': out += "&gt;"; break;
          case '"': out += "&quot;"; break;
          default: out += c;
          }
      return out;
    }

    /** Raw bytes of @p values, as a string so that the base64 encoder can take them. */
    template <typename T>
    std::string
    as_bytes (const std::vector<T> &values)
    {
      std::string bytes (values.size () * sizeof (T), '\0');
      if (!values.empty ())
        std::memcpy (bytes.data (), values.data (), bytes.size ());
      return bytes;
    }

    /**
     * The inline binary payload of a DataArray: a UInt32 byte count followed by the
     * data, base64-encoded as a single stream (what VTK reads for uncompressed data).
     */
    std::string
    binary_payload (const std::string &data)
    {
      if (data.size () > std::numeric_limits<std::uint32_t>::max ())
        throw std::runtime_error ("write_vtu: data array of " + std::to_string (data.size ()) +
                                  " bytes exceeds the UInt32 header limit");
      const std::uint32_t n_bytes = static_cast<std::uint32_t> (data.size ());
      std::string block (sizeof (n_bytes), '\0');
      std::memcpy (block.data (), &n_bytes, sizeof (n_bytes));
      return internal::base64_encode (block + data);
    }

    /** One <DataArray .../> element; @p name may be empty (the points have none). */
    void
    write_data_array (std::ostream &out, const std::string &type, const std::string &name,
                      const unsigned int n_components, const std::string &data)
    {
      out << "        <DataArray type=\"" << type << "\"";
      if (!name.empty ())
        out << " Name=\"" << xml_escape (name) << "\"";
      out << " NumberOfComponents=\"" << n_components << "\" format=\"binary\">\n"
          << "          " << binary_payload (data) << "\n"
          << "        </DataArray>\n";
    }

    /** Catches arrays whose size does not match the grid before they corrupt the file. */
    void
    check_array (const DataArray &array, const std::size_t n_entries, const char *where)
    {
      if (array.n_components == 0 || array.values.size () != array.n_components * n_entries)
        throw std::runtime_error (
          std::string ("write_vtu: ") + where + " array '" + array.name + "' has " +
          std::to_string (array.values.size ()) + " values, expected " +
          std::to_string (n_entries) + " x " + std::to_string (array.n_components));
    }

    void
    write_arrays (std::ostream &out, const char *tag, const std::vector<DataArray> &arrays,
                  const std::size_t n_entries)
    {
      out << "      <" << tag << ">\n";
      for (const DataArray &array : arrays)
        {
          check_array (array, n_entries, tag);
          write_data_array (out, "Float64", array.name, array.n_components,
                            as_bytes (array.values));
        }
      out << "      </" << tag << ">\n";
    }

    void
    write_points (std::ostream &out, const std::vector<base::Vec3> &points)
    {
      std::vector<double> xyz;
      xyz.reserve (3 * points.size ());
      for (const base::Vec3 &p : points)
        xyz.insert (xyz.end (), {p.x, p.y, p.z});
      out << "      <Points>\n";
      write_data_array (out, "Float64", "", 3, as_bytes (xyz));
      out << "      </Points>\n";
    }

    void
    write_cells (std::ostream &out, const PointsAndLines &grid)
    {
      constexpr std::uint8_t vtk_vertex = 1, vtk_line = 3, vtk_triangle = 5;
      std::vector<std::int64_t> connectivity, offsets;
      std::vector<std::uint8_t> types;
      if (grid.with_vertex_cells)
        for (std::size_t i = 0; i < grid.points.size (); ++i)
          {
            connectivity.push_back (static_cast<std::int64_t> (i));
            offsets.push_back (static_cast<std::int64_t> (connectivity.size ()));
            types.push_back (vtk_vertex);
          }
      for (const auto &[a, b] : grid.lines)
        {
          if (a >= grid.points.size () || b >= grid.points.size ())
            throw std::runtime_error ("write_vtu: line (" + std::to_string (a) + ", " +
                                      std::to_string (b) + ") refers to a point beyond the " +
                                      std::to_string (grid.points.size ()) + " points");
          connectivity.insert (connectivity.end (), {std::int64_t (a), std::int64_t (b)});
          offsets.push_back (static_cast<std::int64_t> (connectivity.size ()));
          types.push_back (vtk_line);
        }
      for (const auto &triangle : grid.triangles)
        {
          for (const std::uint32_t corner : triangle)
            {
              if (corner >= grid.points.size ())
                throw std::runtime_error ("write_vtu: a triangle refers to point " + std::to_string (corner) +
                                          ", beyond the " + std::to_string (grid.points.size ()) + " points");
              connectivity.push_back (static_cast<std::int64_t> (corner));
            }
          offsets.push_back (static_cast<std::int64_t> (connectivity.size ()));
          types.push_back (vtk_triangle);
        }
      out << "      <Cells>\n";
      write_data_array (out, "Int64", "connectivity", 1, as_bytes (connectivity));
      write_data_array (out, "Int64", "offsets", 1, as_bytes (offsets));
      write_data_array (out, "UInt8", "types", 1, as_bytes (types));
      out << "      </Cells>\n";
    }

    std::size_t
    n_cells (const PointsAndLines &grid)
    {
      return (grid.with_vertex_cells ? grid.points.size () : 0) + grid.lines.size () + grid.triangles.size ();
    }

    std::string
    vtk_file_open_tag (const char *type, const char *version, const bool with_header_type)
    {
      std::string tag = std::string ("<VTKFile type=\"") + type + "\" version=\"" + version +
                        "\" byte_order=\"" + byte_order () + "\"";
      if (with_header_type)
        tag += " header_type=\"UInt32\"";
      return "<?xml version=\"1.0\"?>\n" + tag + ">\n";
    }

    void
    declare_arrays (std::ostream &out, const char *tag, const std::vector<DataArray> &arrays)
    {
      out << "    <" << tag << ">\n";
      for (const DataArray &array : arrays)
        out << "      <PDataArray type=\"Float64\" Name=\"" << xml_escape (array.name)
            << "\" NumberOfComponents=\"" << array.n_components << "\"/>\n";
      out << "    </" << tag << ">\n";
    }
  } // namespace

  void
  write_vtu (const std::string &filename, const PointsAndLines &grid)
  {
    std::ostringstream out;
    // Classic locale: no digit grouping in the counts whatever the global locale.
    out.imbue (std::locale::classic ());
    out << vtk_file_open_tag ("UnstructuredGrid", "1.0", true) << "  <UnstructuredGrid>\n"
        << "    <Piece NumberOfPoints=\"" << grid.points.size () << "\" NumberOfCells=\""
        << n_cells (grid) << "\">\n";
    write_arrays (out, "PointData", grid.point_data, grid.points.size ());
    write_arrays (out, "CellData", grid.cell_data, n_cells (grid));
    write_points (out, grid.points);
    write_cells (out, grid);
    out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
    write_file_atomically (filename, out.str ());
  }

  void
  write_pvtu (const std::string &filename, const std::vector<std::string> &piece_files,
              const PointsAndLines &layout)
  {
    std::ostringstream out;
    out.imbue (std::locale::classic ());
    out << vtk_file_open_tag ("PUnstructuredGrid", "1.0", true)
        << "  <PUnstructuredGrid GhostLevel=\"0\">\n";
    declare_arrays (out, "PPointData", layout.point_data);
    declare_arrays (out, "PCellData", layout.cell_data);
    out << "    <PPoints>\n"
        << "      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
        << "    </PPoints>\n";
    for (const std::string &piece : piece_files)
      out << "    <Piece Source=\"" << xml_escape (piece) << "\"/>\n";
    out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    write_file_atomically (filename, out.str ());
  }

  void
  write_pvd (const std::string &filename, const std::vector<std::pair<double, std::string>> &entries)
  {
    std::ostringstream out;
    // Classic locale: '.' as decimal separator whatever the global locale.
    out.imbue (std::locale::classic ());
    out << std::setprecision (17) << vtk_file_open_tag ("Collection", "0.1", false)
        << "  <Collection>\n";
    for (const auto &[t, f] : entries)
      out << "    <DataSet timestep=\"" << t << "\" group=\"\" part=\"0\" file=\""
          << xml_escape (f) << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    write_file_atomically (filename, out.str ());
  }

  void
  write_file_atomically (const std::string &filename, const std::string &text)
  {
    const std::string tmp = filename + ".tmp";
    {
      std::ofstream out (tmp, std::ios::binary | std::ios::trunc);
      if (!out)
        throw std::runtime_error ("cannot open '" + tmp + "' for writing: " +
                                  std::strerror (errno));
      out.write (text.data (), static_cast<std::streamsize> (text.size ()));
      out.close ();
      if (!out)
        {
          std::remove (tmp.c_str ());
          throw std::runtime_error ("cannot write '" + tmp + "' (disk full?)");
        }
    }
    if (std::rename (tmp.c_str (), filename.c_str ()) != 0)
      {
        const std::string reason = std::strerror (errno);
        std::remove (tmp.c_str ());
        throw std::runtime_error ("cannot rename '" + tmp + "' to '" + filename +
                                  "': " + reason);
      }
  }
} // namespace spall::io
