#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/base/version.h>
#include <spall/io/file_text.h>
#include <spall/io/json_reader.h>
#include <spall/io/vtu_writer.h>
#include <spall/scene/interruption.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/scene.h>
#include <spall/study/process_pool.h>
#include <spall/study/sweep_runner.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <thread>

namespace spall::study
{
  namespace
  {
    /** The file's text, "" if it cannot be read (no key or log yet). */
    std::string
    read_text (const std::string &filename)
    {
      std::string text;
      io::read_file (filename, text);
      return text;
    }

    /** Bytes the kernel says new processes may use (MemAvailable). */
    double
    available_memory ()
    {
      std::ifstream meminfo ("/proc/meminfo");
      std::string key;
      double kb = 0.;
      while (meminfo >> key >> kb)
        {
          if (key == "MemAvailable:")
            return 1024. * kb;
          meminfo.ignore (std::numeric_limits<std::streamsize>::max (), '\n');
        }
      return 0.;
    }

    /**
     * What identifies a run: the scene with its includes and settings, the ranks and
     * the version. It also checks the settings against the declared entries, so a
     * misspelt --vary stops the study before any run.
     */
    std::string
    run_key (const SweepOptions &options, const SweepPoint &point)
    {
      try
        {
          const scene::SceneFile file (options.scene, point.settings);
          dealii::ParameterHandler prm;
          scene::Scene::declare_parameters (prm, file.contents ());
          file.parse_into (prm);
          return std::string ("spall ") + SPALL_VERSION + "\nranks " + std::to_string (options.ranks) + "\n" +
                 file.source_text ();
        }
      catch (const base::InputError &e)
        {
          // The run gets its --vary values as --set settings: name both.
          throw base::InputError ("--vary, " + point.name + ": " + e.what ());
        }
    }

    std::vector<std::string>
    run_command (const SweepOptions &options, const SweepPoint &point, const std::string &executable)
    {
      std::vector<std::string> argv;
      if (options.ranks > 1)
        {
          for (const std::string &word : dealii::Utilities::split_string_list (options.mpirun, ' '))
            if (!word.empty ())
              argv.push_back (word);
          argv.insert (argv.end (), {"-np", std::to_string (options.ranks)});
        }
      argv.insert (argv.end (), {executable, "run", options.scene, "--output", options.directory + "/" + point.name,
                                 "--force"});
      for (const std::string &setting : point.settings)
        argv.insert (argv.end (), {"--set", setting});
      return argv;
    }

    /** Status, memory and results of a run that ended with @p exit_status. */
    void
    collect (const SweepOptions &options, SweepRun &run)
    {
      const std::string folder = options.directory + "/" + run.point.name;
      run.results.assign (options.results.size (), std::numeric_limits<double>::quiet_NaN ());
      run.status = "failed";
      if ((run.exit_status != 0 && run.exit_status != 3) || !std::filesystem::exists (folder + "/summary.json"))
        return;
      const io::FlatJson summary = io::read_json (folder + "/summary.json");
      const auto status = summary.strings.find ("status");
      run.status = status == summary.strings.end () ? "failed" : status->second;
      const auto memory = summary.numbers.find ("output/peak resident memory of all ranks");
      run.peak_memory = memory == summary.numbers.end () ? 0. : memory->second;
      if (!run.completed ())
        return;
      bool need_history = false;
      for (const ResultSpec &r : options.results)
        need_history = need_history || r.needs_history ();
      const io::History history = need_history ? io::read_history (folder + "/history.csv") : io::History ();
      for (std::size_t r = 0; r < options.results.size (); ++r)
        run.results[r] = options.results[r].evaluate (summary, history);
    }

    void
    report_end (const SweepOptions &options, const SweepRun &run, const std::size_t done, const std::size_t total,
                std::ostream &log)
    {
      log << "  [" << done << "/" << total << "] " << run.point.name;
      for (std::size_t q = 0; q < run.point.values.size (); ++q)
        log << ", " << options.parameters[q].name () << " = " << run.point.values[q];
      log << ": " << run.status << (run.reused ? " (reused)" : "") << ", " << std::setprecision (3)
          << run.wall_seconds << " s, " << scene::byte_text (run.peak_memory) << "\n";
      if (run.status == "failed")
        {
          const std::string text = read_text (options.directory + "/" + run.point.name + ".log");
          log << "    exit status " << run.exit_status << "; the end of " << options.directory << "/"
              << run.point.name << ".log:\n    " << text.substr (text.size () > 600 ? text.size () - 600 : 0) << "\n";
        }
      log << std::flush;
    }

    /**
     * Runs at once: one until a run has ended (it measures what a run needs), then the
     * jobs asked for, and no more than the memory holds at the largest peak seen
     * (when the peak and the memory are known).
     */
    std::size_t
    runs_allowed (const unsigned int jobs, const bool any_ended, const double largest_peak, const double memory)
    {
      if (!any_ended)
        return 1;
      if (largest_peak <= 0. || memory <= 0.)
        return jobs;
      const double fit = std::floor (0.8 * memory / largest_peak);
      return std::max<std::size_t> (1, std::min<std::size_t> (jobs, static_cast<std::size_t> (std::max (fit, 1.))));
    }

    /**
     * Takes @p run from an earlier study in the same folder if it ended there, completed
     * or unstable, with the same key; a run that failed or was interrupted is run again.
     */
    bool
    reuse_earlier_run (const SweepOptions &options, const std::string &key, SweepRun &run)
    {
      const std::string base = options.directory + "/" + run.point.name;
      std::ifstream outcome (base + ".outcome");
      if (read_text (base + ".key") != key || !(outcome >> run.exit_status >> run.wall_seconds) ||
          (run.exit_status != 0 && run.exit_status != 3) || !std::filesystem::exists (base + "/summary.json"))
        return false;
      run.reused = true;
      collect (options, run);
      return true;
    }

    /** Keeps the outcome of a run that ended beside its folder, and collects its results. */
    void
    record_end (const SweepOptions &options, const ProcessOutcome &outcome, SweepRun &run)
    {
      run.exit_status = outcome.exit_status;
      run.wall_seconds = outcome.wall_seconds;
      io::write_file_atomically (options.directory + "/" + run.point.name + ".outcome",
                                 std::to_string (outcome.exit_status) + " " + base::exact_text (outcome.wall_seconds) +
                                   "\n");
      collect (options, run);
    }
  } // namespace

  std::vector<SweepRun>
  run_sweep (const SweepOptions &options, const std::string &executable, std::ostream &log)
  {
    std::filesystem::create_directories (options.directory);
    const std::vector<SweepPoint> grid = sweep_grid (options.parameters);
    std::vector<SweepRun> runs (grid.size ());
    std::vector<std::string> keys;
    for (const SweepPoint &point : grid)
      keys.push_back (run_key (options, point));
    const unsigned int cores = std::max (1U, std::thread::hardware_concurrency ());
    const unsigned int jobs = options.jobs > 0 ? options.jobs : std::max (1U, cores / options.ranks);
    const double memory = available_memory ();
    log << "study of " << options.scene << ": " << grid.size () << " runs of " << options.ranks << " rank"
        << (options.ranks > 1 ? "s" : "") << ", up to " << jobs << " at once (" << cores << " cores, "
        << scene::byte_text (memory) << " available), in " << options.directory << "\n";

    std::vector<std::size_t> pending;
    double largest_peak = 0.;
    std::size_t done = 0;
    for (std::size_t k = 0; k < grid.size (); ++k)
      {
        runs[k].point = grid[k];
        if (reuse_earlier_run (options, keys[k], runs[k]))
          {
            largest_peak = std::max (largest_peak, runs[k].peak_memory);
            report_end (options, runs[k], ++done, grid.size (), log);
          }
        else
          pending.push_back (k);
      }
    std::reverse (pending.begin (), pending.end ()); // taken from the back: grid order
    const scene::InterruptionGuard guard;
    const auto interrupted = [] { return scene::InterruptionGuard::received () != 0; };
    ProcessPool pool;
    while (!pending.empty () || pool.n_running () > 0)
      {
        while (!pending.empty () && pool.n_running () < runs_allowed (jobs, done > 0, largest_peak, memory))
          {
            const std::size_t k = pending.back ();
            pending.pop_back ();
            const std::string base = options.directory + "/" + grid[k].name;
            std::filesystem::remove (base + ".outcome");
            io::write_file_atomically (base + ".key", keys[k]);
            pool.start (k, run_command (options, grid[k], executable), base + ".log");
          }
        const auto ended = pool.wait_any (interrupted);
        if (!ended)
          throw StudyInterrupted ("interrupted by signal " + std::to_string (scene::InterruptionGuard::received ()) +
                                  ": the running runs were stopped (they write checkpoints); the finished ones are "
                                  "kept, and the same command goes on with the others");
        const auto [k, outcome] = *ended;
        record_end (options, outcome, runs[k]);
        largest_peak = std::max (largest_peak, runs[k].peak_memory);
        report_end (options, runs[k], ++done, grid.size (), log);
      }
    return runs;
  }
} // namespace spall::study
