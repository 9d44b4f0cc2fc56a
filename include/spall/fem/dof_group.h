#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>

#include <spall/base/time_function.h>
#include <spall/base/vec3.h>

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

namespace spall::fem
{
  /**
   * The locally owned degrees of freedom of the FE solid whose support points lie in a
   * region, with their vector component (0, 1, 2). Imposed velocities and probes act on
   * such groups, as the DEM's act on DE groups.
   */
  struct DofGroup
  {
    std::vector<dealii::types::global_dof_index> dofs;
    std::vector<unsigned int> components;

    /** Selects the owned dofs of @p dof_handler with support point in @p region_spec. Collective. */
    static DofGroup select (const dealii::DoFHandler<3> &dof_handler, const std::string &region_spec,
                            const mesh::HostMesh &mesh, const std::string &where);
  };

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

    std::string name, region;
    base::Vec3 velocity;
    base::TimeFunction function;
    DofGroup group;
    /** This rank's share of the reaction, and the work of the reactions so far (this rank). */
    base::Vec3 reaction;
    /** Power of the reactions at the last step, for the trapezoidal work. */
    double work = 0., last_power = 0.;
  };
} // namespace spall::fem
