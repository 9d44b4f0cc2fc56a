#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>
#include <deal.II/numerics/rtree.h>
#include <deal.II/grid/manifold_lib.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/file_text.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace spall::mesh
{
  namespace
  {
    dealii::Point<3>
    to_point (const base::Vec3 &x)
    {
      return {x.x, x.y, x.z};
    }
  } // namespace

  // The coarse vertices go to p4est so that the owner of any point can be found on every
  // rank (find_point_owner_rank); partitioning is done by spall, at the start and when
  // the DEs' load moves, not by refinement.
  HostMesh::HostMesh ()
    : tria (MPI_COMM_WORLD, dealii::Triangulation<3>::none,
            dealii::parallel::distributed::Triangulation<3>::Settings (
              dealii::parallel::distributed::Triangulation<3>::communicate_vertices_to_p4est |
              dealii::parallel::distributed::Triangulation<3>::no_automatic_repartitioning))
  {}

  std::vector<unsigned int>
  HostMesh::owner_ranks (const std::vector<base::Vec3> &points) const
  {
    std::vector<dealii::Point<3>> p (points.size ());
    for (std::size_t k = 0; k < points.size (); ++k)
      p[k] = to_point (points[k]);
    // find_point_owner_rank is not const in deal.II 9.4, though it changes nothing.
    const auto ranks =
      const_cast<dealii::parallel::distributed::Triangulation<3> &> (tria).find_point_owner_rank (p);
    std::vector<unsigned int> owners (ranks.size ());
    for (std::size_t k = 0; k < ranks.size (); ++k)
      owners[k] = ranks[k] == dealii::numbers::invalid_subdomain_id ? outside : ranks[k];
    return owners;
  }

  std::vector<int>
  HostMesh::owned_cells_of (const std::vector<base::Vec3> &points) const
  {
    namespace bgi = boost::geometry::index;
    std::vector<int> cells (points.size (), -1);
    const dealii::GridTools::Cache<3> cache (tria);
    const auto &tree = cache.get_locally_owned_cell_bounding_boxes_rtree ();
    for (std::size_t k = 0; k < points.size (); ++k)
      {
        const dealii::Point<3> p = to_point (points[k]);
        dealii::CellId chosen;
        for (auto hit = tree.qbegin (bgi::intersects (p)); hit != tree.qend (); ++hit)
          if (hit->second->point_inside (p) && (cells[k] < 0 || hit->second->id () < chosen))
            {
              chosen = hit->second->id ();
              cells[k] = static_cast<int> (hit->second->active_cell_index ());
            }
      }
    return cells;
  }

  void
  HostMesh::repartition (const std::vector<unsigned int> &weight)
  {
    partition_weights.clear ();
    for (const auto &cell : tria.active_cell_iterators ())
      if (cell->is_locally_owned ())
        partition_weights.push_back ({cell->id ().to_binary<3> (), weight[cell->active_cell_index ()]});
    const auto connection = tria.signals.weight.connect (
      [&weight] (const dealii::Triangulation<3>::cell_iterator &cell,
                 const dealii::Triangulation<3>::CellStatus) -> unsigned int {
        return cell->is_active () ? weight[cell->active_cell_index ()] : 0;
      });
    tria.repartition ();
    connection.disconnect ();
  }

  void
  HostMesh::save_partition (io::ArchiveWriter &out) const
  {
    out.put (partition_weights);
  }

  std::vector<unsigned int>
  HostMesh::read_partition (io::ArchiveReader &in) const
  {
    std::vector<CellWeight> saved;
    in.get (saved);
    const std::vector<CellWeight> all = parallel::all_gather (saved);
    if (all.empty ())
      return {};
    std::map<std::array<unsigned int, 4>, unsigned int> by_cell;
    for (const CellWeight &c : all)
      by_cell[c.cell] = c.weight;
    std::vector<unsigned int> weight (tria.n_active_cells (), 0);
    for (const auto &cell : tria.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          const auto found = by_cell.find (cell->id ().to_binary<3> ());
          base::check_input (found != by_cell.end (), "checkpoint file '" + in.source () +
                                                        "' does not match the scene: its mesh has other cells");
          weight[cell->active_cell_index ()] = found->second;
        }
    return weight;
  }

  void
  HostMesh::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Mesh");
    base::declare_choice (prm, "Shape", "box", "box|cylinder|gmsh",
                          "Host mesh: a generated box or cylinder, or a gmsh .msh file.");
    base::declare_vec3 (prm, "Lower corner", {0., 0., 0.}, -1e4, 1e4, "m", "Box: lower corner.");
    base::declare_vec3 (prm, "Upper corner", {1., 1., 1.}, -1e4, 1e4, "m", "Box: upper corner.");
    prm.declare_entry ("Subdivisions", "1, 1, 1",
                       dealii::Patterns::List (dealii::Patterns::Integer (1, 10000), 3, 3, ","),
                       "Box: cells per direction (x, y, z).");
    base::declare_vec3 (prm, "Cylinder centre", {0., 0., 0.}, -1e4, 1e4, "m",
                        "Cylinder: centre of the axis.");
    base::declare_choice (prm, "Cylinder axis", "z", "x|y|z", "Cylinder: direction of the axis.");
    base::declare_double (prm, "Cylinder radius", 0.5, 1e-6, 1e4, "m", "Cylinder: radius.");
    base::declare_double (prm, "Cylinder length", 1., 1e-6, 1e4, "m", "Cylinder: length.");
    base::declare_string (prm, "Gmsh file", "",
                          "gmsh: path of the .msh file (relative to the scene file); its "
                          "physical volume tags become material ids.");
    base::declare_integer (prm, "Global refinements", 0, 0, 8,
                           "Uniform refinements of the generated or imported coarse mesh.");
    prm.leave_subsection ();
  }

  void
  HostMesh::parse_parameters (dealii::ParameterHandler &prm, const std::string &scene_file, const double cell_limit)
  {
    max_cells = cell_limit;
    prm.enter_subsection ("Mesh");
    const std::string shape = prm.get ("Shape");
    const unsigned int refinements = static_cast<unsigned int> (prm.get_integer ("Global refinements"));
    if (shape == "box")
      {
        const auto parts = dealii::Utilities::split_string_list (prm.get ("Subdivisions"), ',');
        const unsigned int n[3] = {static_cast<unsigned int> (std::stoi (parts[0])),
                                   static_cast<unsigned int> (std::stoi (parts[1])),
                                   static_cast<unsigned int> (std::stoi (parts[2]))};
        const base::Vec3 lo = base::get_vec3 (prm, "Lower corner");
        const base::Vec3 hi = base::get_vec3 (prm, "Upper corner");
        for (unsigned int d = 0; d < 3; ++d)
          base::check_input (hi[d] > lo[d], scene_file + ": subsection 'Mesh': 'Upper corner' must "
                                            "exceed 'Lower corner' in every direction");
        check_cell_count (double (n[0]) * n[1] * n[2], refinements, scene_file);
        create_box (lo, hi, n);
        for (unsigned int r = 0; r < refinements; ++r)
          tria.refine_global (1);
        tria.repartition ();
      }
    else if (shape == "cylinder")
      {
        const std::string axis = prm.get ("Cylinder axis");
        create_cylinder (base::get_vec3 (prm, "Cylinder centre"),
                         axis == "x" ? 0 : (axis == "y" ? 1 : 2), prm.get_double ("Cylinder radius"),
                         prm.get_double ("Cylinder length"), refinements);
      }
    else
      {
        std::string file = prm.get ("Gmsh file");
        base::check_input (!file.empty (), scene_file + ": subsection 'Mesh': 'Shape = gmsh' needs "
                                           "'Gmsh file' (path of a .msh file)");
        const std::filesystem::path path =
          std::filesystem::path (file).is_absolute ()
            ? std::filesystem::path (file)
            : std::filesystem::path (scene_file).parent_path () / file;
        read_gmsh (path.string (), refinements);
      }
    prm.leave_subsection ();
  }

  void
  HostMesh::create_box (const base::Vec3 &lo, const base::Vec3 &hi, const unsigned int n[3])
  {
    kind = Shape::box;
    dealii::GridGenerator::subdivided_hyper_rectangle (tria, {n[0], n[1], n[2]}, to_point (lo),
                                                       to_point (hi));
    finish_creation ();
  }

  void
  HostMesh::create_cylinder (const base::Vec3 &centre, const unsigned int axis, const double radius,
                             const double length, const unsigned int refinements)
  {
    kind = Shape::cylinder;
    cylinder_centre = centre;
    cylinder_axis = axis;
    cylinder_radius = radius;
    cylinder_length = length;
    // deal.II's cylinder lies along x around the origin: rotate it onto the axis, move
    // it to the centre, and attach the manifold of the moved hull.
    dealii::Triangulation<3> coarse;
    dealii::GridGenerator::cylinder (coarse, radius, 0.5 * length);
    if (axis == 1)
      dealii::GridTools::rotate (dealii::Tensor<1, 3> ({0., 0., 1.}), 0.5 * M_PI, coarse);
    else if (axis == 2)
      dealii::GridTools::rotate (dealii::Tensor<1, 3> ({0., 1., 0.}), -0.5 * M_PI, coarse);
    dealii::GridTools::shift (dealii::Tensor<1, 3> ({centre.x, centre.y, centre.z}), coarse);
    check_cell_count (coarse.n_active_cells (), refinements, "the cylinder");
    tria.copy_triangulation (coarse);
    dealii::Tensor<1, 3> direction;
    direction[axis] = 1.;
    tria.set_manifold (0, dealii::CylindricalManifold<3> (direction, to_point (centre)));
    tria.refine_global (refinements);
    // The curved hull was needed to place the refined vertices. p4est's search of the
    // owner rank of a point (owner_ranks) accepts only flat meshes; it looks at the
    // coarse cells' trilinear shape anyway, so the manifold is detached here: nothing
    // refines the mesh later.
    tria.set_all_manifold_ids (dealii::numbers::flat_manifold_id);
    tria.reset_all_manifolds ();
    finish_creation ();
    // The vertices miss the hull between them (unrefined, they lie at 45 degrees only):
    // the box of the true cylinder.
    for (unsigned int d = 0; d < 3; ++d)
      {
        const double half = d == axis ? 0.5 * length : radius;
        lower[d] = centre[d] - half;
        upper[d] = centre[d] + half;
      }
  }

  void
  HostMesh::read_gmsh (const std::string &filename, const unsigned int refinements)
  {
    kind = Shape::gmsh;
    io::require_regular_file (filename, "the gmsh file (entry 'Gmsh file' of subsection 'Mesh')");
    std::ifstream in (filename);
    base::check_input (static_cast<bool> (in), "cannot open the gmsh file '" + filename +
                                                 "' (entry 'Gmsh file' of subsection 'Mesh')");
    dealii::GridIn<3> grid_in;
    grid_in.attach_triangulation (tria);
    try
      {
        grid_in.read_msh (in);
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info (info);
        throw base::InputError ("cannot read the gmsh file '" + filename + "': " + info.str ());
      }
    check_cell_count (tria.n_active_cells (), refinements, "gmsh file '" + filename + "'");
    tria.refine_global (refinements);
    finish_creation ();
  }

  void
  HostMesh::check_cell_count (const double coarse_cells, const unsigned int refinements, const std::string &where) const
  {
    const double cells = coarse_cells * std::pow (8., refinements);
    base::check_input (cells <= max_cells,
                       where + ", subsection 'Mesh': " + std::to_string (static_cast<long long> (coarse_cells)) +
                         " cells refined " + std::to_string (refinements) + " times make " +
                         std::to_string (cells) + " cells, more than the " + std::to_string (max_cells) +
                         " that the memory limit allows ('Memory limit' in subsection 'Simulation'); lower "
                         "'Subdivisions' or 'Global refinements'");
  }

  void
  HostMesh::finish_creation ()
  {
    // Without automatic repartitioning the refinements stay where p4est first put the
    // coarse cells: balance the cell counts once (DE weights come later).
    tria.repartition ();
    // A rank knows only the vertices of the cells it refined (its own and its ghosts),
    // and on a curved boundary the refined ones reach further out than the coarse ones:
    // reduce over the ranks so that every rank packs the same box.
    lower = {1e300, 1e300, 1e300};
    upper = {-1e300, -1e300, -1e300};
    for (const auto &v : tria.get_vertices ())
      for (unsigned int d = 0; d < 3; ++d)
        {
          lower[d] = std::min (lower[d], v[d]);
          upper[d] = std::max (upper[d], v[d]);
        }
    for (unsigned int d = 0; d < 3; ++d)
      {
        lower[d] = dealii::Utilities::MPI::min (lower[d], MPI_COMM_WORLD);
        upper[d] = dealii::Utilities::MPI::max (upper[d], MPI_COMM_WORLD);
      }
  }

  int
  HostMesh::material_id_at (const base::Vec3 &x) const
  {
    // Walk the coarse cells, which every rank holds, then descend: the answer does not
    // depend on the partition.
    const dealii::Point<3> p = to_point (x);
    const dealii::MappingQ1<3> mapping;
    for (auto cell = tria.begin (0); cell != tria.end (0); ++cell)
      {
        auto c = cell;
        bool inside = false;
        try
          {
            inside = dealii::GeometryInfo<3>::is_inside_unit_cell (
              mapping.transform_real_to_unit_cell (c, p), 1e-10);
          }
        catch (const dealii::Mapping<3>::ExcTransformationFailed &)
          {
            inside = false;
          }
        if (inside)
          return static_cast<int> (c->material_id ());
      }
    return -1;
  }

  double
  HostMesh::signed_distance (const base::Vec3 &x) const
  {
    switch (kind)
      {
        case Shape::box:
          return box_signed_distance (x, lower, upper);
        case Shape::cylinder:
          {
            const base::Vec3 d = x - cylinder_centre;
            const double along = d[cylinder_axis];
            const double across = std::sqrt (std::max (0., base::norm_square (d) - along * along));
            return capped_signed_distance (across - cylinder_radius, std::abs (along) - 0.5 * cylinder_length);
          }
        case Shape::gmsh:
          break;
      }
    throw base::InputError ("a dense packing needs a box or cylinder host mesh; for a gmsh mesh, "
                            "fill a 'Zone' made of boxes, spheres and cylinders inside it");
  }

  bool
  HostMesh::contains (const base::Vec3 &x) const
  {
    return contains_sphere (x, 0.);
  }

  bool
  HostMesh::contains_sphere (const base::Vec3 &x, const double r) const
  {
    switch (kind)
      {
        case Shape::box:
          for (unsigned int d = 0; d < 3; ++d)
            if (x[d] - r < lower[d] || x[d] + r > upper[d])
              return false;
          return true;
        case Shape::cylinder:
          {
            const base::Vec3 d = x - cylinder_centre;
            const double along = d[cylinder_axis];
            const double across = std::sqrt (base::norm_square (d) - along * along);
            return std::abs (along) + r <= 0.5 * cylinder_length && across + r <= cylinder_radius;
          }
        case Shape::gmsh:
          return material_id_at (x) >= 0;
      }
    return false;
  }

  void
  HostMesh::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("mesh");
    s.set ("shape", kind == Shape::box ? "box" : (kind == Shape::cylinder ? "cylinder" : "gmsh"));
    for (unsigned int d = 0; d < 3; ++d)
      {
        s.set (std::string ("lower corner ") + "xyz"[d], lower[d]);
        s.set (std::string ("upper corner ") + "xyz"[d], upper[d]);
      }
    if (kind == Shape::cylinder)
      {
        s.set ("cylinder radius", cylinder_radius);
        s.set ("cylinder length", cylinder_length);
        s.set ("cylinder axis", std::string (1, "xyz"[cylinder_axis]));
      }
    s.set ("cells", static_cast<double> (tria.n_global_active_cells ()));
  }
} // namespace spall::mesh
