#pragma once

#include <spall/base/time_function.h>
#include <spall/dem/de_group.h>
#include <spall/dem/particle_store.h>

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
    Vec3 velocity, angular_velocity, centre;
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
    double work = 0.;
  };

  /**
   * Subsection `Imposed velocity` (repeatable: `Imposed velocity 2`, ...): DEs whose
   * velocity is (V + L (x0 - c)) f(t), with x0 the DE's initial centre, and whose
   * rotation is blocked; V = 0, L = 0 fixes them. The gradient L imposes an affine
   * displacement field on the group (a homogeneous strain, for virtual material tests).
   * The reaction force (what the supports must push) is recorded for probes and its
   * work for the ledger.
   */
  struct ImposedMotion
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);
    void select (ParticleStore &particles, const mesh::HostMesh &mesh, int group_index);
    /**
     * Records the reactions at the current forces in particles.reaction; adds their
     * work if dt_work > 0. total_reaction is this rank's share.
     */
    void add_reactions (ParticleStore &particles, double time, double dt_work);
    Vec3 velocity_at (double time, const Vec3 &initial_position) const
    {
      const Vec3 d = initial_position - gradient_origin;
      const Vec3 v = velocity + d.x * gradient_columns[0] + d.y * gradient_columns[1] + d.z * gradient_columns[2];
      return function.value (time) * v;
    }

    std::string name, region_spec, where;
    Vec3 velocity, gradient_origin;
    /** Columns of L: gradient_columns[j][i] = dv_i / dx_j. */
    Vec3 gradient_columns[3];
    base::TimeFunction function;
    DeGroup group;
    Vec3 total_reaction;
    double work = 0.;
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
    Vec3 previous_per_de;
    double work = 0.;
  };
} // namespace spall::dem
