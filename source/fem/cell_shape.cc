#include <deal.II/grid/grid_generator.h>

#include <spall/fem/cell_shape.h>
#include <spall/parallel/exchange.h>

#include <map>

namespace spall::fem
{
  VertexOffsets
  key_offsets (const CellShapeKey &key)
  {
    const double unit = std::ldexp (1., static_cast<int> (key[21]));
    VertexOffsets offsets{};
    for (unsigned int k = 0; k < offsets.size (); ++k)
      offsets[k] = static_cast<double> (key[k]) * unit;
    return offsets;
  }

  std::vector<VertexOffsets>
  agreed_offsets (const std::vector<CellShapeKey> &keys, const std::vector<VertexOffsets> &offsets)
  {
    struct Shape
    {
      CellShapeKey key;
      VertexOffsets offsets;
    };
    std::vector<Shape> local;
    for (std::size_t s = 0; s < keys.size (); ++s)
      local.push_back ({keys[s], offsets[s]});
    std::map<CellShapeKey, VertexOffsets> smallest;
    for (const Shape &shape : parallel::all_gather (local))
      {
        const auto [at, is_new] = smallest.emplace (shape.key, shape.offsets);
        if (!is_new && shape.offsets < at->second)
          at->second = shape.offsets;
      }
    std::vector<VertexOffsets> agreed;
    for (const auto &key : keys)
      agreed.push_back (smallest.at (key));
    return agreed;
  }

  void
  shape_cell (const VertexOffsets &offsets, dealii::Triangulation<3> &cell)
  {
    std::vector<dealii::Point<3>> vertices (8);
    for (unsigned int v = 1; v < 8; ++v)
      for (unsigned int d = 0; d < 3; ++d)
        vertices[v][d] = offsets[3 * (v - 1) + d];
    cell.clear ();
    dealii::GridGenerator::general_cell (cell, vertices);
  }
} // namespace spall::fem
