#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <spall/base/cpu_clones.h>
#include <spall/fem/cell_shape.h>
#include <spall/fem/element_stiffness.h>
#include <spall/fem/shared_cell_matrices.h>

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

namespace spall::fem
{
  void
  SharedCellMatrices::reinit (const dealii::DoFHandler<3> &dofs, const unsigned int degree,
                              const base::ElasticMaterial &material, const Vector &layout)
  {
    const dealii::MappingQ1<3> mapping;
    dealii::FEValues<3> values (mapping, dofs.get_fe (), dealii::QGauss<3> (degree + 1),
                                dealii::update_gradients | dealii::update_JxW_values);
    dofs_per_cell = dofs.get_fe ().n_dofs_per_cell ();
    matrices.clear ();
    cell_shape.clear ();
    cell_dofs.clear ();
    std::map<CellShapeKey, std::uint32_t> shapes;
    dealii::FullMatrix<double> k;
    std::vector<dealii::types::global_dof_index> indices (dofs_per_cell);
    const auto &partitioner = *layout.get_partitioner ();
    for (const auto &cell : dofs.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          const auto [at, is_new] = shapes.emplace (cell_shape_key (cell), static_cast<std::uint32_t> (shapes.size ()));
          if (is_new)
            {
              values.reinit (cell);
              element_stiffness_matrix (values, material, k);
              // Symmetric: row j is column j.
              for (unsigned int j = 0; j < dofs_per_cell; ++j)
                for (unsigned int i = 0; i < dofs_per_cell; ++i)
                  matrices.push_back (k (i, j));
            }
          cell_shape.push_back (at->second);
          cell->get_dof_indices (indices);
          for (const auto dof : indices)
            cell_dofs.push_back (partitioner.global_to_local (dof));
        }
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
    const bool had_ghosts = x.has_ghost_elements ();
    if (!had_ghosts)
      x.update_ghost_values ();
    y = 0.;
    switch (dofs_per_cell)
      {
        case 24:
          add_products_q1 (y.begin (), x.begin (), matrices.data (), cell_shape.data (), cell_dofs.data (),
                           cell_shape.size ());
          break;
        case 81:
          add_products_q2 (y.begin (), x.begin (), matrices.data (), cell_shape.data (), cell_dofs.data (),
                           cell_shape.size ());
          break;
        default:
          throw std::logic_error ("SharedCellMatrices: FE_Q(1) or FE_Q(2) vector elements only");
      }
    y.compress (dealii::VectorOperation::add);
    if (!had_ghosts)
      x.zero_out_ghost_values ();
  }
} // namespace spall::fem
