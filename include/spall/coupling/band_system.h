#pragma once

#include <spall/base/vec3.h>
#include <spall/coupling/coupling_settings.h>
#include <spall/coupling/envelope_cholesky.h>

#include <cstdint>
#include <vector>

namespace spall::coupling
{
  /**
   * The condensed system of a coupling band (COUPLING §2, step 3), the same on every
   * rank: the band DEs k with their masses m̃_k and the shape values N_kJ of the FE nodes
   * J of their host cells, the band nodes with their masses M̃_J, and
   *
   *   A V = (M̃_F + Nᵀ M̃_D N) V = M̃_F V* + Nᵀ M̃_D v*,
   *
   * scalar, symmetric positive definite, constant, one system per velocity component.
   * Every rank holds it whole and solves it the same way, so that the band's velocities
   * are the same bit for bit for any number of ranks.
   */
  class BandSystem
  {
  public:
    /** N_kJ: band node @c node and the shape value there. */
    struct Shape
    {
      std::uint32_t node;
      double value;
    };

    /**
     * @p de_mass m̃_k; the shapes of DE k are shapes[start[k]] to shapes[start[k + 1]];
     * @p node_mass M̃_J.
     */
    void build (std::vector<double> de_mass, std::vector<std::uint32_t> start, std::vector<Shape> shapes,
                std::vector<double> node_mass);

    /** The system with the band nodes' masses @p node_mass instead (a tie added some). */
    void set_node_masses (std::vector<double> node_mass);

    std::size_t n_des () const { return de_mass.size (); }
    std::size_t n_nodes () const { return node_mass.size (); }
    const std::vector<double> &node_masses () const { return node_mass; }
    const std::vector<double> &de_masses () const { return de_mass; }

    /**
     * The constrained velocities of the band nodes, @p velocity (V* in, V out, 3 per
     * node), from the DEs' trial velocities @p de_trial; where @p fixed[3 J + c] is set
     * (an imposed velocity) V keeps its value. Exact: by the Cholesky factor of A on the
     * free entries (made at the first solve with those entries), or by conjugate
     * gradients with a Jacobi preconditioner to a relative residual @p tolerance, started
     * from V* + @p guess (a correction V − V*, or none); lumped: A's rows summed into its
     * diagonal. Returns the CG iterations (0 otherwise); throws base::UnstableRun if they
     * do not converge.
     */
    unsigned int solve (const std::vector<base::Vec3> &de_trial, std::vector<base::Vec3> &velocity,
                        const std::vector<std::uint8_t> &fixed, MultiplierSolve method, BandSolver solver,
                        double tolerance, const std::vector<base::Vec3> *guess = nullptr) const;

    /** The entries of the Cholesky factors made so far (0 before the first factored solve). */
    std::size_t factor_size () const;

    /** v_k = Σ_J N_kJ V_J. */
    base::Vec3 interpolate (std::size_t k, const std::vector<base::Vec3> &velocity) const;

  private:
    /** y = A x for component values x (one per node). */
    void multiply (const std::vector<double> &x, std::vector<double> &y) const;
    /**
     * One component's solve of A x = b on the free entries, by preconditioned conjugate
     * gradients; returns the iterations.
     */
    unsigned int conjugate_gradients (double tolerance) const;
    /** x on the free entries from A x = b, by the factor of A there; x holds the fixed values. */
    void factored_solve () const;
    /** The factor of A on the entries @p free, made the first time they are asked for. */
    const EnvelopeCholesky &factor_on (const std::vector<bool> &free) const;
    /** b3 = M̃_F V* + Nᵀ M̃_D v*, the three components at once. */
    void assemble_right_hand_side (const std::vector<base::Vec3> &de_trial,
                                   const std::vector<base::Vec3> &velocity) const;

    std::vector<double> de_mass, node_mass;
    std::vector<std::uint32_t> start;
    std::vector<Shape> shapes;
    /** A in compressed rows (columns in increasing order), its diagonal and row sums. */
    std::vector<std::uint32_t> row_start, column;
    std::vector<double> value, diagonal, row_sum;
    /**
     * A component's right-hand side, unknowns and free entries, and the iterations'
     * vectors: kept, so that a step allocates nothing.
     */
    mutable std::vector<double> b, x, r, z, p, q;
    mutable std::vector<bool> free;
    /** A's Cholesky factor on each set of free entries met (one, unless components are imposed apart). */
    struct Factor
    {
      std::vector<bool> free;
      EnvelopeCholesky cholesky;
    };
    mutable std::vector<Factor> factors;
    mutable std::vector<base::Vec3> b3;
  };
} // namespace spall::coupling
