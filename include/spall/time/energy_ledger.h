#pragma once

namespace spall::time
{
  /**
   * The energies of the scene at one step, summed over parts and interactions.
   *
   * Kinetic energies are the ones that central differences conserve exactly for a
   * linear system, ½ m v^{n-1/2}·v^{n+1/2} (staggered velocities), and the external
   * work is integrated with the trapezoidal rule ½ (F^n + F^{n+1})·(x^{n+1} − x^n):
   * with these two choices the balance of a linear elastic scene closes to round-off,
   * so any drift the watchdog sees is real.
   */
  struct EnergyLedger
  {
    double kinetic_translational = 0.;
    double kinetic_rotational = 0.;
    double elastic = 0.;
    /** Work of loads, gravity and imposed motions since t = 0. */
    double external_work = 0.;
    /** Energy dissipated (friction, damage, damping) since t = 0. */
    double dissipated = 0.;

    double kinetic () const { return kinetic_translational + kinetic_rotational; }
    double mechanical () const { return kinetic () + elastic; }

    /** (mechanical + dissipated) − (initial mechanical + external work): 0 when balanced. */
    double balance_error (const double initial_mechanical) const
    {
      return mechanical () + dissipated - initial_mechanical - external_work;
    }

    EnergyLedger &operator+= (const EnergyLedger &o)
    {
      kinetic_translational += o.kinetic_translational;
      kinetic_rotational += o.kinetic_rotational;
      elastic += o.elastic;
      external_work += o.external_work;
      dissipated += o.dissipated;
      return *this;
    }
  };
} // namespace spall::time
