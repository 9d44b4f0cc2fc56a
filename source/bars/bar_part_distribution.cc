// How the bar network is shared among the ranks and its shares kept current
// (BarPart, see bar_part.h and network_distribution.h).
#include <spall/bars/bar_part.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>

namespace spall::bars
{
  namespace
  {
    /** What a held node needs of its owner each step. */
    struct NodeMotion
    {
      base::Vec3 position;
      Quaternion orientation;
      base::Vec3 velocity, angular_velocity;
    };

    /** What a node's new owner takes over; its forces are made anew at each step. */
    struct NodeState
    {
      NodeMotion motion;
      base::Vec3 last_reaction;
    };

    /** What a rank that starts computing an element takes over, besides its fibres. */
    struct ElementState
    {
      BeamResponse response;
      BeamDeformation deformation;
    };

    /** Entries new to this rank, by the rank that had them current: an exchange's held_from. */
    template <typename IsNew, typename FormerOwner>
    std::vector<std::vector<std::uint32_t>>
    newcomers (const std::vector<std::uint32_t> &entries, IsNew &&is_new, FormerOwner &&former_owner)
    {
      std::vector<std::vector<std::uint32_t>> from (parallel::n_ranks ());
      for (const std::uint32_t i : entries)
        if (is_new (i))
          from[former_owner (i)].push_back (i);
      return from;
    }
  } // namespace

  void
  BarPart::distribute ()
  {
    // By the reference positions: a node keeps its owner however far it moves, until the
    // cells are repartitioned, and a restart finds the same owners.
    std::vector<unsigned int> owner = host.owner_ranks (initial_position);
    for (unsigned int &r : owner)
      if (r == mesh::HostMesh::outside)
        r = 0;
    shares.assign (std::move (owner), elements, interaction_nodes);
  }

  void
  BarPart::read_nodes (std::vector<std::uint32_t> nodes)
  {
    interaction_nodes = std::move (nodes);
    distribute ();
  }

  void
  BarPart::refresh_copies ()
  {
    if (shares.copies ().n_neighbours () == 0)
      return;
    shares.copies ().forward<NodeMotion> (
      [this] (const std::uint32_t i) {
        return NodeMotion{position[i], orientation[i], velocity[i], angular_velocity[i]};
      },
      [this] (const std::uint32_t i, const NodeMotion &m) {
        position[i] = m.position;
        orientation[i] = m.orientation;
        velocity[i] = m.velocity;
        angular_velocity[i] = m.angular_velocity;
      });
  }

  void
  BarPart::after_repartition ()
  {
    const NetworkDistribution before = shares;
    distribute ();
    take_over (before);
  }

  void
  BarPart::take_over (const NetworkDistribution &before)
  {
    // Each exchange is built for this one hand-over: repartitions are rare.
    parallel::IndexExchange nodes, computed, fibre_slots;
    nodes.build (newcomers (
      shares.owned_nodes (), [&] (const std::uint32_t i) { return !before.owns (i); },
      [&] (const std::uint32_t i) { return before.owner (i); }));
    nodes.forward<NodeState> (
      [this] (const std::uint32_t i) {
        return NodeState{{position[i], orientation[i], velocity[i], angular_velocity[i]}, last_reaction[i]};
      },
      [this] (const std::uint32_t i, const NodeState &s) {
        position[i] = s.motion.position;
        orientation[i] = s.motion.orientation;
        velocity[i] = s.motion.velocity;
        angular_velocity[i] = s.motion.angular_velocity;
        last_reaction[i] = s.last_reaction;
      });
    // An element new here was computed by the former owner of its first node.
    auto new_element = [&] (const std::uint32_t e) {
      return !before.owns (elements[e][0]) && !before.owns (elements[e][1]);
    };
    auto former_owner = [&] (const std::uint32_t e) { return before.owner (elements[e][0]); };
    computed.build (newcomers (shares.computed_elements (), new_element, former_owner));
    computed.forward<ElementState> (
      [this] (const std::uint32_t e) { return ElementState{last_response[e], last_deformation[e]}; },
      [this] (const std::uint32_t e, const ElementState &s) {
        last_response[e] = s.response;
        last_deformation[e] = s.deformation;
      });
    std::vector<std::vector<std::uint32_t>> slots (parallel::n_ranks ());
    for (const std::uint32_t e : shares.computed_elements ())
      if (new_element (e))
        for (std::size_t f = fibre_offset[e]; f < fibre_offset[e] + n_fibres (e); ++f)
          slots[former_owner (e)].push_back (static_cast<std::uint32_t> (f));
    fibre_slots.build (slots);
    fibre_slots.forward<FibreState> ([this] (const std::uint32_t f) { return fibres[f]; },
                                     [this] (const std::uint32_t f, const FibreState &s) { fibres[f] = s; });
  }
} // namespace spall::bars
