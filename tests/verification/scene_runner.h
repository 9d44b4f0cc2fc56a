#pragma once

#include <spall/io/history_writer.h>
#include <spall/scene/scene.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace spall::testing
{
  /** Reads a verification scene shipped beside the tests. */
  inline std::string
  read_scene (const std::string &name)
  {
    std::ifstream in (std::string (SPALL_TEST_DIR) + "/" + name);
    std::ostringstream text;
    text << in.rdbuf ();
    return text.str ();
  }

  /** Replaces the value of the first line `set ENTRY = ...` of a scene text. */
  inline std::string
  with_entry (std::string text, const std::string &entry, const std::string &value)
  {
    const auto at = text.find ("set " + entry);
    if (at == std::string::npos)
      throw std::logic_error ("no entry " + entry);
    const auto eq = text.find ('=', at), eol = text.find ('\n', at);
    return text.replace (eq + 1, eol - eq - 1, " " + value);
  }

  /** Inserts @p block (whole lines) right after the first line `subsection PARENT`. */
  inline std::string
  with_block (std::string text, const std::string &parent, const std::string &block)
  {
    const std::string line = "subsection " + parent + "\n";
    const auto at = text.find (line);
    if (at == std::string::npos)
      throw std::logic_error ("no subsection " + parent);
    return text.insert (at + line.size (), block);
  }

  /** A scene written to a file, built and run; its history read back. */
  struct SceneRun
  {
    std::unique_ptr<scene::SceneFile> file;
    std::unique_ptr<scene::Scene> scene;
    io::History history;
    std::ostringstream log;

    /** Builds the scene @p text under the test output directory as @p name. */
    SceneRun (const std::string &name, const std::string &text)
    {
      const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/" + name;
      std::filesystem::create_directories (dir);
      const std::string path = dir + "/" + name + ".prm";
      std::ofstream (path) << text;
      file = std::make_unique<scene::SceneFile> (path);
      scene = std::make_unique<scene::Scene> (*file, dir, log);
    }

    void run ()
    {
      scene->run ();
      history = io::read_history (scene->output_directory () + "/history.csv");
    }

    std::vector<double> column (const std::string &name) const { return history.column (name); }
  };
} // namespace spall::testing
