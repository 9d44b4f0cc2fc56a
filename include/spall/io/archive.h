#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace spall::io
{
  /**
   * The binary state of one rank for a checkpoint: fields appended one after the other
   * as raw bytes (the restart runs the same build on the same kind of machine), read
   * back in the same order by ArchiveReader. Sections are opened by a name, which the
   * reader checks, so that a checkpoint of another scene or another version is refused
   * with the name of the part that differs instead of being read as garbage.
   */
  class ArchiveWriter
  {
  public:
    template <typename T>
    void
    put (const T &value)
    {
      static_assert (std::is_trivially_copyable_v<T>);
      const auto *p = reinterpret_cast<const char *> (&value);
      data.append (p, sizeof (T));
    }

    template <typename T>
    void
    put (const std::vector<T> &values)
    {
      static_assert (std::is_trivially_copyable_v<T>);
      put (static_cast<std::uint64_t> (values.size ()));
      data.append (reinterpret_cast<const char *> (values.data ()), values.size () * sizeof (T));
    }

    void
    put (const std::string &text)
    {
      put (static_cast<std::uint64_t> (text.size ()));
      data.append (text);
    }

    /** Starts a section: its name is checked on reading. */
    void section (const std::string &name) { put (name); }

    /**
     * put() for a list of fields that ArchiveReader::field() reads back: a part writes
     * its checkpoint fields once, in a template over the archive (io::ArchiveWriter with
     * the part const, io::ArchiveReader), and saves and loads from that one list.
     */
    template <typename T>
    ArchiveWriter &
    field (const T &value)
    {
      put (value);
      return *this;
    }

    const std::string &bytes () const { return data; }

  private:
    std::string data;
  };

  /** Reads what an ArchiveWriter wrote; throws base::InputError, naming @p source, on a mismatch. */
  class ArchiveReader
  {
  public:
    ArchiveReader (std::string bytes, std::string source);

    template <typename T>
    void
    get (T &value)
    {
      static_assert (std::is_trivially_copyable_v<T>);
      std::memcpy (&value, take (sizeof (T)), sizeof (T));
    }

    template <typename T>
    void
    get (std::vector<T> &values)
    {
      static_assert (std::is_trivially_copyable_v<T>);
      values.resize (take_count (sizeof (T)));
      if (!values.empty ())
        std::memcpy (values.data (), take (values.size () * sizeof (T)), values.size () * sizeof (T));
    }

    void get (std::string &text);

    /** Reads a section name and throws unless it is @p name. */
    void section (const std::string &name);

    /** get(), for the field lists of ArchiveWriter::field(). */
    template <typename T>
    ArchiveReader &
    field (T &value)
    {
      get (value);
      return *this;
    }

    bool at_end () const { return position == data.size (); }
    const std::string &source () const { return origin; }

  private:
    const char *take (std::size_t n);
    /** Reads a count of items of @p item_size bytes, checked against what is left. */
    std::size_t take_count (std::size_t item_size);

    std::string data, origin;
    std::size_t position = 0;
  };
} // namespace spall::io
