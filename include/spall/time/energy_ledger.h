#pragma once

#include <array>
#include <cstddef>

namespace spall::time
{
  /** Where a dissipated energy went: the ledger's split of `dissipated` ([ux]). */
  enum class Dissipation
  {
    /** Damage and breaking of cohesive links: their softening work, and the shear and rolling energy a link held when it broke. */
    fracture,
    /** Sliding: Mohr–Coulomb slip and plastic rolling of cohesive links, contact and wall friction. */
    friction,
    /** The steel–concrete bond's slip and detachment. */
    bond,
    /** Plastic work of the bars' steel, and the crushing of a Riera missile (projectile::RieraLoad). */
    plasticity,
    /** Viscous damping of the FE solid, the bars and the bond. */
    damping,
    /**
     * The DEM–FE coupling's constraint: the kinetic energy its impulses take from the
     * trial velocities of the band (COUPLING §2, ΔD ≥ 0).
     */
    coupling
  };
  inline constexpr std::size_t n_dissipations = 6;
  /** The history column of each Dissipation, in their order. */
  inline constexpr std::array<const char *, n_dissipations> dissipation_columns = {
    {"dissipated: fracture", "dissipated: friction", "dissipated: bond", "dissipated: plasticity",
     "dissipated: damping", "dissipated: coupling"}};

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
    /** Energy dissipated since t = 0, by where it went. */
    std::array<double, n_dissipations> dissipated_by{};

    void dissipate (const Dissipation kind, const double energy)
    {
      dissipated_by[static_cast<std::size_t> (kind)] += energy;
    }
    /** All the dissipated energy: the sum of the split, in its order. */
    double dissipated () const
    {
      double sum = 0.;
      for (const double d : dissipated_by)
        sum += d;
      return sum;
    }
    double kinetic () const { return kinetic_translational + kinetic_rotational; }
    double mechanical () const { return kinetic () + elastic; }

    /** (mechanical + dissipated) − (initial mechanical + external work): 0 when balanced. */
    double balance_error (const double initial_mechanical) const
    {
      return mechanical () + dissipated () - initial_mechanical - external_work;
    }

    EnergyLedger &operator+= (const EnergyLedger &o)
    {
      kinetic_translational += o.kinetic_translational;
      kinetic_rotational += o.kinetic_rotational;
      elastic += o.elastic;
      external_work += o.external_work;
      for (std::size_t k = 0; k < n_dissipations; ++k)
        dissipated_by[k] += o.dissipated_by[k];
      return *this;
    }
  };
} // namespace spall::time
