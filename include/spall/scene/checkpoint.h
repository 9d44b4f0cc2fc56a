#pragma once

#include <spall/io/archive.h>
#include <spall/time/explicit_integrator.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::scene
{
  /** Subsection `Checkpoint`: when a run saves what it needs to be resumed. */
  struct CheckpointSettings
  {
    /** Wall time between two checkpoints [s]; 0: none by wall time. */
    double wall_interval = 1800.;
    /** Simulated time between two checkpoints [s]; 0: none by simulated time. */
    double time_interval = 0.;
    /** Also one at the end, from which a longer run can go on (--end-time). */
    bool at_end = true;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm);
  };

  /**
   * Decides, after every step, whether a checkpoint is due (by simulated time, by wall
   * time, at the end) and whether the run must stop (SIGTERM or SIGINT received: see
   * InterruptionGuard), and has the scene write it. Signals and the wall clock differ
   * between ranks: they are polled together, every few steps, in one reduction.
   */
  class CheckpointControl : public time::RunControl
  {
  public:
    using Writer = std::function<void (const time::StepState &, const std::string &why)>;
    CheckpointControl (const CheckpointSettings &settings, Writer write);

    bool after_step (const time::StepState &state) override;
    /** The signal that stopped the run, or 0. */
    int stopping_signal () const { return signal; }

    /** Checkpoint: the next simulated time one is due. */
    void save (io::ArchiveWriter &out) const { out.put (next_time); }
    void load (io::ArchiveReader &in) { in.get (next_time); }

  private:
    /** Collective: the signal received on any rank, or -1 if the wall interval is over on any, or 0. */
    int poll () const;

    CheckpointSettings settings;
    Writer write;
    double next_time = 0.;
    std::chrono::steady_clock::time_point last_written;
    int signal = 0;
  };

  /** What a restart needs to know before it builds the scene. */
  struct CheckpointHeader
  {
    std::string spall_version, scene_file, scene_text;
    /** The --set settings of the run (SceneFile), part of scene_text too. */
    std::vector<std::string> settings;
    unsigned int n_ranks = 1;
    unsigned long step = 0;
    double time = 0.;
  };

  /**
   * The checkpoint folder DIR/NAME: header.bin, checkpoint.json (for people) and one
   * rank-NNNNN.bin per rank. It is written as DIR/NAME.new and renamed over the
   * previous one only when complete, so that a crash while writing leaves the last
   * complete checkpoint. Collective.
   */
  void write_checkpoint (const std::string &directory, const std::string &name, const CheckpointHeader &header,
                         const std::string &rank_bytes);
  /** The checkpoint folder of a run's output @p directory; throws base::InputError if it has none. */
  std::string find_checkpoint (const std::string &directory);
  CheckpointHeader read_checkpoint_header (const std::string &checkpoint);
  /** This rank's file of @p checkpoint; throws unless it was written by as many ranks. */
  io::ArchiveReader read_checkpoint_rank (const std::string &checkpoint, const CheckpointHeader &header);
} // namespace spall::scene
