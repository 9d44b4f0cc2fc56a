#pragma once

#include <spall/time/energy_ledger.h>
#include <spall/time/part.h>

#include <string>

namespace spall::time
{
  /**
   * Stops a run that goes unstable. Four symptoms:
   * - a NaN/Inf in the state or the energies;
   * - an energy balance error larger than @p tolerance times the energy scale of the
   *   run (the largest of the mechanical energy seen so far, the external work and the
   *   dissipated energy). An unstable explicit step makes energy grow exponentially, so
   *   the test trips within a few periods of the fastest mode;
   * - one point (a DE, an FE node) with more than twice the kinetic energy the whole
   *   run has received (initial mechanical energy and the work of the loads): the local sign of an instability that the balance of a large
   *   scene shows late, and which no physics allows;
   * - a point faster than the scene's speed limit, when it sets one.
   * The message names the step, the time, the symptom, the likely cause and the knob.
   */
  class Watchdog
  {
  public:
    Watchdog (double tolerance, double time_step_factor, double speed_limit);

    void set_initial (const EnergyLedger &ledger);

    /**
     * Throws base::UnstableRun; @p fastest is the point of largest kinetic energy over
     * every part and rank.
     */
    void check (const EnergyLedger &ledger, bool state_finite, const FastestPoint &fastest,
                unsigned long step, double time);

    /** Largest |balance error| / energy scale seen so far. */
    double worst_relative_error () const { return worst; }
    double initial_mechanical () const { return initial; }

    /** Checkpoint: initial energy, scale, budget and worst error so far. */
    void save (io::ArchiveWriter &out) const;
    void load (io::ArchiveReader &in);

  private:
    /** The symptom found in this check, or empty. */
    std::string symptom (bool finite, double relative, const FastestPoint &fastest) const;

    double tolerance, time_step_factor, speed_limit;
    /** Largest energy the run has received: initial mechanical energy plus external work. */
    double initial = 0., scale = 0., worst = 0., budget = 0.;
    static constexpr unsigned long start_up_steps = 20;
  };
} // namespace spall::time
