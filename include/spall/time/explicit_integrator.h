#pragma once

#include <spall/base/phase_timer.h>
#include <spall/time/eigenfrequency_estimate.h>
#include <spall/time/integrator_settings.h>
#include <spall/time/interaction.h>
#include <spall/time/part.h>
#include <spall/time/watchdog.h>

#include <memory>
#include <ostream>
#include <vector>

namespace spall::time
{
  /** What observers see after each step. */
  struct StepState
  {
    unsigned long step;
    double time;
    double dt;
    bool last;
  };

  /**
   * Something done at some steps: history lines, VTU frames, probes. The integrator
   * asks wants() every step (cheap) and builds the energy ledger only when someone
   * needs it.
   */
  class StepObserver
  {
  public:
    virtual ~StepObserver () = default;
    virtual bool wants (const StepState &state) const = 0;
    virtual void observe (const StepState &state, const EnergyLedger &ledger) = 0;
  };

  /**
   * Consulted after every step, once the observers are done: writes checkpoints when
   * they are due and may end the run early (an interruption).
   */
  class RunControl
  {
  public:
    virtual ~RunControl () = default;
    /** Collective. Returns true to end the run after @p state's step. */
    virtual bool after_step (const StepState &state) = 0;
  };

  /**
   * Decides, in the prepare phase of a step (after the parts', before the
   * interactions'), whether the mesh the parts share is repartitioned among the ranks
   * (scene::LoadBalancer). Collective.
   */
  class PartitionControl
  {
  public:
    virtual ~PartitionControl () = default;
    virtual void rebalance () = 0;
  };

  /**
   * The one explicit central-difference loop of MODEL §1 over every part and
   * interaction of the scene, with the global step dt = c_stab × min dt_crit, the
   * energy ledger, the stability watchdog, observers, progress line and phase timers.
   */
  class ExplicitIntegrator
  {
  public:
    ExplicitIntegrator (const IntegratorSettings &settings,
                        std::vector<std::unique_ptr<Part>> &parts,
                        std::vector<std::unique_ptr<Interaction>> &interactions,
                        std::ostream &log, bool log_active);

    void add_observer (StepObserver &observer) { observers.push_back (&observer); }
    void set_run_control (RunControl &c) { control = &c; }
    void set_partition_control (PartitionControl &c) { partition = &c; }

    /** Computes dt, the forces at t = 0 and the half-step start; optional eigen check. */
    void initialize ();
    /**
     * Instead of initialize(), for a restart: reads the step, dt and the watchdog's
     * accounts from a checkpoint (the parts read their own state), and counts the
     * steps to the end time of the settings, which may be later than the first run's.
     */
    void resume (io::ArchiveReader &in);
    void save_state (io::ArchiveWriter &out) const;

    /**
     * Runs to the end time, or until the run control ends it (interrupted() is then
     * true); throws base::UnstableRun from the watchdog.
     */
    void run ();
    bool interrupted () const { return step < n_steps; }
    /** The point of largest kinetic energy over the parts and ranks. Collective. */
    FastestPoint fastest_point () const;

    double time_step () const { return dt; }
    double smallest_critical_time_step () const { return dt_crit; }
    unsigned long n_steps_done () const { return step; }
    /** The steps to the end time at this time step. */
    unsigned long n_steps_planned () const { return n_steps; }
    double time () const { return static_cast<double> (step) * dt; }
    const base::PhaseTimer &timer () const { return phases; }
    const Watchdog &watchdog () const { return guard; }
    const EigenfrequencyEstimate &eigenfrequency () const { return eigen; }
    /** Ledger of the last step (built on demand). */
    EnergyLedger ledger () const;

  private:
    /** One step of the loop, every phase of it (part.h): predict to close. */
    void advance ();
    /** The phases of one step after the prediction (part.h): prepare to close. */
    void prepare (const StepTime &step);
    void compute_forces (const StepTime &step);
    void update_velocities (const StepTime &step);
    void notify_observers (const StepState &state);

    IntegratorSettings settings;
    std::vector<std::unique_ptr<Part>> &parts;
    std::vector<std::unique_ptr<Interaction>> &interactions;
    std::vector<StepObserver *> observers;
    RunControl *control = nullptr;
    PartitionControl *partition = nullptr;
    std::ostream &log;
    bool log_active;
    double dt = 0., dt_crit = 0.;
    /** Throws base::UnstableRun where the parts' and interactions' current critical step has fallen below dt, and by more than 2 %. Collective. */
    void check_current_step (const StepState &state) const;
    static constexpr double shortened_step_share = 0.98;
    unsigned long step = 0, n_steps = 0;
    Watchdog guard;
    EigenfrequencyEstimate eigen;
    base::PhaseTimer phases;
  };
} // namespace spall::time
