#pragma once

namespace spall::scene
{
  /**
   * While it lives, SIGTERM and SIGINT (a batch system's time limit, Ctrl-C, mpirun
   * passing either on) no longer kill the run: they only raise a flag that the run
   * polls, so that it writes a checkpoint and stops cleanly. A second signal of the
   * same kind kills as usual, for a run that does not reach its next poll.
   */
  class InterruptionGuard
  {
  public:
    InterruptionGuard ();
    ~InterruptionGuard ();
    InterruptionGuard (const InterruptionGuard &) = delete;
    InterruptionGuard &operator= (const InterruptionGuard &) = delete;

    /** The signal received on this rank since the guard was made, or 0. */
    static int received ();
  };
} // namespace spall::scene
