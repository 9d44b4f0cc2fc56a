#include <deal.II/base/parameter_handler.h>

#include <spall/base/parameters.h>
#include <spall/fem/solid_probe.h>
#include <spall/mesh/region.h>

namespace spall::fem
{
  void
  SolidProbe::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Name", "", "Column name in history.csv (default: the subsection's name).");
    base::declare_string (prm, "Region", "all", "The nodes whose position lies in this region (" +
                                                  mesh::Region::syntax () + ").");
    base::declare_choice (prm, "Quantity", "displacement", "displacement|velocity",
                          "Mean displacement [m] or half-step velocity [m/s] of the nodes.");
    base::declare_choice (prm, "Component", "x", "x|y|z", "Which component.");
  }

  void
  SolidProbe::parse_parameters (dealii::ParameterHandler &prm, const std::string &default_name)
  {
    name = prm.get ("Name").empty () ? default_name : prm.get ("Name");
    region = prm.get ("Region");
    of_velocity = prm.get ("Quantity") == "velocity";
    component = static_cast<unsigned int> (prm.get ("Component")[0] - 'x');
  }

  void
  SolidProbe::select (const dealii::DoFHandler<3> &dofs, const mesh::HostMesh &mesh, const std::string &at)
  {
    where = at;
    group = {};
    const DofGroup all = DofGroup::select (dofs, region, mesh, where);
    for (std::size_t k = 0; k < all.dofs.size (); ++k)
      if (all.components[k] == component)
        {
          group.dofs.push_back (all.dofs[k]);
          group.components.push_back (component);
        }
  }

  std::pair<double, double>
  SolidProbe::local_sum (const Vector &u, const Vector &v) const
  {
    const Vector &field = of_velocity ? v : u;
    double sum = 0.;
    for (const auto dof : group.dofs)
      sum += field[dof];
    return {sum, static_cast<double> (group.dofs.size ())};
  }
} // namespace spall::fem
