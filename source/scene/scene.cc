#include <deal.II/base/mpi.h>

#include <spall/bars/bar_part.h>
#include <spall/bond/bond_interaction.h>
#include <spall/base/exceptions.h>
#include <spall/base/version.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/scene/interruption.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/output_observers.h>
#include <spall/scene/physical_ranges.h>
#include <spall/scene/problem_size.h>
#include <spall/scene/scene.h>
#include <spall/tie/bar_solid_tie.h>

#include <chrono>
#include <filesystem>
#include <sstream>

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
    dem::DemPart::declare_parameters (prm, contents);
    fem::SolidPart::declare_parameters (prm, contents);
    bars::BarPart::declare_parameters (prm, contents);
    bond::BondSettings::declare_parameters (prm);
    tie::BarSolidTie::declare_parameters (prm, contents);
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
    host = std::make_unique<mesh::HostMesh> ();
    host->parse_parameters (prm, scene_file, size_limit.max_cells ());
    if (file.contents ().has ("DEM"))
      check_packing_size (prm, *host, size_limit, scene_file);
    parallel::LoadBalanceSettings balance;
    balance.parse_parameters (prm);
    // Model only what the scene requires: a part exists only if its subsection does.
    dem::DemPart *dem = nullptr;
    if (file.contents ().has ("DEM"))
      {
        auto part = std::make_unique<dem::DemPart> (prm, file.contents (), *host, scene_file, balance);
        dem = part.get ();
        all_parts.push_back (std::move (part));
      }
    fem::SolidPart *solid = nullptr;
    if (file.contents ().has ("Solid"))
      {
        auto part = std::make_unique<fem::SolidPart> (prm, file.contents (), *host, scene_file);
        solid = part.get ();
        all_parts.push_back (std::move (part));
        // The FE dofs follow the partition made when the DEs were placed.
        if (dem)
          dem->freeze_partition ();
      }
    bars::BarPart *bar_network = nullptr;
    if (file.contents ().has ("Bars"))
      {
        auto part = std::make_unique<bars::BarPart> (prm, file.contents (), *host, scene_file);
        bar_network = part.get ();
        all_parts.push_back (std::move (part));
      }
    if (file.contents ().has ("Bond"))
      {
        base::check_input (dem && bar_network, scene_file + ": subsection 'Bond' ties the DEs to the bars; the "
                                                            "scene needs the subsections 'DEM' and 'Bars' too");
        bond::BondSettings bond_settings;
        bond_settings.parse_parameters (prm, scene_file + ", subsection 'Bond'");
        all_interactions.push_back (
          std::make_unique<bond::BondInteraction> (bond_settings, *dem, *bar_network, scene_file));
      }
    // After the bond: a tie passes on the bond's forces on the nodes it holds.
    if (!file.contents ().instances ("", "Tie").empty ())
      {
        base::check_input (solid && bar_network, scene_file + ": subsection 'Tie' welds bar nodes to the solid; the "
                                                              "scene needs the subsections 'Solid' and 'Bars' too");
        all_interactions.push_back (
          std::make_unique<tie::BarSolidTie> (prm, file.contents (), *host, *solid, *bar_network, scene_file));
      }
    base::check_input (!all_parts.empty (),
                       scene_file + ": the scene has no part; add a subsection 'DEM', 'Solid' or 'Bars'");
    stepper = std::make_unique<time::ExplicitIntegrator> (simulation, all_parts, all_interactions,
                                                          log, is_root);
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
    for (const auto &part : all_parts)
      part->describe (log); // collective; rank 0 writes
    for (const auto &interaction : all_interactions)
      interaction->describe (log);
    history = std::make_unique<HistoryObserver> (settings.directory + "/history.csv", settings.history_interval,
                                                 all_parts, is_root);
    frames = std::make_unique<FrameObserver> (settings.directory, settings.frame_interval, all_parts);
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
            report_output_estimate ();
          }
        else
          resume_from (restart_from);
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
    for (const auto &part : all_parts)
      part->save_state (out);
    for (const auto &interaction : all_interactions)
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
    for (const auto &part : all_parts)
      part->load_state (in, settings.directory);
    for (const auto &interaction : all_interactions)
      interaction->load_state (in);
    base::check_input (in.at_end (), "checkpoint file '" + in.source () + "' holds more than the scene reads: "
                                     "it was written for another scene or by another version");
  }

  std::string
  Scene::write_unstable_state ()
  {
    const unsigned long step = stepper->n_steps_done ();
    const double t = stepper->time ();
    const unsigned int frame = frames->n_frames ();
    for (const auto &part : all_parts)
      part->write_output (settings.directory, frame, t);
    write_checkpoint_folder ("checkpoint_unstable");
    std::ostringstream text;
    text << "The state at step " << step << " is frame " << frame << " of the output (" << settings.directory
         << ") and the checkpoint " << settings.directory << "/checkpoint_unstable, for inspection";
    if (std::filesystem::exists (settings.directory + "/checkpoint/header.bin"))
      text << "; the last checkpoint before it is " << settings.directory << "/checkpoint";
    text << ".";
    return text.str ();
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
  Scene::write_summary (const std::string &status, const std::string &message) const
  {
    const time::EnergyLedger e = stepper->ledger ();
    const double steps = static_cast<double> (stepper->n_steps_done ());
    // This process's steps, for the throughput: a restart's timers start at its restart.
    const double steps_here = steps - static_cast<double> (restart_step);
    double link_updates = 0.;
    for (const auto &part : all_parts)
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
    output.set ("peak resident memory of all ranks", peak_resident_bytes ());
    summary.set ("time", stepper->time ());
    summary.set ("dt", stepper->time_step ());
    summary.set ("smallest critical dt", stepper->smallest_critical_time_step ());
    summary.set ("time step factor", simulation.time_step_factor);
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
    energy.set ("dissipated", e.dissipated);
    energy.set ("balance error", e.balance_error (stepper->watchdog ().initial_mechanical ()));
    energy.set ("worst relative balance error", stepper->watchdog ().worst_relative_error ());
    for (const auto &part : all_parts)
      part->add_summary (summary);
    for (const auto &interaction : all_interactions)
      interaction->add_summary (summary);
    if (is_root)
      io::write_file_atomically (settings.directory + "/summary.json", summary.to_string () + "\n");
  }
} // namespace spall::scene
