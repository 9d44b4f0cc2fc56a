#include <spall/contact/contact_group.h>

#include <algorithm>
#include <limits>
#include <ostream>

namespace spall::contact
{
  void
  ContactGroup::describe (std::ostream &out) const
  {
    for (const auto &m : members)
      m->describe (out);
  }

  double
  ContactGroup::critical_time_step () const
  {
    double dt = std::numeric_limits<double>::max ();
    for (const auto &m : members)
      dt = std::min (dt, m->critical_time_step ());
    return dt;
  }

  double
  ContactGroup::current_critical_time_step () const
  {
    // 0: unchanged; the smallest of the members that changed.
    double dt = 0.;
    for (const auto &m : members)
      if (const double now = m->current_critical_time_step (); now > 0.)
        dt = dt > 0. ? std::min (dt, now) : now;
    return dt;
  }

  void
  ContactGroup::prepare (const time::StepTime &step)
  {
    for (const auto &m : members)
      m->prepare (step);
  }

  void
  ContactGroup::add_forces (const time::StepTime &step)
  {
    for (const auto &m : members)
      m->add_forces (step);
  }

  void
  ContactGroup::add_energies (time::EnergyLedger &ledger) const
  {
    for (const auto &m : members)
      m->add_energies (ledger);
  }

  std::vector<std::string>
  ContactGroup::history_columns () const
  {
    std::vector<std::string> names;
    for (const auto &m : members)
      for (const std::string &c : m->history_columns ())
        names.push_back (c);
    return names;
  }

  void
  ContactGroup::add_history_values (std::vector<double> &values) const
  {
    for (const auto &m : members)
      m->add_history_values (values);
  }

  void
  ContactGroup::add_summary (io::JsonObject &summary) const
  {
    for (const auto &m : members)
      m->add_summary (summary);
  }

  void
  ContactGroup::save_state (io::ArchiveWriter &out) const
  {
    for (const auto &m : members)
      m->save_state (out);
  }

  void
  ContactGroup::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    for (const auto &m : members)
      m->load_state (in, output_directory);
  }
} // namespace spall::contact
