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
   * Subsection `Bars/Mesh file [N]`: bars from the line elements of a gmsh .msh file
   * (any version gmsh reads, through its API), one physical group per kind of bar:
   * `Groups = 1: 0.012 Steel, 2: 0.006 Stirrups` gives the diameter and steel subsection
   * of each group's tag. Each group's lines are chained into polylines between their
   * ends and branch points; the file's elements are the bar elements. Nodes of different
   * groups at one point are one node (tied).
   */
  struct BarMeshFile
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    /** The bars of the file; its path is relative to the directory of @p scene_file. */
    static std::vector<BarPolyline> parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                                      const std::string &where, const std::string &scene_file);
  };
} // namespace spall::bars
