#pragma once

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <spall/base/homogeneous_motion.h>
#include <spall/base/scene_contents.h>
#include <spall/fem/shell_element.h>
#include <spall/fem/shell_loads.h>
#include <spall/fem/shell_piece.h>
#include <spall/io/frame_series.h>
#include <spall/time/field_part.h>
#include <spall/time/part.h>

#include <array>
#include <map>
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
  class Meshes;
}

namespace spall::fem
{
  /**
   * The shell (subsection `Shell`, SHELLS.md A): Belytschko–Lin–Tsay quadrilaterals on
   * the scene's surface mesh "shell" (a parallel::distributed::Triangulation<2,3>), made
   * of the pieces `Shell/Piece [N]` (plates, cylinders, gmsh files), each with its
   * material and thickness. Each node has three velocities and three angular velocities
   * (a DoFHandler<2,3> of six FE_Q(1) components numbers them, spreads them over the
   * ranks and keeps their ghosts); the element is written per cell (shell_element.h),
   * its history (stresses through the thickness, hourglass resultants, thickness) kept per
   * cell. Elastic or J2 steel per piece. Lumped masses ρ t A / 4 and isotropic rotational
   * inertias with the A/9 scaling that keeps rotations off the critical step. Supports,
   * point and surface loads, gravity, mass-proportional damping (dynamic relaxation),
   * probes; the hourglass and drilling springs' energy in the history, warned of past 10 %.
   *
   * Each rank computes its owned cells and the ghost cells around its nodes, in one order
   * of the cells that every rank shares (global_cell_order.h), and keeps the history of
   * both: a node's force has the same terms in the same order for any number of ranks,
   * and no sum over ranks is needed.
   */
  class ShellPart : public time::Part
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    /** @p max_cells: the most cells the memory limit allows (scene::ProblemSizeLimit). */
    ShellPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, mesh::Meshes &meshes,
               const std::string &scene_file, double max_cells);
    ~ShellPart () override;

    std::string name () const override { return "shell"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override { return element_time_step; }
    /**
     * The element step scaled by the most any owned cell's length A / L_max (its area
     * over its longest edge, LS-DYNA's shell length) has shrunk since the start: folds
     * and crushing shorten cells, and the step with them.
     */
    double current_critical_time_step () const override;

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

    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    /** In link updates: a cell costs about four (bench/fem/shell_elements.sh, 6.5e6 cells per core-second). */
    double link_updates_per_step () const override { return 4. * static_cast<double> (n_global_cells); }

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    /** The owned dofs: reference node position and component (0–5) of each, by local index. */
    const std::vector<base::Vec3> &owned_nodes () const { return node_of; }
    const std::vector<unsigned int> &owned_components () const { return component_of; }
    /** The owned half-step velocities (and angular velocities), by local index: what a test may set at t = 0. */
    double *velocities () { return v.begin (); }
    /** Σ M v over the owned translational dofs: this rank's share of the linear momentum. */
    base::Vec3 momentum () const;
    /** This rank's elastic and hourglass energies (owned cells). */
    ShellCellEnergy stored_energy () const;

    // What a contact reads and adds to (contact::ShellSurface).
    using Vector = dealii::LinearAlgebra::distributed::Vector<double>;
    const dealii::DoFHandler<2, 3> &dof_handler_of () const { return *dof_handler; }
    const Vector &displacement_vector () const { return u; }
    const Vector &velocity_vector () const { return v; }
    const Vector &mass_vector () const { return mass; }
    /** The owned dofs, all six components of each node. */
    time::DofView dofs ();
    /** The displacement's and velocity's ghosts brought up to date. Collective. */
    void update_motion_ghosts ();
    /** The index of the state of the cell of active index @p active_index (owned, or a ghost of this rank). */
    std::size_t state_of_cell (const unsigned int active_index) const { return state_of_active.at (active_index); }
    /** The current thickness of the cell of state @p state. */
    double thickness_of_state (const std::size_t state) const { return states[state].thickness; }
    /** The largest thickness at the start of the cells at each owned dof's node, by local index. */
    std::vector<double> owned_node_thickness () const;

  private:

    /**
     * One cell the rank computes (owned or ghost), in the global order: the local
     * indices of its 24 dofs (node by node counter-clockwise, six components each), its
     * nodes' reference positions and its piece.
     */
    struct Cell
    {
      std::array<unsigned int, 24> dof;
      std::array<base::Vec3, 4> reference;
      unsigned int piece = 0, active_index = 0;
      bool owned = false;
    };

    void make_mesh (mesh::Meshes &meshes, double warping_limit, double max_cells);
    void read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                const std::string &scene_file);
    void number_cells ();
    void compute_lumped_mass ();
    /** The owned dofs of @p components at nodes in @p region. Collective (the region must hold a node). */
    ShellDofs select_dofs (const std::string &region, const ShellComponents &components, const std::string &where) const;
    void select_loads ();
    void set_initial_velocity (const base::HomogeneousMotion &motion);
    double compute_element_time_step () const;
    /** The current positions of the nodes of @p cell (reference plus displacement; ghosts up to date). */
    std::array<base::Vec3, 4> positions (const Cell &cell) const;
    /** Adds the surface loads' nodal forces at this step's factor, and their work. */
    void add_surface_loads (const time::StepTime &step);

    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

    const mesh::HostMesh *host = nullptr;
    dealii::parallel::distributed::Triangulation<2, 3> *surface = nullptr;
    std::vector<ShellPiece> pieces;
    std::unique_ptr<dealii::FESystem<2, 3>> fe;
    std::unique_ptr<dealii::DoFHandler<2, 3>> dof_handler;
    std::vector<Cell> cells;
    std::vector<ShellCellState> states;
    /** The index in `cells` and `states` of each active cell this rank computes (by active index). */
    std::map<unsigned int, std::size_t> state_of_active;
    std::size_t n_global_cells = 0;
    /** Reference node and component of each owned dof. */
    std::vector<base::Vec3> node_of;
    std::vector<unsigned int> component_of;
    /**
     * Displacement (rotations: the integral of the angular velocity), half-step velocity,
     * force (owned and ghost entries: the cells add to both, the ghosts' are dropped),
     * lumped mass and inertia, its inverse (0 where imposed), the velocity before the
     * update, the damping force and the reaction at each imposed dof at the last step.
     */
    Vector u, v, force, mass, inverse_mass, previous_v, damping_force, last_reaction;
    std::vector<ShellImposedVelocity> imposed;
    std::vector<ShellPointLoad> point_loads;
    std::vector<ShellSurfaceLoad> surface_loads;
    std::vector<ShellProbe> probes;
    base::Vec3 gravity;
    time::LoadWork gravity_work;
    double rayleigh_alpha = 0., damped = 0., plastic_work = 0.;
    double element_time_step = 0., kinetic_translational = 0., kinetic_rotational = 0.;
    /** The largest share of the hourglass springs in the stored energy seen in the history, and whether it was warned of (above 10 %). */
    mutable double largest_hourglass_share = 0.;
    mutable bool hourglass_warned = false;
    io::FrameSeries frames{"shell"};
  };
} // namespace spall::fem
