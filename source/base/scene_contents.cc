#include <spall/base/text.h>
#include <spall/base/scene_contents.h>

#include <algorithm>
#include <cctype>
#include <sstream>

namespace spall::base
{
  namespace
  {
    /** "a   b" -> "a b", as ParameterHandler treats runs of spaces in names. */
    std::string
    collapse_spaces (const std::string &s)
    {
      std::string out;
      for (const char c : s)
        if (!(c == ' ' && !out.empty () && out.back () == ' '))
          out.push_back (c == '\t' ? ' ' : c);
      return out;
    }
  } // namespace

  SceneContents
  SceneContents::scan (const std::string &text)
  {
    SceneContents contents;
    std::istringstream in (text);
    std::string line;
    std::vector<std::string> stack;
    while (std::getline (in, line))
      {
        line = trim (line.substr (0, line.find ('#')));
        if (line.rfind ("subsection", 0) == 0 && line.size () > 10 && std::isspace (line[10]))
          {
            stack.push_back (collapse_spaces (trim (line.substr (10))));
            std::string path;
            for (const auto &name : stack)
              path += (path.empty () ? "" : "/") + name;
            if (contents.paths.insert (path).second)
              contents.ordered.push_back (path);
          }
        else if (line == "end" && !stack.empty ())
          stack.pop_back ();
      }
    return contents;
  }

  std::vector<std::string>
  SceneContents::instances (const std::string &parent, const std::string &prefix) const
  {
    std::vector<std::string> names;
    const std::string head = parent.empty () ? "" : parent + "/";
    for (const auto &path : ordered)
      {
        if (path.rfind (head, 0) != 0)
          continue;
        const std::string name = path.substr (head.size ());
        if (name.find ('/') != std::string::npos || name.rfind (prefix, 0) != 0)
          continue;
        const std::string rest = name.substr (prefix.size ());
        const bool numbered = rest.size () > 1 && rest[0] == ' ' &&
                              std::all_of (rest.begin () + 1, rest.end (),
                                           [] (unsigned char c) { return std::isdigit (c); });
        if (rest.empty () || numbered)
          names.push_back (name);
      }
    return names;
  }
} // namespace spall::base
