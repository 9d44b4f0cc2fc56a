#pragma once

#include <spall/time/interaction.h>
#include <spall/time/part.h>

#include <memory>
#include <vector>

namespace spall::time
{
  /** Result of the power iteration on M^{-1/2} K M^{-1/2}. */
  struct EigenfrequencyEstimate
  {
    /** Largest angular eigenfrequency found (rad/s); 0 if the scene has no stiffness. */
    double omega_max = 0.;
    /** Relative change of the Rayleigh quotient over the last iteration. */
    double last_change = 0.;
    unsigned int iterations = 0;
  };

  /**
   * One iterate of the power iteration as the interactions see it: each part's share x
   * of the normalised vector, and the share y of A x it is being added to (the parts'
   * own stiffness first, then every interaction's springs between them).
   */
  class PowerIterate
  {
  public:
    PowerIterate (const std::vector<std::unique_ptr<Part>> &parts, const std::vector<std::vector<double>> &x,
                  std::vector<std::vector<double>> &y)
      : parts (parts), xs (x), ys (y)
    {}
    const std::vector<double> &x (const Part &part) const { return xs[index_of (part)]; }
    std::vector<double> &y (const Part &part) const { return ys[index_of (part)]; }

  private:
    std::size_t index_of (const Part &part) const;

    const std::vector<std::unique_ptr<Part>> &parts;
    const std::vector<std::vector<double>> &xs;
    std::vector<std::vector<double>> &ys;
  };

  /**
   * Estimates the largest eigenfrequency of the assembled linearised operator of every
   * part and interaction by power iteration (MODEL §1; the interactions' springs added,
   * their velocity constraints projected out): the per-link critical step is
   * not a proof of stability of the assembly, this is the check. Stops when the
   * Rayleigh quotient changes by less than @p tolerance or after @p max_iterations.
   * Deterministic (each part draws the start vector from the global numbering of its
   * degrees of freedom). Collective.
   */
  EigenfrequencyEstimate
  estimate_largest_eigenfrequency (const std::vector<std::unique_ptr<Part>> &parts,
                                   const std::vector<std::unique_ptr<Interaction>> &interactions,
                                   unsigned int max_iterations, double tolerance = 1e-4);
} // namespace spall::time
