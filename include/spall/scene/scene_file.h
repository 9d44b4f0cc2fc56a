#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/scene_contents.h>

#include <string>

namespace spall::scene
{
  /**
   * A scene file: its path, its text, which subsections it mentions, and the parsing
   * of its entries into a ParameterHandler with messages a user understands (file,
   * line, entry and what is allowed, without deal.II's stack trace).
   *
   * A line `include FILE` at the top level reads FILE (relative to the scene file) in
   * its place, e.g. the calibration written by `spall calibrate elastic`; an included
   * file cannot include another.
   */
  class SceneFile
  {
  public:
    /** Reads @p path and its includes; throws base::InputError if one cannot be read. */
    explicit SceneFile (const std::string &path);

    /** Parses the file into @p prm (already declared); throws base::InputError. */
    void parse_into (dealii::ParameterHandler &prm) const;

    const std::string &path () const { return file; }
    /** The text with its includes in place: what a restart compares. */
    const std::string &source_text () const { return text; }
    const base::SceneContents &contents () const { return scanned; }

  private:
    std::string file, text;
    base::SceneContents scanned;
  };
} // namespace spall::scene
