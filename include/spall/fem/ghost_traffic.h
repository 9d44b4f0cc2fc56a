#pragma once

#include <deal.II/base/partitioner.h>

#include <spall/parallel/traffic.h>

namespace spall::fem
{
  /**
   * Counts (parallel::traffic) the messages of one ghost update of a vector of layout
   * @p layout: this rank's owned values to each rank that holds them as ghosts.
   */
  inline void
  count_ghost_update (const dealii::Utilities::MPI::Partitioner &layout)
  {
    for (const auto &[rank, count] : layout.import_targets ())
      parallel::count_message (count * sizeof (double));
  }

  /** The same for one compress: the ghost entries back to their owners. */
  inline void
  count_compress (const dealii::Utilities::MPI::Partitioner &layout)
  {
    for (const auto &[rank, count] : layout.ghost_targets ())
      parallel::count_message (count * sizeof (double));
  }
} // namespace spall::fem
