// Packing files (`spall pack`, `Packing/Type = file`): written whole, read whole or in
// one piece per rank (zone_packing.h).
#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/dem/zone_packing.h>
#include <spall/io/file_text.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall::dem
{
  void
  write_packing_file (const std::string &filename, const ZonePacking &packing)
  {
    std::ostringstream out;
    out << "# spall packing: x y z r [m], one DE per line\n";
    char line[128];
    if (packing.report)
      out << "# " << packing.report->text () << "\n";
    for (const auto &[name, value] : {std::pair{"lambda", packing.lambda}, std::pair{"compactness", packing.compactness}})
      if (value)
        {
          std::snprintf (line, sizeof line, "# %s %.17g\n", name, *value);
          out << line;
        }
    for (const Sphere &s : packing.spheres)
      {
        std::snprintf (line, sizeof line, "%.17g %.17g %.17g %.17g\n", s.centre.x, s.centre.y, s.centre.z, s.radius);
        out << line;
      }
    io::write_file_atomically (filename, out.str ());
  }

  namespace
  {
    /**
     * Reads one line of a packing file into @p packing: a DE (`x y z r`), the header's
     * lambda or compactness, or nothing (another comment, a blank line). @p where names
     * the file and line in errors.
     */
    void
    read_line (std::string text, const std::string &where, ZonePacking &packing)
    {
      text = base::trim (text);
      if (text.empty () || text[0] == '#')
        {
          std::istringstream line (text.substr (std::min<std::size_t> (1, text.size ())));
          std::string name;
          double value = 0.;
          if (line >> name >> value && (name == "lambda" || name == "compactness"))
            {
              const bool is_lambda = name == "lambda";
              base::check_input (is_lambda ? (value >= 1. && value <= 3.) : (value > 0.05 && value <= 1.),
                                 where + ": " + name + " " + std::to_string (value) + " is outside " +
                                   (is_lambda ? "[1, 3]" : "(0.05, 1]"));
              (is_lambda ? packing.lambda : packing.compactness) = value;
            }
          return;
        }
      std::istringstream line (text);
      Sphere s;
      std::string extra;
      const bool ok = static_cast<bool> (line >> s.centre.x >> s.centre.y >> s.centre.z >> s.radius) &&
                      !(line >> extra) && s.radius > 0. && std::isfinite (s.radius);
      base::check_input (ok, where + ": expected 'x y z r' with r > 0, got '" + text + "'");
      packing.spheres.push_back (s);
    }

    std::string
    where_in (const std::string &filename, const std::size_t line)
    {
      return "packing file '" + filename + "', line " + std::to_string (line);
    }

    /** The offset of the first line that starts at or after @p offset (the file's size if none). */
    std::uintmax_t
    next_line_start (std::ifstream &in, const std::uintmax_t offset, const std::uintmax_t size)
    {
      if (offset == 0 || offset >= size)
        return std::min (offset, size);
      in.clear ();
      in.seekg (static_cast<std::streamoff> (offset - 1));
      std::string rest;
      std::getline (in, rest); // from the byte before: an empty rest if a line starts at offset
      // A last line without a newline runs to the end (and tellg() fails at the end).
      return in && !in.eof () ? static_cast<std::uintmax_t> (in.tellg ()) : size;
    }

    /** The header's values that this rank read, for the ranks to agree on the last one in the file. */
    struct HeaderValues
    {
      double lambda, compactness;
      bool has_lambda, has_compactness;
    };
  } // namespace

  ZonePacking
  read_packing_file (const std::string &filename)
  {
    io::require_regular_file (filename, "the packing file");
    std::ifstream in (filename);
    base::check_input (in.good (), "cannot read the packing file '" + filename + "'");
    ZonePacking packing;
    std::string text;
    for (std::size_t number = 1; std::getline (in, text); ++number)
      read_line (text, where_in (filename, number), packing);
    return packing;
  }

  ZonePacking
  read_packing_file_piece (const std::string &filename)
  {
    io::require_regular_file (filename, "the packing file");
    std::ifstream in (filename, std::ios::binary);
    base::check_input (in.good (), "cannot read the packing file '" + filename + "'");
    // Each rank reads the lines that start in its share of the bytes.
    const std::uintmax_t size = std::filesystem::file_size (filename);
    const unsigned int me = parallel::this_rank (), n = parallel::n_ranks ();
    const std::uintmax_t begin = next_line_start (in, size * me / n, size),
                         end = next_line_start (in, size * (me + 1) / n, size);
    std::string bytes (end - begin, '\0');
    in.clear ();
    in.seekg (static_cast<std::streamoff> (begin));
    in.read (bytes.data (), static_cast<std::streamsize> (bytes.size ()));
    base::check_input (in.good () || bytes.empty (), "cannot read the packing file '" + filename + "'");
    std::size_t n_lines = 0;
    for (const char c : bytes)
      n_lines += c == '\n';
    n_lines += !bytes.empty () && bytes.back () != '\n';
    const std::vector<std::size_t> lines = parallel::all_gather (std::vector<std::size_t>{n_lines});
    std::size_t number = 1;
    for (unsigned int r = 0; r < me; ++r)
      number += lines[r];
    ZonePacking packing;
    std::istringstream piece (bytes);
    bytes = {};
    for (std::string text; std::getline (piece, text); ++number)
      read_line (text, where_in (filename, number), packing);
    // Ids in the file's order.
    const std::vector<std::size_t> des = parallel::all_gather (std::vector<std::size_t>{packing.spheres.size ()});
    std::uint64_t id = 0;
    for (unsigned int r = 0; r < me; ++r)
      id += des[r];
    for (std::size_t k = 0; k < packing.spheres.size (); ++k)
      packing.ids.push_back (id + k);
    packing.in_pieces = true;
    // The last value in the file counts, as when it is read whole.
    const HeaderValues mine{packing.lambda.value_or (0.), packing.compactness.value_or (0.),
                            packing.lambda.has_value (), packing.compactness.has_value ()};
    for (const HeaderValues &h : parallel::all_gather (std::vector<HeaderValues>{mine}))
      {
        if (h.has_lambda)
          packing.lambda = h.lambda;
        if (h.has_compactness)
          packing.compactness = h.compactness;
      }
    return packing;
  }
} // namespace spall::dem
