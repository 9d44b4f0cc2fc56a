// The supports, loads and probes of a shell (shell_loads.h).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/fem/shell_loads.h>
#include <spall/mesh/region.h>

#include <algorithm>

namespace spall::fem
{
  namespace
  {
    const std::array<std::string, 6> component_names{{"x", "y", "z", "rx", "ry", "rz"}};

    unsigned int
    component_index (const std::string &name)
    {
      return static_cast<unsigned int> (std::find (component_names.begin (), component_names.end (), name) -
                                        component_names.begin ());
    }

    void
    declare_region (dealii::ParameterHandler &prm, const std::string &what)
    {
      base::declare_string (prm, "Region", "all", "The " + what + " whose position lies in this region (" +
                                                    mesh::Region::syntax () + ").");
    }

    void
    declare_function (dealii::ParameterHandler &prm, const std::string &of)
    {
      base::declare_string (prm, "Time function", "constant", "Multiplier of " + of + ": " + base::TimeFunction::syntax () + ".");
    }
  } // namespace

  ShellComponents
  parse_shell_components (const std::string &text, const std::string &where)
  {
    ShellComponents listed{};
    if (text == "none")
      return listed;
    for (const std::string &item : dealii::Utilities::split_string_list (text, ','))
      {
        const unsigned int c = component_index (item);
        base::check_input (c < 6, where + ": '" + item + "' is not a shell component (allowed: 'none' or a list of "
                                                         "x, y, z, rx, ry, rz)");
        listed[c] = true;
      }
    return listed;
  }

  void
  ShellImposedVelocity::declare_parameters (dealii::ParameterHandler &prm)
  {
    declare_region (prm, "nodes");
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Imposed velocity V.");
    base::declare_vec3 (prm, "Angular velocity", {}, -1e7, 1e7, "rad/s", "Imposed angular velocity W.");
    declare_function (prm, "V and W");
    base::declare_string (prm, "Components", "x, y, z, rx, ry, rz",
                          "The components imposed, a list of x, y, z (velocity) and rx, ry, rz (angular velocity); "
                          "the others stay free ('x, y, z': a pin, all six: a clamp).");
  }

  void
  ShellImposedVelocity::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    velocity = base::get_vec3 (prm, "Velocity");
    angular_velocity = base::get_vec3 (prm, "Angular velocity");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    components = parse_shell_components (prm.get ("Components"), where + ", entry 'Components'");
    base::check_input (std::find (components.begin (), components.end (), true) != components.end (),
                       where + ", entry 'Components': 'none' imposes nothing; list at least one of x, y, z, rx, ry, rz");
  }

  void
  ShellPointLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    declare_region (prm, "nodes");
    base::declare_vec3 (prm, "Force", {}, -1e12, 1e12, "N", "Total force F, shared equally by the nodes.");
    base::declare_vec3 (prm, "Moment", {}, -1e12, 1e12, "N m", "Total moment M, shared equally by the nodes.");
    declare_function (prm, "F and M");
  }

  void
  ShellPointLoad::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    force = base::get_vec3 (prm, "Force");
    moment = base::get_vec3 (prm, "Moment");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }

  void
  ShellSurfaceLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    declare_region (prm, "cells (their centres)");
    base::declare_vec3 (prm, "Traction", {}, -1e12, 1e12, "Pa", "Force per unit area T, of fixed direction.");
    base::declare_double (prm, "Pressure", 0., -1e12, 1e12, "Pa",
                          "Pressure p along the current normal of each cell (positive pushes against the normal).");
    declare_function (prm, "T and p");
  }

  void
  ShellSurfaceLoad::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    traction = base::get_vec3 (prm, "Traction");
    pressure = prm.get_double ("Pressure");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }

  void
  ShellProbe::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Name", "", "Column name in history.csv (default: the subsection's name).");
    declare_region (prm, "nodes");
    base::declare_choice (prm, "Quantity", "displacement", "displacement|velocity",
                          "Mean displacement [m] (rotation [rad] for rx, ry, rz, while small) or half-step velocity "
                          "[m/s] (angular velocity [rad/s]) of the nodes.");
    base::declare_choice (prm, "Component", "x", "x|y|z|rx|ry|rz", "Which component.");
  }

  void
  ShellProbe::parse_parameters (dealii::ParameterHandler &prm, const std::string &default_name, const std::string &at)
  {
    where = at;
    name = prm.get ("Name").empty () ? default_name : prm.get ("Name");
    region = prm.get ("Region");
    of_velocity = prm.get ("Quantity") == "velocity";
    component = component_index (prm.get ("Component"));
  }
} // namespace spall::fem
