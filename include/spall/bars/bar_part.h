#pragma once

#include <spall/bars/bar_layout.h>
#include <spall/bars/bar_loads.h>
#include <spall/bars/beam_response.h>
#include <spall/bars/beam_section.h>
#include <spall/bars/corotational_beam.h>
#include <spall/bars/network_distribution.h>
#include <spall/bars/rotation.h>
#include <spall/bars/steel.h>
#include <spall/base/homogeneous_motion.h>
#include <spall/base/scene_contents.h>
#include <spall/io/frame_series.h>
#include <spall/time/point_part.h>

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
}

namespace spall::bars
{
  /** The kind of bar an element belongs to: its section and steel. */
  struct BarKind
  {
    CircularSection section;
    Steel steel;
  };

  /**
   * The bar network (subsection `Bars`, MODEL §3): rebars and stirrups as 3D
   * co-rotational Euler–Bernoulli beams with fibre sections of elasto-plastic steel,
   * lumped masses (half an element's at each node) and a lumped isotropic rotational
   * inertia (half an element's polar rho J l at each node, so that the rotation of a
   * node needs no gyroscopic term). Node orientations are quaternions advanced by
   * exp(dt omega). Its critical step is the smallest over the elements of 2 / omega_e
   * of the element with its lumped masses (an upper bound of the network's frequency).
   *
   * Under MPI the network is shared out like the DEs (NetworkDistribution): each rank
   * integrates the nodes in its cells, computes the elements at them and holds copies of
   * the nodes next to them and of those its bond links read, refreshed from their owners
   * once per step (before the elements' forces). The interactions add their forces at
   * any node this rank holds to the view's `shared_force`, exact sums that
   * finish_forces brings to the nodes' owners: the same totals, and the same motion, for
   * any number of ranks, with messages only between ranks that share nodes. The arrays
   * stay whole on every rank (their entries current where NetworkDistribution says), so
   * that ids index them everywhere.
   * A node another part carries (a tie: PointView::slaved) is neither integrated nor
   * counted here.
   */
  class BarPart : public time::PointPart
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    BarPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
             const std::string &scene_file);
    ~BarPart () override;

    std::string name () const override { return "bars"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override { return element_time_step; }

    void predict_positions (double dt) override;
    void zero_forces () override;
    void add_internal_forces (const time::StepTime &step) override;
    void add_external_forces (const time::StepTime &step) override;
    void finish_forces () override;
    void update_velocities (double dt) override;
    void constrain_velocities (const time::StepTime &step) override;
    void close_step (const time::StepTime &step) override;
    void start_half_step (double dt) override;
    /** The nodes change owners with the cells: the new owners take their states over. Collective. */
    void after_repartition () override;

    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    time::FastestPoint fastest_point () const override;

    std::size_t n_dofs () const override;
    void apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;
    void power_displacements (const std::vector<double> &x, std::vector<base::Vec3> &displacement,
                              std::vector<base::Vec3> &rotation) const override;
    void add_power_forces (const std::vector<base::Vec3> &force, const std::vector<base::Vec3> &moment,
                           std::vector<double> &y) const override;

    time::PointView points () override;
    void receive_point_forces () override;
    /**
     * The nodes that this rank's interactions read (the bond: its links' elements and
     * their neighbours): held here, current at every force phase, from now on (until the
     * next call). Collective.
     */
    void read_nodes (std::vector<std::uint32_t> nodes);
    const NetworkDistribution &distribution () const { return shares; }

    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    double link_updates_per_step () const override { return static_cast<double> (elements.size ()); }

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    std::size_t n_nodes () const { return position.size (); }
    std::size_t n_elements () const { return elements.size (); }
    const std::vector<base::Vec3> &positions () const { return position; }
    const std::vector<base::Vec3> &velocities () const { return velocity; }
    const std::vector<double> &masses () const { return mass; }
    const std::vector<std::array<std::uint32_t, 2>> &element_nodes () const { return elements; }
    /** The name of bar @p bar: its subsection, or the generator's name for it. */
    const std::string &bar_name (std::size_t bar) const { return bar_names[bar]; }
    /** The bar (polyline of the layout, in file order) of each element. */
    const std::vector<std::uint32_t> &element_bars () const { return element_bar; }
    /**
     * The previous and next elements of the same bar (no_element at its ends): where a
     * bond hands its normal spring over when a DE slips past a node.
     */
    const std::vector<std::array<std::uint32_t, 2>> &element_neighbours () const { return neighbours; }
    static constexpr std::uint32_t no_element = 0xFFFFFFFFu;
    /** The diameter of element @p e's bar. */
    double element_diameter (std::size_t e) const { return kinds[element_kind[e]].section.diameter; }
    /** Axial force of element @p e at the last force evaluation [N]. */
    double axial_force (std::size_t e) const { return last_response[e].axial; }

  private:
    void read_layout (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                      const std::string &scene_file);
    void read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                const mesh::HostMesh &mesh, const std::string &scene_file);
    void compute_masses ();
    /** @p motion on the free nodes (their spin its rotation). */
    void set_initial_velocity (const base::HomogeneousMotion &motion);
    double compute_element_time_step () const;
    /**
     * Element @p e's deformation, response and nodal forces at positions @p x and
     * orientations @p q, from its fibres' states at the start of the step; the
     * advanced states go to @p advanced unless it is null (a trial).
     */
    BeamNodalForces element_forces (std::size_t e, const std::vector<base::Vec3> &x, const std::vector<Quaternion> &q,
                                    BeamDeformation &deformation, BeamResponse &response, FibreState *advanced) const;
    /** Adds the elements' forces to the nodes; commits the fibres and the work when @p commit. */
    void add_element_forces (bool commit);
    /** The nodes' owners by the host cells of their reference positions, and the shares they make. Collective. */
    void distribute ();
    /** Copies the owners' positions, orientations and velocities into the held nodes. Collective. */
    void refresh_copies ();
    /** Gives the nodes and elements new here under @p before's shares their states from their former owners. */
    void take_over (const NetworkDistribution &before);
    base::Vec3 imposed_velocity (const BarImposedVelocity &motion, double time) const
    {
      return motion.function.value (time) * motion.velocity;
    }
    double probe_value (const BarProbe &probe) const;
    /** The fibres of element @p e (n_section_points sections of its kind's). */
    std::size_t n_fibres (const std::size_t e) const
    {
      return n_section_points * kinds[element_kind[e]].section.fibres.size ();
    }
    /** Whether node @p i's translation (rotation) is another part's (PointView::slaved). */
    bool translation_slaved (std::size_t i) const { return slaved[i] & time::PointView::translation; }
    bool rotation_slaved (std::size_t i) const { return slaved[i] & time::PointView::rotation; }

    /** The checkpoint's fields, one list for save and load (@p self const when saving). */
    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

    const mesh::HostMesh &host;
    NetworkDistribution shares;
    /** The nodes this rank's interactions read (read_nodes). */
    std::vector<std::uint32_t> interaction_nodes;
    std::vector<BarKind> kinds;
    std::vector<std::array<std::uint32_t, 2>> elements;
    std::vector<std::uint32_t> element_kind, element_bar;
    std::vector<std::string> bar_names;
    std::vector<std::array<std::uint32_t, 2>> neighbours;
    std::vector<BeamReference> references;
    /** n_section_points × fibres per section per element. */
    std::vector<FibreState> fibres;
    std::vector<std::size_t> fibre_offset;
    /** Last response and deformation of each element, for the trapezoidal internal work. */
    std::vector<BeamResponse> last_response;
    std::vector<BeamDeformation> last_deformation;

    std::vector<base::Vec3> initial_position, position, velocity, angular_velocity;
    /** The nodes' velocities before the update of this step, for close_step. */
    std::vector<base::Vec3> previous_velocity, previous_angular_velocity;
    /**
     * The forces on the nodes: the elements' and loads', and after finish_forces the
     * interactions' too, whose shares each rank adds to `shared_force` and
     * `shared_moment` at the nodes it holds (exact sums, brought to the owners: the same
     * totals for any number of ranks).
     */
    std::vector<base::Vec3> force, moment;
    std::vector<base::ExactVec3> shared_force, shared_moment;
    /** An interaction adds forces to the nodes (receive_point_forces): the shares exist. */
    bool receiving = false;
    std::vector<Quaternion> orientation;
    /** Lumped masses and isotropic inertias; their inverses are 0 where held. */
    std::vector<double> mass, inertia, inverse_mass, inverse_inertia;
    /** Each node's imposed-motion reaction at the last step (for the trapezoidal work). */
    std::vector<base::Vec3> last_reaction;
    /** PointView::slaved: what of each node another part carries. */
    std::vector<std::uint8_t> slaved;

    std::vector<BarImposedVelocity> imposed;
    std::vector<BarPointLoad> point_loads;
    std::vector<BarProbe> probes;
    /** Mass-proportional damping alpha [1/s] and the energy it took. */
    double mass_damping = 0., damped = 0.;
    /** Work of the internal forces (elastic energy + what plasticity and rupture took). */
    double internal_work = 0.;
    double element_time_step = 0., kinetic_translational = 0., kinetic_rotational = 0.;
    /** Mutable scratch of the power iteration (no allocation per call). */
    mutable std::vector<base::Vec3> scratch_x, scratch_f, scratch_m, scratch_f0, scratch_m0;
    mutable std::vector<Quaternion> scratch_q;
    mutable std::vector<FibreState> scratch_fibres;
    io::FrameSeries frames{"bars"};
  };
} // namespace spall::bars
