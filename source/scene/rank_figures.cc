#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/scene/output_estimate.h>
#include <spall/scene/rank_figures.h>

#include <sys/resource.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace spall::scene
{
  namespace
  {
    /** Sets @p name in @p figures to the smallest, mean and largest of @p local over the ranks. Collective. */
    void
    set_spread (io::JsonObject &figures, const std::string &name, const double local)
    {
      const std::vector<double> all = parallel::all_gather (std::vector<double>{local});
      io::JsonObject &spread = figures.child (name);
      spread.set ("smallest", *std::min_element (all.begin (), all.end ()));
      spread.set ("mean", std::accumulate (all.begin (), all.end (), 0.) / static_cast<double> (all.size ()));
      spread.set ("largest", *std::max_element (all.begin (), all.end ()));
    }
  } // namespace

  void
  RankFigures::end_setup (const double seconds)
  {
    setup_seconds = seconds;
    rusage usage{};
    getrusage (RUSAGE_SELF, &usage);
    setup_cpu_seconds = static_cast<double> (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                        1e-6 * static_cast<double> (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    resident_after_setup = resident_memory ();
    at_setup = parallel::traffic ();
  }

  void
  RankFigures::add_summary (io::JsonObject &summary, const double steps) const
  {
    const double per_step = 1. / std::max (1., steps);
    rusage usage{};
    getrusage (RUSAGE_SELF, &usage);
    io::JsonObject &figures = summary.child ("per rank");
    set_spread (figures, "set-up wall time [s]", setup_seconds);
    set_spread (figures, "set-up CPU time [s]", setup_cpu_seconds);
    set_spread (figures, "resident memory after set-up [bytes]", resident_after_setup);
    set_spread (figures, "peak resident memory [bytes]", 1024. * static_cast<double> (usage.ru_maxrss));
    set_spread (figures, "messages per step", per_step * static_cast<double> (loop.messages));
    set_spread (figures, "message bytes per step", per_step * static_cast<double> (loop.message_bytes));
    set_spread (figures, "collectives per step", per_step * static_cast<double> (loop.collectives));
    set_spread (figures, "collective bytes per step", per_step * static_cast<double> (loop.collective_bytes));
  }
} // namespace spall::scene
