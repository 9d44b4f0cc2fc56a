#include <deal.II/base/exceptions.h>

#include <spall/time/field_part.h>
#include <spall/time/part.h>

#include <random>

namespace spall::time
{
  double
  power_iteration_value (const std::uint64_t seed, const std::uint64_t id)
  {
    std::mt19937_64 random (seed + id);
    return std::uniform_real_distribution<double> (-1., 1.) (random);
  }

  void
  add_interpolated (const std::vector<PointShape> &shapes, const double *dof_values,
                    std::vector<base::ExactVec3> &value, std::vector<base::ExactVec3> *half_curl)
  {
    for (const PointShape &s : shapes)
      {
        AssertIndexRange (s.point, value.size ());
        AssertIndexRange (s.component, 3);
        const double v = dof_values[s.dof];
        base::Vec3 unit;
        unit[s.component] = 1.;
        value[s.point].add ((s.value * v) * unit);
        // ½ ∇N × e_c v: the local rotation a unit velocity of component c gives.
        if (half_curl)
          (*half_curl)[s.point].add ((0.5 * v) * base::cross (s.gradient, unit));
      }
  }
} // namespace spall::time
