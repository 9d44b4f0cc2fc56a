#pragma once

#include <spall/coupling/band_weights.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::coupling
{
  /** How the band's constraint is solved (COUPLING §2, step 3). */
  enum class MultiplierSolve
  {
    /** The condensed band system (M_F + Nᵀ M_D N) V = ..., solved to round-off (BandSolver). */
    exact,
    /** Its rows summed into the diagonal: cheaper, loses 1–13 % of a pulse (COUPLING §2). */
    lumped
  };

  /** How the exact band system is solved. */
  enum class BandSolver
  {
    /** A Cholesky factor made once (EnvelopeCholesky), two triangular sweeps a step. */
    factorization,
    /** Jacobi-preconditioned conjugate gradients to 'Solver tolerance', from the last correction. */
    conjugate_gradients
  };

  /** Subsection `Coupling` of a scene file: the overlap band between the DEM zone and the FE solid. */
  struct CouplingSettings
  {
    /** The band's width: in m, or in mean DE diameters when @c width_in_diameters. */
    double width = 0.;
    bool width_in_diameters = false;
    WeightShape weights = WeightShape::linear;
    MultiplierSolve multipliers = MultiplierSolve::exact;
    BandSolver solver = BandSolver::factorization;
    /** epsilon of m̃ = max(w, epsilon) m and of the FE masses. */
    double mass_floor = 1e-3;
    /** Relative residual at which the conjugate gradients stop. */
    double solver_tolerance = 1e-13;
    /** Fractions of the band's links broken at which a run is warned, and stopped (COUPLING §4). */
    double breakage_warning = 0.01, breakage_stop = 0.05;
    /** Relative difference of E or density between the DEs' concrete and the solid above which set-up warns. */
    double mismatch_warning = 0.2;

    static void declare_parameters (dealii::ParameterHandler &prm);
    /** Reads subsection `Coupling`; errors name @p where. */
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
    /** The band width in m, for DEs of mean radius @p mean_radius. */
    double width_in_m (double mean_radius) const { return width_in_diameters ? 2. * mean_radius * width : width; }
  };
} // namespace spall::coupling
