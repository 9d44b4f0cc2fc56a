#include <spall/io/file_text.h>

#include <fstream>
#include <sstream>

namespace spall::io
{
  bool
  read_file (const std::string &filename, std::string &bytes)
  {
    std::ifstream in (filename, std::ios::binary);
    if (!in)
      return false;
    std::ostringstream buffer;
    buffer << in.rdbuf ();
    bytes = buffer.str ();
    return true;
  }
} // namespace spall::io
