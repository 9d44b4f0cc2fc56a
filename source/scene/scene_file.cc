#include <spall/base/exceptions.h>
#include <spall/scene/scene_file.h>

#include <fstream>
#include <sstream>

namespace spall::scene
{
  SceneFile::SceneFile (const std::string &path) : file (path)
  {
    std::ifstream in (path);
    base::check_input (static_cast<bool> (in), "cannot open the scene file '" + path + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf ();
    text = buffer.str ();
    scanned = base::SceneContents::scan (text);
  }

  void
  SceneFile::parse_into (dealii::ParameterHandler &prm) const
  {
    try
      {
        prm.parse_input (file);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info (info);
        std::string message = info.str ();
        while (!message.empty () && (message.back () == '\n' || message.back () == ' '))
          message.pop_back ();
        throw base::InputError (file + ": " + message +
                                "\n(`spall info --parameters` lists every entry with its range)");
      }
  }
} // namespace spall::scene
