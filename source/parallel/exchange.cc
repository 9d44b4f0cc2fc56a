#include <stdexcept>
#include <spall/parallel/exchange.h>
#include <spall/parallel/traffic.h>

#include <limits>

namespace spall::parallel
{
  unsigned int
  this_rank ()
  {
    int rank = 0;
    MPI_Comm_rank (MPI_COMM_WORLD, &rank);
    return static_cast<unsigned int> (rank);
  }

  unsigned int
  n_ranks ()
  {
    int size = 1;
    MPI_Comm_size (MPI_COMM_WORLD, &size);
    return static_cast<unsigned int> (size);
  }

  int
  checked_offset (const int offset, const std::size_t count)
  {
    const std::size_t end = static_cast<std::size_t> (offset) + count;
    if (end > static_cast<std::size_t> (std::numeric_limits<int>::max ()))
      throw std::runtime_error ("MPI exchange of more than 2 GiB on one rank");
    return static_cast<int> (end);
  }

  std::vector<ByteBuffer>
  exchange_all_to_all (const std::vector<ByteBuffer> &outgoing)
  {
    const unsigned int n = n_ranks ();
    std::vector<int> send_counts (n), recv_counts (n), send_offsets (n + 1, 0), recv_offsets (n + 1, 0);
    // MPI counts and offsets are ints: what one rank sends, and receives, in one
    // exchange stays below 2 GiB.
    for (unsigned int r = 0; r < n; ++r)
      {
        send_counts[r] = static_cast<int> (outgoing[r].size ());
        send_offsets[r + 1] = checked_offset (send_offsets[r], outgoing[r].size ());
      }
    count_collective (n * sizeof (int) + static_cast<std::size_t> (send_offsets[n]));
    MPI_Alltoall (send_counts.data (), 1, MPI_INT, recv_counts.data (), 1, MPI_INT, MPI_COMM_WORLD);
    for (unsigned int r = 0; r < n; ++r)
      recv_offsets[r + 1] = checked_offset (recv_offsets[r], static_cast<std::size_t> (recv_counts[r]));
    std::vector<char> send (static_cast<std::size_t> (send_offsets[n]));
    for (unsigned int r = 0; r < n; ++r)
      std::copy (outgoing[r].bytes.begin (), outgoing[r].bytes.end (), send.begin () + send_offsets[r]);
    std::vector<char> receive (static_cast<std::size_t> (recv_offsets[n]));
    MPI_Alltoallv (send.data (), send_counts.data (), send_offsets.data (), MPI_CHAR, receive.data (),
                   recv_counts.data (), recv_offsets.data (), MPI_CHAR, MPI_COMM_WORLD);
    std::vector<ByteBuffer> incoming (n);
    for (unsigned int r = 0; r < n; ++r)
      incoming[r].bytes.assign (receive.begin () + recv_offsets[r], receive.begin () + recv_offsets[r + 1]);
    return incoming;
  }
} // namespace spall::parallel
