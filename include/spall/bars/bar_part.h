#pragma once

#include <spall/bars/bar_layout.h>
#include <spall/bars/bar_loads.h>
#include <spall/bars/beam_response.h>
#include <spall/bars/beam_section.h>
#include <spall/bars/corotational_beam.h>
#include <spall/bars/rotation.h>
#include <spall/bars/steel.h>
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
   * Under MPI every rank holds and advances the whole network, identically: bars are
   * few against the DEs (Meppen: 30,180 beams for 305,071 DEs), so this costs less than
   * exchanging them. Its points are `replicated` (time::PointView): the elements' forces
   * and the loads are the same on every rank, while the interactions (the bond) add
   * each rank's share of theirs to the view's shared forces, exact sums that
   * finish_forces sums over the ranks, so that the network moves the same for any
   * number of ranks. Energies, degrees of freedom and the fastest point are counted on rank 0 only.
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
    /** Velocity @p v plus the rigid rotation @p w about @p centre, on the free nodes. */
    void set_initial_velocity (const base::Vec3 &v, const base::Vec3 &w, const base::Vec3 &centre);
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
    base::Vec3 imposed_velocity (const BarImposedVelocity &motion, double time) const
    {
      return motion.function.value (time) * motion.velocity;
    }
    double probe_value (const BarProbe &probe) const;
    /** Whether node @p i's translation (rotation) is another part's (PointView::slaved). */
    bool translation_slaved (std::size_t i) const { return slaved[i] & time::PointView::translation; }
    bool rotation_slaved (std::size_t i) const { return slaved[i] & time::PointView::rotation; }

    /** The checkpoint's fields, one list for save and load (@p self const when saving). */
    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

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
     * The forces on the nodes: the elements' and loads', the same on every rank, and
     * after finish_forces the interactions' too, whose shares each rank adds to
     * `shared_force` and `shared_moment` (exact sums, summed over the ranks: the same
     * totals for any number of ranks).
     */
    std::vector<base::Vec3> force, moment;
    std::vector<base::ExactVec3> shared_force, shared_moment;
    /** An interaction adds forces to the nodes (receive_point_forces): the shares exist. */
    bool receiving = false;
    std::vector<Quaternion> orientation;
    /** Lumped masses and isotropic inertias; their inverses are 0 where held. */
    std::vector<double> mass, inertia, inverse_mass, inverse_inertia;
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
