#pragma once

#include <spall/parallel/load_balance_settings.h>
#include <spall/time/explicit_integrator.h>
#include <spall/time/part.h>

#include <memory>
#include <vector>

namespace spall::io
{
  class ArchiveWriter;
  class ArchiveReader;
  class JsonObject;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::scene
{
  /**
   * The one partition of the host mesh for every part (DESIGN.md): each part tells its
   * work per step (Part::local_load) and the same work cell by cell
   * (Part::add_cell_weights: DEs and their links, FE dofs); when the most loaded rank
   * carries more than `Parallel/Imbalance threshold` times the mean, the mesh is
   * repartitioned by the sum of their weights, and every part moves its data to the new
   * owners (before_repartition, after_repartition). It checks at set-up and after every
   * step in which a part changed its layout (a redistribution of the DEs); a check that
   * cannot do better (cells are indivisible) is not repeated until some rank's load has
   * moved by 5 % of the mean. Collective.
   */
  class LoadBalancer : public time::PartitionControl
  {
  public:
    LoadBalancer (const parallel::LoadBalanceSettings &settings, mesh::HostMesh &mesh,
                  const std::vector<std::unique_ptr<time::Part>> &parts);

    /** Repartitions if the load is too uneven. Collective. */
    void balance ();
    /** After the parts' prepare phase: balance() if a part's layout changed. */
    void rebalance () override;

    std::size_t n_repartitions () const { return repartitions; }
    /** The load imbalance now: the most loaded rank's over the mean. Collective. */
    double imbalance () const;

    /** The partition (the cells' weights) and the balancer's accounts; saved by rank. */
    void save (io::ArchiveWriter &out) const;
    /**
     * Restores the partition of the run that wrote the checkpoint (the parts move their
     * data to it) and the accounts. Before the parts read their state. Collective.
     */
    void load (io::ArchiveReader &in);
    /**
     * Takes the parts' layouts as seen, once a restart has read their states (which
     * restore their counters): the next check comes at the next event, as in the run
     * that wrote the checkpoint.
     */
    void note_layouts () { seen_layouts = layout_sum (); }
    void add_summary (io::JsonObject &summary) const;

  private:
    double local_load () const;
    std::size_t layout_sum () const;
    /** Repartitions by the parts' cell weights. Collective. */
    void repartition ();
    /** Repartitions by @p weights (per active cell) and has the parts move their data. Collective. */
    void repartition_with (const std::vector<unsigned int> &weights);

    parallel::LoadBalanceSettings settings;
    mesh::HostMesh &mesh;
    const std::vector<std::unique_ptr<time::Part>> &parts;
    std::size_t repartitions = 0, seen_layouts = 0;
    /** This rank's load right after the last repartition (none yet: -1). */
    double load_after_repartition = -1.;
  };
} // namespace spall::scene
