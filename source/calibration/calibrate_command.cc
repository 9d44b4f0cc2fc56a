#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/calibration/calibrate_command.h>
#include <spall/calibration/elastic_calibration.h>
#include <spall/parallel/exchange.h>
#include <spall/scene/scene_file.h>

#include <cstdlib>
#include <filesystem>

namespace spall::calibration
{
  void
  calibrate_elastic_command (const std::string &path, const std::string &directory, std::ostream &log)
  {
    base::check_input (parallel::n_ranks () == 1, "spall calibrate runs on one process (no mpirun)");
    const scene::SceneFile file (path);
    dealii::ParameterHandler prm;
    ElasticCalibrationSettings::declare_parameters (prm);
    file.parse_into (prm);
    ElasticCalibrationSettings settings;
    settings.parse_parameters (prm, path + ", subsection 'Elastic calibration'");
    std::filesystem::create_directories (directory);

    const ElasticCalibration result = calibrate_elastic (settings, directory, log);
    write_calibration (settings, result, directory);
    log << "wrote " << directory << "/calibration.prm (include it in scenes), calibration.json, "
        << "sweep.csv, curves.csv; " << result.sweep.size () + 2 << " compressions of " << result.n_des
        << " DEs in " << result.wall_time << " s\n";

    // Debian's python3 has python3-matplotlib (installed by scripts/install-dependencies.sh);
    // a python3 earlier in PATH (pyenv, a virtualenv) may not.
    const std::string python = std::filesystem::exists ("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string plot = python + " " + SPALL_SCRIPTS_DIR + "/plot_calibration.py '" + directory + "'";
    if (std::system ((plot + " > /dev/null 2>&1").c_str ()) == 0)
      log << "plotted " << directory << "/elastic_calibration.png\n";
    else
      log << "no plot (python3 with matplotlib missing?); to make it: " << plot << "\n";
  }
} // namespace spall::calibration
