#include <spall/dem/packing_layers.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace spall::dem
{
  PackingLayers::PackingLayers (const Vec3 &lower_corner, const Vec3 &upper_corner, const double least_thickness)
    : lower (lower_corner)
    , upper (upper_corner)
  {
    const Vec3 size = upper - lower;
    axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    n = static_cast<unsigned int> (std::max (1., std::floor (size[axis] / least_thickness)));
    thickness = size[axis] / n;
  }

  unsigned int
  PackingLayers::layer_of (const Vec3 &x) const
  {
    const double at = std::floor ((x[axis] - lower[axis]) / thickness);
    // NaN and far points go to the end layers.
    return at >= 0. ? static_cast<unsigned int> (std::min<double> (at, n - 1)) : 0u;
  }

  void
  PackingLayers::bounds (const unsigned int layer, Vec3 &layer_lower, Vec3 &layer_upper) const
  {
    layer_lower = lower;
    layer_upper = upper;
    layer_lower[axis] = lower[axis] + layer * thickness;
    layer_upper[axis] = lower[axis] + (layer + 1) * thickness;
  }

  PackingBlocks::PackingBlocks (const PackingLayers &layers_, const double size)
    : layers (layers_)
  {
    Vec3 lower, upper;
    layers.bounds (0, lower, upper);
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = static_cast<unsigned int> (std::max (1., std::floor ((upper[d] - lower[d]) / size)));
  }

  void
  PackingBlocks::bounds (const std::size_t block, Vec3 &lower, Vec3 &upper) const
  {
    Vec3 layer_lower, layer_upper;
    layers.bounds (layer_of (block), layer_lower, layer_upper);
    std::size_t rest = block % per_layer ();
    for (unsigned int d = 0; d < 3; ++d)
      {
        const unsigned int c = static_cast<unsigned int> (rest % n[d]);
        rest /= n[d];
        const double width = (layer_upper[d] - layer_lower[d]) / n[d];
        lower[d] = layer_lower[d] + c * width;
        upper[d] = layer_lower[d] + (c + 1) * width;
      }
  }

  double
  volume_inside (const PackingDomain &domain, const Vec3 &lower, const Vec3 &upper, const double cell)
  {
    const Vec3 size = upper - lower;
    const double distance = domain.signed_distance (0.5 * (lower + upper)), half_diagonal = 0.5 * norm (size);
    if (distance < -half_diagonal)
      return size.x * size.y * size.z;
    if (distance > half_diagonal)
      return 0.;
    unsigned int n[3];
    for (unsigned int d = 0; d < 3; ++d)
      n[d] = std::max (1u, static_cast<unsigned int> (std::ceil (size[d] / cell)));
    const Vec3 step{size.x / n[0], size.y / n[1], size.z / n[2]};
    std::size_t inside = 0;
    for (unsigned int k = 0; k < n[2]; ++k)
      for (unsigned int j = 0; j < n[1]; ++j)
        for (unsigned int i = 0; i < n[0]; ++i)
          inside += domain.signed_distance (lower + Vec3{(i + 0.5) * step.x, (j + 0.5) * step.y, (k + 0.5) * step.z}) < 0.;
    return static_cast<double> (inside) * step.x * step.y * step.z;
  }

  std::vector<unsigned int>
  slab_owners (const std::vector<double> &layer_weight, const unsigned int n_ranks)
  {
    const double total = std::accumulate (layer_weight.begin (), layer_weight.end (), 0.);
    std::vector<unsigned int> owner (layer_weight.size (), 0);
    double before = 0.;
    for (std::size_t layer = 0; layer < layer_weight.size (); ++layer)
      {
        // The rank whose share holds the middle of the layer's weight.
        const double middle = total > 0. ? (before + 0.5 * layer_weight[layer]) / total
                                         : (layer + 0.5) / static_cast<double> (layer_weight.size ());
        owner[layer] = std::min (n_ranks - 1, static_cast<unsigned int> (middle * n_ranks));
        before += layer_weight[layer];
      }
    return owner;
  }
} // namespace spall::dem
