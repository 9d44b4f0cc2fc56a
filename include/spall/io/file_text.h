#pragma once

#include <string>

namespace spall::io
{
  /**
   * Reads the whole file @p filename (bytes as they are) into @p bytes; false if it
   * cannot be opened. Callers say what the file was for in their own message.
   */
  bool read_file (const std::string &filename, std::string &bytes);
} // namespace spall::io
