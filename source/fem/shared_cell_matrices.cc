#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/tria.h>

#include <spall/base/cpu_clones.h>
#include <spall/fem/cell_shape.h>
#include <spall/fem/element_stiffness.h>
#include <spall/fem/ghost_traffic.h>
#include <spall/fem/global_cell_order.h>
#include <spall/fem/shared_cell_matrices.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace spall::fem
{
  void
  SharedCellMatrices::find_shapes (const dealii::DoFHandler<3> &dofs, const PointWeight *weight,
                                   const unsigned int degree)
  {
    dofs_per_cell = dofs.get_fe ().n_dofs_per_cell ();
    matrices.clear ();
    cell_shape.clear ();
    cell_dofs.clear ();
    keys.clear ();
    smallest_offsets.clear ();
    weighted_matrices.clear ();
    weighted_shape.clear ();
    weighted_cell_dofs.clear ();
    weighted_cells.clear ();
    weighted_gauss.clear ();
    const dealii::QGauss<3> gauss (degree + 1);
    initialize_relevant_vector (dofs, x_relevant);
    initialize_relevant_vector (dofs, y_relevant);
    std::map<CellShapeKey, std::uint32_t> shapes;
    std::vector<dealii::types::global_dof_index> indices (dofs_per_cell);
    const auto &partitioner = *x_relevant.get_partitioner ();
    // The owned and ghost cells in the order every rank takes (global_cell_order.h).
    for (const auto &cell : cells_in_global_order (dofs))
      {
        if (weight)
          {
            std::vector<double> w = quadrature_weights (cell, gauss, *weight);
            if (all_equal (w, 0.))
              continue; // the DEM core: no stiffness
            if (!all_equal (w, 1.))
              {
                weighted_shape.push_back (static_cast<std::uint32_t> (weighted_cells.size ()));
                weighted_cells.push_back (cell);
                weighted_gauss.push_back (std::move (w));
                cell->get_dof_indices (indices);
                for (const auto dof : indices)
                  weighted_cell_dofs.push_back (partitioner.global_to_local (dof));
                continue;
              }
          }
        const CellShapeKey key = cell_shape_key (cell);
        const auto [at, is_new] = shapes.emplace (key, static_cast<std::uint32_t> (keys.size ()));
        const VertexOffsets offsets = vertex_offsets (cell);
        if (is_new)
          {
            keys.push_back (key);
            smallest_offsets.push_back (offsets);
          }
        else if (offsets < smallest_offsets[at->second])
          smallest_offsets[at->second] = offsets;
        cell_shape.push_back (at->second);
        cell->get_dof_indices (indices);
        for (const auto dof : indices)
          cell_dofs.push_back (partitioner.global_to_local (dof));
      }
  }

  void
  SharedCellMatrices::compute_matrices (const dealii::FiniteElement<3> &fe, const unsigned int degree,
                                        const base::ElasticMaterial &material)
  {
    const dealii::MappingQ1<3> mapping;
    const dealii::QGauss<3> gauss (degree + 1);
    dealii::FullMatrix<double> k;
    dealii::Triangulation<3> cell;
    matrices.clear ();
    // Each shape's matrix on the geometry every rank agrees on (cell_shape.h), with
    // FEValues made anew: it would take the one cell of a remade triangulation for
    // the cell it last saw and keep its Jacobians.
    for (const VertexOffsets &offsets : agreed_offsets (keys, smallest_offsets))
      {
        shape_cell (offsets, cell);
        dealii::FEValues<3> values (mapping, fe, gauss, dealii::update_gradients | dealii::update_JxW_values);
        values.reinit (cell.begin_active ());
        element_stiffness_matrix (values, material, k);
        // Symmetric: row j is column j.
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            matrices.push_back (k (i, j));
      }
    // A weighted cell's matrix on its own geometry, with an FEValues of its own (one
    // reused would take the Jacobians of the cell it saw last for a translate of it):
    // every rank holding the cell computes the same one.
    for (std::size_t c = 0; c < weighted_cells.size (); ++c)
      {
        dealii::FEValues<3> values (mapping, fe, gauss, dealii::update_gradients | dealii::update_JxW_values);
        values.reinit (weighted_cells[c]);
        element_stiffness_matrix (values, material, k, &weighted_gauss[c]);
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          for (unsigned int i = 0; i < dofs_per_cell; ++i)
            weighted_matrices.push_back (k (i, j));
      }
    weighted_cells.clear ();
    weighted_gauss.clear ();
  }

  namespace
  {
    /**
     * y += K x_e for two cells of one shape at once: each column of K, loaded once,
     * serves both, which halves the loads per multiply-add (the kernel is bound by them).
     */
    template <unsigned int n>
    SPALL_ALWAYS_INLINE void
    add_two_cell_products (double *y, const double *x, const double *k, const std::uint32_t *first,
                           const std::uint32_t *second)
    {
      double xa[n], xb[n], ya[n] = {}, yb[n] = {};
      for (unsigned int i = 0; i < n; ++i)
        {
          xa[i] = x[first[i]];
          xb[i] = x[second[i]];
        }
      // Column by column: the inner loop has no reduction, so it vectorises.
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          {
            ya[i] += k[n * j + i] * xa[j];
            yb[i] += k[n * j + i] * xb[j];
          }
      for (unsigned int i = 0; i < n; ++i)
        y[first[i]] += ya[i];
      for (unsigned int i = 0; i < n; ++i)
        y[second[i]] += yb[i];
    }

    template <unsigned int n>
    SPALL_ALWAYS_INLINE void
    add_cell_product (double *y, const double *x, const double *k, const std::uint32_t *local)
    {
      double xe[n], ye[n] = {};
      for (unsigned int i = 0; i < n; ++i)
        xe[i] = x[local[i]];
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          ye[i] += k[n * j + i] * xe[j];
      for (unsigned int i = 0; i < n; ++i)
        y[local[i]] += ye[i];
    }

    /** y += K x over all cells, pairing consecutive cells of one shape. */
    template <unsigned int n>
    SPALL_ALWAYS_INLINE void
    add_products (double *y, const double *x, const double *matrices, const std::uint32_t *cell_shape,
                  const std::uint32_t *cell_dofs, const std::size_t cells)
    {
      std::size_t c = 0;
      for (; c + 1 < cells; c += 2)
        {
          const double *k = matrices + std::size_t (n) * n * cell_shape[c];
          if (cell_shape[c + 1] == cell_shape[c])
            add_two_cell_products<n> (y, x, k, cell_dofs + n * c, cell_dofs + n * (c + 1));
          else
            {
              add_cell_product<n> (y, x, k, cell_dofs + n * c);
              add_cell_product<n> (y, x, matrices + std::size_t (n) * n * cell_shape[c + 1], cell_dofs + n * (c + 1));
            }
        }
      if (c < cells)
        add_cell_product<n> (y, x, matrices + std::size_t (n) * n * cell_shape[c], cell_dofs + n * c);
    }

    // One version for CPUs with AVX2 and FMA, one for any x86-64, chosen when the
    // program loads: the kernel runs 1.7 times faster with the wider vectors
    // (doc/performance.md), and the binary still runs everywhere.
    SPALL_CPU_CLONES void
    add_products_q1 (double *y, const double *x, const double *matrices, const std::uint32_t *cell_shape,
                     const std::uint32_t *cell_dofs, const std::size_t cells)
    {
      add_products<24> (y, x, matrices, cell_shape, cell_dofs, cells);
    }

    SPALL_CPU_CLONES void
    add_products_q2 (double *y, const double *x, const double *matrices, const std::uint32_t *cell_shape,
                     const std::uint32_t *cell_dofs, const std::size_t cells)
    {
      add_products<81> (y, x, matrices, cell_shape, cell_dofs, cells);
    }
  } // namespace

  void
  SharedCellMatrices::vmult (Vector &y, const Vector &x) const
  {
    // y's owned dofs get every cell's term here, in the cells' global order: no
    // compress. Vectors of another layout (fewer ghosts) go through copies.
    const bool own_layout = x.get_partitioner () == partitioner () && y.get_partitioner () == partitioner ();
    const Vector &in = own_layout ? x : x_relevant;
    Vector &out = own_layout ? y : y_relevant;
    const bool had_ghosts = in.has_ghost_elements ();
    if (!own_layout)
      std::copy (x.begin (), x.begin () + x.locally_owned_size (), x_relevant.begin ());
    if (!had_ghosts || !own_layout)
      {
        count_ghost_update (*in.get_partitioner ());
        in.update_ghost_values ();
      }
    out = 0.;
    switch (dofs_per_cell)
      {
        case 24:
          add_products_q1 (out.begin (), in.begin (), matrices.data (), cell_shape.data (), cell_dofs.data (),
                           cell_shape.size ());
          add_products_q1 (out.begin (), in.begin (), weighted_matrices.data (), weighted_shape.data (),
                           weighted_cell_dofs.data (), weighted_shape.size ());
          break;
        case 81:
          add_products_q2 (out.begin (), in.begin (), matrices.data (), cell_shape.data (), cell_dofs.data (),
                           cell_shape.size ());
          add_products_q2 (out.begin (), in.begin (), weighted_matrices.data (), weighted_shape.data (),
                           weighted_cell_dofs.data (), weighted_shape.size ());
          break;
        default:
          throw std::logic_error ("SharedCellMatrices: FE_Q(1) or FE_Q(2) vector elements only");
      }
    if (own_layout)
      {
        out.zero_out_ghost_values ();
        if (!had_ghosts)
          x.zero_out_ghost_values ();
      }
    else
      copy_owned (y_relevant, y);
  }
} // namespace spall::fem
