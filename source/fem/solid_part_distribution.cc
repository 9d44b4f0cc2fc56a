// The FE solid on the partition of the host mesh: its share of the load, the transfer
// of its state when the scene repartitions, and where points lie in it (SolidPart, see
// solid_part.h).
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <spall/fem/solid_part.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <set>
#include <tuple>

namespace spall::fem
{
  namespace
  {
    /**
     * The work of one dof update, in DE updates (Part::local_load): an FE_Q(1) dof costs
     * about 4e-8 s a step with the operators of bench/fem, a DE update about 1.2e-8 s
     * (doc/performance.md).
     */
    constexpr double dof_cost = 3.;
  } // namespace

  double
  SolidPart::local_load () const
  {
    return dof_cost * static_cast<double> (v.locally_owned_size ());
  }

  void
  SolidPart::add_cell_weights (std::vector<unsigned int> &weights) const
  {
    // Each owned dof counts in the first of this rank's cells that holds it.
    std::set<dealii::types::global_dof_index> counted;
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    const dealii::IndexSet &owned = dof_handler.locally_owned_dofs ();
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          cell->get_dof_indices (cell_dofs);
          unsigned int fresh = 0;
          for (const auto dof : cell_dofs)
            fresh += owned.is_element (dof) && counted.insert (dof).second ? 1 : 0;
          weights[cell->active_cell_index ()] += static_cast<unsigned int> (dof_cost * fresh);
        }
  }

  void
  SolidPart::before_repartition ()
  {
    transfer = std::make_unique<Transfer> (dof_handler);
    const dealii::IndexSet relevant = dealii::DoFTools::extract_locally_relevant_dofs (dof_handler);
    for (auto [from, to] : {std::pair{&u, &transfer->u}, {&v, &transfer->v}, {&last_reaction, &transfer->reaction}})
      {
        to->reinit (dof_handler.locally_owned_dofs (), relevant, dof_handler.get_communicator ());
        to->copy_locally_owned_data_from (*from);
        to->update_ghost_values ();
      }
    transfer->solution.prepare_for_coarsening_and_refinement ({&transfer->u, &transfer->v, &transfer->reaction});
  }

  void
  SolidPart::after_repartition ()
  {
    build_on_partition ();
    std::vector<Vector *> moved = {&u, &v, &last_reaction};
    transfer->solution.interpolate (moved);
    transfer.reset ();
    ++repartitions;
  }

  std::vector<time::PointShape>
  SolidPart::locate (const std::vector<base::Vec3> &points, std::vector<unsigned int> &n_cells) const
  {
    const dealii::MappingQ1<3> mapping;
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    // Every rank packs the shape functions of its cells around each point, for all
    // their dofs (point, dof, component, N, grad N, the cell's id); the owner of each
    // dof takes them.
    std::vector<double> packed;
    n_cells.assign (points.size (), 0);
    // A cell around each point from the cache's tree of this rank's cells, the last one
    // found as the hint (a coupling band's DEs come in order), then its neighbours
    // around the point: a search of all cells per point took 4 minutes for 25,000 band
    // DEs in 36,000 cells.
    const dealii::GridTools::Cache<3> cache (host->triangulation (), mapping);
    dealii::Triangulation<3>::active_cell_iterator hint;
    for (std::size_t k = 0; k < points.size (); ++k)
      {
        const dealii::Point<3> p (points[k][0], points[k][1], points[k][2]);
        std::vector<std::pair<dealii::DoFHandler<3>::active_cell_iterator, dealii::Point<3>>> around;
        try
          {
            const auto first = dealii::GridTools::find_active_cell_around_point (cache, p, hint);
            if (first.first.state () == dealii::IteratorState::valid)
              {
                hint = first.first;
                const dealii::DoFHandler<3>::active_cell_iterator cell (&host->triangulation (), first.first->level (),
                                                                        first.first->index (), &dof_handler);
                around = dealii::GridTools::find_all_active_cells_around_point (mapping, dof_handler, p, 1e-10,
                                                                                {cell, first.second});
              }
          }
        catch (...)
          {
            // Not in this rank's part of the mesh.
          }
        for (const auto &[cell, reference] : around)
          if (cell->is_locally_owned ())
            {
              ++n_cells[k];
              dealii::FEValues<3> values (mapping, *fe, dealii::Quadrature<3> (reference),
                                          dealii::update_values | dealii::update_gradients);
              values.reinit (cell);
              cell->get_dof_indices (cell_dofs);
              const auto id = cell->id ().template to_binary<3> ();
              for (unsigned int j = 0; j < cell_dofs.size (); ++j)
                {
                  const unsigned int c = fe->system_to_component_index (j).first;
                  const dealii::Tensor<1, 3> g = values.shape_grad_component (j, 0, c);
                  const dealii::Point<3> node = mapping.transform_unit_to_real_cell (cell, fe->unit_support_point (j));
                  packed.insert (packed.end (), {static_cast<double> (k), static_cast<double> (cell_dofs[j]),
                                                 static_cast<double> (c), values.shape_value_component (j, 0, c),
                                                 g[0], g[1], g[2], double (id[0]), double (id[1]), double (id[2]),
                                                 double (id[3]), node[0], node[1], node[2]});
                }
            }
      }
    std::vector<double> counts (n_cells.begin (), n_cells.end ());
    parallel::sum_in_place (counts);
    for (std::size_t k = 0; k < counts.size (); ++k)
      n_cells[k] = static_cast<unsigned int> (counts[k]);
    // This rank's dofs' entries, in an order of global numbers (dof, point, cell), so
    // that a dof's forces from several entries add up the same way on any ranks.
    constexpr std::size_t width = 14;
    const dealii::IndexSet &owned = dof_handler.locally_owned_dofs ();
    std::vector<std::vector<double>> mine;
    for (const auto &from_rank : dealii::Utilities::MPI::all_gather (MPI_COMM_WORLD, packed))
      for (std::size_t j = 0; j + width <= from_rank.size (); j += width)
        if (owned.is_element (static_cast<dealii::types::global_dof_index> (from_rank[j + 1])))
          mine.emplace_back (from_rank.begin () + j, from_rank.begin () + j + width);
    auto order = [] (const std::vector<double> &e) {
      return std::make_tuple (e[1], e[0], e[7], e[8], e[9], e[10]);
    };
    std::sort (mine.begin (), mine.end (),
               [&order] (const std::vector<double> &a, const std::vector<double> &b) { return order (a) < order (b); });
    std::vector<time::PointShape> shapes;
    for (const std::vector<double> &e : mine)
      {
        const auto point = static_cast<std::uint32_t> (e[0]);
        const auto dof = static_cast<dealii::types::global_dof_index> (e[1]);
        // A point on a face, an edge or a vertex takes the mean over its cells.
        const double share = 1. / static_cast<double> (n_cells[point]);
        shapes.push_back ({point, static_cast<std::uint32_t> (owned.index_within_set (dof)),
                           static_cast<unsigned int> (e[2]), share * e[3], share * base::Vec3{e[4], e[5], e[6]},
                           base::Vec3{e[11], e[12], e[13]}});
      }
    return shapes;
  }
} // namespace spall::fem
