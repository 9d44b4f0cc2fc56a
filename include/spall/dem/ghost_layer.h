#pragma once

#include <spall/dem/particle_store.h>

#include <mpi.h>

#include <cstdint>
#include <type_traits>
#include <vector>

namespace spall::dem
{
  /**
   * The ghost DEs of a rank: copies of DEs owned by other ranks that lie within reach
   * of one of its own DEs, so that every link and contact with an owned end can be
   * computed here from the same data as on the other side (no force is sent back).
   *
   * build() finds them geometrically: every rank bins its owned DEs in cubes of the
   * reach, the ranks swap their lists of occupied cubes, and a DE is sent to every rank
   * that occupies a cube next to its own. The send lists and ghost ranges it records
   * are then reused by refresh() at every step until the next build.
   */
  class GhostLayer
  {
  public:
    /**
     * Drops the ghosts of @p particles and appends copies of every DE owned elsewhere
     * within @p reach of an owned DE (and possibly a few more). Collective.
     */
    void build (ParticleStore &particles, double reach);

    /** Copies position, velocity and angular velocity from the owners. Collective. */
    void refresh (ParticleStore &particles) const;

    /** Copies the owned entries of a per-DE array into its ghost entries. Collective. */
    template <typename T>
    void update (std::vector<T> &values) const;

    /** Number of ranks this one exchanges with, and doubles sent per refresh. */
    std::size_t n_neighbours () const { return neighbours.size (); }
    std::size_t n_sent () const;

  private:
    struct Neighbour
    {
      int rank;
      std::vector<std::uint32_t> send;
      std::size_t receive_begin = 0, receive_count = 0;
    };

    template <typename T, typename Get, typename Set>
    void exchange (Get &&get, Set &&set) const;

    std::vector<Neighbour> neighbours;
  };

  template <typename T, typename Get, typename Set>
  void
  GhostLayer::exchange (Get &&get, Set &&set) const
  {
    static_assert (std::is_trivially_copyable_v<T>);
    std::vector<std::vector<T>> outgoing (neighbours.size ()), incoming (neighbours.size ());
    std::vector<MPI_Request> requests;
    requests.reserve (2 * neighbours.size ());
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      {
        const Neighbour &nb = neighbours[n];
        incoming[n].resize (nb.receive_count);
        if (nb.receive_count > 0)
          {
            requests.emplace_back ();
            MPI_Irecv (incoming[n].data (), static_cast<int> (nb.receive_count * sizeof (T)), MPI_BYTE,
                       nb.rank, 17, MPI_COMM_WORLD, &requests.back ());
          }
        outgoing[n].reserve (nb.send.size ());
        for (const std::uint32_t i : nb.send)
          outgoing[n].push_back (get (i));
        if (!outgoing[n].empty ())
          {
            requests.emplace_back ();
            MPI_Isend (outgoing[n].data (), static_cast<int> (outgoing[n].size () * sizeof (T)), MPI_BYTE,
                       nb.rank, 17, MPI_COMM_WORLD, &requests.back ());
          }
      }
    MPI_Waitall (static_cast<int> (requests.size ()), requests.data (), MPI_STATUSES_IGNORE);
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      for (std::size_t k = 0; k < incoming[n].size (); ++k)
        set (neighbours[n].receive_begin + k, incoming[n][k]);
  }

  template <typename T>
  void
  GhostLayer::update (std::vector<T> &values) const
  {
    exchange<T> ([&values] (const std::uint32_t i) { return values[i]; },
                 [&values] (const std::size_t g, const T &v) { values[g] = v; });
  }
} // namespace spall::dem
