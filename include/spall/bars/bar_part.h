#pragma once

#include <spall/bars/bar_layout.h>
#include <spall/bars/bar_loads.h>
#include <spall/bars/beam_response.h>
#include <spall/bars/beam_section.h>
#include <spall/bars/corotational_beam.h>
#include <spall/bars/rotation.h>
#include <spall/bars/steel.h>
#include <spall/base/scene_contents.h>
#include <spall/time/part.h>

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

namespace spall::io
{
  class PvdRecord;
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
   * exchanging them. Interactions (the bond) add their forces, from each rank's DEs,
   * to interaction_forces(), which is summed over the ranks before the velocity update.
   * Energies, degrees of freedom and the fastest point are counted on rank 0 only.
   */
  class BarPart : public time::Part
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    BarPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
             const std::string &scene_file);
    ~BarPart () override;

    std::string name () const override { return "bars"; }
    double critical_time_step () const override { return element_time_step; }
    void predict_positions (double dt) override;
    void zero_forces () override;
    void add_internal_forces (double time, double dt_increment) override;
    void add_external_forces (double time, double dt_work) override;
    void update_velocities (double time_mid, double dt) override;
    void start_half_step (double dt) override;
    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    std::size_t n_dofs () const override;
    void apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const override;
    void power_iteration_start (std::vector<double> &x) const override;
    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;
    void describe (std::ostream &out) const override;
    double link_updates_per_step () const override { return static_cast<double> (elements.size ()); }
    time::FastestPoint fastest_point () const override;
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

    /**
     * Forces on the nodes from interactions, this rank's share; summed over the ranks
     * and applied at the velocity update. An interaction calls use_interaction_forces()
     * once, at set-up, so that a network alone pays no reduction.
     */
    std::vector<base::Vec3> &interaction_forces () { return coupling; }
    void use_interaction_forces ()
    {
      coupling.assign (position.size (), base::Vec3{});
      slip.assign (elements.size (), 0.);
    }
    /**
     * The largest |slip| of the bond links anchored on each element at the last step,
     * this rank's links (the output takes the maximum over the ranks); written by the
     * bond, zeroed with the forces.
     */
    std::vector<double> &bond_slips () { return slip; }

    /**
     * Ties node @p node to another part (a weld): from now on the node follows the
     * velocity that set_tied_velocity() gives it, its translational mass belongs to
     * that part (the bar no longer counts its kinetic energy and momentum), and the
     * forces on it (element_force(), element_moment(), interaction_force()) are the
     * tie's to pass on. With @p rotations the same holds for its rotation (its
     * rotational inertia is dropped). Refuses a node already held, driven, tied or
     * loaded, naming @p where.
     */
    void tie_node (std::uint32_t node, bool rotations, const std::string &where);
    /**
     * The force and moment of the elements on node @p node (identical on every rank)
     * and this rank's share of the interactions' forces on it; valid between the
     * interactions' forces and the velocity update.
     */
    const base::Vec3 &element_force (std::uint32_t node) const { return force[node]; }
    const base::Vec3 &element_moment (std::uint32_t node) const { return moment[node]; }
    base::Vec3 interaction_force (std::uint32_t node) const { return coupling.empty () ? base::Vec3{} : coupling[node]; }
    void set_tied_velocity (std::uint32_t node, const base::Vec3 &v) { velocity[node] = v; }
    void set_tied_angular_velocity (std::uint32_t node, const base::Vec3 &w) { angular_velocity[node] = w; }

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

    std::vector<base::Vec3> initial_position, position, velocity, angular_velocity, force, moment, coupling;
    std::vector<double> slip;
    std::vector<Quaternion> orientation;
    /** Lumped masses and isotropic inertias; their inverses are 0 where held. */
    std::vector<double> mass, inertia, inverse_mass, inverse_inertia;
    /** 1 where a tie carries the node's translational mass (its kinetic energy is the other part's). */
    std::vector<std::uint8_t> tied;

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
    std::unique_ptr<io::PvdRecord> pvd;
  };
} // namespace spall::bars
