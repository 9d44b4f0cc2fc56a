#pragma once

#include <spall/io/archive.h>
#include <spall/io/history_writer.h>
#include <spall/scene/part_registry.h>
#include <spall/time/explicit_integrator.h>

#include <memory>
#include <string>
#include <vector>

namespace spall::scene
{
  /** True at the first step at or past each multiple of @p interval (0: every step). */
  class IntervalClock
  {
  public:
    explicit IntervalClock (double interval) : interval (interval) {}
    bool due (const time::StepState &s) const
    {
      return interval <= 0. || s.step == 0 || s.last || s.time >= next - 0.5 * s.dt;
    }
    void advance (const time::StepState &s)
    {
      while (interval > 0. && next <= s.time + 0.5 * s.dt)
        next += interval;
    }
    void save (io::ArchiveWriter &out) const { out.put (next); }
    void load (io::ArchiveReader &in) { in.get (next); }

  private:
    double interval, next = 0.;
  };

  /** history.csv: time, step, energies, and every part's and interaction's columns. */
  class HistoryObserver : public time::StepObserver
  {
  public:
    HistoryObserver (const std::string &filename, double interval, const PartRegistry &registry, bool active);
    bool wants (const time::StepState &s) const override { return clock.due (s); }
    void observe (const time::StepState &s, const time::EnergyLedger &ledger) override;
    /** Checkpoint: the clock, the initial energy and the length of the file. */
    void save (io::ArchiveWriter &out) const;
    /** Reads what save() wrote and resumes the file after its rows up to the checkpoint. */
    void load (io::ArchiveReader &in);

  private:
    IntervalClock clock;
    const PartRegistry &registry;
    std::string filename;
    std::vector<std::string> columns;
    bool active;
    /** Opened at the first row, or resumed by load(). */
    std::unique_ptr<io::HistoryWriter> writer;
    double initial_mechanical = 0.;
    std::vector<double> row;
  };

  /** VTU frames of every part and interaction, at an interval of simulated time. */
  class FrameObserver : public time::StepObserver
  {
  public:
    FrameObserver (std::string directory, double interval, PartRegistry &registry);
    /** Frame @p index of every part and interaction at @p time. Collective. */
    void write (unsigned int index, double time);
    bool wants (const time::StepState &s) const override;
    void observe (const time::StepState &s, const time::EnergyLedger &) override;
    unsigned int n_frames () const { return frames; }
    void save (io::ArchiveWriter &out) const;
    void load (io::ArchiveReader &in);

  private:
    std::string directory;
    double interval;
    IntervalClock clock;
    PartRegistry &registry;
    unsigned int frames = 0;
  };
} // namespace spall::scene
