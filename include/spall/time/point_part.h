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
   * The points of a part (DEs, bar nodes, later rigid bodies) as an interaction sees
   * them: arrays indexed by the part's local point index, the points this rank owns
   * first, then those it holds for others (ghost DEs). A part may instead keep its
   * arrays whole on every rank, indexed by point id (`whole_arrays`: the bar network),
   * with the `owner` rank of each point; their entries are then current only at the
   * points this rank owns or holds for its interactions.
   *
   * The view is valid until the part's layout() changes; an interaction takes it anew
   * each time it uses it (a call, no copy). Positions are the part's to change;
   * velocities are written by constraints. Forces and moments are added to in the force
   * phase, each contribution once, at a point this rank owns; a part that takes forces
   * at points it holds for others (the bar network) has `shared_force` and
   * `shared_moment` instead, exact sums, which finish_forces brings to the owners, so
   * that the totals do not depend on how the terms fall among the ranks
   * (time::add_point_force). After finish_forces, `force` and `moment` hold the total
   * force on every point this rank owns. Masses and inertias may be
   * changed at set-up (a coupling's weights), their inverses with them; an inverse of 0
   * marks a degree of freedom that a constraint sets. `angular_velocity`, `moment`,
   * `radius` and `slaved` are null where the points have none; `global_id` is null where
   * the index is the id (`whole_arrays`).
   */
  struct PointView
  {
    std::size_t n_owned = 0, n_held = 0;
    bool whole_arrays = false;
    const unsigned int *owner = nullptr;
    const std::uint64_t *global_id = nullptr;
    const base::Vec3 *position = nullptr, *initial_position = nullptr;
    base::Vec3 *velocity = nullptr, *angular_velocity = nullptr;
    base::Vec3 *force = nullptr, *moment = nullptr;
    base::ExactVec3 *shared_force = nullptr, *shared_moment = nullptr;
    const double *radius = nullptr;
    double *mass = nullptr, *inverse_mass = nullptr, *inertia = nullptr, *inverse_inertia = nullptr;
    /**
     * Per point, what another part carries (a tie welding it into a solid): with
     * `translation` its mass and velocity are the other part's, with `rotation` its
     * spin too; this part then neither integrates nor counts them. Set by the
     * interaction, with the inverse mass (inertia) set to 0.
     */
    std::uint8_t *slaved = nullptr;
    static constexpr std::uint8_t translation = 1, rotation = 2;
    /**
     * The host-mesh cell of each owned point, as its active_cell_index on this rank (-1
     * outside the mesh), where the part lays its points out on the host mesh (the DEs);
     * null elsewhere. What an interaction works cell by cell with (the coupling's band).
     */
    const std::int32_t *host_cell = nullptr;
  };

  /** Adds an interaction's force @p f on point @p i of @p view: its share, where the part has shares. */
  inline void
  add_point_force (const PointView &view, const std::size_t i, const base::Vec3 &f)
  {
    if (view.shared_force)
      view.shared_force[i].add (f);
    else
      view.force[i] += f;
  }

  /**
   * A part made of points with mass (PointView). Besides the view it gives the power
   * iteration in point terms, so that an interaction's springs between points of two
   * parts (the bond) join it.
   */
  class PointPart : public Part
  {
  public:
    virtual PointView points () = 0;
    /**
     * The mass of point @p i (held by this rank) as the body has it: its own mass, unless
     * a coupling band weighted it (a band DE moves with the FE field, which carries the
     * rest): what a spring attached to the point sees, for its critical step.
     */
    virtual double physical_mass (std::size_t i) { return points ().mass[i]; }
    /**
     * Called once at set-up by each interaction that will add forces to the points, so
     * that a part alone pays nothing for the sums that gather them across ranks.
     */
    virtual void receive_point_forces () {}

    /**
     * The displacements and rotations s = M^{-1/2} x of every point this rank holds, for
     * the part's share @p x of the power iterate. Collective.
     */
    virtual void power_displacements (const std::vector<double> &x, std::vector<base::Vec3> &displacement,
                                      std::vector<base::Vec3> &rotation) const = 0;
    /**
     * Adds to @p y the part's share of −M^{-1/2} f for the forces and moments that an
     * interaction computed at the points this rank holds (each once over the ranks).
     * Collective.
     */
    virtual void add_power_forces (const std::vector<base::Vec3> &force, const std::vector<base::Vec3> &moment,
                                   std::vector<double> &y) const = 0;
  };
} // namespace spall::time
