#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>
#include <spall/contact/facet.h>
#include <spall/time/field_part.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace spall::contact
{
  /** An axis-aligned box; `empty` where a rank holds nothing to touch. */
  struct Box
  {
    Vec3 lower, upper;
    bool empty = true;

    bool
    overlaps (const Box &other) const
    {
      return !empty && !other.empty && lower.x <= other.upper.x && other.lower.x <= upper.x &&
             lower.y <= other.upper.y && other.lower.y <= upper.y && lower.z <= other.upper.z &&
             other.lower.z <= upper.z;
    }
    void
    extend (const Vec3 &x)
    {
      for (unsigned int d = 0; d < 3; ++d)
        {
          lower[d] = empty ? x[d] : std::min (lower[d], x[d]);
          upper[d] = empty ? x[d] : std::max (upper[d], x[d]);
        }
      empty = false;
    }
    void
    inflate (const double by)
    {
      lower -= Vec3{by, by, by};
      upper += Vec3{by, by, by};
    }
  };

  /** An owned node of an FE part as a contact sees it: its reference position, its three translational dofs (local indices), half its thickness (0 on a solid). */
  struct ContactNode
  {
    Vec3 position;
    std::array<unsigned int, 3> dofs;
    double half_thickness = 0.;
  };

  /**
   * The surface of an FE part as contacts see it: its facets (the solid's faces on its
   * boundary, SolidSurface; the shell's cells, two-sided, ShellSurface), each kept by
   * the rank that owns its cell, and its owned nodes. Each step it hands each rank the
   * facets that reach the box of what that rank holds, in their current position and
   * motion, and brings back the reactions on their nodes to the nodes' owners in exact
   * sums: what the part receives does not depend on how the facets and what touches
   * them fall among the ranks.
   */
  class ContactSurface
  {
  public:
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;

    virtual ~ContactSurface () = default;

    /** The part the surface belongs to (its critical step and layout). */
    virtual time::Part &part () const = 0;
    /** Its dofs (the force a contact adds to, the masses it scales by). */
    virtual time::DofView dofs () const = 0;
    /** The owned nodes, in an order that does not depend on the ranks' number for a node's neighbours (by position). */
    virtual std::vector<ContactNode> owned_nodes () const = 0;

    /** Finds this rank's facets and their nodes' owners anew (after a repartition). Collective. */
    void index ();
    /** The number of facets over the ranks, and the smallest lumped mass of their nodes, at the last index(). */
    std::size_t n_facets () const { return facet_count; }
    double lightest_node () const { return lightest; }
    /** The largest half thickness of a facet (0 on a solid). */
    double largest_half_thickness () const { return thickest; }
    /**
     * The largest A_k / M_k and A_k / sqrt(M_k) over the surface's nodes, A_k = ∫ N_k dA
     * over the facets, M_k the lumped mass: what bounds the frequency of a node that
     * every DE on its facets presses (DeFaceContact::critical_time_step).
     */
    double largest_area_per_mass () const { return area_per_mass; }
    double largest_area_per_root_mass () const { return area_per_root_mass; }

    /**
     * The facets, at the displacement and velocity of the part now, that come within
     * the box @p boxes[r] of each rank r: this rank receives those within its own,
     * sorted by key. Collective.
     */
    std::vector<Facet> facets_near (const std::vector<Box> &boxes);

    /** A force on the facet's nodes, summed exactly; send_reactions() takes them to the nodes' owners. */
    void add_reaction (const Facet &facet, const FacetPoint &at, const Vec3 &force);
    /** Adds the reactions gathered since the last call to the part's force on its owned dofs. Collective. */
    void send_reactions ();

  protected:
    struct Face
    {
      Facet facet;
      /** Each node's reference position and its dofs' local indices in the part's vectors. */
      std::array<Vec3, Facet::max_nodes> reference;
      std::array<std::array<unsigned int, 3>, Facet::max_nodes> local;
      /** The part's own index of the face's cell (the shell's state, for its thickness). */
      unsigned int cell = 0;
    };

    /** The faces of this rank's cells, without their nodes' owners. */
    virtual void collect_faces (std::vector<Face> &faces) const = 0;
    /** The part's owned dofs and its displacement, velocity and lumped mass (the ghosts of this rank's cells readable between begin_motion() and end_motion()). */
    virtual const dealii::IndexSet &owned_dofs () const = 0;
    virtual const Vector &displacement () const = 0;
    virtual const Vector &velocity () const = 0;
    virtual const Vector &mass () const = 0;
    /** Brings the ghosts of the displacement and velocity up to date, and lets them go. Collective. */
    virtual void begin_motion () {}
    virtual void end_motion () {}
    /** Half the current thickness of the face's cell (0: a one-sided face). */
    virtual double half_thickness (const Face &) const { return 0.; }

  private:
    struct Reaction
    {
      std::array<std::uint64_t, 3> dofs;
      unsigned int owner;
      base::ExactVec3 force;
    };

    /** The reactions gathered since the last call, summed exactly at their nodes' owners (by first dof). Collective. */
    std::map<std::uint64_t, Reaction> merge_at_owners ();
    /** The node areas and masses of the bounds above. Collective. */
    void find_node_areas ();

    std::vector<Face> faces;
    std::size_t facet_count = 0;
    double lightest = 0., area_per_mass = 0., area_per_root_mass = 0., thickest = 0.;
    /** The reactions of this step by the node's first dof. */
    std::map<std::uint64_t, Reaction> reactions;
  };

  /**
   * The owned nodes of an FE part from the reference node and the component of each
   * owned dof (translations 0–2; others skipped), sorted by position, each with
   * @p half_thickness.
   */
  std::vector<ContactNode> nodes_of_dofs (const std::vector<Vec3> &node_of_dof, const std::vector<unsigned int> &component,
                                          const std::vector<double> &half_thickness = {});
} // namespace spall::contact
