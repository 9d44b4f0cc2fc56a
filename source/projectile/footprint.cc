#include <spall/base/exact_sum.h>
#include <spall/parallel/reductions.h>
#include <spall/projectile/footprint.h>

#include <algorithm>
#include <limits>

namespace spall::projectile
{
  void
  Footprint::find (time::PointPart &target)
  {
    const time::PointView p = target.points ();
    owned.clear ();
    double lightest_here = std::numeric_limits<double>::max ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (region.contains (p.initial_position[i]))
        {
          owned.push_back (static_cast<std::uint32_t> (i));
          if (p.inverse_mass[i] > 0.)
            lightest_here = std::min (lightest_here, target.physical_mass (i));
        }
    n_des = parallel::sum (static_cast<double> (owned.size ()));
    lightest = parallel::min (lightest_here);
  }

  double
  Footprint::mean_velocity (const time::PointView &target, const base::Vec3 &direction) const
  {
    velocity_sum[0].clear ();
    for (const std::uint32_t i : owned)
      velocity_sum[0].add (dot (target.velocity[i], direction));
    parallel::sum_in_place (velocity_sum);
    return velocity_sum[0].value () / n_des;
  }

  void
  Footprint::push (const time::PointView &target, const base::Vec3 &total) const
  {
    const base::Vec3 share = (1. / n_des) * total;
    for (const std::uint32_t i : owned)
      time::add_point_force (target, i, share);
  }
} // namespace spall::projectile
