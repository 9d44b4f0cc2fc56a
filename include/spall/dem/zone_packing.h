#pragma once

#include <spall/dem/packing_report.h>
#include <spall/dem/test_packings.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::dem
{
  /**
   * The spheres that fill the DEM zone; the report of a dense packing; the lambda and
   * compactness that 'auto' takes (from the report, or from a packing file's header).
   */
  struct ZonePacking
  {
    std::vector<Sphere> spheres;
    std::optional<PackingReport> report;
    std::optional<double> lambda, compactness;
    /** Signed distance to the zone's surface (negative inside); empty where it is not known. */
    std::function<double (const Vec3 &)> signed_distance;
  };

  /** Declares subsection `Packing` (inside `DEM`). */
  void declare_packing_parameters (dealii::ParameterHandler &prm);

  /**
   * Fills the DEM zone (entry `Zone` of the current subsection `DEM`) as subsection
   * `Packing` says: a lattice, a random loose packing, a dense packing (MODEL §2,
   * dense_packing.h) or a packing file written by `spall pack`. @p scene_file names the
   * file in messages and anchors relative paths.
   */
  ZonePacking pack_zone (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh,
                         const std::string &scene_file);

  /**
   * Writes @p packing as a text file: `#` comment lines (the report, and the lines
   * `# lambda L` and `# compactness C` when known), then one line `x y z r` per sphere
   * with 17 significant digits, which read back exactly. Atomic (temporary file, rename).
   */
  void write_packing_file (const std::string &filename, const ZonePacking &packing);
  /** Reads a packing file; throws base::InputError naming the file and line. */
  ZonePacking read_packing_file (const std::string &filename);
} // namespace spall::dem
