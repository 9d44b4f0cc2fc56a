#pragma once

#include <spall/base/vec3.h>
#include <spall/time/energy_ledger.h>

#include <cstdint>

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
  /**
   * Where a part moves fastest: the largest ½ m |v|² of one of its points. Plain data,
   * so that the rank holding the largest sends it to the others in one message.
   */
  struct FastestPoint
  {
    enum class Kind : std::uint8_t
    {
      none,
      de,
      fe_dof,
      bar_node
    };
    double kinetic_energy = 0., speed = 0.;
    base::Vec3 position;
    Kind kind = Kind::none;
    /** The DE's global id, the FE degree of freedom's global index or the bar node's index. */
    std::uint64_t id = 0;
  };

  /**
   * A part of the scene that owns degrees of freedom (DE assembly, FE solid, bar
   * network, rigid body). The integrator drives every part through the same
   * central-difference step; what a part computes inside each call is its business.
   * Virtual dispatch happens once per part and call, never per link or element.
   *
   * The step, for every part at once:
   *   predict_positions(dt)                 x^{n+1} = x^n + dt v^{n+1/2}
   *   zero_forces()
   *   add_internal_forces(t, dt)             links, elements (history advanced over dt)
   *   [interactions add their forces]
   *   add_external_forces(t, dt)             loads, gravity, reactions of imposed motion
   *   update_velocities(t + dt/2, dt)        v^{n+3/2} = v^{n+1/2} + dt M^{-1} f
   *   [interactions constrain velocities]    ties set the dofs they slave
   *
   * Under MPI every rank holds its share of each part. critical_time_step,
   * add_energies, state_is_finite, n_dofs and apply_scaled_stiffness are local (the
   * integrator reduces them); write_output, the history values, the summary, describe
   * and link_updates_per_step are collective and give global figures.
   */
  class Part
  {
  public:
    virtual ~Part () = default;

    virtual std::string name () const = 0;

    /** Smallest critical step of the part's links and elements (MODEL §1). */
    virtual double critical_time_step () const = 0;

    virtual void predict_positions (double dt) = 0;
    virtual void zero_forces () = 0;
    /** @p dt_increment = 0 evaluates forces without advancing history (t = 0). */
    virtual void add_internal_forces (double time, double dt_increment) = 0;
    /** @p dt_work = 0 records the forces without adding work (t = 0). */
    virtual void add_external_forces (double time, double dt_work) = 0;
    /**
     * Advances the velocities by dt M^{-1} f, or sets imposed ones for @p time_mid,
     * and records the kinetic energy ½ m v_old·v_new.
     */
    virtual void update_velocities (double time_mid, double dt) = 0;
    /**
     * Turns v^0 into v^{-1/2} = v^0 − dt/2 M^{-1} f^0 once the forces at t = 0 are
     * known, so that the first update_velocities gives the half-step start
     * v^{1/2} = v^0 + dt/2 M^{-1} f^0.
     */
    virtual void start_half_step (double dt) = 0;

    virtual void add_energies (EnergyLedger &ledger) const = 0;

    /** False if any position or velocity is NaN or infinite. */
    virtual bool state_is_finite () const = 0;

    /**
     * Power iteration support: the number of free degrees of freedom and the action
     * y = M^{-1/2} K M^{-1/2} x of the linearised stiffness scaled by the lumped mass.
     */
    virtual std::size_t n_dofs () const = 0;
    virtual void apply_scaled_stiffness (const std::vector<double> &x,
                                         std::vector<double> &y) const = 0;
    /**
     * Fills @p x (n_dofs() values) with the start vector of the power iteration: uniform
     * in [-1, 1], drawn per degree of freedom from its global numbering so that the
     * estimate does not depend on the number of ranks.
     */
    virtual void power_iteration_start (std::vector<double> &x) const = 0;

    /** Writes the output files of this part for output index @p index at @p time. */
    virtual void write_output (const std::string &directory, unsigned int index,
                               double time) = 0;

    /** Probe columns for history.csv, and their current values in the same order. */
    virtual std::vector<std::string> history_columns () const = 0;
    virtual void add_history_values (std::vector<double> &values) const = 0;

    /** Counts and figures for summary.json and the start-up report. */
    virtual void add_summary (io::JsonObject &summary) const = 0;
    virtual void describe (std::ostream &out) const = 0;
    /** Work done per step, for the throughput report (e.g. link updates). */
    virtual double link_updates_per_step () const = 0;

    /**
     * The point of the part with the largest kinetic energy (a DE, an FE node), for the
     * watchdog's speed checks. Local: the integrator finds the largest over the ranks.
     */
    virtual FastestPoint fastest_point () const = 0;

    /**
     * Checkpoint: writes this rank's share of everything the part needs to go on from
     * the end of this step (positions, half-step velocities, history variables, energy
     * accounts, its distribution among the ranks, output records). Local.
     */
    virtual void save_state (io::ArchiveWriter &out) const = 0;
    /**
     * Reads what save_state wrote, on the same scene and number of ranks; the output
     * records go on in @p output_directory. Collective.
     */
    virtual void load_state (io::ArchiveReader &in, const std::string &output_directory) = 0;
  };

  /**
   * Forces between two parts (bond DE–bar, DEM–FE coupling, contact, tie). Called after
   * every part has added its internal forces.
   */
  class Interaction
  {
  public:
    virtual ~Interaction () = default;
    virtual std::string name () const = 0;
    /** Local, as the parts'. */
    virtual double critical_time_step () const = 0;
    /** @p dt_increment = 0 evaluates forces without advancing history (t = 0). */
    virtual void add_forces (double time, double dt_increment) = 0;
    /**
     * After every part has updated its velocities: an interaction that slaves degrees
     * of freedom of one part to another's motion (a tie) sets them here. Collective.
     */
    virtual void constrain_velocities () {}
    /** Local: this rank's share. */
    virtual void add_energies (EnergyLedger &ledger) const = 0;
    /** Collective, as the parts'. */
    virtual void add_summary (io::JsonObject &summary) const = 0;
    virtual void describe (std::ostream &out) const = 0;
    /** Checkpoint of this rank's share, as the parts'. */
    virtual void save_state (io::ArchiveWriter &out) const = 0;
    virtual void load_state (io::ArchiveReader &in) = 0;
  };
} // namespace spall::time
