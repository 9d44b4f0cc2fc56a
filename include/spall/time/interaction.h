#pragma once

#include <spall/time/energy_ledger.h>
#include <spall/time/step_time.h>

#include <limits>
#include <ostream>
#include <string>
#include <vector>

namespace spall::io
{
  class JsonObject;
  class ArchiveWriter;
  class ArchiveReader;
}

namespace spall::time
{
  class PowerIterate;

  /**
   * Forces and constraints between parts (the bond DE–bar, the tie, later the DEM–FE
   * coupling and contacts). An interaction is built after the parts it joins, finds
   * them through the scene by name or kind (scene::PartRegistry) and reads and writes
   * them only through their views (PointPart::points, FieldPart::dofs and locate). Its
   * calls come in the phases of the step written out in part.h:
   *
   *   prepare(step)               after every part's prepare and the partition
   *                               control: indices into a part are refreshed where its
   *                               layout() has changed
   *   add_forces(step)            after the parts' internal forces, before their loads
   *   carry_forces(step)          once every part's forces are complete (finish_forces):
   *                               the forces of points another part carries (a tie's
   *                               nodes) are passed to it
   *   constrain_velocities(step)  after the parts' own constraints, in the order of the
   *                               wiring table (scene/wiring_table.cc)
   *
   * Every call is optional. critical_time_step and add_energies are local (this rank's
   * share); the others are collective.
   */
  class Interaction
  {
  public:
    virtual ~Interaction () = default;

    /** Its name in the history columns and the summary: "bond", "tie". */
    virtual std::string name () const = 0;
    virtual void describe (std::ostream &out) const = 0;

    virtual double critical_time_step () const { return std::numeric_limits<double>::max (); }
    /** As Part::current_critical_time_step: from the current step of the parts it joins, or 0 where unchanged. Local. */
    virtual double current_critical_time_step () const { return 0.; }
    virtual void prepare (const StepTime &) {}
    virtual void add_forces (const StepTime &) {}
    virtual void carry_forces (const StepTime &) {}
    /**
     * Sets the velocities it slaves (a tie) once the parts have their trial velocities
     * and their own constraints, for step.middle().
     */
    virtual void constrain_velocities (const StepTime &) {}

    virtual void add_energies (EnergyLedger &) const {}
    /** Power iteration: adds the action of its springs to the parts' y. Collective. */
    virtual void add_scaled_stiffness (PowerIterate &) const {}
    /**
     * Power iteration: projects the parts' y onto the velocities its constraints allow,
     * orthogonally in the iteration's coordinates M^{1/2} v (the mass-orthogonal
     * projection of the step), so that the iteration runs on P A P, the operator the
     * constrained step integrates. Collective.
     */
    virtual void project_scaled (PowerIterate &) {}

    virtual void write_output (const std::string & /*directory*/, unsigned int /*index*/, double /*time*/) {}
    virtual std::vector<std::string> history_columns () const { return {}; }
    virtual void add_history_values (std::vector<double> &) const {}
    virtual void add_summary (io::JsonObject &) const {}

    /** Checkpoint of this rank's share, as the parts'. */
    virtual void save_state (io::ArchiveWriter &) const {}
    virtual void load_state (io::ArchiveReader &, const std::string & /*output_directory*/) {}
  };
} // namespace spall::time
