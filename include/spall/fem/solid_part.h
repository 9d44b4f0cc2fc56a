#pragma once

#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>

#include <spall/base/elastic_material.h>
#include <spall/base/homogeneous_motion.h>
#include <spall/base/scene_contents.h>
#include <spall/fem/elasticity_operator.h>
#include <spall/fem/solid_loads.h>
#include <spall/fem/solid_probe.h>
#include <spall/io/frame_series.h>
#include <spall/time/field_part.h>

#include <memory>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
  class Region;
}

namespace spall::fem
{
  /**
   * The finite-element solid (subsection `Solid`, MODEL §5): small-strain isotropic
   * linear elasticity on the host mesh with vector FE_Q(1) or FE_Q(2), lumped mass
   * (Gauss-Lobatto quadrature on the element nodes, so the mass matrix is diagonal),
   * internal forces by ElasticityOperator, distributed vectors. Its material is the
   * scene's concrete, or its own (`Material = own`). Its critical step is the smallest
   * over the elements of 2 / omega_e, omega_e the largest frequency of the element with
   * its lumped mass: an upper bound of the assembly's (Irons' theorem), which the
   * integrator's power iteration can check. Loads: imposed velocities, point and
   * surface loads on node and face regions; optional Rayleigh damping.
   *
   * Its dofs follow the partition of the host mesh: when the scene repartitions it, the
   * displacements, velocities and reactions move to the new owners of their cells
   * (deal.II's SolutionTransfer) and everything the partition decides (the operator,
   * the lumped mass, the dof groups of the loads and probes) is made anew; layout()
   * tells the interactions. It fills the cells of the host mesh whose centre lies in
   * `Region` (every cell by default): the other cells are void, no stiffness and no
   * mass, and their nodes that no filled cell shares keep a lumped mass of 0 and stay
   * where they are (inverse mass 0, velocity 0), so that a DE block can sit on an FE
   * slab of one host mesh. The void cells keep their dofs (what they cost: a share of
   * the operator's loop, measured in `fem.md`); an FE_Nothing core is [coupling]'s.
   */
  class SolidPart : public time::FieldPart
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    SolidPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
               const std::string &scene_file, const base::ElasticMaterial &concrete);
    ~SolidPart () override;

    std::string name () const override { return "solid"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override { return element_time_step; }

    void predict_positions (double dt) override;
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

    std::size_t n_dofs () const override;
    void apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;

    double local_load () const override;
    void add_cell_weights (std::vector<unsigned int> &weights) const override;
    void before_repartition () override;
    void after_repartition () override;
    std::size_t layout () const override { return repartitions; }

    /**
     * Weights the solid for the DEM–FE coupling (COUPLING §1): its energy density by
     * @p fe_weight at the Gauss points (cells of weight 0, the DEM core, drop out of K)
     * and each lumped mass to max(Σ_q w_F ρ N_J JxW, @p floor M_J), q the Gauss points of
     * K in the band's cells (the row sums of the weighted consistent mass). The element critical
     * step stays the unweighted one: weights scale an element's mass and stiffness alike,
     * and the coupling holds the band's light nodes to the DEs. Call once, at set-up,
     * before any step; kept through repartitions. Collective.
     */
    void weight_for_coupling (const PointWeight &fe_weight, double floor);
    const base::ElasticMaterial &elastic_material () const { return material; }
    /** Σ M v over the owned dofs, by component: this rank's share of the linear momentum. */
    base::Vec3 momentum () const;
    /** Σ (x − c) × M v over the owned nodes, x displaced: this rank's share of the angular momentum about @p about. */
    base::Vec3 angular_momentum (const base::Vec3 &about) const;
    /** The node (reference position) of each owned dof, by local index. */
    std::vector<base::Vec3> owned_dof_nodes () const;
    /** The vector component (0, 1, 2) of each owned dof, by local index. */
    std::vector<unsigned int> owned_components () const;
    /** The coupling's weight w_F (empty without a coupling). */
    const PointWeight &coupling_weight () const { return fe_weight; }
    double share_at (const base::Vec3 &x) const override;
    /** Whether the solid fills the host-mesh cell of centre @p centre (`Region`). */
    bool fills (const base::Vec3 &centre) const;
    /** Whether it fills @p cell. */
    template <typename CellIterator>
    bool
    fills_cell (const CellIterator &cell) const
    {
      const dealii::Point<3> c = cell->center ();
      return fills (base::Vec3{c[0], c[1], c[2]});
    }
    /** Whether face @p f of @p cell is on the solid's surface: a filled cell's, on the mesh's boundary or against a void cell. */
    template <typename CellIterator>
    bool
    on_surface (const CellIterator &cell, const unsigned int f) const
    {
      return fills_cell (cell) && (cell->at_boundary (f) || !fills_cell (cell->neighbor (f)));
    }
    const dealii::DoFHandler<3> &dof_handler_of () const { return dof_handler; }
    /**
     * The displacement and half-step velocity with the ghost entries of this rank's
     * cells brought up to date (what a contact on the surface reads), until
     * drop_motion_ghosts(). Collective.
     */
    void update_motion_ghosts ();
    void drop_motion_ghosts ();
    const Vector &displacement_vector () const { return u; }
    const Vector &velocity_vector () const { return v; }
    /** The lumped mass (0 at the nodes that only void cells hold). */
    const Vector &mass_vector () const { return mass; }

    time::DofView dofs () override;
    std::vector<time::PointShape> locate (const std::vector<base::Vec3> &points,
                                          std::vector<unsigned int> &n_cells) const override;

    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    double link_updates_per_step () const override { return static_cast<double> (dof_handler.n_dofs ()); }

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

  private:
    /** Reads the imposed velocities, point and surface loads and probes under `Solid`. */
    void read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                const std::string &scene_file);
    /**
     * What the partition of the mesh decides: the dofs, the operator, the vectors, the
     * lumped mass and the dofs the loads and probes act on. Collective.
     */
    void build_on_partition ();
    /** The imposed dofs' groups and inverse masses, the loads' and probes' dofs. Collective. */
    void select_dofs ();
    void compute_lumped_mass ();
    /** Refuses a `Region` that cuts a cell or fills none. Collective. */
    void check_region_follows_cells (const std::string &scene_file) const;
    /** Adds @p cell's lumped masses weighted by w_F to @p weighted (@p cell_mass: unweighted). */
    void add_weighted_masses (const dealii::FEValues<3> &values, const dealii::DoFHandler<3>::active_cell_iterator &cell,
                              const std::vector<dealii::types::global_dof_index> &cell_dofs,
                              const std::vector<double> &cell_mass, Vector &weighted) const;
    void set_initial_velocity (const base::HomogeneousMotion &motion);
    /** The nodal forces of @p load at g = 1, on this rank's faces. */
    void integrate_surface_load (SolidSurfaceLoad &load) const;
    double compute_element_time_step () const;
    /** Velocity of dof @p k of imposed group @p g at @p time. */
    double imposed_velocity (std::size_t g, std::size_t k, double time) const;
    /** The position of owned dof @p local (its node, displaced). */
    base::Vec3 dof_position (unsigned int local) const;

    /** The checkpoint's fields, one list for save and load (@p self const when saving). */
    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

    const mesh::HostMesh *host;
    base::ElasticMaterial material;
    unsigned int degree = 1;
    ElasticityOperator::Kind operator_kind = ElasticityOperator::Kind::automatic;
    std::unique_ptr<dealii::FESystem<3>> fe;
    dealii::DoFHandler<3> dof_handler;
    ElasticityOperator elasticity;
    /** The weight on the solid's energy: `Region`'s indicator times w_F; empty when neither. */
    PointWeight energy_weight () const;
    /** The cells the solid fills (`Region`); null: every cell. */
    std::shared_ptr<const mesh::Region> region;
    /** The coupling's w_F and mass floor (weight_for_coupling); empty without one. */
    PointWeight fe_weight;
    double mass_floor = 0.;
    /**
     * Displacement (with ghosts), half-step velocity and the one before the update,
     * force, internal force, lumped mass and its inverse (0 where imposed), and the
     * reaction at each imposed dof at the last step (for the trapezoidal work).
     */
    Vector u, v, previous_v, force, internal, mass, inverse_mass, last_reaction;
    std::vector<SolidImposedVelocity> imposed;
    std::vector<SolidPointLoad> point_loads;
    std::vector<SolidSurfaceLoad> surface_loads;
    std::vector<SolidProbe> probes;
    /** Rayleigh damping C = alpha M + beta K, its force (allocated only when on) and the energy it took (this rank). */
    double rayleigh_alpha = 0., rayleigh_beta = 0., damped = 0.;
    /** The acceleration of gravity (0: none), its force M g on the free dofs, and its work. */
    base::Vec3 gravity;
    time::LoadWork gravity_work;
    /** owned_components(), kept until the layout changes (the gravity's loop needs it each step). */
    const std::vector<unsigned int> &dof_components () const;
    mutable std::vector<unsigned int> component_cache;
    mutable std::size_t component_cache_layout = static_cast<std::size_t> (-1);
    Vector damping_force;
    double element_time_step = 0., kinetic = 0.;
    std::size_t repartitions = 0;
    /** The transfer of u, v and the reactions to a new partition, between before and after_repartition. */
    struct Transfer
    {
      explicit Transfer (const dealii::DoFHandler<3> &dofs) : solution (dofs) {}
      dealii::parallel::distributed::SolutionTransfer<3, Vector> solution;
      /** Ghosted copies of u, v and the last reactions, from which the cells' values are packed. */
      Vector u, v, reaction;
    };
    std::unique_ptr<Transfer> transfer;
    io::FrameSeries frames{"solid"};
  };
} // namespace spall::fem
