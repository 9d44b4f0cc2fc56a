#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/file_text.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/scene/checkpoint.h>
#include <spall/scene/interruption.h>

#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace spall::scene
{
  void
  CheckpointSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Checkpoint");
    base::declare_double (prm, "Wall time interval", 1800., 0., 1e9, "s",
                          "Wall time between two checkpoints (0: none by wall time). A run also "
                          "writes one when it receives SIGTERM or SIGINT, and then stops.");
    base::declare_double (prm, "Time interval", 0., 0., 1e6, "s",
                          "Simulated time between two checkpoints (0: none by simulated time).");
    base::declare_bool (prm, "At end", true,
                        "Write a checkpoint at the end too, from which the run can be taken "
                        "further (spall run --restart DIR --end-time T).");
    prm.leave_subsection ();
  }

  void
  CheckpointSettings::parse_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Checkpoint");
    wall_interval = prm.get_double ("Wall time interval");
    time_interval = prm.get_double ("Time interval");
    at_end = prm.get_bool ("At end");
    prm.leave_subsection ();
  }

  CheckpointControl::CheckpointControl (const CheckpointSettings &settings, Writer write)
    : settings (settings), write (std::move (write)), next_time (settings.time_interval),
      last_written (std::chrono::steady_clock::now ())
  {}

  int
  CheckpointControl::poll () const
  {
    const double waited = std::chrono::duration<double> (std::chrono::steady_clock::now () - last_written).count ();
    const int local[2] = {InterruptionGuard::received (),
                          settings.wall_interval > 0. && waited >= settings.wall_interval ? 1 : 0};
    int global[2] = {0, 0};
    MPI_Allreduce (local, global, 2, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return global[0] != 0 ? global[0] : -global[1];
  }

  bool
  CheckpointControl::after_step (const time::StepState &state)
  {
    // Polling costs one reduction: every step in a serial run, every 10 under MPI.
    const unsigned long every = parallel::n_ranks () == 1 ? 1 : 10;
    const int polled = state.step % every == 0 || state.last ? poll () : 0;
    std::string why;
    if (polled > 0)
      why = "signal " + std::to_string (polled);
    else if (state.last && settings.at_end)
      why = "end of the run";
    else if (settings.time_interval > 0. && state.time >= next_time - 0.5 * state.dt)
      why = "simulated-time interval";
    else if (polled < 0)
      why = "wall-time interval";
    while (settings.time_interval > 0. && next_time <= state.time + 0.5 * state.dt)
      next_time += settings.time_interval;
    if (why.empty ())
      return false;
    write (state, why);
    last_written = std::chrono::steady_clock::now ();
    signal = polled > 0 ? polled : 0;
    return signal != 0 && !state.last;
  }

  namespace
  {
    std::string
    rank_file (const std::string &checkpoint, const unsigned int rank)
    {
      std::ostringstream name;
      name << checkpoint << "/rank-" << std::setw (5) << std::setfill ('0') << rank << ".bin";
      return name.str ();
    }

    std::string
    read_file (const std::string &filename)
    {
      std::string bytes;
      base::check_input (io::read_file (filename, bytes), "cannot read checkpoint file '" + filename + "'");
      return bytes;
    }

    void
    write_header (const std::string &folder, const CheckpointHeader &h)
    {
      io::ArchiveWriter out;
      out.section ("spall checkpoint header 2");
      out.put (h.spall_version);
      out.put (h.scene_file);
      out.put (h.scene_text);
      out.put (static_cast<std::uint64_t> (h.settings.size ()));
      for (const std::string &setting : h.settings)
        out.put (setting);
      out.put (h.n_ranks);
      out.put (h.step);
      out.put (h.time);
      io::write_file_atomically (folder + "/header.bin", out.bytes ());
      io::JsonObject json;
      json.set ("spall version", h.spall_version);
      json.set ("scene", h.scene_file);
      for (std::size_t k = 0; k < h.settings.size (); ++k)
        json.set ("set " + std::to_string (k + 1), h.settings[k]);
      json.set ("ranks", static_cast<double> (h.n_ranks));
      json.set ("step", static_cast<double> (h.step));
      json.set ("time", h.time);
      io::write_file_atomically (folder + "/checkpoint.json", json.to_string () + "\n");
    }
  } // namespace

  void
  write_checkpoint (const std::string &directory, const std::string &name, const CheckpointHeader &header,
                    const std::string &rank_bytes)
  {
    namespace fs = std::filesystem;
    const bool root = parallel::this_rank () == 0;
    const std::string final_folder = directory + "/" + name, fresh = final_folder + ".new",
                      previous = final_folder + ".old";
    if (root)
      {
        fs::remove_all (fresh);
        fs::create_directories (fresh);
      }
    MPI_Barrier (MPI_COMM_WORLD);
    io::write_file_atomically (rank_file (fresh, parallel::this_rank ()), rank_bytes);
    MPI_Barrier (MPI_COMM_WORLD);
    if (root)
      {
        write_header (fresh, header);
        // The old one goes only once the new one is complete; find_checkpoint also
        // looks for NAME.old, should the run die between the two renames.
        fs::remove_all (previous);
        if (fs::exists (final_folder))
          fs::rename (final_folder, previous);
        fs::rename (fresh, final_folder);
        fs::remove_all (previous);
      }
    MPI_Barrier (MPI_COMM_WORLD);
  }

  std::string
  find_checkpoint (const std::string &directory)
  {
    namespace fs = std::filesystem;
    for (const char *name : {"checkpoint", "checkpoint.old"})
      if (fs::exists (fs::path (directory) / name / "header.bin"))
        return (fs::path (directory) / name).string ();
    throw base::InputError ("'" + directory + "' holds no checkpoint (no " + directory +
                            "/checkpoint/header.bin): give the output directory of a run that wrote one");
  }

  CheckpointHeader
  read_checkpoint_header (const std::string &checkpoint)
  {
    const std::string filename = checkpoint + "/header.bin";
    io::ArchiveReader in (read_file (filename), filename);
    CheckpointHeader h;
    in.section ("spall checkpoint header 2");
    in.get (h.spall_version);
    in.get (h.scene_file);
    in.get (h.scene_text);
    std::uint64_t n_settings = 0;
    in.get (n_settings);
    base::check_input (n_settings < 100000, "checkpoint header '" + filename + "' is damaged (settings count)");
    h.settings.resize (n_settings);
    for (std::string &setting : h.settings)
      in.get (setting);
    in.get (h.n_ranks);
    in.get (h.step);
    in.get (h.time);
    return h;
  }

  io::ArchiveReader
  read_checkpoint_rank (const std::string &checkpoint, const CheckpointHeader &header)
  {
    base::check_input (header.n_ranks == parallel::n_ranks (),
                       "checkpoint '" + checkpoint + "' was written by " + std::to_string (header.n_ranks) +
                         " ranks: restart it with as many (mpirun -np " + std::to_string (header.n_ranks) + ")");
    const std::string filename = rank_file (checkpoint, parallel::this_rank ());
    return io::ArchiveReader (read_file (filename), filename);
  }
} // namespace spall::scene
