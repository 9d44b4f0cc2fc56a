#pragma once

#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <array>
#include <cmath>

namespace spall::fem
{
  /**
   * A hexahedron's shape up to translation: its vertices relative to the first, rounded
   * to 1e-9 of the cell's diameter. Cells with the same key have the same element
   * matrices and the same critical step: the element computations of a generated mesh
   * (few shapes) are done once per shape.
   */
  using CellShapeKey = std::array<long long, 21>;

  template <typename CellIterator>
  CellShapeKey
  cell_shape_key (const CellIterator &cell)
  {
    const auto origin = cell->vertex (0);
    const double unit = 1e-9 * cell->diameter ();
    CellShapeKey key{};
    for (unsigned int v = 1; v < 8; ++v)
      for (unsigned int d = 0; d < 3; ++d)
        key[3 * (v - 1) + d] = std::llround ((cell->vertex (v)[d] - origin[d]) / unit);
    return key;
  }
} // namespace spall::fem
