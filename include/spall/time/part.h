#pragma once

#include <spall/base/vec3.h>
#include <spall/time/energy_ledger.h>
#include <spall/time/step_time.h>

#include <cmath>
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
      bar_node,
      rigid_body
    };
    double kinetic_energy = 0., speed = 0.;
    base::Vec3 position;
    Kind kind = Kind::none;
    /** The DE's global id, the FE degree of freedom's global index, the bar node's or the rigid body's index. */
    std::uint64_t id = 0;

    /** Keeps the point of larger kinetic energy (a non-finite one wins: the watchdog names it). */
    bool
    is_exceeded_by (const double energy) const
    {
      return energy > kinetic_energy || !std::isfinite (energy);
    }
  };

  /**
   * A part of the scene that owns degrees of freedom (DE assembly, FE solid, bar
   * network, rigid body). The integrator drives every part and interaction through the
   * same central-difference step, phase by phase; what a part does inside each call is
   * its business. Virtual dispatch happens once per part and call, never per link or
   * element.
   *
   * One step (ExplicitIntegrator::advance, doc/time-step.md), for every part at once:
   *
   *   predict_positions(dt)        x^{n+1} = x^n + dt v^{n+1/2}
   *   prepare(step)                ghosts, redistribution (then the partition control
   *                                and the interactions' prepare)
   *   zero_forces()
   *   add_internal_forces(step)    links, elements (history advanced over step.increment())
   *   [interactions add_forces]
   *   add_external_forces(step)    loads, gravity
   *   finish_forces()              totals where shares were added on several ranks
   *   [interactions carry_forces]  a tie passes its nodes' forces to the solid
   *   update_velocities(dt)        v* = v^{n+1/2} + dt M^{-1} f on the free dofs; v^{n+1/2} kept
   *   constrain_velocities(step)   the part's own imposed velocities, at step.middle()
   *   [interactions constrain_velocities, in the order of the wiring table]
   *   close_step(step)             kinetic energy ½ m v^{n+1/2}·v^{n+3/2}, reactions
   *                                of the imposed motions and their work
   *
   * A constrained degree of freedom has inverse mass 0, so that update_velocities
   * leaves it and a constraint sets it. Under MPI every rank holds its share of each
   * part: critical_time_step, add_energies, state_is_finite, fastest_point, n_dofs,
   * apply_scaled_stiffness and local_load are local (the integrator reduces them);
   * write_output, the history values, the summary and describe are collective and give
   * global figures. The optional calls have defaults that do nothing, so that a part
   * writes only what it has.
   */
  class Part
  {
  public:
    virtual ~Part () = default;

    /** Its name in the history columns, the summary and find_part: "dem", "solid", "bars". */
    virtual std::string name () const = 0;
    virtual void describe (std::ostream &out) const = 0;

    /** Smallest critical step of the part's links and elements (MODEL §1). */
    virtual double critical_time_step () const = 0;
    /**
     * The critical step in the part's current state where deformation changes it (a
     * shell's cells shortened by folds), or 0 where it stays critical_time_step(): the
     * integrator holds the run's step against it at every watchdog check. Local.
     */
    virtual double current_critical_time_step () const { return 0.; }

    virtual void predict_positions (double dt) = 0;
    /** Ghost refresh and redistribution, before the forces; collective. */
    virtual void prepare (const StepTime &) {}
    virtual void zero_forces () = 0;
    virtual void add_internal_forces (const StepTime &step) = 0;
    virtual void add_external_forces (const StepTime &) {}
    /** Makes the force totals where interactions added shares on several ranks; collective. */
    virtual void finish_forces () {}
    /** v* = v + dt M^{-1} f for every free degree of freedom, keeping v for close_step. */
    virtual void update_velocities (double dt) = 0;
    /** The part's own imposed velocities for step.middle(); collective. */
    virtual void constrain_velocities (const StepTime &) {}
    /**
     * After every constraint: records the kinetic energy ½ m v_old·v_new, the
     * reactions of the imposed motions (what they must add to the force for the
     * velocities they impose) and their work over step.increment().
     */
    virtual void close_step (const StepTime &step) = 0;
    /**
     * Turns v^0 into v^{-1/2} = v^0 − dt/2 M^{-1} f^0 once the forces at t = 0 are
     * known (imposed dofs: their velocity at −dt/2), so that the first
     * update_velocities gives the half-step start v^{1/2} = v^0 + dt/2 M^{-1} f^0.
     */
    virtual void start_half_step (double dt) = 0;

    virtual void add_energies (EnergyLedger &ledger) const = 0;
    /** False if any position or velocity is NaN or infinite. */
    virtual bool state_is_finite () const = 0;
    /**
     * The point of the part with the largest kinetic energy (a DE, an FE node), for the
     * watchdog's speed checks. Local: the integrator finds the largest over the ranks.
     */
    virtual FastestPoint fastest_point () const = 0;

    /**
     * Power iteration support: the number of free degrees of freedom and the action
     * y = M^{-1/2} K M^{-1/2} x of the linearised stiffness scaled by the lumped mass.
     * A part without stiffness of its own has none.
     */
    virtual std::size_t n_dofs () const { return 0; }
    virtual void apply_scaled_stiffness (const std::vector<double> &, std::vector<double> &) const {}
    /**
     * Fills @p x (n_dofs() values) with the start vector of the power iteration: uniform
     * in [-1, 1], drawn per degree of freedom from its global numbering so that the
     * estimate does not depend on the number of ranks (power_iteration_value).
     */
    virtual void power_iteration_start (std::vector<double> &) const {}

    /**
     * The partition of the host mesh (scene::LoadBalancer): this rank's work per step
     * (in DE updates, about 1e-8 s each), the same work cell by cell (@p weights is
     * indexed by active_cell_index), and the transfer of the part's data when the
     * partition changes: before_repartition is called on every part, then the mesh is
     * repartitioned, then after_repartition, which moves the part's data to the new
     * owners and bumps layout(). Collective.
     */
    virtual double local_load () const { return 0.; }
    virtual void add_cell_weights (std::vector<unsigned int> &) const {}
    virtual void before_repartition () {}
    virtual void after_repartition () {}
    /**
     * A counter bumped whenever the part reorders its data or moves it between ranks
     * (a redistribution of the DEs, a repartition), the same on every rank: an
     * interaction that keeps indices into the part refreshes them when it changes.
     */
    virtual std::size_t layout () const { return 0; }

    /** Writes the output files of this part for output index @p index at @p time. */
    virtual void write_output (const std::string & /*directory*/, unsigned int /*index*/, double /*time*/) {}
    /** Probe columns for history.csv, and their current values in the same order. */
    virtual std::vector<std::string> history_columns () const { return {}; }
    virtual void add_history_values (std::vector<double> &) const {}
    /** Counts and figures for summary.json. */
    virtual void add_summary (io::JsonObject &) const {}
    /** Work done per step, for the throughput report (e.g. link updates). */
    virtual double link_updates_per_step () const { return 0.; }

    /**
     * Checkpoint: writes this rank's share of everything the part needs to go on from
     * the end of this step (positions, half-step velocities, history variables, energy
     * accounts, output records). Local.
     */
    virtual void save_state (io::ArchiveWriter &out) const = 0;
    /**
     * Reads what save_state wrote, on the same scene and number of ranks and after the
     * scene has restored the partition of the host mesh; the output records go on in
     * @p output_directory. Collective.
     */
    virtual void load_state (io::ArchiveReader &in, const std::string &output_directory) = 0;
  };

  /**
   * The start value of the power iteration for degree of freedom @p id of a part, from
   * the part's own @p seed: uniform in [-1, 1] and independent of the ranks.
   */
  double power_iteration_value (std::uint64_t seed, std::uint64_t id);
} // namespace spall::time
