#include <spall/base/exceptions.h>
#include <spall/scene/report_command.h>

#include <cstdlib>
#include <filesystem>

namespace spall::scene
{
  bool
  report_run (const std::string &directory, std::ostream &log)
  {
    base::check_input (std::filesystem::is_regular_file (std::filesystem::path (directory) / "history.csv"),
                       "spall report: '" + directory + "' holds no history.csv; give the output directory of a run");
    // Debian's python3 has python3-matplotlib (scripts/install-dependencies.sh); a python3
    // earlier in PATH (pyenv, a virtualenv) may not.
    const std::string python = std::filesystem::exists ("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string command = python + " " + SPALL_SCRIPTS_DIR + "/spall_report.py '" + directory + "'";
    if (std::system (command.c_str ()) == 0)
      return true;
    log << "spall report: the script failed: " << command << "\n";
    return false;
  }
} // namespace spall::scene
