// The pieces of a shell's surface mesh: plates, cylinders, gmsh files (shell_geometry.h).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/fem/shell_element.h>
#include <spall/fem/shell_geometry.h>
#include <spall/io/file_text.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace spall::fem
{
  void
  SurfaceCells::append (const SurfaceCells &other)
  {
    const auto offset = static_cast<unsigned int> (vertices.size ());
    vertices.insert (vertices.end (), other.vertices.begin (), other.vertices.end ());
    for (dealii::CellData<2> cell : other.cells)
      {
        for (unsigned int &v : cell.vertices)
          v += offset;
        cells.push_back (cell);
      }
  }

  void
  ShellGeometry::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_choice (prm, "Geometry", "plate", "plate|cylinder|mesh",
                          "plate: the parallelogram Corner + s Edge 1 + t Edge 2 (s, t in [0, 1]), normal Edge 1 x "
                          "Edge 2; cylinder: the surface at Radius about the axis from Axis start to Axis end, from "
                          "Angle from to Angle to, normal outward; mesh: the quadrilaterals of Mesh file.");
    base::declare_vec3 (prm, "Corner", {0., 0., 0.}, -1e4, 1e4, "m", "Plate: its first corner.");
    base::declare_vec3 (prm, "Edge 1", {1., 0., 0.}, -1e4, 1e4, "m", "Plate: the edge from Corner along the first subdivision.");
    base::declare_vec3 (prm, "Edge 2", {0., 1., 0.}, -1e4, 1e4, "m", "Plate: the edge from Corner along the second.");
    prm.declare_entry ("Subdivisions", "4, 4", dealii::Patterns::List (dealii::Patterns::Integer (1, 100000), 2, 2, ","),
                       "[-] Cells along Edge 1 and Edge 2 (plate), or around and along the axis (cylinder).");
    base::declare_vec3 (prm, "Axis start", {0., 0., 0.}, -1e4, 1e4, "m", "Cylinder: the start of its axis.");
    base::declare_vec3 (prm, "Axis end", {0., 0., 1.}, -1e4, 1e4, "m", "Cylinder: the end of its axis.");
    base::declare_double (prm, "Radius", 0.5, 0., 1e4, "m", "Cylinder: the radius of its mid-surface.");
    base::declare_double (prm, "Angle from", 0., -360., 360., "degree",
                          "Cylinder: where the sector starts, about the axis from 'Angle zero direction'.");
    base::declare_double (prm, "Angle to", 360., -360., 720., "degree",
                          "Cylinder: where it ends (Angle from + 360: the closed tube).");
    base::declare_vec3 (prm, "Angle zero direction", {1., 0., 0.}, -1e4, 1e4, "-",
                        "Cylinder: the direction of angle 0 (projected on the plane normal to the axis).");
    base::declare_string (prm, "Mesh file", "",
                          "mesh: a gmsh .msh file of quadrilaterals (relative to the scene file).");
    base::declare_double (prm, "Mesh scale", 1., 1e-9, 1e9, "-", "mesh: the factor its coordinates are multiplied by.");
  }

  void
  ShellGeometry::parse_parameters (const dealii::ParameterHandler &prm, const std::string &piece_where,
                                   const std::string &scene_file)
  {
    where = piece_where;
    kind = prm.get ("Geometry");
    corner = base::get_vec3 (prm, "Corner");
    edge_1 = base::get_vec3 (prm, "Edge 1");
    edge_2 = base::get_vec3 (prm, "Edge 2");
    const auto n = dealii::Utilities::split_string_list (prm.get ("Subdivisions"), ',');
    n_1 = static_cast<unsigned int> (std::stoi (n[0]));
    n_2 = static_cast<unsigned int> (std::stoi (n[1]));
    axis_start = base::get_vec3 (prm, "Axis start");
    axis_end = base::get_vec3 (prm, "Axis end");
    radius = prm.get_double ("Radius");
    angle_from = prm.get_double ("Angle from");
    angle_to = prm.get_double ("Angle to");
    zero_direction = base::get_vec3 (prm, "Angle zero direction");
    scale = prm.get_double ("Mesh scale");
    file = prm.get ("Mesh file");
    if (kind == "plate")
      base::check_input (norm (cross (edge_1, edge_2)) > 1e-12 * norm_square (edge_1 + edge_2),
                         where + ", entries 'Edge 1' and 'Edge 2': they must span a plane (got " +
                           base::to_string (edge_1) + " and " + base::to_string (edge_2) + ")");
    if (kind == "cylinder")
      {
        const base::Vec3 axis = axis_end - axis_start;
        base::check_input (norm (axis) > 0., where + ", entries 'Axis start' and 'Axis end': the axis has no length");
        base::check_input (radius > 0., where + ", entry 'Radius': a cylinder needs a radius > 0");
        base::check_input (angle_to > angle_from && angle_to - angle_from <= 360.,
                           where + ", entries 'Angle from' and 'Angle to': 'Angle to' must exceed 'Angle from' by "
                                   "at most 360 degrees (got " + base::exact_text (angle_from) + " and " +
                             base::exact_text (angle_to) + ")");
        base::check_input (norm (cross (axis, zero_direction)) > 1e-9 * norm (axis) * norm (zero_direction),
                           where + ", entry 'Angle zero direction': it must not be parallel to the axis");
      }
    if (kind == "mesh")
      {
        base::check_input (!file.empty (), where + ", entry 'Mesh file': 'Geometry = mesh' needs a gmsh file");
        if (!std::filesystem::path (file).is_absolute ())
          file = (std::filesystem::path (scene_file).parent_path () / file).string ();
      }
  }

  namespace
  {
    dealii::Point<3>
    point (const base::Vec3 &x)
    {
      return {x.x, x.y, x.z};
    }

    /** The structured grid of (n_1 + 1) × (n_2 + 1) vertices at @p at (i, j), wrapped around in i when @p closed. */
    template <typename At>
    SurfaceCells
    structured (const unsigned int n_1, const unsigned int n_2, const bool closed, const unsigned int piece, const At &at)
    {
      SurfaceCells s;
      const unsigned int columns = closed ? n_1 : n_1 + 1;
      for (unsigned int j = 0; j <= n_2; ++j)
        for (unsigned int i = 0; i < columns; ++i)
          s.vertices.push_back (point (at (i, j)));
      auto index = [columns] (const unsigned int i, const unsigned int j) { return j * columns + i % columns; };
      for (unsigned int j = 0; j < n_2; ++j)
        for (unsigned int i = 0; i < n_1; ++i)
          {
            dealii::CellData<2> cell;
            cell.vertices = {index (i, j), index (i + 1, j), index (i, j + 1), index (i + 1, j + 1)};
            cell.material_id = piece;
            s.cells.push_back (cell);
          }
      return s;
    }

    SurfaceCells
    read_quadrilaterals (const std::string &file, const double scale, const unsigned int piece, const std::string &where)
    {
      io::require_regular_file (file, "the gmsh file of " + where + " (entry 'Mesh file')");
      std::ifstream in (file);
      dealii::Triangulation<2, 3> serial;
      dealii::GridIn<2, 3> grid_in;
      grid_in.attach_triangulation (serial);
      try
        {
          grid_in.read_msh (in);
        }
      catch (const dealii::ExceptionBase &e)
        {
          std::ostringstream info;
          e.print_info (info);
          throw base::InputError (where + ", entry 'Mesh file': cannot read '" + file +
                                  "' as a surface of quadrilaterals: " + info.str ());
        }
      SurfaceCells s;
      std::map<unsigned int, unsigned int> renumbered;
      for (const auto &cell : serial.active_cell_iterators ())
        {
          base::check_input (cell->reference_cell () == dealii::ReferenceCells::Quadrilateral,
                             where + ", entry 'Mesh file': '" + file + "' holds triangles; the shell's element is a "
                                     "quadrilateral (mesh the surface with quadrilaterals, gmsh's 'Recombine')");
          dealii::CellData<2> data;
          for (unsigned int v = 0; v < 4; ++v)
            {
              const auto [at, fresh] = renumbered.emplace (cell->vertex_index (v), s.vertices.size ());
              if (fresh)
                s.vertices.push_back (scale * cell->vertex (v));
              data.vertices[v] = at->second;
            }
          data.material_id = piece;
          s.cells.push_back (data);
        }
      return s;
    }
  } // namespace

  SurfaceCells
  ShellGeometry::cells (const unsigned int piece) const
  {
    if (kind == "plate")
      return structured (n_1, n_2, false, piece, [this] (const unsigned int i, const unsigned int j) {
        return corner + (double (i) / n_1) * edge_1 + (double (j) / n_2) * edge_2;
      });
    if (kind == "cylinder")
      {
        const base::Vec3 axis = axis_end - axis_start, unit = (1. / norm (axis)) * axis;
        const base::Vec3 r0 = zero_direction - dot (zero_direction, unit) * unit;
        const base::Vec3 u0 = (1. / norm (r0)) * r0, u90 = cross (unit, u0);
        const bool closed = std::abs (angle_to - angle_from - 360.) < 1e-9;
        const double from = angle_from * M_PI / 180., span = (angle_to - angle_from) * M_PI / 180.;
        return structured (n_1, n_2, closed, piece, [&] (const unsigned int i, const unsigned int j) {
          const double theta = from + span * i / n_1;
          return axis_start + (double (j) / n_2) * axis + radius * (std::cos (theta) * u0 + std::sin (theta) * u90);
        });
      }
    return read_quadrilaterals (file, scale, piece, where);
  }

  std::string
  three_digits (const double x)
  {
    std::ostringstream text;
    text.precision (3);
    text << x;
    return text.str ();
  }

  void
  check_surface_cells (const SurfaceCells &surface, const double warping_limit, const std::string &where)
  {
    // Counter-clockwise: deal.II's vertices 0, 1, 3, 2. Two consistently oriented cells
    // run along their shared edge in opposite directions.
    const std::array<unsigned int, 4> ccw{{0, 1, 3, 2}};
    std::map<std::pair<unsigned int, unsigned int>, std::size_t> directed;
    for (std::size_t c = 0; c < surface.cells.size (); ++c)
      {
        const auto &v = surface.cells[c].vertices;
        std::array<base::Vec3, 4> p;
        for (unsigned int k = 0; k < 4; ++k)
          {
            const dealii::Point<3> &x = surface.vertices[v[ccw[k]]];
            p[k] = {x[0], x[1], x[2]};
          }
        const base::Vec3 centre = 0.25 * (p[0] + p[1] + p[2] + p[3]);
        const std::string cell = "the cell of centre (" + base::to_string (centre) + ")";
        for (unsigned int k = 0; k < 4; ++k)
          {
            const auto [at, fresh] = directed.emplace (std::make_pair (v[ccw[k]], v[ccw[(k + 1) % 4]]), c);
            base::check_input (fresh, where + ": " + cell + " and its neighbour run along their shared edge in the "
                                              "same direction: their normals are opposite (orient the mesh's cells "
                                              "consistently)");
          }
        const double diagonals = norm (p[2] - p[0]) + norm (p[3] - p[1]);
        const base::Vec3 s3 = cross (p[2] - p[0], p[3] - p[1]);
        base::check_input (norm (s3) > 1e-10 * diagonals * diagonals, where + ": " + cell + " has no area");
        const ShellFrame frame (p);
        // Each corner lies |h·ẑ| / 4 from the mean plane; over the mean diagonal.
        const double warp = std::abs (dot (frame.e3, p[0] - p[1] + p[2] - p[3])) / (2. * diagonals);
        base::check_input (warp <= warping_limit,
                           where + ": " + cell + " is warped by " + three_digits (warp) +
                             " (corners' distance from their mean plane over the mean diagonal), above 'Warping limit' = " +
                             base::exact_text (warping_limit) + ": refine the mesh there or raise the limit");
      }
  }
} // namespace spall::fem
