#include <deal.II/base/parameter_handler.h>

#include <spall/bars/bar_loads.h>
#include <spall/base/parameters.h>
#include <spall/mesh/region.h>

namespace spall::bars
{
  namespace
  {
    void
    declare_region_and_function (dealii::ParameterHandler &prm, const std::string &of)
    {
      base::declare_string (prm, "Region", "all",
                            "The bar nodes whose position lies in this region (" + mesh::Region::syntax () + ").");
      base::declare_string (prm, "Time function", "constant",
                            "Multiplier of " + of + ": " + base::TimeFunction::syntax () + ".");
    }
  } // namespace

  void
  BarImposedVelocity::declare_parameters (dealii::ParameterHandler &prm)
  {
    declare_region_and_function (prm, "V");
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Imposed velocity V (0 holds the nodes).");
    base::declare_choice (prm, "Rotations", "free", "free|held", "Whether the nodes' rotations are held too.");
  }

  void
  BarImposedVelocity::parse_parameters (const dealii::ParameterHandler &prm, const std::string &where)
  {
    region = prm.get ("Region");
    velocity = base::get_vec3 (prm, "Velocity");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    hold_rotations = prm.get ("Rotations") == "held";
  }

  void
  BarPointLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    declare_region_and_function (prm, "F and C");
    base::declare_vec3 (prm, "Force", {}, -1e12, 1e12, "N", "Total force F, shared equally by the nodes.");
    base::declare_vec3 (prm, "Moment", {}, -1e12, 1e12, "N m", "Total moment C (fixed axes), shared equally.");
  }

  void
  BarPointLoad::parse_parameters (const dealii::ParameterHandler &prm, const std::string &where)
  {
    region = prm.get ("Region");
    force = base::get_vec3 (prm, "Force");
    moment = base::get_vec3 (prm, "Moment");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }

  void
  BarProbe::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Name", "", "Column name in history.csv (default: the subsection's name).");
    base::declare_vec3 (prm, "Point", {}, -1e4, 1e4, "m", "The probe reads the node or element nearest to it.");
    base::declare_choice (prm, "Quantity", "displacement", "displacement|rotation|axial force|axial strain",
                          "Displacement [m] or rotation vector [rad] of the node, or axial force [N] or "
                          "strain of the element's axis.");
    base::declare_choice (prm, "Component", "x", "x|y|z", "Component of a displacement or rotation.");
  }

  void
  BarProbe::parse_parameters (const dealii::ParameterHandler &prm, const std::string &default_name)
  {
    name = prm.get ("Name").empty () ? default_name : prm.get ("Name");
    point = base::get_vec3 (prm, "Point");
    const std::string q = prm.get ("Quantity");
    quantity = q == "rotation"       ? Quantity::rotation
               : q == "axial force"  ? Quantity::axial_force
               : q == "axial strain" ? Quantity::axial_strain
                                     : Quantity::displacement;
    component = static_cast<unsigned int> (prm.get ("Component")[0] - 'x');
  }
} // namespace spall::bars
