#pragma once

#include <spall/fem/dof_group.h>
#include <spall/fem/elasticity_operator.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::fem
{
  /**
   * Subsection `Solid/Probe [N]`: one history column, the mean displacement or
   * (half-step) velocity along x, y or z of the solid's nodes in a region, over the
   * ranks. A region around one node gives the displacement at a point.
   */
  struct SolidProbe
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &default_name);
    /** Selects the probe's dofs (those of its component in its region). Collective. */
    void select (const dealii::DoFHandler<3> &dofs, const mesh::HostMesh &mesh, const std::string &where);
    /** This rank's sum and count, to be reduced by the caller. */
    std::pair<double, double> local_sum (const Vector &u, const Vector &v) const;

    std::string name, region, where;
    bool of_velocity = false;
    unsigned int component = 0;
    DofGroup group;
  };
} // namespace spall::fem
