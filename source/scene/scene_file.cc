#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/io/file_text.h>
#include <spall/scene/name_suggestion.h>
#include <spall/scene/scene_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

namespace spall::scene
{
  namespace
  {
    std::string
    read_text (const std::string &path, const std::string &what)
    {
      io::require_regular_file (path, "the " + what);
      std::string text;
      base::check_input (io::read_file (path, text), "cannot open the " + what + " '" + path + "'");
      return text;
    }

    /** The first word of a parameter-file line, without comment ("" for none). */
    std::string
    first_word (const std::string &line, std::string &rest)
    {
      const std::string code = base::trim (line.substr (0, line.find ('#')));
      const auto blank = code.find_first_of (" \t");
      rest = blank == std::string::npos ? std::string () : base::trim (code.substr (blank));
      return code.substr (0, blank);
    }

    /** A --set setting taken apart: its subsection path and entry, and its value. */
    struct Setting
    {
      std::vector<std::string> path;
      std::string value;
      /** The value `off` or `on` for a whole subsection. */
      bool switches () const { return value == "off" || value == "on"; }
    };

    Setting
    parse_setting (const std::string &setting)
    {
      const auto equal = setting.find ('=');
      const std::string where = "--set '" + setting + "'";
      base::check_input (equal != std::string::npos && setting.find_first_of ("\n#") == std::string::npos,
                         where + ": expected SUBSECTION/.../ENTRY=VALUE, e.g. "
                                 "'Simulation/Time step factor=0.1' (no '#', one line), or SUBSECTION=off|on");
      const std::string names = setting.substr (0, equal);
      Setting s{dealii::Utilities::split_string_list (names, '/'), base::trim (setting.substr (equal + 1))};
      base::check_input (!s.path.empty () && names.back () != '/' &&
                           std::none_of (s.path.begin (), s.path.end (), [] (const std::string &n) { return n.empty (); }),
                         where + ": a subsection or entry name is empty");
      return s;
    }

    /**
     * Blanks (keeping the line count, hence deal.II's line numbers) the lines of every
     * block `subsection ...` whose path is @p path; says whether there was one.
     */
    bool
    blank_subsection (std::string &text, const std::vector<std::string> &path)
    {
      std::istringstream lines (text);
      std::string line, result;
      std::vector<std::string> open;
      std::size_t blanking_below = 0; // depth at which the blanked block started; 0: none
      bool found = false;
      while (std::getline (lines, line))
        {
          std::string rest;
          const std::string word = first_word (line, rest);
          if (word == "subsection")
            {
              open.push_back (rest);
              if (blanking_below == 0 && open == path)
                {
                  blanking_below = open.size ();
                  found = true;
                }
            }
          const bool blank = blanking_below > 0;
          if (word == "end" && !open.empty ())
            {
              if (open.size () == blanking_below)
                blanking_below = 0;
              open.pop_back ();
            }
          result += (blank ? std::string () : line) + "\n";
        }
      text = result;
      return found;
    }

    /**
     * Refuses a subsection opened twice in the same subsection of one file (@p text, named
     * @p label): deal.II reads the two blocks as one, so that a second `Wall` without its
     * number silently changes the first. A block after an `include` may still set what
     * the included file set (another file).
     */
    void
    check_no_repeated_subsection (const std::string &text, const std::string &label)
    {
      std::istringstream lines (text);
      // Per open subsection, the line at which each of its subsections was opened.
      std::vector<std::map<std::string, unsigned int>> opened (1);
      std::vector<std::string> path;
      std::string line;
      for (unsigned int number = 1; std::getline (lines, line); ++number)
        {
          std::string rest;
          const std::string word = first_word (line, rest);
          if (word == "subsection")
            {
              const auto [first, fresh] = opened.back ().emplace (rest, number);
              std::string parent;
              for (const std::string &p : path)
                parent += (parent.empty () ? "" : "/") + p;
              base::check_input (
                fresh, label + ", line " + std::to_string (number) + ": subsection '" + rest + "' again" +
                         (parent.empty () ? "" : " in '" + parent + "'") + " (first at line " +
                         std::to_string (first->second) + "): the two blocks would be read as one. A second one of a "
                         "repeatable subsection takes a number ('" + rest + " 2'); otherwise join the blocks");
              opened.emplace_back ();
              path.push_back (rest);
            }
          else if (word == "end" && !path.empty ())
            {
              opened.pop_back ();
              path.pop_back ();
            }
        }
    }

    /**
     * Refuses a value holding '{' in @p text (named @p label): deal.II takes such a value
     * for a list of variants of a parameter study and checks it against no pattern, so
     * that a stray '{' after a number ("0.2{") would pass until the run read it.
     */
    void
    check_no_braces (const std::string &text, const std::string &label)
    {
      std::istringstream lines (text);
      std::string line;
      for (unsigned int number = 1; std::getline (lines, line); ++number)
        {
          std::string rest;
          const std::string code = line.substr (0, line.find ('#'));
          const std::size_t equals = code.find ('=');
          if (first_word (code, rest) == "set" && equals != std::string::npos &&
              code.find ('{', equals) != std::string::npos)
            throw base::InputError (label + ", line " + std::to_string (number) + ": '" + base::trim (code) +
                                    "': a value cannot hold '{'");
        }
    }

    /**
     * The text of the file @p target included at @p where: it must not include another,
     * nor hold a subsection of @p switched_off (which only the scene's own text can lose).
     */
    std::string
    read_included (const std::filesystem::path &target, const std::string &where,
                   const std::vector<std::vector<std::string>> &switched_off)
    {
      io::require_regular_file (target.string (), where + ": the included file");
      const std::string included = read_text (target.string (), "file included at " + where + ",");
      check_no_repeated_subsection (included, target.string () + " (included at " + where + ")");
      check_no_braces (included, target.string () + " (included at " + where + ")");
      for (const auto &off : switched_off)
        {
          std::string copy = included, name;
          for (const std::string &part : off)
            name += (name.empty () ? "" : "/") + part;
          base::check_input (!blank_subsection (copy, off), "--set '" + name + "=off': the subsection is in the file "
                                                              "included at " + where + " (" + target.string () +
                                                              "); take it out there");
        }
      std::istringstream inner (included);
      for (std::string inner_line; std::getline (inner, inner_line);)
        {
          std::string unused;
          base::check_input (first_word (inner_line, unused) != "include",
                             target.string () + " (included at " + where + "): an included file must not include another");
        }
      return included;
    }

    /**
     * deal.II's parse error @p message as "FILE, line N: what", its location being
     * "Line <N> of file <FILE>:" (or "<FILE: " for a subsection). A line that is no
     * parameter-file line is named, not echoed (it may be any file's content).
     */
    std::string
    located_message (const std::string &message, const std::string &scene)
    {
      std::smatch at;
      if (!std::regex_search (message, at, std::regex ("Line <([0-9]+)> of file <(.*?)(>:?|: )")))
        return scene + ": " + base::trim (message);
      const std::string file = at[2], where = file + ", line " + at[1].str () + ": ";
      if (message.find ("could not be parsed") != std::string::npos)
        return where + "not a line of a parameter file (expected 'set NAME = VALUE', 'subsection NAME', 'end', "
                       "'include FILE' or a comment)" +
               (file == scene ? "" : "; is '" + file + "', included by " + scene + ", a scene file?");
      std::string what = base::trim (at.suffix ().str ());
      // Its range message, on one line: "entry 'E' = 25: not in [Double 1000...1e+13]".
      std::smatch range;
      if (std::regex_search (what, range,
                             std::regex ("The entry value\\s+([^\\n]*?)\\s+for the entry named\\s+([^\\n]*?)\\s+"
                                         "does not match the given pattern:\\s+(.*)")))
        what = "entry '" + range[2].str () + "' = " + range[1].str () + ": not in " + base::trim (range[3]) + ".";
      // "DEM.Wal 2": the parents, dot-separated, then the name.
      std::smatch unknown;
      if (std::regex_search (what, unknown, std::regex ("There is no such subsection to be entered: (.*)")))
        {
          const std::string path = base::trim (unknown[1]), name = path.substr (path.rfind ('.') + 1);
          const std::string parent = name.size () < path.size () ? path.substr (0, path.size () - name.size () - 1) : "";
          what = "there is no subsection '" + name + "'" +
                 (parent.empty () ? "" : " in '" + std::regex_replace (parent, std::regex ("\\."), "/") + "'") + ".";
        }
      return where + what;
    }
  } // namespace

  SceneFile::SceneFile (const std::string &path, const std::vector<std::string> &settings)
    : file (path), overrides (settings)
  {
    std::string original = read_text (path, "scene file");
    check_no_repeated_subsection (original, path);
    check_no_braces (original, path);
    // A subsection switched off is taken out of the text here (its lines blanked).
    std::vector<std::vector<std::string>> switched_off;
    for (const std::string &setting : settings)
      {
        const Setting s = parse_setting (setting);
        base::check_input (s.value.find ('{') == std::string::npos,
                           "--set '" + setting + "' (for " + path + "): a value cannot hold '{'");
        if (s.value == "off")
          {
            blank_subsection (original, s.path);
            switched_off.push_back (s.path);
          }
      }
    // deal.II opens an included file relative to the working directory; a scene's
    // includes are relative to the scene, so each `include` line gets the resolved
    // path (the line count, hence deal.II's line numbers, stays the same). The scan of
    // the subsections present also sees the included text.
    const std::filesystem::path directory = std::filesystem::path (path).parent_path ();
    std::istringstream lines (original);
    std::string line, scanned_text;
    int depth = 0;
    for (unsigned int number = 1; std::getline (lines, line); ++number)
      {
        std::string rest;
        const std::string word = first_word (line, rest);
        depth += word == "subsection" ? 1 : (word == "end" ? -1 : 0);
        if (word == "include")
          {
            const std::string where = path + ", line " + std::to_string (number);
            base::check_input (depth == 0, where + ": 'include' is allowed at the top level "
                                                   "only, outside any subsection");
            base::check_input (!rest.empty (), where + ": 'include' needs a file name");
            const std::filesystem::path target = std::filesystem::path (rest).is_absolute ()
                                                   ? std::filesystem::path (rest)
                                                   : directory / rest;
            const std::string included = read_included (target, where, switched_off);
            line = "include " + std::filesystem::absolute (target).string ();
            scanned_text += included + "\n";
            identity += included + "\n";
          }
        else
          identity += line + "\n";
        text += line + "\n";
        scanned_text += line + "\n";
      }
    const std::string settings_text = append_settings ();
    scanned_text += settings_text;
    identity += settings_text;
    scanned = base::SceneContents::scan (scanned_text);
  }

  std::string
  SceneFile::append_settings ()
  {
    std::string blocks;
    unsigned int line = static_cast<unsigned int> (std::count (text.begin (), text.end (), '\n')) + 1;
    for (const std::string &setting : overrides)
      {
        const Setting s = parse_setting (setting);
        // An entry: its subsections and a `set` line. A subsection switched on: the
        // empty block, which makes it present with its defaults. Off: nothing (it
        // was taken out of the text).
        const std::size_t depth = s.switches () ? s.path.size () : s.path.size () - 1;
        std::string block = "# --set '" + setting + "'\n";
        if (s.value != "off")
          {
            for (std::size_t k = 0; k < depth; ++k)
              block += "subsection " + s.path[k] + "\n";
            if (!s.switches ())
              block += "set " + s.path.back () + " = " + s.value + "\n";
            for (std::size_t k = 0; k < depth; ++k)
              block += "end\n";
          }
        setting_lines.push_back (line);
        line += static_cast<unsigned int> (std::count (block.begin (), block.end (), '\n'));
        blocks += block;
      }
    text += blocks;
    return blocks;
  }

  const std::string *
  SceneFile::setting_at_line (const unsigned int line) const
  {
    const auto after = std::upper_bound (setting_lines.begin (), setting_lines.end (), line);
    if (after == setting_lines.begin ())
      return nullptr;
    return &overrides[static_cast<std::size_t> (after - setting_lines.begin ()) - 1];
  }

  void
  SceneFile::parse_into (dealii::ParameterHandler &prm) const
  {
    try
      {
        std::istringstream in (text);
        prm.parse_input (in, file);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info (info);
        std::string message = info.str ();
        while (!message.empty () && (message.back () == '\n' || message.back () == ' '))
          message.pop_back ();
        // deal.II names the file of the line (the scene file, or one it includes),
        // closing it with '>' or, for a subsection, with ': '.
        std::smatch line;
        const std::string *setting =
          std::regex_search (message, line, std::regex ("Line <([0-9]+)> of file <(.*?)(>|: )")) && line[2] == file
            ? setting_at_line (static_cast<unsigned int> (std::stoul (line[1])))
            : nullptr;
        std::string suggestion = suggestion_for (prm, text, message);
        if (setting && message.find ("No entry with name") != std::string::npos)
          {
            // An entry path that names a subsection: it is switched, not set.
            const Setting parsed = parse_setting (*setting);
            std::string parent;
            for (std::size_t k = 0; k + 1 < parsed.path.size (); ++k)
              parent += (k ? "/" : "") + parsed.path[k];
            const std::vector<std::string> subsections = declared_names (prm, parent, true);
            if (std::find (subsections.begin (), subsections.end (), parsed.path.back ()) != subsections.end ())
              suggestion = " '" + parsed.path.back () + "' is a subsection: switch it with =off or =on.";
          }
        if (setting)
          message = "--set '" + *setting + "' (for " + file + "): " +
                    base::trim (std::regex_replace (message, std::regex ("Line <[0-9]+> of file <.*?(>:?|: )"), ""));
        else
          message = located_message (message, file);
        throw base::InputError (message + suggestion +
                                "\n(`spall info --parameters` lists every entry with its range)");
      }
  }
} // namespace spall::scene
