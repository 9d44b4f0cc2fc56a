#pragma once

#include <deal.II/grid/tria.h>
#include <deal.II/grid/tria_accessor.h>
#include <deal.II/grid/tria_iterator.h>

#include <array>
#include <cmath>
#include <vector>

namespace spall::fem
{
  /**
   * A hexahedron's shape up to translation: its vertices relative to the first, rounded
   * to units of a power of two near 1e-9 of the cell's diameter (the last entry is the
   * exponent). Cells with the same key have the same element matrices and the same
   * critical step: the element computations of a generated mesh (few shapes) are done
   * once per shape.
   */
  using CellShapeKey = std::array<long long, 22>;
  /** The vertices of a hexahedron relative to its first, in deal.II's vertex order. */
  using VertexOffsets = std::array<double, 21>;

  template <typename CellIterator>
  CellShapeKey
  cell_shape_key (const CellIterator &cell)
  {
    const auto origin = cell->vertex (0);
    const int exponent = std::ilogb (1e-9 * cell->diameter ());
    const double unit = std::ldexp (1., exponent);
    CellShapeKey key{};
    for (unsigned int v = 1; v < 8; ++v)
      for (unsigned int d = 0; d < 3; ++d)
        key[3 * (v - 1) + d] = std::llround ((cell->vertex (v)[d] - origin[d]) / unit);
    key[21] = exponent;
    return key;
  }

  template <typename CellIterator>
  VertexOffsets
  vertex_offsets (const CellIterator &cell)
  {
    VertexOffsets offsets{};
    for (unsigned int v = 1; v < 8; ++v)
      for (unsigned int d = 0; d < 3; ++d)
        offsets[3 * (v - 1) + d] = cell->vertex (v)[d] - cell->vertex (0)[d];
    return offsets;
  }

  /** The offsets of @p key itself: its integers times its unit (exact). */
  VertexOffsets key_offsets (const CellShapeKey &key);

  /**
   * The one geometry every rank takes for each of this rank's shapes @p keys, whose
   * cells here have offsets @p offsets (the smallest, lexicographically, of this rank's
   * cells of the key): the smallest over all ranks. So a shape's element matrix is the
   * same on every rank, whichever of its cells a rank holds. Collective.
   */
  std::vector<VertexOffsets> agreed_offsets (const std::vector<CellShapeKey> &keys,
                                             const std::vector<VertexOffsets> &offsets);

  /** Makes @p cell a triangulation of one hexahedron: its first vertex at the origin, the others at @p offsets. */
  void shape_cell (const VertexOffsets &offsets, dealii::Triangulation<3> &cell);
} // namespace spall::fem
