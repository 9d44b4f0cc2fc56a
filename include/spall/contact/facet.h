#pragma once

#include <spall/base/vec3.h>

#include <array>
#include <cstdint>

namespace spall::contact
{
  using base::Vec3;

  /**
   * One boundary face of the FE solid (or one cell of a shell) as a contact sees it in a step: the nodes of the
   * face of an FE_Q(p) cell (p = 1, 2) on a (p+1) × (p+1) grid of face coordinates
   * (a, b) ∈ [0, 1]², node k = i + (p+1) j at (i/p, j/p), with their current positions
   * and velocities; the face is x(a, b) = Σ N_k(a, b) x_k with N_k the tensor products
   * of the 1D Lagrange polynomials, the trace of the cell's shape functions (and of its
   * geometry: the mapping is Q1, which FE_Q(2) interpolates exactly). Trivially
   * copyable: it travels between ranks as it is.
   */
  struct Facet
  {
    static constexpr unsigned int max_nodes = 9;
    /** The cell's CellId (binary) and the face's number: a key that does not depend on the partition. */
    std::array<unsigned int, 4> cell{};
    unsigned int face = 0;
    /** p + 1: 2 or 3 nodes a side. */
    unsigned int side = 2;
    /** ±1: the outward normal is orientation × (∂x/∂a × ∂x/∂b). */
    double orientation = 1.;
    /**
     * Half the thickness of a shell's cell: the facet is its mid-surface and has two
     * sides, each at this distance; 0 for a solid's face (one side, the outward).
     */
    double half_thickness = 0.;
    std::array<Vec3, max_nodes> x{}, v{};
    /** Each node's three dofs (global indices) and the rank that owns them. */
    std::array<std::array<std::uint64_t, 3>, max_nodes> dofs{};
    std::array<unsigned int, max_nodes> owner{};

    unsigned int n_nodes () const { return side * side; }
    bool
    operator< (const Facet &other) const
    {
      return cell != other.cell ? cell < other.cell : face < other.face;
    }
  };

  /** The point of a facet nearest to a given one, and what a contact there needs. */
  struct FacetPoint
  {
    double a = 0.5, b = 0.5;
    Vec3 x;
    /** The facet's unit outward normal at the point. */
    Vec3 normal;
    /** False where the point lies on the facet's boundary (an edge or a corner). */
    bool interior = true;
    /** N_k(a, b). */
    std::array<double, Facet::max_nodes> shape{};
  };

  /** N_k(a, b) and its derivatives on @p facet's grid. */
  void facet_shapes (const Facet &facet, double a, double b, std::array<double, Facet::max_nodes> &value,
                     std::array<double, Facet::max_nodes> *d_a = nullptr,
                     std::array<double, Facet::max_nodes> *d_b = nullptr);

  /**
   * The point of @p facet nearest to @p y: Newton on |x(a, b) − y|² within [0, 1]²
   * (Gauss–Newton where the curvature makes the Hessian indefinite), a coordinate that
   * reaches a bound held there while the other goes on: exact in one step for a flat
   * parallelogram, quadratic for a warped or curved face.
   */
  FacetPoint closest_point (const Facet &facet, const Vec3 &y);

  /** The facet's velocity at @p p: Σ N_k v_k. */
  Vec3 velocity_at (const Facet &facet, const FacetPoint &p);
} // namespace spall::contact
