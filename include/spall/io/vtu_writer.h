#pragma once

#include <spall/base/vec3.h>

#include <spall/io/archive.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace spall::io
{
  /** One named data array attached to points or cells of an unstructured grid. */
  struct DataArray
  {
    std::string name;
    /** 1 for a scalar, 3 for a vector. */
    unsigned int n_components = 1;
    /** n_components values per entry, entry-major. */
    std::vector<double> values;
  };

  /**
   * An unstructured grid made only of vertices (one VTK_VERTEX cell per point, for DEs),
   * two-point lines (VTK_LINE, for links and bars) and triangles (VTK_TRIANGLE, the
   * surfaces of rigid bodies), with point and cell data. Cells are: first every vertex
   * cell (if with_vertex_cells), then the lines, then the triangles.
   */
  struct PointsAndLines
  {
    std::vector<base::Vec3> points;
    bool with_vertex_cells = true;
    /** Pairs of point indices. */
    std::vector<std::pair<std::uint32_t, std::uint32_t>> lines;
    /** Triples of point indices, counter-clockwise seen from outside. */
    std::vector<std::array<std::uint32_t, 3>> triangles;
    std::vector<DataArray> point_data;
    /** One value set per cell, in the cell order above. */
    std::vector<DataArray> cell_data;
  };

  /**
   * Writes @p grid as a VTK XML .vtu file (binary, base64-encoded, readable by ParaView).
   * The file is written to a temporary name and renamed, so a crash never leaves a
   * half-written file under the final name.
   */
  void write_vtu (const std::string &filename, const PointsAndLines &grid);

  /**
   * Writes the .pvtu that gathers @p piece_files (names relative to the .pvtu), with the
   * data array layout of @p layout (its values are not used).
   */
  void write_pvtu (const std::string &filename, const std::vector<std::string> &piece_files,
                   const PointsAndLines &layout);

  /**
   * Writes the ParaView collection (.pvd) @p filename: one dataset per output time, the
   * files relative to it.
   */
  void write_pvd (const std::string &filename, const std::vector<std::pair<double, std::string>> &entries);

  /** Writes @p text to @p filename atomically (temporary file, then rename). */
  void write_file_atomically (const std::string &filename, const std::string &text);
} // namespace spall::io
