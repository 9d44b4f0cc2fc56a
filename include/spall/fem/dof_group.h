#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/dofs/dof_handler.h>

#include <spall/base/vec3.h>

#include <array>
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
    /** Drops the dofs of the components not in @p keep. */
    void
    keep_components (const std::array<bool, 3> &keep)
    {
      std::size_t kept = 0;
      for (std::size_t k = 0; k < dofs.size (); ++k)
        if (keep[components[k]])
          {
            dofs[kept] = dofs[k];
            components[kept++] = components[k];
          }
      dofs.resize (kept);
      components.resize (kept);
    }
  };

} // namespace spall::fem
