#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/dem/dem_probe.h>
#include <spall/parallel/reductions.h>
#include <spall/mesh/region.h>

#include <algorithm>

namespace spall::dem
{
  void
  DemProbe::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Name", "", "Column name in history.csv (default: the "
                                           "subsection name).");
    base::declare_string (prm, "Region", "all", "DEs whose centre lies in this region (see "
                                                "'Initial velocity/Region').");
    base::declare_choice (prm, "Quantity", "displacement", "displacement|position|velocity|force|stress",
                          "Mean displacement [m], mean position [m], mean velocity [m/s], "
                          "resultant force [N] or mean stress [Pa, tension positive] of the "
                          "group.");
    base::declare_choice (prm, "Component", "x", "x|y|z|norm|xx|yy|zz|xy|yz|xz",
                          "Which component: x, y, z or norm of a vector; xx ... xz of the stress.");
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
               : q == "position"   ? Quantity::position
               : q == "velocity"   ? Quantity::velocity
               : q == "force"      ? Quantity::force
                                   : Quantity::stress;
    const std::vector<std::string> vector_components = {"x", "y", "z", "norm"},
                                   tensor_components = {"xx", "yy", "zz", "xy", "yz", "xz"};
    const auto &allowed = quantity == Quantity::stress ? tensor_components : vector_components;
    const auto found = std::find (allowed.begin (), allowed.end (), c);
    base::check_input (found != allowed.end (),
                       where + ", entry 'Component': '" + c + "' is not a component of the " + q +
                         (quantity == Quantity::stress ? " (allowed: xx, yy, zz, xy, yz, xz)"
                                                       : " (allowed: x, y, z, norm)"));
    component = static_cast<unsigned int> (found - allowed.begin ());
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
        else if (quantity == Quantity::position)
          sum += p.position[i];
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
