#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/scene_contents.h>

#include <string>
#include <vector>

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
   *
   * Settings "Subsection/.../Entry=value" (`spall run --set`, `spall study`) change
   * entries without editing the file: they are appended to its text as subsection
   * blocks, so they win over the file's own values and a subsection they name (a
   * `Wall 3`) counts as present. "Subsection/...=off" takes a subsection of the file
   * out (its lines are blanked; one in an included file is refused), "=on" adds it
   * with its defaults: a part or effect switched off or on. An error in one names the
   * setting.
   */
  class SceneFile
  {
  public:
    /** Reads @p path and its includes; throws base::InputError if one cannot be read. */
    explicit SceneFile (const std::string &path, const std::vector<std::string> &settings = {});

    /** Parses the file into @p prm (already declared); throws base::InputError. */
    void parse_into (dealii::ParameterHandler &prm) const;

    const std::string &path () const { return file; }
    const std::vector<std::string> &settings () const { return overrides; }
    /**
     * The text with each include replaced by the file's contents and the settings
     * appended (it parses as the scene does): what
     * identifies the scene to a restart and to a study's reuse of a run.
     */
    const std::string &source_text () const { return identity; }
    /** The text deal.II parses: the scene's, its includes by absolute path, the settings appended. */
    const std::string &parsed_text () const { return text; }
    const base::SceneContents &contents () const { return scanned; }

  private:
    /** Appends the blocks of the settings to the text; records their first lines. */
    std::string append_settings ();
    /** The setting whose block holds line @p line of the text (from 1), or nullptr. */
    const std::string *setting_at_line (unsigned int line) const;

    /** What deal.II parses (includes as absolute paths), and source_text(). */
    std::string file, text, identity;
    std::vector<std::string> overrides;
    /** The first line of each setting's block in the text. */
    std::vector<unsigned int> setting_lines;
    base::SceneContents scanned;
  };
} // namespace spall::scene
