#include <deal.II/base/parameter_handler.h>

#include <spall/scene/name_suggestion.h>

#include <algorithm>
#include <cctype>
#include <regex>
#include <sstream>

namespace spall::scene
{
  namespace
  {
    std::string
    lower (std::string s)
    {
      std::transform (s.begin (), s.end (), s.begin (), [] (unsigned char c) { return std::tolower (c); });
      return s;
    }

    std::size_t
    edit_distance (const std::string &a, const std::string &b)
    {
      std::vector<std::size_t> row (b.size () + 1);
      for (std::size_t j = 0; j <= b.size (); ++j)
        row[j] = j;
      for (std::size_t i = 1; i <= a.size (); ++i)
        {
          std::size_t diagonal = row[0];
          row[0] = i;
          for (std::size_t j = 1; j <= b.size (); ++j)
            {
              const std::size_t above = row[j];
              row[j] = std::min ({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
              diagonal = above;
            }
        }
      return row[b.size ()];
    }

    std::string
    trim (const std::string &s)
    {
      const auto from = s.find_first_not_of (" \t"), to = s.find_last_not_of (" \t\r");
      return from == std::string::npos ? "" : s.substr (from, to - from + 1);
    }

    /** "subsection NAME", "end" or "set NAME = ..." of a .prm line (comment removed). */
    struct PrmLine
    {
      enum Kind
      {
        other,
        open,
        close,
        entry
      } kind = other;
      std::string name;
    };

    PrmLine
    read_line (std::string line)
    {
      line = trim (line.substr (0, line.find ('#')));
      if (line.rfind ("subsection ", 0) == 0)
        return {PrmLine::open, trim (line.substr (11))};
      if (line == "end")
        return {PrmLine::close, ""};
      if (line.rfind ("set ", 0) == 0)
        return {PrmLine::entry, trim (line.substr (4, line.find ('=') - 4))};
      return {};
    }
  } // namespace

  std::string
  closest_name (const std::string &wrong, const std::vector<std::string> &candidates)
  {
    std::string best;
    std::size_t best_distance = std::string::npos;
    for (const std::string &c : candidates)
      {
        const std::size_t d = edit_distance (lower (wrong), lower (c));
        if (d < best_distance)
          best_distance = d, best = c;
      }
    const std::size_t allowed = std::max<std::size_t> (1, wrong.size () / 3);
    return best_distance <= allowed ? best : "";
  }

  std::vector<std::string>
  declared_names (const dealii::ParameterHandler &prm, const std::string &path, const bool subsections)
  {
    std::ostringstream listing;
    prm.print_parameters (listing, dealii::ParameterHandler::ShortPRM);
    std::istringstream in (listing.str ());
    std::vector<std::string> open, names;
    const auto here = [&] () {
      std::string p;
      for (const auto &s : open)
        p += (p.empty () ? "" : "/") + s;
      return p;
    };
    for (std::string line; std::getline (in, line);)
      {
        const PrmLine l = read_line (line);
        if (l.kind == PrmLine::open)
          {
            if (subsections && here () == path)
              names.push_back (l.name);
            open.push_back (l.name);
          }
        else if (l.kind == PrmLine::close && !open.empty ())
          open.pop_back ();
        else if (l.kind == PrmLine::entry && !subsections && here () == path)
          names.push_back (l.name);
      }
    return names;
  }

  std::string
  subsection_at_line (const std::string &text, const unsigned int line)
  {
    std::istringstream in (text);
    std::vector<std::string> open;
    unsigned int number = 0;
    for (std::string row; number + 1 < line && std::getline (in, row); ++number)
      {
        const PrmLine l = read_line (row);
        if (l.kind == PrmLine::open)
          open.push_back (l.name);
        else if (l.kind == PrmLine::close && !open.empty ())
          open.pop_back ();
      }
    std::string path;
    for (const auto &s : open)
      path += (path.empty () ? "" : "/") + s;
    return path;
  }

  namespace
  {
    /** closest_name for a subsection, numbered instances included. */
    std::string
    closest_subsection (const std::string &wrong, const std::vector<std::string> &candidates)
    {
      // A numbered instance with its prefix misspelt or its space lost ('Wal 2', 'Wall2'):
      // the closest prefix, with the number.
      std::smatch numbered;
      if (std::regex_match (wrong, numbered, std::regex ("(.*?[^0-9 ]) *([0-9]+)")))
        {
          std::vector<std::string> prefixes;
          for (const std::string &c : candidates)
            prefixes.push_back (std::regex_replace (c, std::regex (" [0-9]+$"), ""));
          const std::string prefix = closest_name (numbered[1], prefixes);
          if (!prefix.empty ())
            return prefix + " " + numbered[2].str ();
        }
      return closest_name (wrong, candidates);
    }

    /** The documentation of entry @p entry of subsection @p path, as `spall info --parameters` prints it. */
    std::string
    entry_documentation (const dealii::ParameterHandler &prm, const std::string &path, const std::string &entry)
    {
      std::ostringstream listing;
      prm.print_parameters (listing, dealii::ParameterHandler::PRM);
      std::istringstream in (listing.str ());
      std::vector<std::string> open;
      std::string comment;
      for (std::string line; std::getline (in, line);)
        {
          const std::string code = trim (line);
          if (code.rfind ("#", 0) == 0)
            {
              comment += (comment.empty () ? "" : " ") + trim (code.substr (1));
              continue;
            }
          const PrmLine l = read_line (line);
          std::string here;
          for (const auto &s : open)
            here += (here.empty () ? "" : "/") + s;
          if (l.kind == PrmLine::open)
            open.push_back (l.name);
          else if (l.kind == PrmLine::close && !open.empty ())
            open.pop_back ();
          else if (l.kind == PrmLine::entry && here == path && l.name == entry)
            return comment;
          comment.clear ();
        }
      return "";
    }

    /** " Is it in GPa? ..." when @p value is below the range of an entry in Pa by 1e9 or 1e6; else "". */
    std::string
    unit_hint (const dealii::ParameterHandler &prm, const std::string &path, const std::string &entry,
               const std::string &value, const std::string &pattern)
    {
      // A modulus or a strength given in GPa or MPa lands below a range in Pa.
      std::smatch range;
      if (!std::regex_search (pattern, range, std::regex ("Double ([-+0-9.e]+)\\.\\.\\.([-+0-9.e]+)")) ||
          entry_documentation (prm, path, entry).rfind ("[Pa]", 0) != 0)
        return "";
      double v = 0.;
      try
        {
          v = std::stod (value);
        }
      catch (const std::exception &)
        {
          return "";
        }
      const double low = std::stod (range[1]), high = std::stod (range[2]);
      for (const auto &[factor, unit] : {std::pair{1e9, "GPa"}, std::pair{1e6, "MPa"}})
        if (v > 0. && v < low && v * factor >= low && v * factor <= high)
          return " Is it in " + std::string (unit) + "? The entry is in Pa: " + value + (factor == 1e9 ? "e9" : "e6") + ".";
      return "";
    }

  } // namespace

  std::string
  suggestion_for (const dealii::ParameterHandler &prm, const std::string &text, const std::string &message)
  {
    std::smatch line, entry, subsection, value;
    if (!std::regex_search (message, line, std::regex ("Line <([0-9]+)>")))
      return "";
    const std::string path = subsection_at_line (text, static_cast<unsigned int> (std::stoul (line[1])));
    std::string name;
    if (std::regex_search (message, entry, std::regex ("No entry with name <([^>]*)>")))
      name = closest_name (entry[1], declared_names (prm, path, false));
    else if (std::regex_search (message, subsection, std::regex ("no such subsection to be entered: (.*)")))
      {
        // deal.II names it with its parents, dot-separated ("DEM.Wal 2").
        const std::string wrong = trim (subsection[1]);
        name = closest_subsection (wrong.substr (wrong.rfind ('.') + 1), declared_names (prm, path, true));
      }
    else if (std::regex_search (message, value,
                                std::regex ("The entry value\\s+([^\\n]*?)\\s+for the entry named\\s+([^\\n]*?)\\s+"
                                            "does not match the given pattern:\\s+(.*)")))
      return unit_hint (prm, path, trim (value[2]), trim (value[1]), value[3]);
    if (name.empty ())
      return "";
    return " Did you mean '" + name + "'" + (path.empty () ? "" : " (in subsection '" + path + "')") + "?";
  }
} // namespace spall::scene
