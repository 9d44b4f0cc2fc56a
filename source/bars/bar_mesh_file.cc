#include <deal.II/base/parameter_handler.h>

#include <spall/bars/bar_mesh_file.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/file_text.h>

#include <gmsh.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace spall::bars
{
  void
  BarMeshFile::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "File", "", "Path of the .msh file with the bars as line elements (relative to the "
                                           "scene file).");
    base::declare_string (prm, "Groups", "",
                          "For each physical group of lines, 'TAG: DIAMETER STEEL', comma-separated, e.g. "
                          "'1: 0.012 Steel, 2: 0.006 Stirrups' (diameter in m, STEEL a subsection 'Bars/STEEL').");
  }

  namespace
  {
    struct Group
    {
      double diameter = 0.;
      std::string steel;
    };

    std::map<int, Group>
    parse_groups (const std::string &text, const std::string &where)
    {
      std::map<int, Group> groups;
      std::istringstream items (text);
      std::string item;
      while (std::getline (items, item, ','))
        {
          std::istringstream in (item);
          int tag = 0;
          char colon = 0;
          Group group;
          in >> tag >> colon >> group.diameter >> group.steel;
          base::check_input (!in.fail () && colon == ':' && group.diameter > 0.,
                             where + ", entry 'Groups': '" + item + "' is not 'TAG: DIAMETER STEEL'");
          groups[tag] = group;
        }
      base::check_input (!groups.empty (), where + ", entry 'Groups': empty; give 'TAG: DIAMETER STEEL' for each "
                                                   "physical group of bars");
      return groups;
    }

    /** The lines (pairs of node tags) of physical group @p tag of dimension 1. */
    std::vector<std::pair<std::size_t, std::size_t>>
    group_lines (const int tag)
    {
      std::vector<std::pair<std::size_t, std::size_t>> lines;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup (1, tag, entities);
      for (const int entity : entities)
        {
          std::vector<int> types;
          std::vector<std::vector<std::size_t>> element_tags, node_tags;
          gmsh::model::mesh::getElements (types, element_tags, node_tags, 1, entity);
          for (std::size_t t = 0; t < types.size (); ++t)
            {
              // Lines of any order: their first two nodes are the ends.
              std::string type_name;
              int dim = 0, order = 0, n_nodes = 0, n_primary = 0;
              std::vector<double> local;
              gmsh::model::mesh::getElementProperties (types[t], type_name, dim, order, n_nodes, local, n_primary);
              for (std::size_t e = 0; e < element_tags[t].size (); ++e)
                lines.emplace_back (node_tags[t][e * n_nodes], node_tags[t][e * n_nodes + 1]);
            }
        }
      return lines;
    }

    /**
     * Chains @p lines into polylines of node tags. A chain runs from a bar end (a node
     * with one line) through nodes with two lines, and straight on through a crossing
     * (the unused line most in line with it, within 25°: a welded mesh in one group is
     * still made of whole bars); it stops at a bend of a branch point or an end. Lines
     * left over start from branch points, closed loops last.
     */
    std::vector<std::vector<std::size_t>>
    chains (const std::vector<std::pair<std::size_t, std::size_t>> &lines, const std::map<std::size_t, base::Vec3> &x)
    {
      std::map<std::size_t, std::vector<std::size_t>> at_node; // node -> line indices
      for (std::size_t l = 0; l < lines.size (); ++l)
        {
          at_node[lines[l].first].push_back (l);
          at_node[lines[l].second].push_back (l);
        }
      auto other_end = [&] (const std::size_t line, const std::size_t node) {
        return lines[line].first == node ? lines[line].second : lines[line].first;
      };
      auto direction = [&] (const std::size_t from, const std::size_t to) {
        const base::Vec3 d = x.at (to) - x.at (from);
        return (1. / base::norm (d)) * d;
      };
      std::vector<bool> used (lines.size (), false);
      std::vector<std::vector<std::size_t>> result;
      auto walk = [&] (std::size_t node, std::size_t line) {
        std::vector<std::size_t> chain{node};
        while (true)
          {
            used[line] = true;
            const std::size_t previous = node;
            node = other_end (line, node);
            chain.push_back (node);
            // The next line: the only other one at a plain node, the straightest at a branch.
            const base::Vec3 in = direction (previous, node);
            double straightest = at_node[node].size () == 2 ? -2. : std::cos (25. * M_PI / 180.);
            std::size_t next = lines.size ();
            for (const std::size_t candidate : at_node[node])
              {
                if (used[candidate])
                  continue;
                const double alignment = base::dot (in, direction (node, other_end (candidate, node)));
                if (alignment > straightest)
                  {
                    straightest = alignment;
                    next = candidate;
                  }
              }
            if (next == lines.size ())
              break;
            line = next;
          }
        result.push_back (chain);
      };
      for (const bool ends_only : {true, false})
        for (const auto &[node, touching] : at_node)
          if (ends_only ? touching.size () == 1 : touching.size () != 2)
            for (const std::size_t line : touching)
              if (!used[line])
                walk (node, line);
      for (std::size_t l = 0; l < lines.size (); ++l)
        if (!used[l])
          walk (lines[l].first, l);
      return result;
    }
  } // namespace

  std::vector<BarPolyline>
  BarMeshFile::parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                 const std::string &where, const std::string &scene_file)
  {
    const std::string file = prm.get ("File");
    base::check_input (!file.empty (), where + ": entry 'File' is empty; give the path of a .msh file");
    const std::string path = (std::filesystem::path (scene_file).parent_path () / file).string ();
    base::check_input (std::filesystem::exists (path), where + ", entry 'File': there is no file '" + path + "'");
    io::require_regular_file (path, where + ", entry 'File': the bar mesh");
    const std::map<int, Group> groups = parse_groups (prm.get ("Groups"), where);

    gmsh::initialize (0, nullptr, false);
    gmsh::option::setNumber ("General.Terminal", 0);
    std::vector<BarPolyline> bars;
    try
      {
        gmsh::open (path);
        std::vector<std::size_t> node_tags;
        std::vector<double> coordinates, parametric;
        gmsh::model::mesh::getNodes (node_tags, coordinates, parametric, -1, -1, false, false);
        std::map<std::size_t, base::Vec3> node;
        for (std::size_t k = 0; k < node_tags.size (); ++k)
          node[node_tags[k]] = {coordinates[3 * k], coordinates[3 * k + 1], coordinates[3 * k + 2]};
        gmsh::vectorpair physical;
        gmsh::model::getPhysicalGroups (physical, 1);
        std::set<int> found;
        for (const auto &[dim, tag] : physical)
          {
            const auto group = groups.find (tag);
            if (group == groups.end ())
              continue; // lines of another purpose
            found.insert (tag);
            for (const auto &chain : chains (group_lines (tag), node))
              {
                BarPolyline bar;
                bar.name = name + " group " + std::to_string (tag) + " bar " + std::to_string (bars.size () + 1);
                bar.diameter = group->second.diameter;
                bar.steel = group->second.steel;
                for (const std::size_t n : chain)
                  bar.points.push_back (node.at (n));
                bar.n_elements.assign (chain.size () - 1, 1);
                bars.push_back (bar);
              }
          }
        for (const auto &[tag, group] : groups)
          base::check_input (found.count (tag) > 0, where + ", entry 'Groups': the file '" + path +
                                                      "' has no physical group " + std::to_string (tag) +
                                                      " of lines");
      }
    catch (...)
      {
        gmsh::finalize ();
        throw;
      }
    gmsh::finalize ();
    return bars;
  }
} // namespace spall::bars
