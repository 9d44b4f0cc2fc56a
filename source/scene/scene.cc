#include <deal.II/base/mpi.h>

#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/version.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/scene/interruption.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/output_observers.h>
#include <spall/scene/physical_ranges.h>
#include <spall/scene/problem_size.h>
#include <spall/scene/report_command.h>
#include <spall/scene/scene.h>
#include <spall/scene/wiring_table.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace spall::scene
{
  void
  Scene::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    time::IntegratorSettings::declare_parameters (prm);
    declare_physical_range_check (prm);
    ProblemSizeLimit::declare_parameters (prm);
    OutputSettings::declare_parameters (prm);
    CheckpointSettings::declare_parameters (prm);
    mesh::HostMesh::declare_parameters (prm);
    parallel::LoadBalanceSettings::declare_parameters (prm);
    prm.enter_subsection ("Concrete");
    base::ElasticMaterial::declare_parameters (prm, "the concrete (the DEs and an FE far field alike)");
    prm.leave_subsection ();
    for (const WiringRow &row : wiring_table ())
      row.declare (prm, contents);
  }

  Scene::Scene (const SceneFile &file, const std::string &output_directory, std::ostream &log,
                const SceneOverrides &overrides)
    : scene_file (file.path ()), scene_text (file.source_text ()), scene_settings (file.settings ()), log (log),
      is_root (dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0)
  {
    dealii::ParameterHandler prm;
    declare_parameters (prm, file.contents ());
    file.parse_into (prm);
    simulation.parse_parameters (prm, scene_file.c_str ());
    if (overrides.end_time)
      simulation.end_time = *overrides.end_time;
    if (overrides.time_step_factor)
      simulation.time_step_factor = *overrides.time_step_factor;
    simulation.estimate_eigenfrequency = simulation.estimate_eigenfrequency || overrides.estimate_eigenfrequency;
    settings.parse_parameters (prm);
    checkpoint_settings.parse_parameters (prm);
    if (!overrides.periodic_checkpoints)
      checkpoint_settings = {0., 0., false};
    check_physical_ranges (prm, file.contents (), scene_file);
    if (!output_directory.empty ())
      settings.directory = output_directory;
    if (settings.directory.empty ())
      settings.directory = "output/" + std::filesystem::path (scene_file).stem ().string ();

    ProblemSizeLimit size_limit;
    size_limit.parse_parameters (prm);
    meshes.host ().parse_parameters (prm, scene_file, size_limit.max_cells ());
    prm.enter_subsection ("Concrete");
    concrete.parse_parameters (prm);
    prm.leave_subsection ();
    build_parts (prm, file, size_limit);
    stepper = std::make_unique<time::ExplicitIntegrator> (simulation, registry.parts (), registry.interactions (),
                                                          log, is_root);
    stepper->set_partition_control (*balancer);
  }

  void
  Scene::build_parts (dealii::ParameterHandler &prm, const SceneFile &file, const ProblemSizeLimit &size_limit)
  {
    // Model only what the scene requires: a part or interaction exists only if its
    // subsection does. The parts first, then one partition of the mesh for all of them,
    // then the interactions between them.
    SceneBuild build{prm, file.contents (), scene_file, meshes, meshes.host (), concrete, size_limit, registry};
    std::string part_subsections;
    for (const WiringRow &row : wiring_table ())
      if (row.make_part)
        {
          part_subsections += (part_subsections.empty () ? "'" : ", '") + row.subsection + "'";
          if (scene_has (row, file.contents ()))
            registry.add (row.make_part (build));
        }
    base::check_input (!registry.parts ().empty (),
                       scene_file + ": the scene has no part; add one of the subsections " + part_subsections);
    parallel::LoadBalanceSettings balance;
    balance.parse_parameters (prm);
    balancer = std::make_unique<LoadBalancer> (balance, meshes.host (), registry.parts ());
    balancer->balance ();
    for (const WiringRow &row : wiring_table ())
      if (row.make_interaction && scene_has (row, file.contents ()))
        {
          std::string needs, missing;
          for (const std::string &needed : row.requires)
            {
              needs += (needs.empty () ? "'" : " and '") + needed + "'";
              if (!file.contents ().has (needed))
                missing += (missing.empty () ? "'" : ", '") + needed + "'";
            }
          base::check_input (missing.empty (), scene_file + ": subsection '" + row.subsection + "' " + row.purpose +
                                                 "; the scene needs the subsections " + needs + " too (it has no " +
                                                 missing + ")");
          registry.add (row.make_interaction (build));
        }
  }

  Scene::~Scene () = default;

  double
  Scene::elapsed_wall_seconds () const
  {
    return earlier_wall_seconds + std::chrono::duration<double> (std::chrono::steady_clock::now () - started).count ();
  }

  Scene::Outcome
  Scene::run (const std::string &restart_from)
  {
    started = std::chrono::steady_clock::now ();
    if (is_root)
      {
        std::filesystem::create_directories (settings.directory);
        log << "spall " << SPALL_VERSION << ": " << scene_file << " -> " << settings.directory << "\n";
      }
    for (const auto &part : registry.parts ())
      part->describe (log); // collective; rank 0 writes
    for (const auto &interaction : registry.interactions ())
      interaction->describe (log);
    history = std::make_unique<HistoryObserver> (settings.directory + "/history.csv", settings.history_interval,
                                                 registry, is_root);
    frames = std::make_unique<FrameObserver> (settings.directory, settings.frame_interval, registry);
    checkpoints = std::make_unique<CheckpointControl> (
      checkpoint_settings, [this] (const time::StepState &state, const std::string &why) {
        write_checkpoint_folder ("checkpoint");
        if (is_root)
          log << "checkpoint at step " << state.step << " (t = " << state.time << " s, " << why << "): "
              << settings.directory << "/checkpoint\n";
      });
    stepper->add_observer (*history);
    stepper->add_observer (*frames);
    stepper->set_run_control (*checkpoints);
    const InterruptionGuard signals;
    try
      {
        if (restart_from.empty ())
          {
            stepper->initialize ();
            return_freed_memory ();
            report_output_estimate ();
            report_run_length ();
          }
        else
          {
            resume_from (restart_from);
            return_freed_memory ();
          }
        rank_figures.end_setup (std::chrono::duration<double> (std::chrono::steady_clock::now () - created).count ());
        stepper->run ();
      }
    catch (const base::UnstableRun &e)
      {
        const std::string written = write_unstable_state ();
        wall_seconds = elapsed_wall_seconds ();
        write_summary ("unstable", e.what ());
        throw base::UnstableRun (std::string (e.what ()) + "\n" + written);
      }
    wall_seconds = elapsed_wall_seconds ();
    if (stepper->interrupted ())
      {
        write_summary ("interrupted", "signal " + std::to_string (checkpoints->stopping_signal ()));
        return Outcome::interrupted;
      }
    write_summary ("completed", "");
    if (settings.report && is_root)
      report_run (settings.directory, log);
    return Outcome::completed;
  }

  void
  Scene::write_checkpoint_folder (const std::string &name)
  {
    io::ArchiveWriter out;
    out.section ("spall checkpoint");
    stepper->save_state (out);
    history->save (out);
    frames->save (out);
    checkpoints->save (out);
    out.put (estimate);
    out.put (elapsed_wall_seconds ());
    balancer->save (out);
    for (const auto &part : registry.parts ())
      part->save_state (out);
    for (const auto &interaction : registry.interactions ())
      interaction->save_state (out);
    CheckpointHeader header{SPALL_VERSION,
                            std::filesystem::absolute (scene_file).string (),
                            scene_text,
                            scene_settings,
                            dealii::Utilities::MPI::n_mpi_processes (MPI_COMM_WORLD),
                            stepper->n_steps_done (),
                            stepper->time ()};
    write_checkpoint (settings.directory, name, header, out.bytes ());
  }

  void
  Scene::resume_from (const std::string &checkpoint)
  {
    const CheckpointHeader header = read_checkpoint_header (checkpoint);
    io::ArchiveReader in = read_checkpoint_rank (checkpoint, header);
    in.section ("spall checkpoint");
    stepper->resume (in);
    restart_step = stepper->n_steps_done ();
    history->load (in);
    frames->load (in);
    checkpoints->load (in);
    in.get (estimate);
    in.get (earlier_wall_seconds);
    // The partition first: each part then reads the state of the cells it owns.
    balancer->load (in);
    for (const auto &part : registry.parts ())
      part->load_state (in, settings.directory);
    for (const auto &interaction : registry.interactions ())
      interaction->load_state (in, settings.directory);
    balancer->note_layouts ();
    base::check_input (in.at_end (), "checkpoint file '" + in.source () + "' holds more than the scene reads: "
                                     "it was written for another scene or by another version");
  }

  std::string
  Scene::write_unstable_state ()
  {
    const unsigned long step = stepper->n_steps_done ();
    const double t = stepper->time ();
    const unsigned int frame = frames->n_frames ();
    frames->write (frame, t);
    write_checkpoint_folder ("checkpoint_unstable");
    std::ostringstream text;
    text << "The state at step " << step << " is frame " << frame << " of the output (" << settings.directory
         << ") and the checkpoint " << settings.directory << "/checkpoint_unstable, for inspection";
    if (std::filesystem::exists (settings.directory + "/checkpoint/header.bin"))
      text << "; the last checkpoint before it is " << settings.directory << "/checkpoint";
    text << ".";
    return text.str ();
  }

  namespace
  {
    /** @p seconds as "4.6 min" or "17 h". */
    std::string
    duration_text (const double seconds)
    {
      std::ostringstream text;
      text.precision (2);
      if (seconds < 60.)
        text << seconds << " s";
      else if (seconds < 3600.)
        text << seconds / 60. << " min";
      else
        text << seconds / 3600. << " h";
      return text.str ();
    }

    /** The link updates per second of one core (doc/performance.md). */
    constexpr double link_updates_per_second = 2.5e7;
  } // namespace

  double
  Scene::estimated_wall_seconds (const double steps) const
  {
    double link_updates = 0.;
    for (const auto &part : registry.parts ())
      link_updates += part->link_updates_per_step ();
    return steps * link_updates / (link_updates_per_second * parallel::n_ranks ());
  }

  void
  Scene::report_run_length ()
  {
    const auto steps = static_cast<double> (stepper->n_steps_planned ());
    const double seconds = estimated_wall_seconds (steps);
    if (is_root && steps > 1e6)
      log << "warning: " << steps << " steps of " << stepper->time_step () << " s ('Time step factor' = "
          << simulation.time_step_factor << " of the critical step): about " << duration_text (seconds)
          << " of wall time at 2.5e7 link updates per second per rank; 0.1 to 0.3 is the usual factor\n";
  }

  void
  Scene::describe_plan ()
  {
    for (const auto &part : registry.parts ())
      part->describe (log); // collective; rank 0 writes
    for (const auto &interaction : registry.interactions ())
      interaction->describe (log);
    // Each part's and interaction's critical step: what each model costs in steps.
    std::vector<std::pair<std::string, double>> steps_of;
    for (const auto &part : registry.parts ())
      steps_of.emplace_back (part->name (), parallel::min (part->critical_time_step ()));
    for (const auto &interaction : registry.interactions ())
      steps_of.emplace_back (interaction->name (), parallel::min (interaction->critical_time_step ()));
    double critical = 1e300;
    for (const auto &[name, step] : steps_of)
      critical = std::min (critical, step);
    const double dt = simulation.time_step_factor * critical;
    const double steps = std::ceil (simulation.end_time / dt - 1e-9);
    const double seconds = estimated_wall_seconds (steps);
    const double memory = parallel::max (resident_memory ());
    if (!is_root)
      return;
    log << "critical steps:";
    for (const auto &[name, step] : steps_of)
      {
        log << ' ' << name << ' ';
        if (step < 1e300 && step < std::numeric_limits<double>::max ())
          log << step << " s" << (step == critical ? " (sets dt)" : "");
        else
          log << "none";
        log << (&step == &steps_of.back ().second ? "\n" : ",");
      }
    log << "time step: dt = " << dt << " s = " << simulation.time_step_factor << " x smallest critical step "
        << critical << " s; " << steps
        << " steps to " << simulation.end_time << " s\n"
        << "memory: " << byte_text (memory) << " resident after set-up on the largest rank; loop: about "
        << duration_text (seconds) << " of wall time at 2.5e7 link updates per second per rank\n";
    if (steps > 1e6)
      log << "warning: " << steps << " steps: a 'Time step factor' of 0.1 to 0.3 is the usual choice\n";
  }

  void
  Scene::report_output_estimate ()
  {
    // The history observer flushes each row: its first one is on disk now.
    estimate = estimate_output (settings.directory, settings.frame_interval, settings.history_interval,
                                simulation.end_time, stepper->time_step ());
    if (is_root)
      log << "output: " << byte_text (estimate.frame_bytes) << " per frame, " << estimate.n_frames
          << " frames and the history: about " << byte_text (estimate.total_bytes) << " in all; memory: "
          << byte_text (estimate.resident_bytes) << " resident after set-up\n";
  }

  void
  Scene::write_summary (const std::string &status, const std::string &message)
  {
    rank_figures.end_loop ();
    const time::EnergyLedger e = stepper->ledger ();
    const double steps = static_cast<double> (stepper->n_steps_done ());
    // This process's steps, for the throughput: a restart's timers start at its restart.
    const double steps_here = steps - static_cast<double> (restart_step);
    double link_updates = 0.;
    for (const auto &part : registry.parts ())
      link_updates += part->link_updates_per_step ();
    const double loop_seconds = std::max (1e-12, stepper->timer ().total () - stepper->timer ().seconds ("initialize"));
    if (is_root)
      {
        log << "done: " << status << ", " << steps << " steps in " << wall_seconds << " s wall; "
            << link_updates * steps_here / loop_seconds << " link updates per second\n";
        for (const auto &[phase, seconds] : stepper->timer ().seconds ())
          log << "  " << phase << ": " << seconds << " s\n";
      }
    // Every rank builds the summary (the parts' entries are collective); rank 0 writes it.
    io::JsonObject summary;
    summary.set ("spall version", SPALL_VERSION);
    summary.set ("scene", scene_file);
    for (std::size_t k = 0; k < scene_settings.size (); ++k)
      summary.set ("set " + std::to_string (k + 1), scene_settings[k]);
    summary.set ("status", status);
    if (!message.empty ())
      summary.set ("message", message);
    summary.set ("ranks", static_cast<double> (dealii::Utilities::MPI::n_mpi_processes (MPI_COMM_WORLD)));
    summary.set ("steps", steps);
    if (restart_step > 0)
      summary.set ("restarted at step", static_cast<double> (restart_step));
    io::JsonObject &output = summary.child ("output");
    output.set ("estimated bytes", estimate.total_bytes);
    MPI_Barrier (MPI_COMM_WORLD); // every rank's last frame is written
    output.set ("bytes before the summary", is_root ? directory_bytes (settings.directory) : 0.);
    output.set ("resident memory after set-up", estimate.resident_bytes);
    output.set ("heap in use after set-up", estimate.heap_bytes);
    output.set ("peak resident memory of all ranks", peak_resident_bytes ());
    summary.set ("time", stepper->time ());
    summary.set ("dt", stepper->time_step ());
    summary.set ("smallest critical dt", stepper->smallest_critical_time_step ());
    summary.set ("time step factor", simulation.time_step_factor);
    meshes.host ().add_summary (summary);
    if (stepper->eigenfrequency ().omega_max > 0.)
      {
        io::JsonObject &eigen = summary.child ("power iteration");
        eigen.set ("omega max", stepper->eigenfrequency ().omega_max);
        eigen.set ("true critical dt", 2. / stepper->eigenfrequency ().omega_max);
        eigen.set ("dt over true critical dt",
                   stepper->time_step () * stepper->eigenfrequency ().omega_max / 2.);
        eigen.set ("iterations", static_cast<double> (stepper->eigenfrequency ().iterations));
      }
    summary.set ("wall time", wall_seconds);
    io::JsonObject &phases = summary.child ("wall time per phase"); // rank 0's
    for (const auto &[phase, seconds] : stepper->timer ().seconds ())
      phases.set (phase, seconds);
    summary.set ("loop wall time", loop_seconds); // without the set-up: what the throughput divides by
    summary.set ("link updates per second", link_updates * steps_here / loop_seconds);
    io::JsonObject &energy = summary.child ("energy");
    energy.set ("kinetic", e.kinetic ());
    energy.set ("elastic", e.elastic);
    energy.set ("external work", e.external_work);
    energy.set ("dissipated", e.dissipated ());
    io::JsonObject &split = energy.child ("dissipated by");
    for (std::size_t k = 0; k < time::n_dissipations; ++k)
      split.set (std::string (time::dissipation_columns[k]).substr (std::string ("dissipated: ").size ()),
                 e.dissipated_by[k]);
    energy.set ("balance error", e.balance_error (stepper->watchdog ().initial_mechanical ()));
    energy.set ("worst relative balance error", stepper->watchdog ().worst_relative_error ());
    rank_figures.add_summary (summary, steps_here);
    balancer->add_summary (summary);
    for (const auto &part : registry.parts ())
      part->add_summary (summary);
    for (const auto &interaction : registry.interactions ())
      interaction->add_summary (summary);
    if (is_root)
      io::write_file_atomically (settings.directory + "/summary.json", summary.to_string () + "\n");
  }
} // namespace spall::scene
