#pragma once

#include <spall/parallel/index_exchange.h>

#include <array>
#include <cstdint>
#include <vector>

namespace spall::bars
{
  /**
   * Which rank owns, computes and holds what of the bar network under MPI ([mpi]).
   *
   * Every rank keeps the network's arrays whole, indexed by node and element id, but
   * works on its share only. A node is owned by the rank of the host-mesh cell that
   * holds its reference position (rank 0 for a node outside the mesh): that rank
   * integrates it, applies its loads and constraints and counts its energy. An element
   * is computed by every rank that owns one of its nodes, from the same data with the
   * same arithmetic, so that the force at a node is summed over its elements in element
   * order as in a serial run, and none is sent back; the owner of its first node counts
   * it (its work, its output). A rank holds copies of the other nodes of its elements
   * and of the nodes its interactions read (the bond's elements, bond::BondInteraction):
   * `copies` refreshes them from their owners and brings the interactions' forces on
   * them back. What a rank neither owns nor holds is stale and never read.
   */
  class NetworkDistribution
  {
  public:
    /**
     * Shares the network out: @p owner of each node (the same on every rank), the
     * @p elements' nodes, and the nodes this rank's interactions read. Collective.
     */
    void assign (std::vector<unsigned int> owner, const std::vector<std::array<std::uint32_t, 2>> &elements,
                 const std::vector<std::uint32_t> &read_nodes);

    unsigned int owner (const std::size_t node) const { return node_owner[node]; }
    /** The owner of every node, by id. */
    const unsigned int *owner_ranks () const { return node_owner.data (); }
    bool owns (const std::size_t node) const { return node_owner[node] == rank; }
    /** Whether this rank counts element @p e (it owns its first node). */
    bool counts (const std::array<std::uint32_t, 2> &element_nodes) const { return owns (element_nodes[0]); }
    /** The nodes this rank owns, in id order. */
    const std::vector<std::uint32_t> &owned_nodes () const { return owned; }
    /** The nodes whose values are current here: owned, then held copies. */
    const std::vector<std::uint32_t> &current_nodes () const { return current; }
    /** The elements this rank computes (one of their nodes is its own), in id order. */
    const std::vector<std::uint32_t> &computed_elements () const { return computed; }
    /** The copies' exchange: held nodes from (forward) and to (backward) their owners. */
    const parallel::IndexExchange &copies () const { return exchange; }

  private:
    unsigned int rank = 0;
    std::vector<unsigned int> node_owner;
    std::vector<std::uint32_t> owned, current, computed;
    parallel::IndexExchange exchange;
  };
} // namespace spall::bars
