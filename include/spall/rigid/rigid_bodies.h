#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/scene_contents.h>
#include <spall/base/time_function.h>
#include <spall/io/frame_series.h>
#include <spall/rigid/body_shape.h>
#include <spall/rigid/free_rotation.h>
#include <spall/time/imposed_reaction.h>
#include <spall/time/load_work.h>
#include <spall/time/point_part.h>

#include <array>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::rigid
{
  /** What one `Rigid body` subsection says, besides its state: shape, mass, loads and imposed motion. */
  struct RigidBody
  {
    /** Its subsection, "Rigid body 2": its name in the history, the summary and a `Contact`'s `Parts`. */
    std::string name;
    BodyShape shape;
    double mass = 0.;
    /** The principal moments of inertia about the centre of mass, along the body's axes. */
    Vec3 moments;
    Vec3 gravity;
    /** The translation components that follow `imposed_velocity` f(t), a support or a platen. */
    std::array<bool, 3> imposed{};
    Vec3 imposed_velocity;
    base::TimeFunction function;
    /** Whether the rotation is held at the initial angular velocity (`Rotation = imposed`). */
    bool rotation_imposed = false;
    Vec3 imposed_spin;

    time::LoadWork gravity_work;
    time::ReactionRecord reaction;
    Vec3 last_reaction, last_reaction_moment;
    /** ∫ F dt of the interactions' forces (the contacts') since t = 0. */
    Vec3 impulse;
    /** Its material's elastic constants, for the Hertz contact of two bodies. */
    double youngs_modulus = 210e9, poisson_ratio = 0.3;
    /** Whether its translation is held whole (every component imposed). */
    bool held () const { return imposed[0] && imposed[1] && imposed[2]; }
  };

  /**
   * The rigid bodies of a scene (subsections `Rigid body [N]`): projectiles, falling
   * masses, supports, platens. Each has a shape (BodyShape: sphere, box, cylinder with a
   * flat, hemispherical or ogive nose), a mass and principal moments given or computed
   * from the shape and a density, an initial velocity and spin, gravity, and moves
   * freely in 6 DOF or with some of its translation imposed and its rotation held.
   *
   * The step is the leapfrog of every part on the centre of mass and on the angular
   * momentum in space L (MODEL §1): v^{n+1/2} = v^{n−1/2} + dt F/m, L^{n+1/2} =
   * L^{n−1/2} + dt T, x^{n+1} = x^n + dt v^{n+1/2}, and the orientation (a quaternion,
   * body to space) advanced by the torque-free flow under L^{n+1/2}
   * (advance_free_rotation: exact for a symmetric body, L conserved to round-off for any).
   * Without torque the spin is thus exact for every body of revolution and for spheres,
   * which the per-point ω update of the DEs and the bar nodes is not meant to be.
   *
   * Every rank holds every body: the interactions add their forces and moments (about
   * the centre of mass) on this rank's side of the contact to the exact sums of the view
   * (`shared_force`, `shared_moment`), finish_forces sums them over the ranks, and each
   * rank advances the same bodies with the same totals, bit for bit for any number of
   * ranks. Rank 0 counts their energies, reactions and impulses.
   *
   * No stiffness of its own: it sets no time step (the contacts do) and has no degree
   * of freedom in the power iteration.
   */
  class RigidBodies : public time::PointPart
  {
  public:
    static void declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents);
    RigidBodies (dealii::ParameterHandler &prm, const base::SceneContents &contents, const std::string &scene_file);

    std::string name () const override { return "rigid"; }
    void describe (std::ostream &out) const override;
    double critical_time_step () const override;

    void predict_positions (double dt) override;
    void zero_forces () override;
    void add_internal_forces (const time::StepTime &) override {}
    void add_external_forces (const time::StepTime &step) override;
    void finish_forces () override;
    void update_velocities (double dt) override;
    void constrain_velocities (const time::StepTime &step) override;
    void close_step (const time::StepTime &step) override;
    void start_half_step (double dt) override;

    void add_energies (time::EnergyLedger &ledger) const override;
    bool state_is_finite () const override;
    time::FastestPoint fastest_point () const override;

    time::PointView points () override;
    void power_displacements (const std::vector<double> &x, std::vector<base::Vec3> &displacement,
                              std::vector<base::Vec3> &rotation) const override;
    void add_power_forces (const std::vector<base::Vec3> &, const std::vector<base::Vec3> &,
                           std::vector<double> &) const override {}

    /** The bodies' surfaces, triangulated, with their velocity (rank 0 writes them: every rank has them). */
    void write_output (const std::string &directory, unsigned int index, double time) override;
    std::vector<std::string> history_columns () const override;
    void add_history_values (std::vector<double> &values) const override;
    void add_summary (io::JsonObject &summary) const override;

    void save_state (io::ArchiveWriter &out) const override;
    void load_state (io::ArchiveReader &in, const std::string &output_directory) override;

    std::size_t size () const { return bodies.size (); }
    const RigidBody &body (const std::size_t b) const { return bodies[b]; }
    /** The body named @p subsection ("Rigid body 2"), or size() if there is none. */
    std::size_t find (const std::string &subsection) const;
    const Vec3 &position (const std::size_t b) const { return centre[b]; }
    const Vec3 &velocity (const std::size_t b) const { return velocities[b]; }
    const Vec3 &angular_velocity (const std::size_t b) const { return spin[b]; }
    const Vec3 &angular_momentum (const std::size_t b) const { return momentum[b]; }
    const Quaternion &orientation (const std::size_t b) const { return attitude[b]; }
    /** The force of the interactions on body @p b at the last step (every rank). */
    Vec3 interaction_force (const std::size_t b) const { return shared_force[b].value (); }

  private:
    void read_body (dealii::ParameterHandler &prm, const std::string &name, const std::string &where,
                    const std::string &scene_file);
    /** Sets the body's velocity components that its imposed motion fixes, for time @p t. */
    void impose (std::size_t b, double t);
    /** The angular momentum of body @p b spinning at @p omega. */
    Vec3 momentum_of_spin (std::size_t b, const Vec3 &omega) const;
    bool on_root () const { return root; }

    template <typename Self, typename Archive>
    static void transfer_state (Self &self, Archive &archive);

    bool root = true;
    std::vector<RigidBody> bodies;
    // The state, one entry per body (the view's arrays).
    std::vector<unsigned int> owner;
    std::vector<Vec3> initial_centre, centre, velocities, previous_velocity, spin, momentum, previous_momentum;
    std::vector<Quaternion> attitude;
    std::vector<Vec3> force, moment;
    std::vector<base::ExactVec3> shared_force, shared_moment;
    std::vector<double> mass, inverse_mass;
    double kinetic_translational = 0., kinetic_rotational = 0.;
    io::FrameSeries frames{"rigid_bodies"};
  };
} // namespace spall::rigid
