#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/scene/name_suggestion.h>
#include <spall/scene/scene_file.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace spall::scene
{
  namespace
  {
    std::string
    read_text (const std::string &path, const std::string &what)
    {
      std::ifstream in (path);
      base::check_input (static_cast<bool> (in), "cannot open the " + what + " '" + path + "'");
      std::ostringstream buffer;
      buffer << in.rdbuf ();
      return buffer.str ();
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
  } // namespace

  SceneFile::SceneFile (const std::string &path, const std::vector<std::string> &settings)
    : file (path), overrides (settings)
  {
    const std::string original = read_text (path, "scene file");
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
            const std::string included = read_text (target.string (), "file included at " + where + ",");
            std::istringstream inner (included);
            for (std::string inner_line; std::getline (inner, inner_line);)
              {
                std::string unused;
                base::check_input (first_word (inner_line, unused) != "include",
                                   target.string () + " (included at " + where +
                                     "): an included file must not include another");
              }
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
        const auto equal = setting.find ('=');
        const std::string where = "--set '" + setting + "'";
        base::check_input (equal != std::string::npos && setting.find_first_of ("\n#") == std::string::npos,
                           where + ": expected SUBSECTION/.../ENTRY=VALUE, e.g. "
                                   "'Simulation/Time step factor=0.1' (no '#', one line)");
        const std::string names = setting.substr (0, equal);
        const std::vector<std::string> path = dealii::Utilities::split_string_list (names, '/');
        base::check_input (!path.empty () && names.back () != '/' && std::none_of (path.begin (), path.end (), [] (const std::string &n) { return n.empty (); }),
                           where + ": a subsection or entry name is empty");
        std::string block = "# " + where + "\n";
        for (std::size_t k = 0; k + 1 < path.size (); ++k)
          block += "subsection " + path[k] + "\n";
        block += "set " + path.back () + " = " + base::trim (setting.substr (equal + 1)) + "\n";
        for (std::size_t k = 0; k + 1 < path.size (); ++k)
          block += "end\n";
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
        const std::string suggestion = suggestion_for (prm, text, message);
        if (setting)
          message = "--set '" + *setting + "' (for " + file + "): " +
                    base::trim (std::regex_replace (message, std::regex ("Line <[0-9]+> of file <.*?(>:?|: )"), ""));
        else
          message = file + ": " + message;
        throw base::InputError (message + suggestion +
                                "\n(`spall info --parameters` lists every entry with its range)");
      }
  }
} // namespace spall::scene
