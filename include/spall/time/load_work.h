#pragma once

namespace spall::time
{
  /**
   * The work of a load F g(t) on its points (a point load, a surface load, gravity) by
   * the trapezoidal rule that the energy ledger uses for every load:
   * ½ (F^n + F^{n+1})·(x^{n+1} − x^n) = ½ dt (g^n + g^{n+1}) F·v^{n+1/2}. The part gives,
   * each step, the factor g of this step and the power the load would have at g = 1,
   * summed over this rank's points.
   */
  class LoadWork
  {
  public:
    /** Adds the step's work; @p dt is 0 at t = 0 (the load's factor is recorded, no work). */
    void
    add (const double factor, const double unit_power, const double dt)
    {
      work += 0.5 * dt * (last_factor + factor) * unit_power;
      last_factor = factor;
    }
    /** This rank's work since t = 0 (the ledger sums the ranks). */
    double work_done () const { return work; }

    /** Checkpoint fields, one list for io::ArchiveWriter (const @p load) and io::ArchiveReader. */
    template <typename Load, typename Archive>
    static void
    transfer (Load &load, Archive &archive)
    {
      archive.field (load.last_factor).field (load.work);
    }

  private:
    double last_factor = 0., work = 0.;
  };
} // namespace spall::time
