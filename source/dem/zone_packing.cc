#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/dem/dense_packing.h>
#include <spall/dem/layered_packing.h>
#include <spall/dem/zone_packing.h>
#include <spall/io/file_text.h>
#include <spall/io/vtu_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall::dem
{
  void
  declare_packing_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Packing");
    base::declare_choice (prm, "Type", "fcc", "simple cubic|fcc|random loose|dense|dense layered|file",
                          "Regular lattices (6 or 12 neighbours), random sequential addition "
                          "(loose, polydisperse), a dense disordered polydisperse packing "
                          "(concrete, MODEL 2), the same generated layer by layer by all the "
                          "ranks together (for large zones under mpirun: the same DEs for any "
                          "number of ranks, a different draw from 'dense'), or a packing file "
                          "written by 'spall pack'.");
    base::declare_double (prm, "Radius", 0.01, 1e-6, 10., "m", "Mean DE radius.");
    base::declare_double (prm, "Radius ratio", 3., 1., 10., "-",
                          "R_max / R_min of the random and dense packings (radii uniform in between).");
    base::declare_integer (prm, "Maximum number of DEs", 100000, 1, 2000000000,
                           "Random loose packing: stop after this many DEs.");
    base::declare_integer (prm, "Number of DEs", 0, 0, 2000000000,
                           "Dense packing: the DE count; 0 takes it from 'Radius' and "
                           "'Target compactness'.");
    base::declare_double (prm, "Target compactness", 0.62, 0.3, 0.7, "-",
                          "Dense packing: the compactness aimed at; radii shrink slightly "
                          "where it cannot be reached without overlaps.");
    base::declare_integer (prm, "Seed", 1, 0, 2147483647, "Random and dense packings: seed.");
    base::declare_string (prm, "File", "",
                          "Type 'file': the packing file (relative to the scene file), from "
                          "'spall pack SCENE --output FILE'.");
    prm.leave_subsection ();
  }

  namespace
  {
    /** The zone inside the mesh, within a box as tight as the shapes allow. */
    PackingDomain
    zone_domain (const mesh::HostMesh &mesh, const mesh::Region &zone)
    {
      // A gmsh mesh has no closed-form surface: the zone alone bounds the packing.
      const bool mesh_bounds = mesh.shape () != mesh::HostMesh::Shape::gmsh;
      base::check_input (mesh_bounds || zone.bounded (),
                         "in a gmsh mesh, a dense packing fills a 'Zone' made of boxes, spheres and "
                         "cylinders (with 'minus') that lies inside the mesh; '" + zone.description () +
                           "' is not one");
      Vec3 lower = mesh.lower_corner (), upper = mesh.upper_corner ();
      zone.clip_box (lower, upper);
      return {lower, upper, [&mesh, zone, mesh_bounds, lower, upper] (const Vec3 &x) {
                double d = std::max (zone.signed_distance (x), mesh::box_signed_distance (x, lower, upper));
                return mesh_bounds ? std::max (d, mesh.signed_distance (x)) : d;
              }};
    }

    ZonePacking
    dense_zone_packing (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh, const mesh::Region &zone,
                        const bool layered, const std::string &where)
    {
      DensePackingSettings settings;
      settings.mean_radius = prm.get_double ("Radius");
      settings.radius_ratio = prm.get_double ("Radius ratio");
      settings.count = static_cast<std::size_t> (prm.get_integer ("Number of DEs"));
      settings.target_compactness = prm.get_double ("Target compactness");
      settings.seed = static_cast<std::uint64_t> (prm.get_integer ("Seed"));
      PackingDomain domain;
      try
        {
          domain = zone_domain (mesh, zone);
          domain.signed_distance (mesh.lower_corner ());
        }
      catch (const base::InputError &e)
        {
          throw base::InputError (where + ": " + e.what ());
        }
      DensePackingStats stats;
      ZonePacking result;
      try
        {
          result.spheres =
            layered ? layered_dense_packing (domain, settings, &stats) : dense_packing (domain, settings, &stats);
        }
      catch (const base::InputError &e)
        {
          throw base::InputError (where + ": " + e.what ());
        }
      base::check_input (stats.converged, where + ": the dense packing did not converge in " +
                                            std::to_string (stats.iterations) +
                                            " iterations; lower 'Target compactness'");
      result.report = analyse_packing (result.spheres, domain, stats.volume);
      // The final state, measured on every pair: the guarantee of the packing.
      base::check_input (result.report->max_protrusion <= settings.protrusion_tolerance &&
                           result.report->max_overlap <= settings.overlap_tolerance,
                         where + ": the dense packing ended with an overlap of " +
                           std::to_string (result.report->max_overlap) + " R_min and a protrusion of " +
                           std::to_string (result.report->max_protrusion) +
                           " R_min, above the tolerances; lower 'Target compactness'");
      if (result.report->lambda_measured)
        result.lambda = result.report->lambda;
      result.compactness = result.report->compactness;
      return result;
    }

    /** Refuses DEs of @p radius that cannot fit the zone (within the mesh's box) even once. */
    void
    check_fits (const mesh::Region &zone, const mesh::HostMesh &mesh, const double radius, const std::string &where)
    {
      Vec3 lower = mesh.lower_corner (), upper = mesh.upper_corner ();
      zone.clip_box (lower, upper);
      const double width = std::min ({upper.x - lower.x, upper.y - lower.y, upper.z - lower.z});
      base::check_input (width > 0., where + ": the DEM zone '" + zone.description () +
                                       "' lies outside the mesh and holds no DE; check 'Zone' and subsection 'Mesh'");
      // A single layer that fills the width exactly is a packing (a chain, a link test).
      base::check_input (2. * radius <= width * (1. + 1e-9),
                         where + ", entry 'Radius': DEs of mean radius " + std::to_string (radius) +
                           " m are larger than the DEM zone '" + zone.description () + "', whose narrowest width in "
                           "the mesh is " + std::to_string (width) + " m; allowed: a radius up to "
                           "half of it (a useful packing has ten or more DEs across)");
    }
  } // namespace

  ZonePacking
  pack_zone (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh, const std::string &scene_file)
  {
    const std::string where = scene_file + ", subsection 'DEM'";
    const std::string packing_where = scene_file + ", subsection 'DEM/Packing'";
    const mesh::Region zone = mesh::Region::parse (prm.get ("Zone"), where + ", entry 'Zone'", mesh);
    prm.enter_subsection ("Packing");
    const std::string type = prm.get ("Type");
    const double radius = prm.get_double ("Radius");
    const SphereFilter keep = [&] (const Vec3 &x, const double r) {
      return zone.contains (x) && mesh.contains_sphere (x, r);
    };
    if (type != "file")
      check_fits (zone, mesh, radius, packing_where);
    ZonePacking packing;
    if (type == "random loose")
      packing.spheres = random_loose_packing (radius, prm.get_double ("Radius ratio"), mesh.lower_corner (),
                                              mesh.upper_corner (), keep,
                                              static_cast<std::size_t> (prm.get_integer ("Maximum number of DEs")),
                                              static_cast<std::uint64_t> (prm.get_integer ("Seed")));
    else if (type == "dense" || type == "dense layered")
      packing = dense_zone_packing (prm, mesh, zone, type == "dense layered", packing_where);
    else if (type == "file")
      {
        const std::string name = prm.get ("File");
        base::check_input (!name.empty (), packing_where + ", entry 'File': type 'file' needs a file");
        const std::filesystem::path path =
          std::filesystem::path (scene_file).parent_path () / std::filesystem::path (name);
        try
          {
            packing = read_packing_file (path.string ());
            base::check_input (!packing.spheres.empty (), "the packing file '" + path.string () + "' holds no DE");
          }
        catch (const base::InputError &e)
          {
            throw base::InputError (packing_where + ", entry 'File': " + e.what ());
          }
      }
    else
      packing.spheres = lattice_packing (type == "fcc" ? LatticeType::face_centred : LatticeType::simple_cubic,
                                         radius, mesh.lower_corner (), mesh.upper_corner (), keep);
    prm.leave_subsection ();
    base::check_input (!packing.spheres.empty (),
                       where + ": the DEM zone '" + zone.description () + "' holds no DE of radius " +
                         std::to_string (radius) + " m; check 'Zone', the mesh and 'Packing/Radius'");
    try
      {
        packing.signed_distance = zone_domain (mesh, zone).signed_distance;
      }
    catch (const base::InputError &)
      {
        // A gmsh mesh with a zone of no closed-form surface: not known.
      }
    return packing;
  }

  void
  write_packing_file (const std::string &filename, const ZonePacking &packing)
  {
    std::ostringstream out;
    out << "# spall packing: x y z r [m], one DE per line\n";
    char line[128];
    if (packing.report)
      out << "# " << packing.report->text () << "\n";
    for (const auto &[name, value] : {std::pair{"lambda", packing.lambda}, std::pair{"compactness", packing.compactness}})
      if (value)
        {
          std::snprintf (line, sizeof line, "# %s %.17g\n", name, *value);
          out << line;
        }
    for (const Sphere &s : packing.spheres)
      {
        std::snprintf (line, sizeof line, "%.17g %.17g %.17g %.17g\n", s.centre.x, s.centre.y, s.centre.z, s.radius);
        out << line;
      }
    io::write_file_atomically (filename, out.str ());
  }

  ZonePacking
  read_packing_file (const std::string &filename)
  {
    io::require_regular_file (filename, "the packing file");
    std::ifstream in (filename);
    base::check_input (in.good (), "cannot read the packing file '" + filename + "'");
    ZonePacking packing;
    std::vector<Sphere> &spheres = packing.spheres;
    std::string text;
    for (std::size_t number = 1; std::getline (in, text); ++number)
      {
        text = base::trim (text);
        const std::string where = "packing file '" + filename + "', line " + std::to_string (number);
        if (text.empty () || text[0] == '#')
          {
            std::istringstream line (text.substr (std::min<std::size_t> (1, text.size ())));
            std::string name;
            double value = 0.;
            if (line >> name >> value && (name == "lambda" || name == "compactness"))
              {
                const bool is_lambda = name == "lambda";
                base::check_input (is_lambda ? (value >= 1. && value <= 3.) : (value > 0.05 && value <= 1.),
                                   where + ": " + name + " " + std::to_string (value) + " is outside " +
                                     (is_lambda ? "[1, 3]" : "(0.05, 1]"));
                (is_lambda ? packing.lambda : packing.compactness) = value;
              }
            continue;
          }
        std::istringstream line (text);
        Sphere s;
        std::string extra;
        const bool ok = static_cast<bool> (line >> s.centre.x >> s.centre.y >> s.centre.z >> s.radius) &&
                        !(line >> extra) && s.radius > 0. && std::isfinite (s.radius);
        base::check_input (ok, where + ": expected 'x y z r' with r > 0, got '" + text + "'");
        spheres.push_back (s);
      }
    return packing;
  }
} // namespace spall::dem
