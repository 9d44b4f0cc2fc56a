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
#include <spall/base/elastic_material.h>
#include <spall/io/frame_series.h>
#include <spall/io/vtu_writer.h>
#include <spall/time/point_part.h>

#include <functional>
#include <cmath>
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
   * conditions, loads, imposed motions and probes. Subsection `DEM`, and the micro-macro
   * constants of subsection `Concrete` (its elastic constants are the scene's concrete).
   *
   * Under MPI each rank owns the DEs whose centre lies in its cells of the host mesh and
   * holds ghost copies of the DEs within reach of them (GhostLayer); DEs migrate to the
   * owner of their cell whenever one has moved by half the Verlet skin, and when the
   * scene repartitions the mesh (after_repartition). Every computation is arranged so
   * that the result does not depend on the number of ranks: the functions of the Part
   * contract that return figures (history, summary) are collective and return global
   * values.
   */
  class DemPart : public time::PointPart
  {
  public:
    /** Below this many DEs a rank, a run on several ranks is warned about (describe). */
    static constexpr double min_des_per_rank = 500.;
    /** Declares `DEM` and the micro-macro constants of `Concrete`, with the repeatable subsections @p contents has. */
    static void declare_parameters (dealii::ParameterHandler &prm,
                                    const base::SceneContents &contents);

    /** Reads the parameters, packs the DEM zone and creates the links. */
    DemPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
             const mesh::HostMesh &mesh, const std::string &scene_file, const base::ElasticMaterial &concrete);

    std::string name () const override { return "dem"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;

    void predict_positions (double dt) override;
    void prepare (const time::StepTime &step) override;
    void zero_forces () override;
    void add_internal_forces (const time::StepTime &step) override;
    void add_external_forces (const time::StepTime &step) override;
    void update_velocities (double dt) override;
    void constrain_velocities (const time::StepTime &step) override;
    void close_step (const time::StepTime &step) override;
    void start_half_step (double dt) override;

    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    time::FastestPoint fastest_point () const override;

    std::size_t n_dofs () const override { return 6 * particles.n_owned; }
    void apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;
    void power_displacements (const std::vector<double> &x, std::vector<Vec3> &displacement,
                              std::vector<Vec3> &rotation) const override;
    void add_power_forces (const std::vector<Vec3> &force, const std::vector<Vec3> &moment,
                           std::vector<double> &y) const override;

    double local_load () const override;
    void add_cell_weights (std::vector<unsigned int> &weights) const override;
    void after_repartition () override;
    std::size_t layout () const override { return redistributions; }
    time::PointView points () override;
    /** 4 rho pi R^3 / (3 c), the DE's mass before a coupling band weighted it. */
    double
    physical_mass (const std::size_t i) override
    {
      const double r = particles.radius[i];
      return 4. * density * M_PI * r * r * r / (3. * compactness);
    }

    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    double link_updates_per_step () const override;

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /**
     * Weights the assembly for the DEM–FE coupling (COUPLING §1): each cohesive link by
     * max(@p dem_weight at its midpoint at t = 0, @p floor), and each owned DE's mass and rotational
     * inertia by max(w_i, @p floor), w_i the mean weight of its links (not the weight at
     * its centre, which would leave its rotations unconstrained and the stable step
     * collapsed); contacts between DEs, once they form, like links. The ghosts take the
     * new masses. Call once, at set-up, before any step.
     * Collective.
     */
    void weight_for_coupling (const std::function<double (const Vec3 &)> &dem_weight, double floor);

    const ParticleStore &store () const { return particles; }
    const CohesiveLinks &links () const { return cohesive; }
    const MicroMacro &elastic_law () const { return law; }

  private:
    /** The mass damping's forces and moments on the free DEs (DEM/Mass damping). */
    void add_damping_forces ();
    /** Reads the micro-macro constants of `Concrete` into law, with the scene's @p concrete. */
    void read_law (dealii::ParameterHandler &prm, const base::ElasticMaterial &concrete, const std::string &scene_file);
    /** The cohesive law, rate effect and rolling resistance subsections, and the contacts. */
    void read_link_laws (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                         const std::string &scene_file);
    /** Initial velocity, gravity, point loads, walls and probes. */
    void read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                const std::string &scene_file);
    /** Refuses a wall (subsection @p where) with every DE behind it: its normal the wrong way. Collective. */
    void check_wall_side (const RigidWall &wall, const std::string &where) const;

    // The DEs the part starts with (dem_part_packing.cc).
    /**
     * Packs the DEM zone, sets lambda and compactness ('auto': the packing's), drops the
     * DEs without a cohesive partner and leaves each rank with the DEs of its cells and,
     * under the surface correction, their factors (surface_factors). Collective.
     */
    void place_packing (dealii::ParameterHandler &prm, const std::string &scene_file,
                        const std::optional<double> &lambda_given, const std::optional<double> &compactness_given);
    /** The DEs of a whole packing that have a partner, every rank alike; global id = index. */
    std::vector<Sphere> keep_linked (const ZonePacking &packing, const std::string &where);
    /** Keeps the spheres of a whole packing whose centre lies in this rank's cells. */
    void take_owned (const std::vector<Sphere> &spheres);
    /** This rank's piece of a packing, sent to the owners of its DEs' cells (emptied). Collective. */
    void take_pieces (ZonePacking &packing);
    /** The report of a dense packing in pieces, once distributed. Collective. */
    void measure_pieces (ZonePacking &packing);
    /** Each owned DE's number of partners (and its surface factor). Collective. */
    std::vector<std::uint32_t> partners_of_pieces (const ZonePacking &packing, const std::string &where);
    /** keep_linked() for a packing in pieces, with the global figures of the kept DEs. Collective. */
    void drop_unlinked_pieces (const ZonePacking &packing, const std::string &where);

    // Distribution among ranks (dem_part_distribution.cc).
    /** Refreshes the ghosts and redistributes if a DE has moved by half the skin. */
    void update_distribution ();
    /** Migrates DEs to the owners of their cells, rebuilds ghosts and lists. Collective. */
    void redistribute ();
    /** Sends the DEs of a packing's pieces, no link made yet, to the owners of their cells. Collective. */
    void distribute_pieces ();
    /**
     * After the owned DEs, their links and @p contact_states are in place: their host
     * cells, the ghosts (within @p reach), the links' local indices, the groups, the
     * contact candidates and the walls' contacts. A restart, which does not rebuild
     * where the run last did, passes @p extra_reach = skin: ghosts and candidates then
     * cover every pair that the run's lists hold and that may touch before its next
     * rebuild. Collective.
     */
    void rebuild_local_lists (double reach, const std::vector<ContactLinks::State> &contact_states,
                              double extra_reach = 0.);
    /** The host cell of each owned DE (ParticleStore::host_cell). */
    void locate_host_cells ();
    /** The work of each owned DE per step, in DE updates: its share of its links and contacts. */
    std::vector<unsigned int> de_costs () const;
    double ghost_reach () const;
    void localize_groups ();

    // Checkpoint (dem_part_checkpoint.cc).
    /** The fields of the checkpoint, one list for save and load (@p self const when saving). */
    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

    /**
     * The bytes of the part's arrays, summed over the ranks, per group and array, with
     * their total and its share per cohesive link (@p n_links, all ranks).
     */
    void add_memory_account (io::JsonObject &memory, double n_links) const;
    io::PointsAndLines particle_grid (const std::vector<std::uint64_t> &fragment) const;
    io::PointsAndLines link_grid () const;

    const mesh::HostMesh *host;
    ParticleStore particles;
    GhostLayer ghosts;
    std::vector<Vec3> positions_at_build;
    /** The owned DEs' velocities before the update of this step, for close_step. */
    std::vector<Vec3> previous_velocity, previous_angular_velocity;
    double skin = 0., max_radius = 0., mean_radius = 0.;
    std::size_t n_global = 0, redistributions = 0, migrations = 0;
    /** Redistributions because a DE moved by half the skin (serial: contact rebuilds). */
    std::size_t skin_rebuilds = 0;
    /** Reach of the ghost layer at its last build. */
    double built_reach = 0.;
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
    /** g_I of the surface correction of each owned DE, from place_packing() to the links' creation. */
    std::vector<double> surface_factors;
    std::optional<PackingReport> packing_report;
    std::optional<Gravity> gravity;
    std::vector<ImposedMotion> imposed;
    std::vector<PointLoad> point_loads;
    std::vector<RigidWall> walls;
    std::vector<DemProbe> probes;
    double kinetic_translational = 0., kinetic_rotational = 0.;
    /** Mass-proportional damping alpha, and the energy it took (this rank's). */
    double mass_damping = 0., damped = 0.;
    bool is_root, write_links = false, rotations_blocked = false;
    /** Time of the last force evaluation: the time of the state the outputs describe. */
    double force_time = 0.;
    io::FrameSeries particle_frames{"particles"}, link_frames{"links"};
  };
} // namespace spall::dem
