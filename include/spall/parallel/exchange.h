#pragma once

#include <spall/parallel/traffic.h>

#include <mpi.h>

#include <cstring>
#include <type_traits>
#include <vector>

namespace spall::parallel
{
  /** Rank of this process and number of processes in MPI_COMM_WORLD. */
  unsigned int this_rank ();
  unsigned int n_ranks ();

  /**
   * A byte buffer of trivially copyable records, written in order by put() and read
   * back in the same order by get(). The one wire format of spall's messages: a record
   * type is shipped as its bytes, so both ends must run the same build.
   */
  class ByteBuffer
  {
  public:
    template <typename T>
    void put (const T &value)
    {
      static_assert (std::is_trivially_copyable_v<T>);
      const std::size_t at = bytes.size ();
      bytes.resize (at + sizeof (T));
      std::memcpy (bytes.data () + at, &value, sizeof (T));
    }

    template <typename T>
    T get ()
    {
      static_assert (std::is_trivially_copyable_v<T>);
      T value;
      std::memcpy (&value, bytes.data () + read_at, sizeof (T));
      read_at += sizeof (T);
      return value;
    }

    bool exhausted () const { return read_at >= bytes.size (); }
    std::size_t size () const { return bytes.size (); }
    void clear ()
    {
      bytes.clear ();
      read_at = 0;
    }

    std::vector<char> bytes;

  private:
    std::size_t read_at = 0;
  };

  /**
   * Sends buffer r of @p outgoing to rank r and returns what every rank sent to this
   * one (index = source rank). Collective; counts first (MPI_Alltoall), then the bytes
   * (MPI_Alltoallv). Used where the communication pattern changes (migration, ghost
   * layer rebuild), not for the per-step refresh.
   */
  std::vector<ByteBuffer> exchange_all_to_all (const std::vector<ByteBuffer> &outgoing);

  /** @p offset + @p count as an MPI int offset; throws beyond 2 GiB. */
  int checked_offset (int offset, std::size_t count);

  /**
   * The @p local values of every rank, concatenated in rank order; @p offsets (if
   * given) receives where each rank's values start (size n_ranks + 1). Collective.
   */
  template <typename T>
  std::vector<T> all_gather (const std::vector<T> &local, std::vector<std::size_t> *offsets = nullptr);

  template <typename T>
  std::vector<T>
  all_gather (const std::vector<T> &local, std::vector<std::size_t> *offsets)
  {
    static_assert (std::is_trivially_copyable_v<T>);
    const unsigned int n = n_ranks ();
    int bytes = checked_offset (0, local.size () * sizeof (T));
    std::vector<int> counts (n), displacements (n + 1, 0);
    MPI_Allgather (&bytes, 1, MPI_INT, counts.data (), 1, MPI_INT, MPI_COMM_WORLD);
    for (unsigned int r = 0; r < n; ++r)
      displacements[r + 1] = checked_offset (displacements[r], static_cast<std::size_t> (counts[r]));
    std::vector<T> all (static_cast<std::size_t> (displacements[n]) / sizeof (T));
    count_collective (sizeof (int) + static_cast<std::size_t> (bytes));
    MPI_Allgatherv (local.data (), bytes, MPI_BYTE, all.data (), counts.data (), displacements.data (),
                    MPI_BYTE, MPI_COMM_WORLD);
    if (offsets)
      {
        offsets->resize (n + 1);
        for (unsigned int r = 0; r <= n; ++r)
          (*offsets)[r] = static_cast<std::size_t> (displacements[r]) / sizeof (T);
      }
    return all;
  }
} // namespace spall::parallel
