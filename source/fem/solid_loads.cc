#include <deal.II/base/parameter_handler.h>

#include <spall/base/component_list.h>
#include <spall/base/parameters.h>
#include <spall/fem/solid_loads.h>
#include <spall/mesh/region.h>

namespace spall::fem
{
  void
  SolidImposedVelocity::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", "The nodes whose position lies in this region (" +
                                                  mesh::Region::syntax () + ").");
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Imposed velocity V (0 clamps the nodes).");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier f(t) of V: " + base::TimeFunction::syntax () + ".");
    base::declare_string (prm, "Components", "x, y, z",
                          "The components imposed, a list of x, y, z; the others stay free (a roller: 'z' "
                          "along a line of nodes under a beam).");
  }

  void
  SolidImposedVelocity::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    velocity = base::get_vec3 (prm, "Velocity");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    components = base::parse_component_list (prm.get ("Components"), where + ", entry 'Components'");
    base::check_input (components[0] || components[1] || components[2],
                       where + ", entry 'Components': 'none' imposes nothing; list at least one of x, y, z");
  }
  void
  SolidPointLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", "The nodes whose position lies in this region (" +
                                                  mesh::Region::syntax () + ").");
    base::declare_vec3 (prm, "Force", {}, -1e12, 1e12, "N", "Total force F, shared equally by the nodes.");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier g(t) of F: " + base::TimeFunction::syntax () + ".");
  }

  void
  SolidPointLoad::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    force = base::get_vec3 (prm, "Force");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }

  void
  SolidSurfaceLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", "The boundary faces whose centre lies in this region (" +
                                                  mesh::Region::syntax () + ").");
    base::declare_vec3 (prm, "Traction", {}, -1e12, 1e12, "Pa", "Traction vector T on the faces.");
    base::declare_double (prm, "Pressure", 0., -1e12, 1e12, "Pa",
                          "Pressure p on the faces (positive pushes into the body), added to T.");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier g(t): " + base::TimeFunction::syntax () + ".");
  }

  void
  SolidSurfaceLoad::parse_parameters (dealii::ParameterHandler &prm, const std::string &at)
  {
    where = at;
    region = prm.get ("Region");
    traction = base::get_vec3 (prm, "Traction");
    pressure = prm.get_double ("Pressure");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }
} // namespace spall::fem
