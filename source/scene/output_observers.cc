#include <spall/scene/output_observers.h>

namespace spall::scene
{
  namespace
  {
    /** The ledger's columns, its dissipated energy split by where it went after them. */
    std::vector<std::string>
    energy_columns ()
    {
      std::vector<std::string> columns = {"time",          "step",       "kinetic translational",
                                          "kinetic rotational", "elastic", "external work",
                                          "dissipated",    "energy balance error"};
      columns.insert (columns.end (), time::dissipation_columns.begin (), time::dissipation_columns.end ());
      return columns;
    }
  } // namespace

  HistoryObserver::HistoryObserver (const std::string &filename, const double interval, const PartRegistry &registry,
                                    const bool active)
    : clock (interval), registry (registry), filename (filename), columns (energy_columns ()), active (active)
  {
    for (const auto &part : registry.parts ())
      for (const auto &c : part->history_columns ())
        columns.push_back (part->name () + ": " + c);
    for (const auto &interaction : registry.interactions ())
      for (const auto &c : interaction->history_columns ())
        columns.push_back (interaction->name () + ": " + c);
  }

  void
  HistoryObserver::save (io::ArchiveWriter &out) const
  {
    clock.save (out);
    out.put (initial_mechanical);
    out.put (writer ? writer->size () : std::uint64_t (0));
  }

  void
  HistoryObserver::load (io::ArchiveReader &in)
  {
    clock.load (in);
    in.get (initial_mechanical);
    std::uint64_t size = 0;
    in.get (size);
    if (active)
      writer = std::make_unique<io::HistoryWriter> (filename, columns, size);
  }

  void
  HistoryObserver::observe (const time::StepState &s, const time::EnergyLedger &e)
  {
    clock.advance (s);
    if (s.step == 0)
      initial_mechanical = e.mechanical ();
    row = {s.time, static_cast<double> (s.step), e.kinetic_translational, e.kinetic_rotational,
           e.elastic, e.external_work, e.dissipated (), e.balance_error (initial_mechanical)};
    row.insert (row.end (), e.dissipated_by.begin (), e.dissipated_by.end ());
    for (const auto &part : registry.parts ())
      part->add_history_values (row);
    for (const auto &interaction : registry.interactions ())
      interaction->add_history_values (row);
    if (active && !writer)
      writer = std::make_unique<io::HistoryWriter> (filename, columns);
    if (writer)
      writer->write_row (row);
  }

  FrameObserver::FrameObserver (std::string directory, const double interval, PartRegistry &registry)
    : directory (std::move (directory)), interval (interval), clock (interval), registry (registry)
  {}

  void
  FrameObserver::write (const unsigned int index, const double time)
  {
    for (const auto &part : registry.parts ())
      part->write_output (directory, index, time);
    for (const auto &interaction : registry.interactions ())
      interaction->write_output (directory, index, time);
  }

  bool
  FrameObserver::wants (const time::StepState &s) const
  {
    return interval <= 0. ? (s.step == 0 || s.last) : clock.due (s);
  }

  void
  FrameObserver::save (io::ArchiveWriter &out) const
  {
    clock.save (out);
    out.put (frames);
  }

  void
  FrameObserver::load (io::ArchiveReader &in)
  {
    clock.load (in);
    in.get (frames);
  }

  void
  FrameObserver::observe (const time::StepState &s, const time::EnergyLedger &)
  {
    clock.advance (s);
    write (frames, s.time);
    ++frames;
  }
} // namespace spall::scene
