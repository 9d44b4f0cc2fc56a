#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>
#include <spall/time/part.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace spall::time
{
  /**
   * The degrees of freedom of a finite-element part that this rank owns, as arrays by
   * their local index: displacement, velocity, the force accumulator, the lumped mass
   * and its inverse (0 where an imposed velocity holds the dof). Valid until the part's
   * layout() changes. An interaction adds to the forces of owned dofs only; it may add
   * mass at set-up (a tie), keeping the inverse consistent.
   */
  struct DofView
  {
    std::size_t n_owned = 0;
    const double *displacement = nullptr;
    double *velocity = nullptr, *force = nullptr, *mass = nullptr, *inverse_mass = nullptr;
  };

  /**
   * One owned degree of freedom's shape function at a located point: its value and
   * gradient there, and where the dof's node is in the reference configuration (a key
   * of the node that does not depend on the partition).
   */
  struct PointShape
  {
    std::uint32_t point, dof;
    unsigned int component;
    double value;
    base::Vec3 gradient;
    base::Vec3 node;
  };

  /**
   * A part of finite elements on a mesh (the volume solid; later shells): its dofs, and
   * where points lie in it, so that an interaction can take the motion of the field at
   * a point and put a force there.
   */
  class FieldPart : public Part
  {
  public:
    virtual DofView dofs () = 0;
    /**
     * For each of @p points (the same list on every rank): the shape functions at it of
     * the dofs this rank owns, averaged over the cells that hold the point (one on a
     * face, an edge or a vertex lies in several), whichever ranks own those cells, so
     * that the result does not depend on the partition. @p n_cells gets the number of
     * those cells over all ranks (0: the point is outside the part). The shapes come
     * sorted by dof, point and cell, an order that does not depend on the ranks either.
     * Collective.
     */
    virtual std::vector<PointShape> locate (const std::vector<base::Vec3> &points,
                                            std::vector<unsigned int> &n_cells) const = 0;
    /**
     * The share of the body's energy the part holds at @p x (a reference position): 1,
     * or less where it shares the body with a DEM zone (the coupling's w_F).
     */
    virtual double share_at (const base::Vec3 &) const { return 1.; }
  };

  /**
   * This rank's share of the field at the located points: v(p) = Σ N_k v_k, and with
   * @p half_curl its local rotation ½ curl v = ½ Σ_k ∇N_k × e_c v_k. Adds to @p value
   * (and @p half_curl), sized by the caller, term by term in exact sums: their sum over
   * the ranks (parallel::sum_in_place) is the field, the same for any number of ranks.
   */
  void add_interpolated (const std::vector<PointShape> &shapes, const double *dof_values,
                         std::vector<base::ExactVec3> &value, std::vector<base::ExactVec3> *half_curl);

  /**
   * The nodal force f_k = N_k F_c + ½ (M × ∇N_k)_c of the forces F and moments M at the
   * located points, for each of @p shapes in turn: what add_interpolated's map
   * transposes (the same virtual power). @p moment may be null.
   */
  inline double
  distributed_force (const PointShape &shape, const base::Vec3 &force, const base::Vec3 *moment)
  {
    const double f = shape.value * force[shape.component];
    return moment ? f + 0.5 * base::cross (*moment, shape.gradient)[shape.component] : f;
  }
} // namespace spall::time
