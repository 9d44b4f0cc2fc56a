// The spall executable: run a scene, check it, print the parameters.
#include <deal.II/base/mpi.h>

#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/base/version.h>
#include <spall/calibration/calibrate_command.h>
#include <spall/scene/checkpoint.h>
#include <spall/scene/pack_command.h>
#include <spall/scene/report_command.h>
#include <spall/scene/scene.h>
#include <spall/study/stability_limit.h>
#include <spall/study/sweep_plan.h>
#include <spall/study/sweep_report.h>
#include <spall/study/sweep_runner.h>

#include "command_help.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace
{
  /** The usage of command @p name (commands ()), for an error message. */
  std::string
  usage_of (const std::string &name)
  {
    for (const auto &command : spall::app::commands ())
      if (command.name == name)
        return "usage: " + command.synopsis + "\n(spall " + name + " --help: what it does, with an example)";
    return spall::app::general_usage ();
  }

  int
  print_parameters ()
  {
    dealii::ParameterHandler prm;
    spall::scene::Scene::declare_parameters (prm, spall::base::SceneContents ());
    prm.print_parameters (std::cout, dealii::ParameterHandler::Text);
    return 0;
  }

  /** The options of `spall run` and `spall check` after the scene file. */
  struct RunOptions
  {
    std::string scene, output, restart;
    std::vector<std::string> settings;
    std::optional<double> end_time;
    bool force = false;
  };

  RunOptions
  parse_run_options (const std::vector<std::string> &args, const bool only_check)
  {
    RunOptions options;
    for (std::size_t a = 1; a < args.size (); ++a)
      {
        const std::string &arg = args[a];
        const bool has_value = a + 1 < args.size ();
        if (arg == "--force" && !only_check)
          options.force = true;
        else if (arg == "--output" && has_value && !only_check)
          options.output = args[++a];
        else if (arg == "--set" && has_value)
          options.settings.push_back (args[++a]);
        else if (arg == "--restart" && has_value && !only_check)
          options.restart = args[++a];
        else if (arg == "--end-time" && has_value && !only_check)
          {
            const std::string &value = args[++a];
            double t = -1.;
            spall::base::check_input (spall::base::read_number (value, t) && t > 0. && t <= 1e3,
                                      "--end-time '" + value + "': allowed is a time in (0, 1000] s");
            options.end_time = t;
          }
        else if (arg.rfind ("--", 0) != 0 && options.scene.empty ())
          options.scene = arg;
        else
          throw spall::base::InputError ("unknown or incomplete option '" + arg + "'\n" +
                                         usage_of (only_check ? "check" : "run"));
      }
    const bool restart = !options.restart.empty ();
    spall::base::check_input (restart != !options.scene.empty (),
                              restart ? std::string ("--restart DIR takes the scene from the checkpoint: give no "
                                                     "scene file\n") + usage_of ("run --restart")
                                      : std::string ("missing scene file\n") + usage_of (only_check ? "check" : "run"));
    spall::base::check_input (!restart || (options.output.empty () && !options.force),
                              "--restart DIR goes on in DIR: --output and --force do not apply");
    spall::base::check_input (!restart || options.settings.empty (),
                              "--restart DIR resumes the run with the settings it had: --set does not apply");
    spall::base::check_input (restart || !options.end_time,
                              "--end-time goes with --restart; in a new run, set 'End time' in the scene");
    return options;
  }

  int
  run_scene (const std::vector<std::string> &args, const bool only_check)
  {
    const RunOptions options = parse_run_options (args, only_check);
    const bool root = dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0;
    std::string checkpoint, scene_path = options.scene, output = options.output;
    std::vector<std::string> settings = options.settings;
    if (!options.restart.empty ())
      {
        checkpoint = spall::scene::find_checkpoint (options.restart);
        const spall::scene::CheckpointHeader header = spall::scene::read_checkpoint_header (checkpoint);
        scene_path = header.scene_file;
        settings = header.settings;
        output = options.restart;
        spall::scene::SceneFile now (scene_path, settings);
        spall::base::check_input (now.source_text () == header.scene_text,
                                  "scene file '" + scene_path + "' (or a file it includes) has changed since the "
                                  "checkpoint in '" + checkpoint + "' was written: a restart resumes the same "
                                  "scene; run the changed one anew");
      }
    spall::scene::SceneFile file (scene_path, settings);
    spall::scene::SceneOverrides overrides;
    overrides.end_time = options.end_time;
    spall::scene::Scene scene (file, output, std::cout, overrides);
    if (only_check)
      {
        scene.describe_plan ();
        if (root)
          std::cout << scene_path << ": ok\n";
        return 0;
      }
    // Nothing is lost: the results of an earlier run stay unless the user says so.
    const std::filesystem::path directory (scene.output_directory ());
    spall::base::check_input (!checkpoint.empty () || options.force || !std::filesystem::exists (directory) ||
                                std::filesystem::is_empty (directory),
                              "output directory '" + directory.string () +
                                "' holds the results of an earlier run; choose another with --output DIR, "
                                "pass --force to overwrite them, or --restart " + directory.string () +
                                " to go on from its last checkpoint");
    if (scene.run (checkpoint) == spall::scene::Scene::Outcome::completed)
      return 0;
    if (root)
      {
        // Under mpirun the restart needs as many ranks: the whole command.
        const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes (MPI_COMM_WORLD);
        const std::string launcher = ranks > 1 ? "mpirun -np " + std::to_string (ranks) + " " : "";
        std::cerr << "spall: interrupted: checkpoint written to " << directory.string () << "/checkpoint; resume with: "
                  << launcher << "spall run --restart " << directory.string () << std::endl;
      }
    return 4;
  }

  /** The path of this program, for the runs of a study. */
  std::string
  this_executable (const char *argv0)
  {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink ("/proc/self/exe", error);
    return error ? std::string (argv0) : self.string ();
  }

  /**
   * `spall study sweep`, before MPI starts: the study only starts and waits for its
   * runs, and a process inside MPI should not fork others that start MPI themselves.
   */
  int
  sweep_without_mpi (const std::vector<std::string> &args, const char *argv0)
  {
    try
      {
        spall::study::sweep_command (args, this_executable (argv0), std::cout);
        return 0;
      }
    catch (const spall::base::InputError &e)
      {
        std::cerr << "spall: error: " << e.what () << std::endl;
        return 2;
      }
    catch (const spall::study::StudyInterrupted &e)
      {
        std::cerr << "spall: " << e.what () << std::endl;
        return 4;
      }
    catch (const std::exception &e)
      {
        std::cerr << "spall: internal error: " << e.what () << std::endl;
        return 1;
      }
  }
} // namespace

int
main (int argc, char **argv)
{
  const std::vector<std::string> args (argv + 1, argv + argc);
  if (args.size () > 1 && args[0] == "study" && args[1] == "sweep" && !spall::app::asks_for_help (args))
    return sweep_without_mpi (args, argv[0]);
  dealii::Utilities::MPI::MPI_InitFinalize mpi (argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0;
  const bool parallel_run = dealii::Utilities::MPI::n_mpi_processes (MPI_COMM_WORLD) > 1;
  const std::string about = std::string ("spall ") + SPALL_VERSION +
                            ": bonded discrete elements and finite elements for reinforced concrete under impact\n";
  try
    {
      // Help is asked for, not a mistake: standard output and status 0. No command is.
      if (args.empty ())
        {
          if (root)
            std::cerr << about << spall::app::general_usage ();
          return 2;
        }
      if (args[0] == "--help" || args[0] == "-h")
        {
          if (root)
            std::cout << about << spall::app::general_usage ();
          return 0;
        }
      if (spall::app::asks_for_help (args) && spall::app::find_command (args))
        {
          if (root)
            spall::app::print_command_help (args, std::cout);
          return 0;
        }
      if (args[0] == "--version")
        {
          if (root)
            std::cout << "spall " << SPALL_VERSION << "\n";
          return 0;
        }
      if (args[0] == "info")
        {
          spall::base::check_input (args.size () == 2 && args[1] == "--parameters", usage_of ("info"));
          return root ? print_parameters () : 0;
        }
      if (args[0] == "report")
        {
          spall::base::check_input (args.size () == 2, usage_of ("report"));
          return !root || spall::scene::report_run (args[1], std::cout) ? 0 : 1;
        }
      if (args[0] == "pack")
        {
          const std::string pack_usage = usage_of ("pack");
          spall::base::check_input (args.size () >= 4 && args.size () % 2 == 0 && args[2] == "--output",
                                    pack_usage);
          std::vector<std::string> settings;
          for (std::size_t a = 4; a < args.size (); a += 2)
            {
              spall::base::check_input (args[a] == "--set", "unknown option '" + args[a] + "'\n" + pack_usage);
              settings.push_back (args[a + 1]);
            }
          spall::scene::pack_scene (spall::scene::SceneFile (args[1], settings), args[3], std::cout);
          return 0;
        }
      if (args[0] == "calibrate")
        {
          spall::base::check_input (args.size () == 5 && (args[1] == "elastic" || args[1] == "fracture") &&
                                      args[3] == "--output",
                                    usage_of ("calibrate elastic") + "\n" + usage_of ("calibrate fracture"));
          if (args[1] == "elastic")
            spall::calibration::calibrate_elastic_command (args[2], args[4], std::cout);
          else
            spall::calibration::calibrate_fracture_command (args[2], args[4], std::cout);
          return 0;
        }
      if (args[0] == "study")
        {
          spall::base::check_input (args.size () >= 2 && args[1] == "stability",
                                    usage_of ("study stability") + "\n" + usage_of ("study sweep"));
          spall::study::stability_command (args, std::cout);
          return 0;
        }
      if (args[0] == "run" || args[0] == "check")
        return run_scene (args, args[0] == "check");
      throw spall::base::InputError ("unknown command '" + args[0] + "'\n" + spall::app::general_usage ());
    }
  catch (const spall::base::InputError &e)
    {
      // A check that failed on some ranks only would leave the others waiting in a
      // collective call: under mpirun the first rank to fail stops them all.
      if (root || parallel_run)
        std::cerr << "spall: error: " << e.what () << std::endl;
      if (parallel_run)
        MPI_Abort (MPI_COMM_WORLD, 2);
      return 2;
    }
  catch (const spall::base::UnstableRun &e)
    {
      if (root)
        std::cerr << "spall: stopped: " << e.what () << std::endl;
      return 3;
    }
  catch (const std::exception &e)
    {
      std::cerr << "spall: internal error: " << e.what () << std::endl;
      if (parallel_run)
        MPI_Abort (MPI_COMM_WORLD, 1);
      return 1;
    }
}
