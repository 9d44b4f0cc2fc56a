#include <spall/base/exceptions.h>
#include <spall/io/archive.h>

namespace spall::io
{
  ArchiveReader::ArchiveReader (std::string bytes, std::string source)
    : data (std::move (bytes)), origin (std::move (source))
  {}

  const char *
  ArchiveReader::take (const std::size_t n)
  {
    base::check_input (n <= data.size () - position,
                       "checkpoint file '" + origin + "' ends too early: it is truncated or was written "
                       "by another version of spall");
    const char *p = data.data () + position;
    position += n;
    return p;
  }

  std::size_t
  ArchiveReader::take_count (const std::size_t item_size)
  {
    std::uint64_t n = 0;
    get (n);
    base::check_input (item_size == 0 || n <= (data.size () - position) / item_size,
                       "checkpoint file '" + origin + "' is damaged: a list is longer than the file");
    return static_cast<std::size_t> (n);
  }

  void
  ArchiveReader::get (std::string &text)
  {
    const std::size_t n = take_count (1);
    text.assign (take (n), n);
  }

  void
  ArchiveReader::section (const std::string &name)
  {
    std::string found;
    get (found);
    base::check_input (found == name, "checkpoint file '" + origin + "' does not match the scene: expected its '" +
                                        name + "' part, found '" + found +
                                        "' (was it written for another scene or by another version?)");
  }
} // namespace spall::io
