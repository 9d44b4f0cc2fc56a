#pragma once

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
   * Estimates the largest eigenfrequency of the assembled linearised operator of every
   * part by power iteration (MODEL §1): the per-link critical step is not a proof of
   * stability of the assembly, this is the check. Stops when the Rayleigh quotient
   * changes by less than @p tolerance or after @p max_iterations. Deterministic (each
   * part draws the start vector from the global numbering of its degrees of freedom).
   */
  EigenfrequencyEstimate
  estimate_largest_eigenfrequency (const std::vector<std::unique_ptr<Part>> &parts,
                                   unsigned int max_iterations, double tolerance = 1e-4);
} // namespace spall::time
