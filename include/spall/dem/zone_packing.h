#pragma once

#include <spall/dem/packing_report.h>
#include <spall/dem/test_packings.h>

#include <cstdint>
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
    /** The whole packing (global id = index), or this rank's piece of it (in_pieces). */
    std::vector<Sphere> spheres;
    /** A piece's global ids, one per sphere; empty for a whole packing. */
    std::vector<std::uint64_t> ids;
    bool in_pieces = false;
    std::optional<PackingReport> report;
    /**
     * A dense packing in pieces is measured once its DEs are distributed (DemPart):
     * the domain's volume, the tolerances its final state must meet, and the
     * subsection that asked for it, for messages.
     */
    struct ReportToMake
    {
      double volume, overlap_tolerance, protrusion_tolerance;
      std::string where;
    };
    std::optional<ReportToMake> report_to_make;
    std::optional<double> lambda, compactness;
    /** Signed distance to the zone's surface (negative inside); empty where it is not known. */
    std::function<double (const Vec3 &)> signed_distance;
  };

  /** Declares subsection `Packing` (inside `DEM`). */
  void declare_packing_parameters (dealii::ParameterHandler &prm);

  /** Whether a packing may be left in pieces, one per rank, where its type allows. */
  enum class PackingHeld
  {
    whole,
    in_pieces
  };

  /**
   * Fills the DEM zone (entry `Zone` of the current subsection `DEM`) as subsection
   * `Packing` says: a lattice, a random loose packing, a dense packing (MODEL §2,
   * dense_packing.h) or a packing file written by `spall pack`. @p scene_file names the
   * file in messages and anchors relative paths. Given PackingHeld::in_pieces, the
   * types `dense layered` and `file` leave each rank with a piece (ZonePacking::ids),
   * the first without its report (ZonePacking::report_to_make). Collective.
   */
  ZonePacking pack_zone (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh,
                         const std::string &scene_file, PackingHeld held = PackingHeld::whole);

  /**
   * Makes @p report the report of the dense @p packing, and its lambda (if measured)
   * and compactness those that 'auto' takes, after checking the guarantee of the
   * packing: its overlaps and protrusions within @p to_make's tolerances.
   */
  void adopt_dense_report (ZonePacking &packing, const PackingReport &report, const ZonePacking::ReportToMake &to_make);

  /**
   * Writes @p packing as a text file: `#` comment lines (the report, and the lines
   * `# lambda L` and `# compactness C` when known), then one line `x y z r` per sphere
   * with 17 significant digits, which read back exactly. Atomic (temporary file, rename).
   */
  void write_packing_file (const std::string &filename, const ZonePacking &packing);
  /** Reads a packing file; throws base::InputError naming the file and line. */
  ZonePacking read_packing_file (const std::string &filename);
  /**
   * Reads this rank's piece of a packing file: the lines that start in its share of the
   * file's bytes, with their DEs' ids in the file's order and the header's lambda and
   * compactness, wherever they are. No rank reads the whole file. Collective.
   */
  ZonePacking read_packing_file_piece (const std::string &filename);
} // namespace spall::dem
