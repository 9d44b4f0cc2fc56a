#pragma once

#include <spall/base/exact_sum.h>
#include <spall/base/vec3.h>
#include <spall/mesh/region.h>
#include <spall/time/point_part.h>

#include <cstdint>
#include <vector>

namespace spall::projectile
{
  /**
   * The DEs a projectile model bears on (a Riera load, a pad): those of a part whose
   * initial centre lies in a region, found again when the part's DEs change ranks. A
   * force on the footprint is shared equally by its DEs; its velocity is their mean,
   * an exact sum over the ranks (the same on every rank for any number of them).
   */
  class Footprint
  {
  public:
    explicit Footprint (mesh::Region region) : region (std::move (region)) {}

    /** The owned DEs of @p target in the region, their number and the lightest free one over the ranks. Collective. */
    void find (time::PointPart &target);
    /** The number of DEs over the ranks. */
    double size () const { return n_des; }
    /** The mass of the lightest free DE over the ranks (the largest double if none is free). */
    double lightest_free_mass () const { return lightest; }
    /** The DEs' mean velocity along @p direction. Collective. */
    double mean_velocity (const time::PointView &target, const base::Vec3 &direction) const;
    /** Shares the total force @p total equally among the DEs this rank owns. */
    void push (const time::PointView &target, const base::Vec3 &total) const;

  private:
    mesh::Region region;
    std::vector<std::uint32_t> owned;
    double n_des = 0., lightest = 0.;
    /** The velocity's sum, kept so that the step allocates nothing. */
    mutable std::vector<base::ExactSum> velocity_sum = std::vector<base::ExactSum> (1);
  };
} // namespace spall::projectile
