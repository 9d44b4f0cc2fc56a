#pragma once

#include <spall/time/energy_ledger.h>

namespace spall::time
{
  /**
   * Stops a run that goes unstable. Two symptoms: a NaN/Inf in the state or the
   * energies, and an energy balance error larger than @p tolerance times the energy
   * scale of the run (the largest of the mechanical energy seen so far, the external
   * work and the dissipated energy). An unstable explicit step makes energy grow
   * exponentially, so the test trips within a few periods of the fastest mode.
   */
  class Watchdog
  {
  public:
    Watchdog (double tolerance, double time_step_factor);

    void set_initial (const EnergyLedger &ledger);

    /** Throws base::UnstableRun with a message naming the step, time and c_stab. */
    void check (const EnergyLedger &ledger, bool state_finite, unsigned long step,
                double time);

    /** Largest |balance error| / energy scale seen so far. */
    double worst_relative_error () const { return worst; }
    double initial_mechanical () const { return initial; }

  private:
    double tolerance, time_step_factor;
    double initial = 0., scale = 0., worst = 0.;
    static constexpr unsigned long start_up_steps = 20;
  };
} // namespace spall::time
