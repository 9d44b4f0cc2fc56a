#include <spall/base/exceptions.h>
#include <spall/coupling/band_weights.h>

#include <algorithm>

namespace spall::coupling
{
  BandWeights::BandWeights (const mesh::Region &zone, const base::Vec3 &mesh_lower, const base::Vec3 &mesh_upper,
                            const double width, const WeightShape shape, const double free_face_tolerance,
                            const double inset, const std::string &where)
    : zone (zone), lower (mesh_lower), upper (mesh_upper), band_width (width), weight_shape (shape),
      tolerance (free_face_tolerance), inset (inset), where (where)
  {
    // Refuses a zone without a closed-form surface now rather than at the first weight.
    zone.signed_distance_within (0.5 * (lower + upper), lower, upper, tolerance, where);
  }

  double
  BandWeights::band_coordinate (const base::Vec3 &x) const
  {
    const double d = zone.signed_distance_within (x, lower, upper, tolerance, where);
    return std::clamp (1. + (d + inset) / band_width, 0., 1.);
  }

  double
  BandWeights::dem_of (const double s) const
  {
    switch (weight_shape)
      {
        case WeightShape::linear:
          return 1. - s;
        case WeightShape::cubic:
          return 1. - s * s * (3. - 2. * s);
        case WeightShape::constant:
          break;
      }
    return s <= 0. ? 1. : s >= 1. ? 0. : 0.5;
  }
} // namespace spall::coupling
