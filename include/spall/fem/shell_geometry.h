#pragma once

#include <deal.II/grid/tria_description.h>

#include <spall/base/vec3.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::fem
{
  /**
   * The cells of a shell's surface mesh before it is made: vertices, and quadrilaterals
   * in deal.II's vertex order (0, 1, 2, 3 lexicographic: counter-clockwise about the
   * normal is 0, 1, 3, 2), each with the piece it belongs to as its material id.
   */
  struct SurfaceCells
  {
    std::vector<dealii::Point<3>> vertices;
    std::vector<dealii::CellData<2>> cells;

    /** Appends @p other, its vertices after ours (pieces do not share vertices). */
    void append (const SurfaceCells &other);
  };

  /**
   * The geometry of one piece of a shell (subsection `Shell/Piece [N]`): a plate spanned
   * by two edges from a corner, a cylinder (or a sector of it) about an axis, or a gmsh
   * file of quadrilaterals. The normal of a plate is Edge 1 × Edge 2, of a cylinder the
   * outward one; a file's cells keep the orientation they have (checked consistent).
   */
  struct ShellGeometry
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (const dealii::ParameterHandler &prm, const std::string &where, const std::string &scene_file);

    /** The piece's cells, with material id @p piece. Throws base::InputError naming `where` on a bad mesh. */
    SurfaceCells cells (unsigned int piece) const;

    std::string kind, where, file;
    base::Vec3 corner, edge_1, edge_2, axis_start, axis_end, zero_direction;
    double radius = 0., angle_from = 0., angle_to = 360., scale = 1.;
    unsigned int n_1 = 1, n_2 = 1;
  };

  /**
   * Refuses cells that a shell cannot take (each message names @p where and the cell's
   * centre): two cells that run along a shared edge in the same direction (opposite
   * normals: an inconsistent orientation), a cell of zero area, or one warped by more
   * than @p warping_limit (the distance of its corners from their mean plane over its mean
   * diagonal; the element is flat, SHELLS.md A1.8).
   */
  void check_surface_cells (const SurfaceCells &surface, double warping_limit, const std::string &where);

  /** @p x to three significant digits, for the measured figures of messages. */
  std::string three_digits (double x);
} // namespace spall::fem
