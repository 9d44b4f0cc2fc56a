#pragma once

#include <deal.II/base/parameter_handler.h>

#include <spall/base/scene_contents.h>

#include <string>

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::scene
{
  /**
   * Entry 'Memory limit' of subsection 'Simulation': the memory a scene may ask for, and
   * the checks, made before anything big is built, that refuse a scene asking for
   * more (a radius typed 0.0002 for 0.002 asks for 1000 times the DEs). The estimates
   * are upper bounds per item: a host-mesh cell with its FE data, a DE with its links.
   */
  struct ProblemSizeLimit
  {
    static constexpr double bytes_per_cell = 4e3, bytes_per_de = 2e3;
    /** Bytes; from 'Memory limit', or 80 % of this machine's memory when it is 0. */
    double bytes = 0.;

    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm);

    double max_cells () const { return bytes / bytes_per_cell; }
    double max_des () const { return bytes / bytes_per_de; }
  };

  /**
   * Refuses a generated packing of the DEM zone whose DE count, estimated from the
   * volume of the zone's box within the mesh, a compactness of 0.64 and the mean
   * radius, exceeds the limit. Reads subsection 'DEM' (packing type, radius, zone).
   */
  void check_packing_size (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh, const ProblemSizeLimit &limit,
                           const std::string &scene_file);
} // namespace spall::scene
