#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/dem/dense_packing.h>
#include <spall/dem/layered_packing.h>
#include <spall/dem/zone_packing.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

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
                        const bool layered, const PackingHeld held, const std::string &where)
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
      result.in_pieces = layered && held == PackingHeld::in_pieces;
      try
        {
          if (result.in_pieces)
            result.spheres = layered_dense_packing_piece (domain, settings, result.ids, &stats);
          else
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
      const ZonePacking::ReportToMake to_make{stats.volume, settings.overlap_tolerance,
                                              settings.protrusion_tolerance, where};
      if (result.in_pieces)
        result.report_to_make = to_make;
      else
        adopt_dense_report (result, analyse_packing (result.spheres, domain, stats.volume), to_make);
      return result;
    }

    /** The number of DEs of @p packing, on all ranks if it is in pieces. */
    std::size_t
    held_count (const ZonePacking &packing)
    {
      return packing.in_pieces ? parallel::sum (packing.spheres.size ()) : packing.spheres.size ();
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

  void
  adopt_dense_report (ZonePacking &packing, const PackingReport &report, const ZonePacking::ReportToMake &to_make)
  {
    // The final state, measured on every pair: the guarantee of the packing.
    base::check_input (report.max_protrusion <= to_make.protrusion_tolerance &&
                         report.max_overlap <= to_make.overlap_tolerance,
                       to_make.where + ": the dense packing ended with an overlap of " +
                         std::to_string (report.max_overlap) + " R_min and a protrusion of " +
                         std::to_string (report.max_protrusion) +
                         " R_min, above the tolerances; lower 'Target compactness'");
    packing.report = report;
    if (report.lambda_measured)
      packing.lambda = report.lambda;
    packing.compactness = report.compactness;
  }

  ZonePacking
  pack_zone (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh, const std::string &scene_file,
             const PackingHeld held)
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
      packing = dense_zone_packing (prm, mesh, zone, type == "dense layered", held, packing_where);
    else if (type == "file")
      {
        const std::string name = prm.get ("File");
        base::check_input (!name.empty (), packing_where + ", entry 'File': type 'file' needs a file");
        const std::filesystem::path path =
          std::filesystem::path (scene_file).parent_path () / std::filesystem::path (name);
        try
          {
            packing = held == PackingHeld::in_pieces ? read_packing_file_piece (path.string ())
                                                     : read_packing_file (path.string ());
            base::check_input (held_count (packing) > 0, "the packing file '" + path.string () + "' holds no DE");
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
    base::check_input (held_count (packing) > 0,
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
} // namespace spall::dem
