// The shell's set-up: its parameters, mesh, dofs, masses and critical step (ShellPart, see shell_part.h).
#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/fem/global_cell_order.h>
#include <spall/fem/shell_part.h>
#include <spall/mesh/meshes.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace spall::fem
{
  void
  ShellPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    prm.enter_subsection ("Shell");
    base::declare_instances<ShellPiece> (prm, contents, "Shell", "Piece");
    base::declare_vec3 (prm, "Initial velocity", {}, -1e5, 1e5, "m/s", "Uniform initial velocity V.");
    base::declare_vec3 (prm, "Initial angular velocity", {}, -1e7, 1e7, "rad/s",
                        "Initial rigid rotation W about 'Rotation centre': v = V + W x (x - c), and the nodes' "
                        "angular velocity W.");
    base::declare_vec3 (prm, "Rotation centre", {}, -1e4, 1e4, "m", "Centre c of the initial rotation.");
    base::declare_vec3 (prm, "Gravity", {}, -1e3, 1e3, "m/s^2", "Acceleration of gravity: a force M g on every free node.");
    base::declare_double (prm, "Rayleigh alpha", 0., 0., 1e9, "1/s",
                          "Mass-proportional damping -alpha M v on every free dof (dynamic relaxation: about twice the "
                          "first angular frequency).");
    base::declare_double (prm, "Warping limit", 0.05, 0., 1., "-",
                          "The largest warp of a cell accepted: the distance of its corners from their mean plane "
                          "over its mean diagonal (the element is flat, SHELLS.md A1.8).");
    base::declare_instances<ShellImposedVelocity> (prm, contents, "Shell", "Imposed velocity");
    base::declare_instances<ShellPointLoad> (prm, contents, "Shell", "Point load");
    base::declare_instances<ShellSurfaceLoad> (prm, contents, "Shell", "Surface load");
    base::declare_instances<ShellProbe> (prm, contents, "Shell", "Probe");
    prm.leave_subsection ();
  }

  ShellPart::ShellPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, mesh::Meshes &meshes,
                        const std::string &scene_file, const double max_cells)
    : host (&meshes.host ())
  {
    prm.enter_subsection ("Shell");
    base::for_each_instance (prm, contents, "Shell", "Piece", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               ShellPiece &piece = pieces.emplace_back ();
                               piece.name = name;
                               piece.parse_parameters (prm, where, scene_file);
                             });
    base::check_input (!pieces.empty (), scene_file + ", subsection 'Shell': a shell needs at least one subsection "
                                                      "'Piece' (its geometry, material and thickness)");
    const base::HomogeneousMotion initial_motion{base::get_vec3 (prm, "Initial velocity"),
                                                 base::get_vec3 (prm, "Initial angular velocity"), {},
                                                 base::get_vec3 (prm, "Rotation centre")};
    gravity = base::get_vec3 (prm, "Gravity");
    rayleigh_alpha = prm.get_double ("Rayleigh alpha");
    const double warping_limit = prm.get_double ("Warping limit");
    read_loads_and_probes (prm, contents, scene_file);
    prm.leave_subsection ();

    make_mesh (meshes, warping_limit, max_cells);
    fe = std::make_unique<dealii::FESystem<2, 3>> (dealii::FE_Q<2, 3> (1), 6);
    dof_handler = std::make_unique<dealii::DoFHandler<2, 3>> (*surface);
    dof_handler->distribute_dofs (*fe);
    number_cells ();
    compute_lumped_mass ();
    select_loads ();
    set_initial_velocity (initial_motion);
    element_time_step = parallel::min (compute_element_time_step ());
    if (rayleigh_alpha > 0.)
      {
        // Explicit damping -alpha M v shortens the stable step: with xi = alpha / (2 omega),
        // dt <= 2 / omega (sqrt(1 + xi^2) - xi).
        const double omega = 2. / element_time_step, xi = 0.5 * rayleigh_alpha / omega;
        element_time_step *= std::sqrt (1. + xi * xi) - xi;
      }
  }

  ShellPart::~ShellPart () = default;

  void
  ShellPart::read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                    const std::string &scene_file)
  {
    base::for_each_instance (prm, contents, "Shell", "Imposed velocity", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               ShellImposedVelocity &motion = imposed.emplace_back ();
                               motion.name = name;
                               motion.reaction = time::ReactionRecord (name);
                               motion.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Shell", "Point load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               ShellPointLoad &load = point_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Shell", "Surface load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               ShellSurfaceLoad &load = surface_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Shell", "Probe", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               probes.emplace_back ().parse_parameters (prm, name, where);
                             });
  }

  void
  ShellPart::make_mesh (mesh::Meshes &meshes, const double warping_limit, const double max_cells)
  {
    SurfaceCells all;
    for (unsigned int p = 0; p < pieces.size (); ++p)
      {
        // A generated piece is counted before it is made (a typo of 'Subdivisions' asks for billions).
        const ShellGeometry &g = pieces[p].geometry;
        const double asked = all.cells.size () + (g.kind == "mesh" ? 0. : double (g.n_1) * g.n_2);
        base::check_input (asked <= max_cells, pieces[p].where + ", entry 'Subdivisions': the shell's pieces up to this one "
                                                                 "have " + base::exact_text (asked) + " cells, more than the " +
                                                 base::exact_text (std::floor (max_cells)) + " that 'Memory limit' in "
                                                 "subsection 'Simulation' allows");
        const SurfaceCells piece = g.cells (p);
        base::check_input (all.cells.size () + piece.cells.size () <= max_cells,
                           pieces[p].where + ", entry 'Mesh file': the shell's pieces up to this one have more cells "
                                             "than the " + base::exact_text (std::floor (max_cells)) +
                             " that 'Memory limit' in subsection 'Simulation' allows");
        check_surface_cells (piece, warping_limit, pieces[p].where);
        all.append (piece);
      }
    surface = &meshes.surface ("shell");
    try
      {
        surface->create_triangulation (all.vertices, all.cells, dealii::SubCellData ());
      }
    catch (const dealii::ExceptionBase &e)
      {
        std::ostringstream info;
        e.print_info (info);
        throw base::InputError (pieces.front ().where + ": deal.II cannot make a mesh of the shell's pieces: " + info.str ());
      }
  }

  void
  ShellPart::number_cells ()
  {
    const dealii::IndexSet relevant = dealii::DoFTools::extract_locally_relevant_dofs (*dof_handler);
    const auto layout = std::make_shared<dealii::Utilities::MPI::Partitioner> (dof_handler->locally_owned_dofs (),
                                                                               relevant, dof_handler->get_communicator ());
    for (Vector *w : {&u, &v, &force, &mass, &inverse_mass, &previous_v, &last_reaction})
      w->reinit (layout);
    if (rayleigh_alpha > 0.)
      damping_force.reinit (layout);
    // deal.II's vertices are lexicographic; the element's run counter-clockwise.
    const std::array<unsigned int, 4> position_of_vertex{{0, 1, 3, 2}};
    std::vector<dealii::types::global_dof_index> indices (fe->n_dofs_per_cell ());
    const unsigned int n_owned = u.locally_owned_size ();
    node_of.assign (n_owned, {});
    component_of.assign (n_owned, 0);
    cells.clear ();
    for (const auto &cell : cells_in_global_order (*dof_handler))
      {
        Cell c;
        cell->get_dof_indices (indices);
        for (unsigned int k = 0; k < indices.size (); ++k)
          {
            const auto [component, vertex] = fe->system_to_component_index (k);
            const unsigned int node = position_of_vertex[vertex], at = 6 * node + component;
            c.dof[at] = layout->global_to_local (indices[k]);
            const dealii::Point<3> x = cell->vertex (vertex);
            c.reference[node] = {x[0], x[1], x[2]};
            if (c.dof[at] < n_owned)
              {
                node_of[c.dof[at]] = c.reference[node];
                component_of[c.dof[at]] = component;
              }
          }
        c.piece = cell->material_id ();
        c.active_index = cell->active_cell_index ();
        c.owned = cell->is_locally_owned ();
        cells.push_back (c);
      }
    states.assign (cells.size (), {});
    state_of_active.clear ();
    for (std::size_t c = 0; c < cells.size (); ++c)
      {
        states[c].thickness = pieces[cells[c].piece].section.thickness;
        state_of_active[cells[c].active_index] = c;
      }
    n_global_cells = surface->n_global_active_cells ();
  }

  time::DofView
  ShellPart::dofs ()
  {
    return {u.locally_owned_size (), u.begin (), v.begin (), force.begin (), mass.begin (), inverse_mass.begin ()};
  }

  void
  ShellPart::update_motion_ghosts ()
  {
    u.update_ghost_values ();
    v.update_ghost_values ();
  }

  std::vector<double>
  ShellPart::owned_node_thickness () const
  {
    std::vector<double> thickness (node_of.size (), 0.);
    for (const Cell &c : cells)
      for (const unsigned int i : c.dof)
        if (i < thickness.size ())
          thickness[i] = std::max (thickness[i], pieces[c.piece].section.thickness);
    return thickness;
  }

  void
  ShellPart::compute_lumped_mass ()
  {
    // Summed over the owned and ghost cells in their global order: the same masses for
    // any partition (global_cell_order.h).
    for (const Cell &c : cells)
      {
        const ShellSection &s = pieces[c.piece].section;
        const ShellFrame frame (c.reference);
        double shortest = 1e300;
        for (unsigned int n = 0; n < 4; ++n)
          shortest = std::min (shortest, norm (c.reference[(n + 1) % 4] - c.reference[n]));
        base::check_input (!c.owned || s.thickness <= shortest,
                           pieces[c.piece].where + ", entry 'Thickness': " + base::exact_text (s.thickness) +
                             " m is more than the shortest edge of the cell of centre (" +
                             base::to_string (0.25 * (c.reference[0] + c.reference[1] + c.reference[2] + c.reference[3])) +
                             "), " + three_digits (shortest) + " m: a shell is thin against its cells (coarsen the "
                             "mesh or model the part as a volume)");
        const double m = s.density * s.thickness * frame.area / 4.,
                     inertia = m * shell_inertia_per_mass (frame.area, s.thickness);
        for (unsigned int k = 0; k < 24; ++k)
          mass.local_element (c.dof[k]) += k % 6 < 3 ? m : inertia;
      }
    for (unsigned int i = 0; i < mass.locally_owned_size (); ++i)
      inverse_mass.local_element (i) = 1. / mass.local_element (i);
  }

  ShellDofs
  ShellPart::select_dofs (const std::string &region_spec, const ShellComponents &components,
                          const std::string &where) const
  {
    const mesh::Region region = mesh::Region::parse (region_spec, where + ", entry 'Region'", *host);
    ShellDofs selected;
    std::size_t nodes = 0;
    for (unsigned int i = 0; i < node_of.size (); ++i)
      if (region.contains (node_of[i]))
        {
          nodes += component_of[i] == 0 ? 1 : 0;
          if (components[component_of[i]])
            {
              selected.local.push_back (i);
              selected.component.push_back (component_of[i]);
            }
        }
    base::check_input (parallel::sum (nodes) > 0,
                       where + ", entry 'Region': region '" + region_spec + "' holds no node of the shell");
    return selected;
  }

  void
  ShellPart::select_loads ()
  {
    for (auto &motion : imposed)
      {
        motion.dofs = select_dofs (motion.region, motion.components, motion.where);
        for (const unsigned int i : motion.dofs.local)
          {
            base::check_input (inverse_mass.local_element (i) != 0.,
                               motion.where + ": a node is already driven by another imposed velocity; their regions "
                                              "must not overlap");
            inverse_mass.local_element (i) = 0.;
          }
      }
    const ShellComponents all{{true, true, true, true, true, true}};
    for (auto &load : point_loads)
      {
        load.dofs = select_dofs (load.region, all, load.where);
        std::vector<double> counts (6, 0.);
        for (const unsigned int c : load.dofs.component)
          counts[c] += 1.;
        parallel::sum_in_place (counts);
        std::copy (counts.begin (), counts.end (), load.count.begin ());
      }
    for (auto &load : surface_loads)
      {
        const mesh::Region region = mesh::Region::parse (load.region, load.where + ", entry 'Region'", *host);
        std::size_t owned = 0;
        for (unsigned int c = 0; c < cells.size (); ++c)
          {
            const auto &x = cells[c].reference;
            if (region.contains (0.25 * (x[0] + x[1] + x[2] + x[3])))
              {
                load.cells.push_back (c);
                owned += cells[c].owned ? 1 : 0;
              }
          }
        base::check_input (parallel::sum (owned) > 0, load.where + ", entry 'Region': region '" + load.region +
                                                        "' holds the centre of no cell of the shell");
      }
    for (auto &probe : probes)
      {
        ShellComponents one{};
        one[probe.component] = true;
        probe.dofs = select_dofs (probe.region, one, probe.where);
      }
  }

  void
  ShellPart::set_initial_velocity (const base::HomogeneousMotion &motion)
  {
    // Imposed dofs take theirs in start_half_step.
    for (unsigned int i = 0; i < node_of.size (); ++i)
      v.local_element (i) =
        component_of[i] < 3 ? motion.at (node_of[i])[component_of[i]] : motion.angular_velocity[component_of[i] - 3];
  }

  double
  ShellPart::compute_element_time_step () const
  {
    // Cached by the cell's shape in its own frame (a generated piece has few) and piece.
    std::map<std::array<long long, 7>, double> by_shape;
    double dt = 1e300;
    for (const Cell &c : cells)
      if (c.owned)
        {
          const ShellFrame frame (c.reference);
          const double unit = 1e-9 * std::sqrt (frame.area);
          std::array<long long, 7> key{};
          for (unsigned int n = 1; n < 4; ++n)
            {
              key[2 * n - 2] = std::llround ((frame.x[n] - frame.x[0]) / unit);
              key[2 * n - 1] = std::llround ((frame.y[n] - frame.y[0]) / unit);
            }
          key[6] = c.piece;
          auto found = by_shape.find (key);
          if (found == by_shape.end ())
            found = by_shape.emplace (key, shell_critical_step (pieces[c.piece].section, c.reference)).first;
          dt = std::min (dt, found->second);
        }
    return dt;
  }

  void
  ShellPart::describe (std::ostream &out) const
  {
    const double dt = parallel::min (element_time_step);
    if (parallel::this_rank () != 0)
      return;
    out << "shell: " << n_global_cells << " Belytschko-Lin-Tsay cells in " << pieces.size () << " piece"
        << (pieces.size () == 1 ? "" : "s") << ", " << dof_handler->n_dofs () << " dofs";
    for (const ShellPiece &p : pieces)
      out << "; " << p.name << ": " << p.geometry.kind << ", t = " << p.section.thickness << " m, E = "
          << p.section.youngs_modulus << " Pa, nu = " << p.section.poisson_ratio << ", rho = " << p.section.density
          << " kg/m^3, " << p.section.n_points << " points through the thickness"
          << (p.section.yield_stress > 0. ? ", J2 steel sigma_0 = " + base::exact_text (p.section.yield_stress) + " Pa" : "");
    out << "; element critical step " << dt << " s\n";
  }
} // namespace spall::fem
