#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>
#include <spall/contact/facet.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <vector>

namespace spall::fem
{
  class SolidPart;
}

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

  /**
   * The surface of the FE solid as contacts see it: the faces of the cells it fills
   * that lie on the mesh's boundary or against a void cell (fem::SolidPart `Region`),
   * each kept by the rank that owns its cell. Each step it hands each rank the facets
   * that reach the box of what that rank holds (its DEs), in their current position and
   * motion, and brings back the reactions on their nodes to the nodes' owners in exact
   * sums: what the solid receives does not depend on how the facets and the DEs fall
   * among the ranks.
   */
  class SolidSurface
  {
  public:
    explicit SolidSurface (fem::SolidPart &solid);

    /** Finds this rank's facets and their nodes' owners anew (after a repartition). Collective. */
    void index ();
    /** The number of facets over the ranks, and the smallest lumped mass of their nodes, at the last index(). */
    std::size_t n_facets () const { return facet_count; }
    double lightest_node () const { return lightest; }
    /**
     * The largest A_k / M_k and A_k / sqrt(M_k) over the surface's nodes, A_k = ∫ N_k dA
     * over the facets, M_k the lumped mass: what bounds the frequency of a node that
     * every DE on its facets presses (DeSolidContact::critical_time_step).
     */
    double largest_area_per_mass () const { return area_per_mass; }
    double largest_area_per_root_mass () const { return area_per_root_mass; }

    /**
     * The facets, at the displacement and velocity of the solid now, that come within
     * the box @p boxes[r] of each rank r: this rank receives those within its own,
     * sorted by key. Collective.
     */
    std::vector<Facet> facets_near (const std::vector<Box> &boxes);

    /** A force on the facet's nodes, summed exactly; send_reactions() takes them to the nodes' owners. */
    void add_reaction (const Facet &facet, const FacetPoint &at, const Vec3 &force);
    /** Adds the reactions gathered since the last call to the solid's force on its owned dofs. Collective. */
    void send_reactions ();

  private:
    struct Face
    {
      Facet facet;
      /** Each node's reference position and its dofs' local indices in the solid's vectors. */
      std::array<Vec3, Facet::max_nodes> reference;
      std::array<std::array<unsigned int, 3>, Facet::max_nodes> local;
    };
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

    fem::SolidPart &solid;
    std::vector<Face> faces;
    std::size_t facet_count = 0;
    double lightest = 0., area_per_mass = 0., area_per_root_mass = 0.;
    /** The reactions of this step by the node's first dof. */
    std::map<std::uint64_t, Reaction> reactions;
  };
} // namespace spall::contact
