#pragma once

#include <spall/base/vec3.h>
#include <spall/bond/bond_interaction.h>

#include <array>
#include <cstdint>
#include <vector>

namespace spall::bond
{
  /** The bar nodes and elements that bar_surface_factors needs. */
  struct BarAxis
  {
    const std::vector<base::Vec3> &node_positions;
    const std::vector<std::array<std::uint32_t, 2>> &element_nodes;
    /** The elements before and after each along its bar (BarPart::no_element at an end). */
    const std::vector<std::array<std::uint32_t, 2>> &element_neighbours;
    /** The bar diameter of each element. */
    const std::vector<double> &element_diameters;
  };

  /**
   * `Bond surface = bar surface`: the factor of each element that makes the interaction
   * surfaces S_int = pi R^2 of the links anchored on it sum to the bar's lateral surface
   * there, pi d times the covered length of the element. An element is covered where
   * it passes within R of the anchor of a link of its own or of a neighbour's (of radius
   * R): the bonded DEs' extent along the bar, which ends at the concrete's faces. With
   * MODEL §4's pi R^2 the bonded surface is a sample, of a thin cylinder of DEs around
   * the bar, and scatters with the packing (about ±12 % at 50 mm of a Ø10 bar); with
   * the factor, the bond force per unit length of bar is pi d tau at every resolution.
   * Returns 1 for an element without links.
   */
  std::vector<double> bar_surface_factors (const std::vector<BondLink> &links, const BarAxis &axis);
} // namespace spall::bond
