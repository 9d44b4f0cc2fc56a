#pragma once

#include <spall/base/homogeneous_motion.h>
#include <spall/base/time_function.h>
#include <spall/dem/de_group.h>
#include <spall/dem/particle_store.h>
#include <spall/time/imposed_reaction.h>
#include <spall/time/load_work.h>
#include <spall/time/step_time.h>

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
   * Loads and imposed motions on DE groups. Each reads its own subsection (under `DEM`)
   * and integrates its own external work with the trapezoidal rule
   * ½ (F^n + F^{n+1})·(x^{n+1} − x^n) that matches the energy ledger.
   */

  /** Subsection `Initial velocity`: rigid motion V + w × (x − c) plus random noise. */
  struct InitialVelocity
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where,
                           const mesh::HostMesh &mesh);
    void apply (ParticleStore &particles) const;

    std::string region = "all";
    base::HomogeneousMotion motion;
    double random_amplitude = 0.;
    unsigned int seed = 1;
    const mesh::HostMesh *mesh = nullptr;
  };

  /** Subsection `Gravity`: a uniform acceleration of every DE. */
  struct Gravity
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm);
    void add_forces (ParticleStore &particles, double dt_work);

    Vec3 acceleration{0., 0., -9.81};
    time::LoadWork work;
  };

  /**
   * Subsection `Imposed velocity` (repeatable: `Imposed velocity 2`, ...): DEs whose
   * velocity is (V + L (x0 - c)) f(t), with x0 the DE's initial centre, and whose
   * rotation is blocked; V = 0, L = 0 fixes them. The gradient L imposes an affine
   * displacement field on the group (a homogeneous strain, for virtual material tests).
   * The reaction force (what the supports must push) is recorded for probes and its
   * work for the ledger.
   *
   * `Free components` turns the group into a rigid platen along them: there the DEs
   * share one velocity, driven by the force of the rest of the assembly on them plus
   * an applied force P g(t) (force control, as in a mixed test that holds a shear force
   * while it pulls), with the group's mass; V f(0) gives its initial value. The other
   * components stay imposed, so the platen does not rotate.
   *
   * `Rotations = free` imposes the translations only: each DE of the group turns under
   * its moment, as a pin or a roller (a support that blocked the spins would clamp a
   * beam's end in part).
   */
  struct ImposedMotion
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
    void select (ParticleStore &particles, const mesh::HostMesh &mesh, int group_index);
    /**
     * Sets the velocities of the group's DEs for step.middle(), and blocks their spins
     * unless `Rotations = free`; a platen's free components first advance by the force
     * on the group. Collective.
     */
    void constrain (ParticleStore &particles, const time::StepTime &step);
    /**
     * Once the velocities are final: each DE's reaction (ParticleStore::reaction) from
     * its velocity @p before the update and the force on it, their sum and their work
     * over the step.
     */
    void record_reactions (ParticleStore &particles, const std::vector<Vec3> &before,
                           const std::vector<Vec3> &spin_before, const time::StepTime &step);
    Vec3 velocity_at (double time, const Vec3 &initial_position) const
    {
      const Vec3 d = initial_position - gradient_origin;
      Vec3 v = function.value (time) *
               (velocity + d.x * gradient_columns[0] + d.y * gradient_columns[1] + d.z * gradient_columns[2]);
      for (unsigned int c = 0; c < 3; ++c)
        if (free[c])
          v[c] = free_velocity[c];
      return v;
    }
    bool has_free_component () const { return free[0] || free[1] || free[2]; }
    /** The DEs' spins are imposed (to zero) unless `Rotations = free`. */
    bool blocks_rotations () const { return !rotations_free; }

    std::string name, region_spec, where;
    Vec3 velocity, gradient_origin;
    /** Columns of L: gradient_columns[j][i] = dv_i / dx_j. */
    Vec3 gradient_columns[3];
    base::TimeFunction function;
    /** The free components, the applied force P g(t) on them and their velocity (half step). */
    bool free[3] = {false, false, false};
    Vec3 applied_force, free_velocity;
    base::TimeFunction force_function;
    bool rotations_free = false;
    DeGroup group;
    /** The reaction of this rank's DEs and its work. */
    time::ReactionRecord reaction;

  private:
    /** Advances the velocity of the free components over @p dt from the forces at @p time. Collective. */
    void advance_free_velocity (const ParticleStore &particles, double time, double dt);
  };

  /** Subsection `Point load` (repeatable): a total force F f(t) shared by a group. */
  struct PointLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
    void select (const ParticleStore &particles, const mesh::HostMesh &mesh);
    void add_forces (ParticleStore &particles, double time, double dt_work);

    std::string name, region_spec, where;
    Vec3 force;
    base::TimeFunction function;
    DeGroup group;
    time::LoadWork work;
  };
} // namespace spall::dem
