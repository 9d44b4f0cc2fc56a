#pragma once

#include <spall/base/phase_timer.h>
#include <spall/base/scene_contents.h>
#include <spall/dem/cohesive_links.h>
#include <spall/dem/surface_correction.h>
#include <spall/dem/contact_links.h>
#include <spall/dem/de_loads.h>
#include <spall/dem/rigid_wall.h>
#include <spall/dem/dem_probe.h>
#include <spall/dem/ghost_layer.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/particle_store.h>
#include <spall/dem/test_packings.h>
#include <spall/dem/zone_packing.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/load_balance_settings.h>
#include <spall/time/part.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::dem
{
  /**
   * The bonded discrete-element assembly of a scene (MODEL §2): the DEs packed in the
   * DEM zone of the host mesh, their cohesive links, frictional contacts, initial
   * conditions, loads, imposed motions and probes. Subsections `Concrete` and `DEM`.
   *
   * Under MPI each rank owns the DEs whose centre lies in its cells of the host mesh and
   * holds ghost copies of the DEs within reach of them (GhostLayer); DEs migrate to the
   * owner of their cell whenever one has moved by half the Verlet skin. Every
   * computation is arranged so that the result does not depend on the number of ranks:
   * the functions of the Part contract that return figures (history, summary) are
   * collective and return global values.
   */
  class DemPart : public time::Part
  {
  public:
    /** Declares `Concrete` and `DEM` with the repeatable subsections @p contents has. */
    static void declare_parameters (dealii::ParameterHandler &prm,
                                    const base::SceneContents &contents);

    /** Reads the parameters, packs the DEM zone and creates the links. */
    DemPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
             mesh::HostMesh &mesh, const std::string &scene_file,
             const parallel::LoadBalanceSettings &balance);

    std::string name () const override { return "dem"; }
    double critical_time_step () const override;
    void predict_positions (double dt) override;
    void zero_forces () override;
    void add_internal_forces (double time, double dt_increment) override;
    void add_external_forces (double time, double dt_work) override;
    void update_velocities (double time_mid, double dt) override;
    void start_half_step (double dt) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    std::size_t n_dofs () const override { return 6 * particles.n_owned; }
    void apply_scaled_stiffness (const std::vector<double> &x,
                                 std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;
    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void describe (std::ostream &out) const override;
    double link_updates_per_step () const override;

    const ParticleStore &store () const { return particles; }
    /** The DEs' force accumulators, for interactions (bond, coupling) to add to. */
    std::vector<Vec3> &forces () { return particles.force; }
    /**
     * Counts the events that reorder the DEs or move them between ranks: an
     * interaction that indexes DEs refreshes its indices when it changes.
     */
    std::size_t n_redistributions () const { return redistributions; }
    const CohesiveLinks &links () const { return cohesive; }
    const MicroMacro &elastic_law () const { return law; }

    time::FastestPoint fastest_point () const override;
    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;
    /**
     * The host mesh carries another part (an FE solid) whose degrees of freedom follow
     * its partition: the DEs no longer repartition it.
     */
    void freeze_partition () { partition_frozen = true; }

  private:
    /** The packing of the DEM zone, every DE on every rank, global id = index. */
    std::vector<Sphere> pack (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh,
                              const std::string &scene_file, const std::optional<double> &lambda_given,
                              const std::optional<double> &compactness_given);
    /** Keeps the spheres whose centre lies in this rank's cells. */
    void take_owned (const std::vector<Sphere> &spheres);

    // Distribution among ranks (dem_part_distribution.cc).
    /** Refreshes the ghosts and redistributes if a DE has moved by half the skin. */
    void update_distribution ();
    /** Migrates DEs to the owners of their cells, rebuilds ghosts and lists. Collective. */
    void redistribute ();
    /**
     * After the owned DEs, their links and @p contact_states are in place: the ghosts
     * (within @p reach), the links' local indices, the groups, the contact candidates
     * and the walls' contacts. A restart, which does not rebuild where the run last
     * did, passes @p extra_reach = skin: ghosts and candidates then cover every pair
     * that the run's lists hold and that may touch before its next rebuild.
     * Collective.
     */
    void rebuild_local_lists (double reach, const std::vector<ContactLinks::State> &contact_states,
                              double extra_reach = 0.);
    /** Repartitions the host mesh if the load is too uneven. Collective. */
    void balance_load ();
    /** This rank's work per step, in DE updates, and its share per owned DE. */
    double local_load () const;
    std::vector<unsigned int> de_costs () const;
    double ghost_reach () const;
    void localize_groups ();

    io::PointsAndLines particle_grid (const std::vector<std::uint64_t> &fragment) const;
    io::PointsAndLines link_grid () const;

    mesh::HostMesh *host;
    parallel::LoadBalanceSettings balance;
    ParticleStore particles;
    GhostLayer ghosts;
    std::vector<Vec3> positions_at_build;
    double skin = 0., max_radius = 0., mean_radius = 0.;
    std::size_t n_global = 0, redistributions = 0, repartitions = 0, migrations = 0;
    /** Redistributions because a DE moved by half the skin (serial: contact rebuilds). */
    std::size_t skin_rebuilds = 0;
    /** This rank's load right after the last repartition (none yet: -1). */
    double load_after_repartition = -1.;
    /** Reach of the ghost layer at its last build. */
    double built_reach = 0.;
    bool partition_frozen = false;
    base::PhaseTimer distribution_time;
    /** Wall time of the link and contact forces. */
    base::PhaseTimer kernel_time;
    CohesiveLinks cohesive;
    std::unique_ptr<ContactLinks> contacts;
    std::vector<std::uint64_t> bonded_keys;
    MicroMacro law;
    double density = 2400., compactness = 1., lambda = 1.;
    std::size_t n_dropped = 0;
    SurfaceCorrection surface_correction;
    /** g_I of the surface correction by global id, from pack() to the links' creation. */
    std::vector<double> surface_factors;
    std::optional<PackingReport> packing_report;
    std::optional<Gravity> gravity;
    std::vector<ImposedMotion> imposed;
    std::vector<PointLoad> point_loads;
    std::vector<RigidWall> walls;
    std::vector<DemProbe> probes;
    double kinetic_translational = 0., kinetic_rotational = 0.;
    bool is_root, write_links = false, rotations_blocked = false;
    /** Time of the last force evaluation: the time of the state the outputs describe. */
    double force_time = 0.;
    std::unique_ptr<io::PvdRecord> particles_pvd, links_pvd;
  };
} // namespace spall::dem
