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

  std::string
  suggestion_for (const dealii::ParameterHandler &prm, const std::string &text, const std::string &message)
  {
    std::smatch line, entry, subsection;
    if (!std::regex_search (message, line, std::regex ("Line <([0-9]+)>")))
      return "";
    const std::string path = subsection_at_line (text, static_cast<unsigned int> (std::stoul (line[1])));
    std::string name;
    if (std::regex_search (message, entry, std::regex ("No entry with name <([^>]*)>")))
      name = closest_name (entry[1], declared_names (prm, path, false));
    else if (std::regex_search (message, subsection, std::regex ("no such subsection to be entered: (.*)")))
      name = closest_name (trim (subsection[1]), declared_names (prm, path, true));
    if (name.empty ())
      return "";
    return " Did you mean '" + name + "'" + (path.empty () ? "" : " (in subsection '" + path + "')") + "?";
  }
} // namespace spall::scene
