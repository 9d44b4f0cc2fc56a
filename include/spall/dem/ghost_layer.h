#pragma once

#include <spall/dem/particle_store.h>
#include <spall/parallel/traffic.h>

#include <mpi.h>

#include <cstdint>
#include <cstring>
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

    /** Adds the bytes of the send lists and of the message buffers, as "ghost layer/<what>". */
    void account_memory (base::MemoryAccount &account) const;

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
    mutable std::vector<std::vector<char>> send_buffers, receive_buffers;
    mutable std::vector<MPI_Request> requests;
  };

  template <typename T, typename Get, typename Set>
  void
  GhostLayer::exchange (Get &&get, Set &&set) const
  {
    static_assert (std::is_trivially_copyable_v<T>);
    // The buffers live as long as the layer: no allocation in the step once they have
    // their size.
    send_buffers.resize (neighbours.size ());
    receive_buffers.resize (neighbours.size ());
    requests.clear ();
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      {
        const Neighbour &nb = neighbours[n];
        receive_buffers[n].resize (nb.receive_count * sizeof (T));
        if (nb.receive_count > 0)
          {
            requests.emplace_back ();
            MPI_Irecv (receive_buffers[n].data (), static_cast<int> (receive_buffers[n].size ()), MPI_BYTE,
                       nb.rank, 17, MPI_COMM_WORLD, &requests.back ());
          }
        send_buffers[n].resize (nb.send.size () * sizeof (T));
        for (std::size_t k = 0; k < nb.send.size (); ++k)
          {
            const T value = get (nb.send[k]);
            std::memcpy (send_buffers[n].data () + k * sizeof (T), &value, sizeof (T));
          }
        if (!nb.send.empty ())
          {
            requests.emplace_back ();
            parallel::count_message (send_buffers[n].size ());
            MPI_Isend (send_buffers[n].data (), static_cast<int> (send_buffers[n].size ()), MPI_BYTE,
                       nb.rank, 17, MPI_COMM_WORLD, &requests.back ());
          }
      }
    MPI_Waitall (static_cast<int> (requests.size ()), requests.data (), MPI_STATUSES_IGNORE);
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      for (std::size_t k = 0; k < neighbours[n].receive_count; ++k)
        {
          T value;
          std::memcpy (&value, receive_buffers[n].data () + k * sizeof (T), sizeof (T));
          set (neighbours[n].receive_begin + k, value);
        }
  }

  template <typename T>
  void
  GhostLayer::update (std::vector<T> &values) const
  {
    exchange<T> ([&values] (const std::uint32_t i) { return values[i]; },
                 [&values] (const std::size_t g, const T &v) { values[g] = v; });
  }
} // namespace spall::dem
