#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>

#include <spall/bars/bar_part.h>
#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/fem/solid_part.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/tie/bar_solid_tie.h>

#include <ostream>

namespace spall::tie
{
  namespace
  {
    struct TieSettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_string (prm, "Bar nodes", "none",
                              "The bar nodes welded to the solid: those in this region (" + mesh::Region::syntax () +
                                "). Each must lie inside the solid.");
        base::declare_choice (prm, "Rotations", "tied", "tied|free",
                              "tied: the nodes turn with the solid (a weld, a clamped end); free: they only "
                              "follow its motion (a pin).");
      }
    };

    /** grad N × e_c: the angular velocity that a unit velocity of a dof of component c gives, doubled. */
    base::Vec3
    curl_of_unit (const base::Vec3 &g, const unsigned int c)
    {
      switch (c)
        {
          case 0:
            return {0., g[2], -g[1]};
          case 1:
            return {-g[2], 0., g[0]};
          default:
            return {g[1], -g[0], 0.};
        }
    }

    /** For each dof of @p cell: global index, component, shape value and gradient at @p reference. */
    void
    append_shape_functions (const dealii::MappingQ1<3> &mapping, const dealii::FESystem<3> &fe,
                            const dealii::DoFHandler<3>::active_cell_iterator &cell,
                            const dealii::Point<3> &reference, std::vector<double> &packed)
    {
      dealii::FEValues<3> values (mapping, fe, dealii::Quadrature<3> (reference),
                                  dealii::update_values | dealii::update_gradients);
      values.reinit (cell);
      std::vector<dealii::types::global_dof_index> cell_dofs (fe.n_dofs_per_cell ());
      cell->get_dof_indices (cell_dofs);
      for (unsigned int k = 0; k < cell_dofs.size (); ++k)
        {
          const unsigned int c = fe.system_to_component_index (k).first;
          const dealii::Tensor<1, 3> g = values.shape_grad_component (k, 0, c);
          packed.insert (packed.end (), {static_cast<double> (cell_dofs[k]), static_cast<double> (c),
                                         values.shape_value_component (k, 0, c), g[0], g[1], g[2]});
        }
    }
  } // namespace

  void
  BarSolidTie::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<TieSettings> (prm, contents, "", "Tie");
  }

  BarSolidTie::BarSolidTie (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                            const mesh::HostMesh &mesh, fem::SolidPart &solid, bars::BarPart &bars,
                            const std::string &scene_file)
    : solid (solid), bars (bars)
  {
    for (const auto &name : contents.instances ("", "Tie"))
      {
        const std::string where = scene_file + ", subsection '" + name + "'";
        prm.enter_subsection (name);
        const std::string region_text = prm.get ("Bar nodes");
        const bool tie_rotations = prm.get ("Rotations") == "tied";
        prm.leave_subsection ();
        const mesh::Region region = mesh::Region::parse (region_text, where + ", entry 'Bar nodes'", mesh);
        std::size_t found = 0;
        for (std::uint32_t node = 0; node < bars.n_nodes (); ++node)
          if (region.contains (bars.positions ()[node]))
            {
              bars.tie_node (node, tie_rotations, where);
              locate (bars.positions ()[node], bars.masses ()[node], static_cast<std::uint32_t> (nodes.size ()),
                      where);
              nodes.push_back (node);
              rotations.push_back (tie_rotations ? 1 : 0);
              ++found;
            }
        base::check_input (found > 0, where + ": region '" + region_text + "' (entry 'Bar nodes') holds no bar node");
        ++n_ties;
      }
    buffer.assign (6 * nodes.size (), 0.);
  }

  void
  BarSolidTie::locate (const base::Vec3 &x, const double node_mass, const std::uint32_t tied_index,
                       const std::string &where)
  {
    const dealii::MappingQ1<3> mapping;
    const dealii::Point<3> p (x[0], x[1], x[2]);
    const dealii::FESystem<3> &fe = solid.finite_element ();
    // A node on a face, an edge or a vertex lies in several cells: it takes the mean of
    // their shape functions' gradients (their mean rotation), whichever ranks own them,
    // so that the result does not depend on the partition.
    std::vector<double> packed;
    unsigned int n_cells = 0;
    try
      {
        for (const auto &[cell, reference] : dealii::GridTools::find_all_active_cells_around_point (
               mapping, solid.dofs (), p, 1e-10))
          if (cell->is_locally_owned ())
            {
              append_shape_functions (mapping, fe, cell, reference, packed);
              ++n_cells;
            }
      }
    catch (...)
      {
        // Not in this rank's part of the mesh.
      }
    const unsigned int total_cells = dealii::Utilities::MPI::sum (n_cells, MPI_COMM_WORLD);
    base::check_input (total_cells > 0, where + ": the bar node at " + base::to_string (x) +
                                          " lies outside the solid; a tied node must be inside it (entry 'Bar nodes')");
    const double share = 1. / static_cast<double> (total_cells);

    // Each rank keeps the dofs it owns, and gives them their share of the node's mass.
    const auto &owned = solid.velocity ();
    for (const auto &from_rank : dealii::Utilities::MPI::all_gather (MPI_COMM_WORLD, packed))
      for (std::size_t j = 0; j + 5 < from_rank.size (); j += 6)
        {
          const auto dof = static_cast<dealii::types::global_dof_index> (from_rank[j]);
          if (!owned.in_local_range (dof))
            continue;
          const Weight w{tied_index, static_cast<unsigned int> (from_rank[j + 1]), dof, share * from_rank[j + 2],
                         share * base::Vec3{from_rank[j + 3], from_rank[j + 4], from_rank[j + 5]}};
          solid.add_tied_mass (dof, w.value * node_mass);
          weights.push_back (w);
        }
  }

  void
  BarSolidTie::add_forces (double, double)
  {
    // The elements' forces are the same on every rank (rank 0 passes them on); the
    // interactions' are each rank's share.
    const bool first = parallel::this_rank () == 0;
    for (std::size_t i = 0; i < nodes.size (); ++i)
      {
        base::Vec3 f = bars.interaction_force (nodes[i]), m;
        if (first)
          {
            f += bars.element_force (nodes[i]);
            if (rotations[i])
              m = bars.element_moment (nodes[i]);
          }
        for (unsigned int d = 0; d < 3; ++d)
          {
            buffer[6 * i + d] = f[d];
            buffer[6 * i + 3 + d] = m[d];
          }
      }
    parallel::sum_in_place (buffer);
    total_force = base::Vec3{};
    for (std::size_t i = 0; i < nodes.size (); ++i)
      total_force += base::Vec3{buffer[6 * i], buffer[6 * i + 1], buffer[6 * i + 2]};
    for (const Weight &w : weights)
      {
        const double *fm = &buffer[6 * w.tied_index];
        const base::Vec3 moment{fm[3], fm[4], fm[5]};
        // f_k = N_k F_c + ½ (M × grad N_k)_c.
        solid.add_tied_force (w.dof, w.value * fm[w.component] + 0.5 * base::cross (moment, w.gradient)[w.component]);
      }
  }

  void
  BarSolidTie::constrain_velocities ()
  {
    std::fill (buffer.begin (), buffer.end (), 0.);
    const auto &v = solid.velocity ();
    for (const Weight &w : weights)
      {
        double *vw = &buffer[6 * w.tied_index];
        const double vk = v[w.dof];
        vw[w.component] += w.value * vk;
        const base::Vec3 turn = curl_of_unit (w.gradient, w.component);
        for (unsigned int d = 0; d < 3; ++d)
          vw[3 + d] += 0.5 * vk * turn[d];
      }
    parallel::sum_in_place (buffer);
    for (std::size_t i = 0; i < nodes.size (); ++i)
      {
        const double *vw = &buffer[6 * i];
        bars.set_tied_velocity (nodes[i], {vw[0], vw[1], vw[2]});
        if (rotations[i])
          bars.set_tied_angular_velocity (nodes[i], {vw[3], vw[4], vw[5]});
      }
  }

  void
  BarSolidTie::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("tie");
    s.set ("bar nodes", static_cast<double> (nodes.size ()));
    for (unsigned int d = 0; d < 3; ++d)
      s.set (std::string ("force on the solid ") + "xyz"[d], total_force[d]);
  }

  void
  BarSolidTie::describe (std::ostream &out) const
  {
    if (parallel::this_rank () != 0)
      return;
    std::size_t turning = 0;
    for (const auto r : rotations)
      turning += r;
    out << "tie: " << nodes.size () << " bar node(s) welded to the solid in " << n_ties << " subsection(s), "
        << turning << " with their rotations\n";
  }
} // namespace spall::tie
