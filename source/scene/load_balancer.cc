#include <deal.II/base/exceptions.h>

#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/scene/load_balancer.h>

#include <cmath>

namespace spall::scene
{
  LoadBalancer::LoadBalancer (const parallel::LoadBalanceSettings &settings, mesh::HostMesh &mesh,
                              const std::vector<std::unique_ptr<time::Part>> &parts)
    : settings (settings), mesh (mesh), parts (parts), seen_layouts (layout_sum ())
  {}

  double
  LoadBalancer::local_load () const
  {
    double load = 0.;
    for (const auto &part : parts)
      load += part->local_load ();
    return load;
  }

  std::size_t
  LoadBalancer::layout_sum () const
  {
    std::size_t sum = 0;
    for (const auto &part : parts)
      sum += part->layout ();
    return sum;
  }

  double
  LoadBalancer::imbalance () const
  {
    const double load = local_load ();
    const double mean = parallel::sum (load) / parallel::n_ranks ();
    return mean > 0. ? parallel::max (load) / mean : 1.;
  }

  void
  LoadBalancer::rebalance ()
  {
    // The layouts change together on every rank (a redistribution is collective).
    if (layout_sum () == seen_layouts)
      return;
    balance ();
    seen_layouts = layout_sum ();
  }

  void
  LoadBalancer::balance ()
  {
    const unsigned int n_ranks = parallel::n_ranks ();
    if (n_ranks == 1)
      return;
    const double load = local_load ();
    const double mean = parallel::sum (load) / n_ranks;
    const double imbalance = mean > 0. ? parallel::max (load) / mean : 1.;
    // Cells are indivisible, so the best partition may stay above the threshold: try
    // again only once some rank's load has moved by 5 % of the mean since the last
    // repartition. A threshold of 1 repartitions at every check.
    const double threshold = settings.imbalance_threshold;
    const double moved = parallel::max (std::abs (load - load_after_repartition));
    if (imbalance <= threshold || (threshold > 1. && moved <= 0.05 * mean))
      return;
    repartition ();
    load_after_repartition = local_load ();
  }

  void
  LoadBalancer::repartition ()
  {
    // Every cell costs one unit besides its parts' work, so that empty cells spread too.
    std::vector<unsigned int> weights (mesh.triangulation ().n_active_cells (), 1);
    for (const auto &part : parts)
      part->add_cell_weights (weights);
    repartition_with (weights);
    ++repartitions;
  }

  void
  LoadBalancer::repartition_with (const std::vector<unsigned int> &weights)
  {
    AssertDimension (weights.size (), mesh.triangulation ().n_active_cells ());
    for (const auto &part : parts)
      part->before_repartition ();
    mesh.repartition (weights);
    for (const auto &part : parts)
      part->after_repartition ();
    seen_layouts = layout_sum ();
  }

  void
  LoadBalancer::save (io::ArchiveWriter &out) const
  {
    out.section ("partition");
    mesh.save_partition (out);
    out.field (repartitions).field (load_after_repartition);
  }

  void
  LoadBalancer::load (io::ArchiveReader &in)
  {
    in.section ("partition");
    const std::vector<unsigned int> weights = mesh.read_partition (in);
    if (!weights.empty ())
      repartition_with (weights);
    in.field (repartitions).field (load_after_repartition);
    seen_layouts = layout_sum ();
  }

  void
  LoadBalancer::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("parallel");
    s.set ("repartitions", static_cast<double> (repartitions));
    s.set ("load imbalance (max/mean)", imbalance ());
  }
} // namespace spall::scene
