#pragma once

namespace spall::time
{
  /**
   * The times of one step of the explicit loop: the forces are evaluated at `time`
   * (t^{n+1}), and the velocities advance over `dt` to `time + dt/2`. The step at t = 0
   * (ExplicitIntegrator::initialize) does not advance: its forces are evaluated without
   * advancing any history variable, and it adds no work.
   */
  struct StepTime
  {
    double time = 0., dt = 0.;
    bool advancing = true;

    /** The time of the half-step velocities this step gives: time + dt/2. */
    double middle () const { return time + 0.5 * dt; }
    /** What the step advances history variables and work by: dt, or 0 at t = 0. */
    double increment () const { return advancing ? dt : 0.; }
  };
} // namespace spall::time
