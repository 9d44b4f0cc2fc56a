#pragma once

#include <spall/bars/bar_layout.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bars
{
  /**
   * Subsection `Bars/Grid [N]`: the orthogonal meshes of bars of a slab or a wall. The
   * concrete is the box [`Lower corner`, `Upper corner`] with its thickness along
   * `Normal`; on each chosen face (`Faces`), two layers of parallel bars along the two
   * other axes, with their axes at `Cover` from the face, from cover to cover across
   * the box. Both layers lie in one plane and share a node at every crossing: the mesh
   * is tied there (the wire ties of a real mesh). The spacing is the nearest to
   * `Spacing` that puts the outer bars at the cover; elements are no longer than
   * `Element length` and every crossing is a node.
   */
  struct BarGrid
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    /** The bars of the grid, named after @p name. */
    static std::vector<BarPolyline> parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                                      const std::string &where);
  };
} // namespace spall::bars
