#pragma once

#include <spall/base/vec3.h>

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::bars
{
  /** How a node is held: free, pinned (translations fixed), clamped (rotations too). */
  enum class Support : std::uint8_t
  {
    free,
    pinned,
    clamped
  };

  /**
   * One bar of a layout: a polyline through @p points, each segment cut into elements of
   * equal length, of one diameter and steel; its two ends may be pinned or clamped. Its
   * elements are consecutive in the network, so that a bond link slipping past a node
   * finds the next element, around corners too.
   */
  struct BarPolyline
  {
    std::string name, steel;
    std::vector<base::Vec3> points;
    /** Elements of each segment (points.size () - 1 entries). */
    std::vector<unsigned int> n_elements;
    double diameter = 0.;
    Support start = Support::free, end = Support::free;
  };

  /** Elements of at most @p element_length on a segment of @p length (at least one). */
  unsigned int elements_for (double length, double element_length);

  /** @p n positions from @p low to @p high, both included (n >= 2). */
  std::vector<double> evenly_spaced (double low, double high, unsigned int n);

  /** Sets @p bar's element counts: each segment cut into elements of at most @p element_length. */
  void cut_into_elements (BarPolyline &bar, double element_length);

  /**
   * Subsection `Bars/Bar [N]`: a straight bar from `From` to `To`, cut into elements of
   * equal length, of diameter `Diameter` and of the steel of subsection `Bars/<Steel>`;
   * its two ends may be pinned or clamped (a welded end plate, a support).
   */
  struct StraightBar
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    /** The bar, named @p name. */
    static BarPolyline parse_parameters (const dealii::ParameterHandler &prm, const std::string &name,
                                         const std::string &where);
  };

  /**
   * The nodes and elements of every bar of a scene. Nodes of different bars closer than
   * a tolerance are one node: bars that meet there are tied (welded or wired), as
   * stirrups to longitudinal bars.
   */
  class BarNetwork
  {
  public:
    /** @p tolerance: the distance under which two nodes are one [m]. */
    explicit BarNetwork (double tolerance) : tolerance (tolerance) {}

    /** Appends @p bar as bar number @p bar_index (elements remember it). */
    void add (const BarPolyline &bar, unsigned int bar_index);

    std::vector<base::Vec3> nodes;
    std::vector<Support> supports;
    std::vector<std::array<std::uint32_t, 2>> elements;
    std::vector<std::uint32_t> element_bar;

  private:
    /** The node at @p x, made if none is within the tolerance. */
    std::uint32_t node_at (const base::Vec3 &x);

    double tolerance;
    /** Nodes by their position rounded to the tolerance (a hash grid of cells 2 × tolerance). */
    std::map<std::tuple<long long, long long, long long>, std::vector<std::uint32_t>> grid;
  };
} // namespace spall::bars
