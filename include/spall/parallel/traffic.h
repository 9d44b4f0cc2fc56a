#pragma once

#include <cstddef>
#include <cstdint>

namespace spall::parallel
{
  /**
   * What this rank has sent since the program started, counted where spall calls MPI
   * ([mpi] item 5): point-to-point messages (the DEs' ghost refresh, the FE solid's
   * ghost updates and compresses) and their bytes; collective calls (reductions,
   * broadcasts, gathers, the all-to-all of migrations) and the bytes this rank puts
   * into them. What deal.II and p4est send inside their own set-up and repartitioning
   * is not counted. The run's summary gives the figures per step and per rank.
   */
  struct Traffic
  {
    std::uint64_t messages = 0, message_bytes = 0, collectives = 0, collective_bytes = 0;

    Traffic
    operator- (const Traffic &earlier) const
    {
      return {messages - earlier.messages, message_bytes - earlier.message_bytes, collectives - earlier.collectives,
              collective_bytes - earlier.collective_bytes};
    }
  };

  /** This rank's counters. */
  Traffic &traffic ();

  inline void
  count_message (const std::size_t bytes)
  {
    ++traffic ().messages;
    traffic ().message_bytes += bytes;
  }

  inline void
  count_collective (const std::size_t bytes)
  {
    ++traffic ().collectives;
    traffic ().collective_bytes += bytes;
  }
} // namespace spall::parallel
