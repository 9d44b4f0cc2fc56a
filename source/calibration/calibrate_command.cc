#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/calibration/calibrate_command.h>
#include <spall/calibration/elastic_calibration.h>
#include <spall/calibration/fracture_calibration.h>
#include <spall/parallel/exchange.h>
#include <spall/scene/scene_file.h>

#include <cstdlib>
#include <filesystem>

namespace spall::calibration
{
  namespace
  {
    /** Runs scripts/SCRIPT on DIRECTORY, which writes DIRECTORY/IMAGE; says so in @p log. */
    void
    plot (std::ostream &log, const std::string &script, const std::string &directory, const std::string &image)
    {
      // Debian's python3 has python3-matplotlib (installed by scripts/install-dependencies.sh);
      // a python3 earlier in PATH (pyenv, a virtualenv) may not.
      const std::string python = std::filesystem::exists ("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      const std::string command = python + " " + SPALL_SCRIPTS_DIR + "/" + script + " '" + directory + "'";
      if (std::system ((command + " > /dev/null 2>&1").c_str ()) == 0)
        log << "plotted " << directory << "/" << image << "\n";
      else
        log << "no plot (python3 with matplotlib missing?); to make it: " << command << "\n";
    }

    /** Reads the calibration file @p path with the settings' entries declared. */
    template <typename Settings>
    Settings
    read_settings (const std::string &path, const std::string &subsection)
    {
      base::check_input (parallel::n_ranks () == 1, "spall calibrate runs on one process (no mpirun)");
      const scene::SceneFile file (path);
      dealii::ParameterHandler prm;
      Settings::declare_parameters (prm);
      file.parse_into (prm);
      Settings settings;
      settings.parse_parameters (prm, path + ", subsection '" + subsection + "'");
      return settings;
    }
  } // namespace

  void
  calibrate_elastic_command (const std::string &path, const std::string &directory, std::ostream &log)
  {
    const auto settings = read_settings<ElasticCalibrationSettings> (path, "Elastic calibration");
    std::filesystem::create_directories (directory);

    const ElasticCalibration result = calibrate_elastic (settings, directory, log);
    write_calibration (settings, result, directory);
    log << "wrote " << directory << "/calibration.prm (include it in scenes), calibration.json, "
        << "sweep.csv, curves.csv; " << result.sweep.size () + 2 << " compressions of " << result.n_des
        << " DEs in " << result.wall_time << " s\n";

    plot (log, "plot_calibration.py", directory, "elastic_calibration.png");
  }

  void
  calibrate_fracture_command (const std::string &path, const std::string &directory, std::ostream &log)
  {
    const auto settings = read_settings<FractureCalibrationSettings> (path, "Fracture calibration");
    std::filesystem::create_directories (directory);
    const FractureCalibration result = calibrate_fracture (settings, directory, log);
    write_fracture_calibration (settings, result, directory);
    log << "wrote " << directory << "/fracture.prm (include it in scenes), fracture.json, iterations.csv, "
        << "tension.csv, compression.csv; " << result.iterations.size () << " iterations on " << result.n_des
        << " DEs in " << result.wall_time << " s\n";
    plot (log, "plot_fracture_calibration.py", directory, "fracture_calibration.png");
    base::check_input (result.converged, "spall calibrate fracture did not reach the tolerance in " +
                                           std::to_string (result.iterations.size ()) +
                                           " iterations (entry 'Maximum iterations' in " + path +
                                           "); the last law is in " + directory + "/fracture.prm");
  }
} // namespace spall::calibration
