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
    base::declare_choice (prm, "Quantity", "displacement",
                          "displacement|position|velocity|force|stress|reaction stress|strain",
                          "Mean displacement [m], mean position [m], mean velocity [m/s], "
                          "resultant force [N] or mean stress [Pa, tension positive] of the "
                          "group; 'reaction stress': the mean stress of a body whose whole "
                          "boundary is the group of imposed DEs, from their reactions over "
                          "'Volume'; 'strain': a strain gauge, (L - L0) / L0 of the distance "
                          "between the mean positions of the group and of 'Second region' "
                          "(tension positive; 'Component' is not used).");
    base::declare_string (prm, "Second region", "",
                          "Quantity 'strain': the DEs at the gauge's other end (a region, as "
                          "'Region').");
    base::declare_choice (prm, "Component", "x", "x|y|z|norm|xx|yy|zz|xy|yz|xz",
                          "Which component: x, y, z or norm of a vector; xx ... xz of the stress.");
    base::declare_double (prm, "Volume", 0., 0., 1e9, "m^3",
                          "Stress: the volume of the group, e.g. of its box; 0 takes the "
                          "volume its DEs stand for, sum 4/3 pi R^3 / compactness. Reaction "
                          "stress: the volume of the body (required).");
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
    volume = prm.get_double ("Volume");
    // Parsed once here so that value(), called at every history line, compares no strings.
    const std::string q = prm.get ("Quantity"), c = prm.get ("Component");
    quantity = q == "displacement" ? Quantity::displacement
               : q == "position"   ? Quantity::position
               : q == "velocity"   ? Quantity::velocity
               : q == "force"      ? Quantity::force
               : q == "stress"     ? Quantity::stress
               : q == "strain"     ? Quantity::strain
                                   : Quantity::reaction_stress;
    second_region_spec = prm.get ("Second region");
    base::check_input ((quantity == Quantity::strain) == !second_region_spec.empty (),
                       where + ", entry 'Second region': " +
                         (quantity == Quantity::strain ? std::string ("a 'strain' gauge needs the region of its other end")
                                                       : "only a 'strain' gauge has a second region (Quantity is '" + q +
                                                           "')"));
    const std::vector<std::string> vector_components = {"x", "y", "z", "norm"},
                                   tensor_components = {"xx", "yy", "zz", "xy", "yz", "xz"};
    const auto &allowed = is_tensor () ? tensor_components : vector_components;
    const auto found = std::find (allowed.begin (), allowed.end (), c);
    base::check_input (found != allowed.end (),
                       where + ", entry 'Component': '" + c + "' is not a component of the " + q +
                         (is_tensor () ? " (allowed: xx, yy, zz, xy, yz, xz)" : " (allowed: x, y, z, norm)"));
    base::check_input (quantity != Quantity::reaction_stress || volume > 0.,
                       where + ", entry 'Volume': a 'reaction stress' needs the volume of the body (> 0)");
    component = static_cast<unsigned int> (found - allowed.begin ());
  }

  void
  DemProbe::select (const ParticleStore &p, const mesh::HostMesh &mesh)
  {
    group = DeGroup::select (p, mesh::Region::parse (region_spec, where + ", entry 'Region'", mesh));
    base::check_input (group.size () > 0,
                       where + ": region '" + region_spec + "' holds no DE to probe");
    if (quantity == Quantity::strain)
      {
        second = DeGroup::select (p, mesh::Region::parse (second_region_spec, where + ", entry 'Second region'", mesh));
        base::check_input (second.size () > 0,
                           where + ": region '" + second_region_spec + "' (entry 'Second region') holds no DE");
        gauge_length = norm (mean_position (p, second, true) - mean_position (p, group, true));
        base::check_input (gauge_length > 0., where + ": the gauge's two regions have the same mean position: "
                                                      "their distance, the gauge length, is 0");
      }
    if (quantity == Quantity::reaction_stress)
      for (const std::uint32_t i : group.members)
        base::check_input (p.motion_group[i] >= 0, where + ": a 'reaction stress' needs DEs with an "
                                                           "imposed velocity; region '" + region_spec +
                                                             "' holds a free one");
  }

  void
  DemProbe::localize (const ParticleStore &p)
  {
    group.localize (p);
    if (quantity == Quantity::strain)
      second.localize (p);
  }

  Vec3
  DemProbe::mean_position (const ParticleStore &p, const DeGroup &g, const bool initial)
  {
    Vec3 sum;
    for (const std::uint32_t i : g.members)
      sum += initial ? p.initial_position[i] : p.position[i];
    return (1. / static_cast<double> (g.size ())) * parallel::sum (sum);
  }

  SymmetricTensor
  DemProbe::reaction_stress (const ParticleStore &p) const
  {
    std::vector<double> s (6, 0.);
    for (const std::uint32_t i : group.members)
      {
        const Vec3 &r = p.reaction[i], &x = p.position[i];
        s[0] += r.x * x.x, s[1] += r.y * x.y, s[2] += r.z * x.z;
        s[3] += 0.5 * (r.x * x.y + r.y * x.x);
        s[4] += 0.5 * (r.y * x.z + r.z * x.y);
        s[5] += 0.5 * (r.x * x.z + r.z * x.x);
      }
    parallel::sum_in_place (s);
    SymmetricTensor t;
    for (unsigned int k = 0; k < 6; ++k)
      t[k] = s[k] / volume;
    return t;
  }

  Vec3
  DemProbe::vector_value (const ParticleStore &p) const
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
    return sum;
  }

  double
  DemProbe::value (const ParticleStore &p, const CohesiveLinks &cohesive, const ContactLinks *contacts,
                   const double compactness) const
  {
    if (quantity == Quantity::stress)
      return group_stress (p, group, cohesive, contacts, compactness, volume)[component];
    if (quantity == Quantity::reaction_stress)
      return reaction_stress (p)[component];
    if (quantity == Quantity::strain)
      return (norm (mean_position (p, second, false) - mean_position (p, group, false)) - gauge_length) / gauge_length;
    const Vec3 v = vector_value (p);
    return component == 3 ? norm (v) : v[component];
  }
} // namespace spall::dem
