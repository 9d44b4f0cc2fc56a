#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/dem/dem_probe.h>
#include <spall/parallel/reductions.h>
#include <spall/mesh/region.h>

namespace spall::dem
{
  void
  DemProbe::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Name", "", "Column name in history.csv (default: the "
                                           "subsection name).");
    base::declare_string (prm, "Region", "all", "DEs whose centre lies in this region (see "
                                                "'Initial velocity/Region').");
    base::declare_choice (prm, "Quantity", "displacement", "displacement|velocity|force",
                          "Mean displacement [m], mean velocity [m/s] or resultant force [N] "
                          "of the group.");
    base::declare_choice (prm, "Component", "x", "x|y|z|norm", "Which component.");
  }

  void
  DemProbe::parse_parameters (dealii::ParameterHandler &prm, const std::string &place,
                              const std::string &default_name)
  {
    where = place;
    name = prm.get ("Name").empty () ? default_name : prm.get ("Name");
    for (char &c : name)
      if (c == ',' || c == '\n')
        c = '_';
    region_spec = prm.get ("Region");
    // Parsed once here so that value(), called at every history line, compares no strings.
    const std::string q = prm.get ("Quantity"), c = prm.get ("Component");
    quantity = q == "displacement" ? Quantity::displacement
                                   : (q == "velocity" ? Quantity::velocity : Quantity::force);
    component = c == "x" ? 0 : (c == "y" ? 1 : (c == "z" ? 2 : 3));
  }

  void
  DemProbe::select (const ParticleStore &p, const mesh::HostMesh &mesh)
  {
    group = DeGroup::select (p, mesh::Region::parse (region_spec, where + ", entry 'Region'", mesh));
    base::check_input (group.size () > 0,
                       where + ": region '" + region_spec + "' holds no DE to probe");
  }

  double
  DemProbe::value (const ParticleStore &p) const
  {
    Vec3 sum;
    for (const std::uint32_t i : group.members)
      {
        if (quantity == Quantity::displacement)
          sum += p.position[i] - p.initial_position[i];
        else if (quantity == Quantity::velocity)
          sum += p.velocity[i];
        else
          sum += p.force[i];
      }
    sum = parallel::sum (sum);
    if (quantity != Quantity::force)
      sum *= 1. / static_cast<double> (group.size ());
    return component == 3 ? norm (sum) : sum[component];
  }
} // namespace spall::dem
