#pragma once

#include <spall/base/time_function.h>
#include <spall/base/vec3.h>
#include <spall/fem/dof_group.h>
#include <spall/time/imposed_reaction.h>
#include <spall/time/load_work.h>

#include <array>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::fem
{
  /**
   * Subsection `Solid/Imposed velocity [N]`: the dofs of a region move at V f(t) (V = 0
   * clamps them). Their reaction (what the support must push) is recorded, and its work.
   */
  struct SolidImposedVelocity
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    double velocity_at (const unsigned int component, const double time) const
    {
      return function.value (time) * velocity[component];
    }

    std::string name, region, where;
    base::Vec3 velocity;
    base::TimeFunction function;
    /** Which components are imposed (entry 'Components'). */
    std::array<bool, 3> components{{true, true, true}};
    /** This rank's dofs of those components in the region (chosen anew after a repartition). */
    DofGroup group;
    /** The reaction of this rank's dofs and its work. */
    time::ReactionRecord reaction;
  };

  /**
   * Subsection `Solid/Point load [N]`: a total force F g(t) shared equally by the nodes
   * of a region, per component (a load at a point when the region holds one node).
   * Its work is integrated with the trapezoidal rule, as the DEM's.
   */
  struct SolidPointLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region, where;
    base::Vec3 force;
    base::TimeFunction function;
    DofGroup group;
    /** Nodes of the group per component, over the ranks (each shares F_c / count). */
    double count[3] = {0., 0., 0.};
    /** Its work on this rank's dofs. */
    time::LoadWork work;
  };

  /**
   * Subsection `Solid/Surface load [N]`: a traction T g(t) [Pa], or a pressure p g(t)
   * (t = -p n, pushing into the body), on the boundary faces whose centre lies in a
   * region. The consistent nodal forces ∫ t phi_i dA are integrated once on the
   * reference configuration (small strains) and scaled by g(t) each step.
   */
  struct SolidSurfaceLoad
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where);

    std::string name, region, where;
    base::Vec3 traction;
    double pressure = 0.;
    base::TimeFunction function;
    /** The owned dofs loaded and their nodal forces at g = 1. */
    std::vector<dealii::types::global_dof_index> dofs;
    std::vector<double> nodal_force;
    /** Its work on this rank's dofs. */
    time::LoadWork work;
  };
} // namespace spall::fem
