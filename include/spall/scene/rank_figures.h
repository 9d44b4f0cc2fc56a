#pragma once

#include <spall/parallel/traffic.h>

namespace spall::io
{
  class JsonObject;
}

namespace spall::scene
{
  /**
   * How the work of a run spreads over the ranks, for the summary's "per rank" ([mpi]
   * item 5): each rank's set-up time (from the scene's construction to the first step,
   * the packing included), wall and CPU (which oversubscribed runs tell apart), its
   * resident memory after the set-up and its peak, and the messages, collective calls
   * and bytes it sent per step of the loop (parallel::Traffic), as the smallest, mean
   * and largest over the ranks. Run at np = 1, 2, 4, 8, they show what shrinks with the
   * ranks and what does not (bench/mpi_counts.sh, doc/parallel.md).
   */
  class RankFigures
  {
  public:
    /** The set-up ends after @p seconds: the traffic from here on is the loop's. */
    void end_setup (double seconds);
    /** The loop ends (before the summary's own reductions). */
    void end_loop () { loop = parallel::traffic () - at_setup; }
    /** Adds "per rank" to @p summary, the traffic per step over @p steps. Collective. */
    void add_summary (io::JsonObject &summary, double steps) const;

  private:
    double setup_seconds = 0., setup_cpu_seconds = 0., resident_after_setup = 0.;
    parallel::Traffic at_setup, loop;
  };
} // namespace spall::scene
