#include <spall/base/exceptions.h>
#include <spall/io/file_text.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall::io
{
  bool
  read_file (const std::string &filename, std::string &bytes)
  {
    if (std::filesystem::exists (filename) && !std::filesystem::is_regular_file (filename))
      return false;
    std::ifstream in (filename, std::ios::binary);
    if (!in)
      return false;
    std::ostringstream buffer;
    buffer << in.rdbuf ();
    bytes = buffer.str ();
    return true;
  }

  void
  require_regular_file (const std::string &filename, const std::string &what)
  {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status (filename, error);
    if (error || !std::filesystem::exists (status) || std::filesystem::is_regular_file (status))
      return;
    const std::string kind = std::filesystem::is_directory (status) ? "a directory"
                                                                    : "not a regular file (a device, a pipe or a socket)";
    throw base::InputError (what + " '" + filename + "' is " + kind + "; give the path of a file");
  }
} // namespace spall::io
