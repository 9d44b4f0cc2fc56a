#pragma once

#include <spall/dem/dense_packing.h>

#include <cstddef>
#include <vector>

namespace spall::dem
{
  using base::Vec3;

  /**
   * A packing box cut across its longest axis into layers of equal thickness, at least
   * @p least_thickness: set by the box and that thickness only, so the same for any
   * number of ranks. Ranks share the layers out as slabs; with layers at least as thick
   * as the reach of every pair, a DE's pairs lie in its layer and the two next to it,
   * and layers of one parity never share a pair.
   */
  class PackingLayers
  {
  public:
    PackingLayers (const Vec3 &lower, const Vec3 &upper, double least_thickness);

    unsigned int size () const { return n; }
    /** The layer holding @p x; points outside the box go to the nearest layer. */
    unsigned int layer_of (const Vec3 &x) const;
    /** The box of @p layer. */
    void bounds (unsigned int layer, Vec3 &layer_lower, Vec3 &layer_upper) const;

  private:
    Vec3 lower, upper;
    unsigned int axis, n;
    double thickness;
  };

  /**
   * The blocks that draw the DEs of a layered packing: each layer cut into boxes of
   * about @p size (the same cut in every layer), numbered layer by layer.
   */
  class PackingBlocks
  {
  public:
    PackingBlocks (const PackingLayers &layers, double size);

    std::size_t per_layer () const { return std::size_t (n[0]) * n[1] * n[2]; }
    std::size_t count () const { return per_layer () * layers.size (); }
    unsigned int layer_of (const std::size_t block) const { return static_cast<unsigned int> (block / per_layer ()); }
    void bounds (std::size_t block, Vec3 &lower, Vec3 &upper) const;

  private:
    const PackingLayers &layers;
    unsigned int n[3];
  };

  /**
   * Volume of the box [@p lower, @p upper] inside @p domain: whole or none when the
   * signed distance at its centre says the surface is farther than its half-diagonal,
   * else by counting the centres of cells of about @p cell.
   */
  double volume_inside (const PackingDomain &domain, const Vec3 &lower, const Vec3 &upper, double cell);

  /**
   * Layers shared out as slabs of about equal @p weight (one per layer, the DEs
   * expected in it): entry L is the rank of layer L, non-decreasing in L.
   */
  std::vector<unsigned int> slab_owners (const std::vector<double> &layer_weight, unsigned int n_ranks);
} // namespace spall::dem
