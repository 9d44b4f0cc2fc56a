#pragma once

#include <spall/time/interaction.h>

#include <memory>
#include <string>
#include <vector>

namespace spall::contact
{
  /**
   * The contacts of a scene as one interaction: the kinds of pair it has (DEs and
   * bodies, the solid and bodies), each called in turn in every phase.
   */
  class ContactGroup : public time::Interaction
  {
  public:
    explicit ContactGroup (std::vector<std::unique_ptr<time::Interaction>> members) : members (std::move (members)) {}

    std::string name () const override { return "contact"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;
    double current_critical_time_step () const override;
    void prepare (const time::StepTime &step) override;
    void add_forces (const time::StepTime &step) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** Member @p k (for tests). */
    const time::Interaction &member (const std::size_t k) const { return *members[k]; }

  private:
    std::vector<std::unique_ptr<time::Interaction>> members;
  };
} // namespace spall::contact
