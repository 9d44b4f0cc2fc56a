#pragma once

#include <spall/fem/shell_element.h>
#include <spall/fem/shell_geometry.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::fem
{
  /**
   * Subsection `Shell/Piece [N]`: one piece of a shell, its geometry and its section
   * (material, thickness, points through the thickness, hourglass coefficient). The
   * pieces of a shell share its mesh, its loads and its output; the material and the
   * thickness are the piece's (a slab's thicker strip is a piece of its own).
   */
  struct ShellPiece
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &where, const std::string &scene_file);

    std::string name, where;
    ShellGeometry geometry;
    ShellSection section;
  };
} // namespace spall::fem
