#pragma once

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::parallel
{
  /** Subsection `Parallel`: when the parts repartition the host mesh among the ranks. */
  struct LoadBalanceSettings
  {
    /**
     * Repartition when the most loaded rank has more than this times the mean load
     * (checked at start and whenever the DEs are redistributed); 1 repartitions at
     * every check.
     */
    double imbalance_threshold = 1.1;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm);
  };
} // namespace spall::parallel
