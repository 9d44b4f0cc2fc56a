#pragma once

#include <string>

namespace spall::io
{
  /**
   * Reads the whole file @p filename (bytes as they are) into @p bytes; false if it
   * cannot be opened. Callers say what the file was for in their own message.
   */
  bool read_file (const std::string &filename, std::string &bytes);

  /**
   * Throws base::InputError, naming @p what ("the packing file") and @p filename, if
   * the file exists but is not a regular file: a directory, a device or a pipe, which
   * would read as nothing, or for ever (/dev/zero). A missing file passes, for the
   * caller's own "cannot open" message.
   */
  void require_regular_file (const std::string &filename, const std::string &what);
} // namespace spall::io
