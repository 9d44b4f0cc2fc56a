// The disk and memory estimate a run prints at its start ([robust]): measured on the
// step-0 frame and history row, scaled by the run's frames and rows, it is within 20 %
// of what the run then wrote, for DE and FE output; the resident memory is positive.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;

  double
  summary_number (const SceneRun &run, const std::string &key)
  {
    std::ifstream in (run.scene->output_directory () + "/summary.json");
    std::ostringstream text;
    text << in.rdbuf ();
    const std::string json = text.str ();
    std::smatch m;
    if (!std::regex_search (json, m, std::regex ("\"" + key + "\": ([-+0-9.eE]+)")))
      throw std::logic_error ("no " + key + " in summary.json");
    return std::stod (m[1]);
  }

  void
  check_estimate (const std::string &name, const std::string &text)
  {
    std::filesystem::remove_all (std::string (SPALL_TEST_OUTPUT) + "/" + name); // no earlier run's files
    SceneRun run (name, text);
    run.run ();
    const double estimated = summary_number (run, "estimated bytes");
    const double written = summary_number (run, "bytes before the summary");
    std::cout << name << ": estimated " << estimated << " bytes, written " << written << "; resident "
              << summary_number (run, "resident memory after set-up") << " bytes\n";
    EXPECT_NEAR (estimated, written, 0.2 * written);
    EXPECT_GT (summary_number (run, "resident memory after set-up"), 1e6);
  }

  TEST (OutputEstimate, DeFramesAndHistory)
  {
    check_estimate ("estimate_dem",
                    with_block (read_scene ("tension.prm"), "Output", "  set Frame interval = 1e-4\n"));
  }

  TEST (OutputEstimate, FeFramesAndHistory)
  {
    check_estimate ("estimate_fem",
                    with_block (read_scene ("bar_wave.prm"), "Output", "  set Frame interval = 5e-5\n"));
  }
} // namespace
