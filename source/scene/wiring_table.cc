// Which subsection of a scene makes which part or interaction, what it needs and what it
// comes after: the one place that wires spall's parts together (doc/layout.md, "Adding
// a part").
#include <spall/bars/bar_part.h>
#include <spall/base/exceptions.h>
#include <spall/bond/bond_interaction.h>
#include <spall/contact/body_body_contact.h>
#include <spall/contact/contact_group.h>
#include <spall/contact/de_face_contact.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/contact/fe_rigid_contact.h>
#include <spall/contact/shell_self_contact.h>
#include <spall/contact/shell_surface.h>
#include <spall/contact/solid_surface.h>
#include <spall/coupling/dem_fe_coupling.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/shell_part.h>
#include <spall/fem/solid_part.h>
#include <spall/mesh/region.h>
#include <spall/projectile/crushable_pad.h>
#include <spall/projectile/riera_load.h>
#include <spall/rigid/rigid_bodies.h>
#include <spall/scene/wiring_table.h>
#include <spall/tie/bar_solid_tie.h>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace spall::scene
{
  namespace
  {
    /**
     * The contacts of a scene's `Contact` subsections: each names two of the DEs, the
     * solid, the shell and the rigid bodies (the pairs built so far), checked here
     * against the parts the scene has; one interaction per kind of pair, grouped when
     * there are several.
     */
    std::unique_ptr<time::Interaction>
    make_contact (SceneBuild &b)
    {
      const std::vector<contact::ContactSettings> all = contact::ContactSettings::parse_all (b.prm, b.contents, b.scene_file);
      auto *des = b.registry.find<dem::DemPart> ("dem");
      auto *solid = b.registry.find<fem::SolidPart> ("solid");
      auto *shell = b.registry.find<fem::ShellPart> ("shell");
      auto *bodies = b.registry.find<rigid::RigidBodies> ("rigid");
      auto is_body = [bodies] (const std::string &name) { return bodies && bodies->find (name) < bodies->size (); };
      // The pairs of each kind, and for those with a body, the body of each.
      std::map<std::string, std::vector<contact::ContactSettings>> with_body;
      std::map<std::string, std::vector<std::size_t>> body_of;
      std::map<std::string, contact::ContactSettings> face_pair;
      std::unique_ptr<contact::ContactSettings> self_pair;
      std::vector<contact::ContactSettings> body_pairs;
      std::vector<std::array<std::size_t, 2>> body_indices;
      for (const contact::ContactSettings &s : all)
        {
          for (const std::string &name : {s.first, s.second})
            base::check_input ((name == "DEM" && des) || (name == "Solid" && solid) || (name == "Shell" && shell) ||
                                 is_body (name),
                               s.where + ", entry 'Parts': '" + name + "' is not a part of the scene (a contact "
                                 "names 'DEM', 'Solid', 'Shell' or one of its 'Rigid body [N]' subsections)");
          const bool body_first = is_body (s.first), body_second = is_body (s.second);
          if (body_first && body_second)
            {
              const std::size_t first = bodies->find (s.first), second = bodies->find (s.second);
              const auto is_sphere = [bodies] (const std::size_t b) {
                return bodies->body (b).shape.kind () == rigid::BodyShape::Kind::sphere;
              };
              base::check_input (first != second, s.where + ", entry 'Parts': '" + s.first + "' twice; name two parts");
              base::check_input (is_sphere (first) || is_sphere (second),
                                 s.where + ", entry 'Parts': contact between two rigid bodies is built with one of "
                                           "them a sphere (Hertz); '" + s.first + "' and '" + s.second +
                                   "' are a " + bodies->body (first).shape.describe () + " and a " +
                                   bodies->body (second).shape.describe ());
              body_pairs.push_back (s);
              body_indices.push_back (is_sphere (first) ? std::array<std::size_t, 2>{first, second}
                                                        : std::array<std::size_t, 2>{second, first});
              continue;
            }
          if (body_first || body_second)
            {
              const std::string &other = body_first ? s.second : s.first;
              with_body[other].push_back (s);
              body_of[other].push_back (bodies->find (body_first ? s.first : s.second));
              continue;
            }
          if (s.first == "Shell" && s.second == "Shell")
            {
              base::check_input (!self_pair, s.where + ", entry 'Parts': the shell's self-contact is set already (" +
                                               (self_pair ? self_pair->where : "") + ")");
              self_pair = std::make_unique<contact::ContactSettings> (s);
              continue;
            }
          const bool de_face = s.first != s.second && (s.first == "DEM" || s.second == "DEM");
          base::check_input (de_face, s.where + ", entry 'Parts': contact between '" + s.first + "' and '" + s.second +
                                        "' is not built yet; spall has contact between a 'Rigid body' and 'DEM', "
                                        "'Solid', 'Shell' or another 'Rigid body', between 'DEM' and 'Solid' or "
                                        "'Shell', and of the shell with itself ('Shell, Shell')");
          const std::string fe = s.first == "DEM" ? s.second : s.first;
          base::check_input (!face_pair.count (fe), s.where + ", entry 'Parts': the DEs and the " +
                                                      (fe == "Shell" ? "shell" : "solid's faces") +
                                                      " are in contact already (" +
                                                      (face_pair.count (fe) ? face_pair.at (fe).where : "") + ")");
          const auto &built = b.registry.interactions ();
          base::check_input (fe != "Solid" || std::none_of (built.begin (), built.end (), [] (const auto &i) {
                               return dynamic_cast<const coupling::DemFeCoupling *> (i.get ()) != nullptr;
                             }),
                             s.where + ", entry 'Parts': the 'Coupling' ties the DEs to the solid already; "
                                       "a contact between them would push where the coupling holds");
          face_pair.emplace (fe, s);
        }
      auto surface_of = [&] (const std::string &part) -> std::unique_ptr<contact::ContactSurface> {
        if (part == "Shell")
          return std::make_unique<contact::ShellSurface> (*shell);
        return std::make_unique<contact::SolidSurface> (*solid);
      };
      std::vector<std::unique_ptr<time::Interaction>> kinds;
      if (with_body.count ("DEM"))
        kinds.push_back (std::make_unique<contact::DeRigidContact> (with_body["DEM"], body_of["DEM"], *des,
                                                                    des->elastic_law (), *bodies));
      for (const std::string part : {"Solid", "Shell"})
        if (with_body.count (part))
          kinds.push_back (std::make_unique<contact::FeRigidContact> (with_body[part], body_of[part], surface_of (part), *bodies));
      if (!body_pairs.empty ())
        kinds.push_back (std::make_unique<contact::BodyBodyContact> (body_pairs, body_indices, *bodies));
      for (const std::string part : {"Solid", "Shell"})
        if (face_pair.count (part))
          kinds.push_back (std::make_unique<contact::DeFaceContact> (face_pair.at (part), *des, des->elastic_law (),
                                                                     surface_of (part)));
      if (self_pair)
        kinds.push_back (std::make_unique<contact::ShellSelfContact> (*self_pair, *shell));
      if (kinds.size () == 1)
        return std::move (kinds.front ());
      return std::make_unique<contact::ContactGroup> (std::move (kinds));
    }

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

      WiringRow rigid;
      rigid.subsection = "Rigid body";
      rigid.repeatable = true;
      rigid.declare = rigid::RigidBodies::declare_parameters;
      rigid.make_part = [] (SceneBuild &b) -> std::unique_ptr<time::Part> {
        return std::make_unique<rigid::RigidBodies> (b.prm, b.contents, b.scene_file);
      };
      rows.push_back (rigid);

      WiringRow shell;
      shell.subsection = "Shell";
      shell.declare = fem::ShellPart::declare_parameters;
      shell.make_part = [] (SceneBuild &b) -> std::unique_ptr<time::Part> {
        return std::make_unique<fem::ShellPart> (b.prm, b.contents, b.meshes, b.scene_file, b.size_limit.max_cells ());
      };
      rows.push_back (shell);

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

      WiringRow contact;
      contact.subsection = "Contact";
      contact.repeatable = true;
      contact.purpose = "puts two parts in contact";
      contact.declare = contact::ContactSettings::declare_parameters;
      contact.make_interaction = make_contact;
      rows.push_back (contact);

      WiringRow riera;
      riera.subsection = "Riera load";
      riera.repeatable = true;
      riera.requires = {"DEM"};
      riera.purpose = "crushes a soft missile on the DEs of its footprint";
      riera.declare = projectile::RieraLoad::declare_parameters;
      riera.make_interaction = [] (SceneBuild &b) -> std::unique_ptr<time::Interaction> {
        return std::make_unique<projectile::RieraLoad> (b.prm, b.contents, b.host, *b.registry.find<time::PointPart> ("dem"),
                                                        b.scene_file);
      };
      rows.push_back (riera);

      WiringRow pad;
      pad.subsection = "Pad";
      pad.repeatable = true;
      pad.requires = {"DEM"};
      pad.purpose = "puts a crushable pad between a rigid body and the DEs";
      pad.declare = projectile::CrushablePad::declare_parameters;
      pad.make_interaction = [] (SceneBuild &b) -> std::unique_ptr<time::Interaction> {
        auto *bodies = b.registry.find<rigid::RigidBodies> ("rigid");
        base::check_input (bodies != nullptr, b.scene_file + ": subsection 'Pad' sits on a rigid body; the scene has "
                                                             "no 'Rigid body [N]' subsection");
        return std::make_unique<projectile::CrushablePad> (b.prm, b.contents, b.host,
                                                           *b.registry.find<time::PointPart> ("dem"), *bodies, b.scene_file);
      };
      rows.push_back (pad);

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
