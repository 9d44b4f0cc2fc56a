// Which subsection of a scene makes which part or interaction, what it needs and what it
// comes after: the one place that wires spall's parts together (doc/layout.md, "Adding
// a part").
#include <spall/bars/bar_part.h>
#include <spall/bond/bond_interaction.h>
#include <spall/coupling/dem_fe_coupling.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>
#include <spall/mesh/region.h>
#include <spall/scene/wiring_table.h>
#include <spall/tie/bar_solid_tie.h>

#include <algorithm>
#include <stdexcept>

namespace spall::scene
{
  namespace
  {
    std::vector<WiringRow>
    make_table ()
    {
      std::vector<WiringRow> rows;

      WiringRow dem;
      dem.subsection = "DEM";
      dem.declare = dem::DemPart::declare_parameters;
      dem.make_part = [] (SceneBuild &b) -> std::unique_ptr<time::Part> {
        check_packing_size (b.prm, b.host, b.size_limit, b.scene_file);
        return std::make_unique<dem::DemPart> (b.prm, b.contents, b.host, b.scene_file, b.concrete);
      };
      rows.push_back (dem);

      WiringRow solid;
      solid.subsection = "Solid";
      solid.declare = fem::SolidPart::declare_parameters;
      solid.make_part = [] (SceneBuild &b) -> std::unique_ptr<time::Part> {
        return std::make_unique<fem::SolidPart> (b.prm, b.contents, b.host, b.scene_file, b.concrete);
      };
      rows.push_back (solid);

      WiringRow bars;
      bars.subsection = "Bars";
      bars.declare = bars::BarPart::declare_parameters;
      bars.make_part = [] (SceneBuild &b) -> std::unique_ptr<time::Part> {
        return std::make_unique<bars::BarPart> (b.prm, b.contents, b.host, b.scene_file);
      };
      rows.push_back (bars);

      WiringRow coupling;
      coupling.subsection = "Coupling";
      coupling.requires = {"DEM", "Solid"};
      coupling.purpose = "ties the DEM zone into the solid across an overlap band";
      coupling.declare = [] (dealii::ParameterHandler &prm, const base::SceneContents &) {
        coupling::CouplingSettings::declare_parameters (prm);
      };
      coupling.make_interaction = [] (SceneBuild &b) -> std::unique_ptr<time::Interaction> {
        const std::string where = b.scene_file + ", subsection 'Coupling'";
        coupling::CouplingSettings settings;
        settings.parse_parameters (b.prm, where);
        b.prm.enter_subsection ("DEM");
        const mesh::Region zone = mesh::Region::parse (b.prm.get ("Zone"), b.scene_file + ", subsection 'DEM', entry 'Zone'", b.host);
        b.prm.leave_subsection ();
        auto &solid = *b.registry.find<fem::SolidPart> ("solid");
        return std::make_unique<coupling::DemFeCoupling> (settings, *b.registry.find<dem::DemPart> ("dem"), solid, zone,
                                                          b.host, b.concrete, solid.elastic_material (), b.scene_file);
      };
      rows.push_back (coupling);

      WiringRow bond;
      bond.subsection = "Bond";
      bond.requires = {"DEM", "Bars"};
      bond.purpose = "ties the DEs to the bars";
      bond.declare = [] (dealii::ParameterHandler &prm, const base::SceneContents &) {
        bond::BondSettings::declare_parameters (prm);
      };
      bond.make_interaction = [] (SceneBuild &b) -> std::unique_ptr<time::Interaction> {
        bond::BondSettings settings;
        settings.parse_parameters (b.prm, b.scene_file + ", subsection 'Bond'");
        return std::make_unique<bond::BondInteraction> (settings, *b.registry.find<time::PointPart> ("dem"),
                                                        *b.registry.find<bars::BarPart> ("bars"), b.scene_file);
      };
      rows.push_back (bond);

      WiringRow tie;
      tie.subsection = "Tie";
      tie.repeatable = true;
      tie.requires = {"Solid", "Bars"};
      tie.purpose = "welds bar nodes to the solid";
      // No order against the bond: it carries its nodes' forces in a phase after every
      // interaction's add_forces, the bond's included.
      tie.declare = tie::BarSolidTie::declare_parameters;
      tie.make_interaction = [] (SceneBuild &b) -> std::unique_ptr<time::Interaction> {
        return std::make_unique<tie::BarSolidTie> (b.prm, b.contents, b.host, *b.registry.find<time::FieldPart> ("solid"),
                                                   *b.registry.find<time::PointPart> ("bars"), b.scene_file);
      };
      rows.push_back (tie);

      check_wiring_table (rows);
      return rows;
    }
  } // namespace

  const std::vector<WiringRow> &
  wiring_table ()
  {
    static const std::vector<WiringRow> table = make_table ();
    return table;
  }

  bool
  scene_has (const WiringRow &row, const base::SceneContents &contents)
  {
    return row.repeatable ? !contents.instances ("", row.subsection).empty () : contents.has (row.subsection);
  }

  void
  check_wiring_table (const std::vector<WiringRow> &table)
  {
    for (std::size_t r = 0; r < table.size (); ++r)
      {
        const WiringRow &row = table[r];
        if (static_cast<bool> (row.make_part) == static_cast<bool> (row.make_interaction))
          throw std::logic_error ("wiring table: '" + row.subsection + "' must make a part or an interaction");
        if (row.make_part && r > 0 && table[r - 1].make_interaction)
          throw std::logic_error ("wiring table: the part '" + row.subsection + "' comes after an interaction");
        auto above = [&] (const std::string &name) {
          return std::any_of (table.begin (), table.begin () + static_cast<long> (r),
                              [&name] (const WiringRow &earlier) { return earlier.subsection == name; });
        };
        for (const std::string &name : row.requires)
          if (!above (name))
            throw std::logic_error ("wiring table: '" + row.subsection + "' requires '" + name + "', not above it");
        for (const std::string &name : row.after)
          if (!above (name))
            throw std::logic_error ("wiring table: '" + row.subsection + "' comes after '" + name + "', not above it");
      }
  }
} // namespace spall::scene
