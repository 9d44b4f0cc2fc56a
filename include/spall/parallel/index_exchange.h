#pragma once

#include <spall/parallel/traffic.h>

#include <mpi.h>

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace spall::parallel
{
  /**
   * A fixed exchange of entries of arrays indexed alike on every rank (the bar network's
   * nodes by their id): each rank holds copies of some entries another rank owns, and
   * build() tells each owner which of its entries which rank holds. Then, at every step
   * until the next build, forward() copies the owners' values into the holders' copies
   * and backward() brings the holders' contributions back to the owners, with one
   * message each way per pair of ranks that share entries.
   */
  class IndexExchange
  {
  public:
    /**
     * @p held_from[r]: the entries this rank holds that rank r owns (none for this
     * rank). Collective: the owners learn what to send.
     */
    void build (const std::vector<std::vector<std::uint32_t>> &held_from);

    /** Sets each held entry i to the owner's get(i): set(i, value). Collective. */
    template <typename T, typename Get, typename Set>
    void forward (Get &&get, Set &&set) const
    {
      swap<T> (false, get, set);
    }
    /** Hands each holder's get(i) to the owner: add(i, value), in rank order. Collective. */
    template <typename T, typename Get, typename Add>
    void backward (Get &&get, Add &&add) const
    {
      swap<T> (true, get, add);
    }

    /** Number of ranks this one exchanges with, and entries it holds and sends. */
    std::size_t n_neighbours () const { return neighbours.size (); }
    std::size_t n_held () const;
    std::size_t n_sent () const;

  private:
    struct Neighbour
    {
      int rank;
      /** The entries this rank owns that the neighbour holds, and those it holds of the neighbour's. */
      std::vector<std::uint32_t> owned, held;
    };
    /** Forward: owned → held; backward: held → owned. */
    template <typename T, typename Get, typename Put>
    void swap (bool backward, Get &get, Put &put) const;

    std::vector<Neighbour> neighbours;
    mutable std::vector<std::vector<char>> send_buffers, receive_buffers;
    mutable std::vector<MPI_Request> requests;
  };

  template <typename T, typename Get, typename Put>
  void
  IndexExchange::swap (const bool backward, Get &get, Put &put) const
  {
    static_assert (std::is_trivially_copyable_v<T>);
    // The buffers live as long as the exchange: no allocation per step once sized.
    send_buffers.resize (neighbours.size ());
    receive_buffers.resize (neighbours.size ());
    requests.clear ();
    const int tag = backward ? 29 : 23;
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      {
        const Neighbour &nb = neighbours[n];
        const std::vector<std::uint32_t> &sent = backward ? nb.held : nb.owned;
        const std::vector<std::uint32_t> &received = backward ? nb.owned : nb.held;
        receive_buffers[n].resize (received.size () * sizeof (T));
        if (!received.empty ())
          {
            requests.emplace_back ();
            MPI_Irecv (receive_buffers[n].data (), static_cast<int> (receive_buffers[n].size ()), MPI_BYTE, nb.rank,
                       tag, MPI_COMM_WORLD, &requests.back ());
          }
        send_buffers[n].resize (sent.size () * sizeof (T));
        for (std::size_t k = 0; k < sent.size (); ++k)
          {
            const T value = get (sent[k]);
            std::memcpy (send_buffers[n].data () + k * sizeof (T), &value, sizeof (T));
          }
        if (!sent.empty ())
          {
            requests.emplace_back ();
            count_message (send_buffers[n].size ());
            MPI_Isend (send_buffers[n].data (), static_cast<int> (send_buffers[n].size ()), MPI_BYTE, nb.rank, tag,
                       MPI_COMM_WORLD, &requests.back ());
          }
      }
    MPI_Waitall (static_cast<int> (requests.size ()), requests.data (), MPI_STATUSES_IGNORE);
    // Neighbours in rank order: what an owner adds from several holders comes in one order.
    for (std::size_t n = 0; n < neighbours.size (); ++n)
      {
        const std::vector<std::uint32_t> &received = backward ? neighbours[n].owned : neighbours[n].held;
        for (std::size_t k = 0; k < received.size (); ++k)
          {
            T value;
            std::memcpy (&value, receive_buffers[n].data () + k * sizeof (T), sizeof (T));
            put (received[k], value);
          }
      }
  }
} // namespace spall::parallel
