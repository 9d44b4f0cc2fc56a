#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/fem/dof_group.h>
#include <spall/mesh/region.h>
#include <spall/parallel/reductions.h>

#include <map>

namespace spall::fem
{
  DofGroup
  DofGroup::select (const dealii::DoFHandler<3> &dof_handler, const std::string &region_spec,
                    const mesh::HostMesh &mesh, const std::string &where)
  {
    const mesh::Region region = mesh::Region::parse (region_spec, where + ", entry 'Region'", mesh);
    std::map<dealii::types::global_dof_index, dealii::Point<3>> points;
    dealii::DoFTools::map_dofs_to_support_points (dealii::MappingQ1<3> (), dof_handler, points);
    const dealii::IndexSet &owned = dof_handler.locally_owned_dofs ();
    // The component of each dof, from the cells that hold it.
    std::map<dealii::types::global_dof_index, unsigned int> component;
    std::vector<dealii::types::global_dof_index> cell_dofs (dof_handler.get_fe ().n_dofs_per_cell ());
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          cell->get_dof_indices (cell_dofs);
          for (unsigned int k = 0; k < cell_dofs.size (); ++k)
            component[cell_dofs[k]] = dof_handler.get_fe ().system_to_component_index (k).first;
        }
    DofGroup group;
    for (const auto &[dof, x] : points)
      if (owned.is_element (dof) && region.contains (base::Vec3{x[0], x[1], x[2]}))
        {
          group.dofs.push_back (dof);
          group.components.push_back (component.at (dof));
        }
    base::check_input (parallel::sum (group.dofs.size ()) > 0,
                       where + ": region '" + region_spec + "' holds no node of the solid");
    return group;
  }

} // namespace spall::fem
