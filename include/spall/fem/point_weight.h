#pragma once

#include <deal.II/base/quadrature.h>
#include <deal.II/fe/mapping_q1.h>

#include <spall/base/vec3.h>

#include <functional>
#include <vector>

namespace spall::fem
{
  /**
   * A weight on the solid's energy as a function of the reference position: the DEM–FE
   * coupling's w_F, 1 in the far field, 0 in the DEM core (COUPLING §1).
   */
  using PointWeight = std::function<double (const base::Vec3 &)>;

  /**
   * @p weight at each point of @p quadrature on @p cell. The points are mapped cell by
   * cell, not taken from an FEValues: that one moves the points of the cell it saw last
   * onto a translated cell, which leaves them an ulp from where another rank, having
   * seen another cell last, puts them.
   */
  template <typename CellIterator>
  std::vector<double>
  quadrature_weights (const CellIterator &cell, const dealii::Quadrature<3> &quadrature, const PointWeight &weight)
  {
    const dealii::MappingQ1<3> mapping;
    std::vector<double> w (quadrature.size ());
    for (unsigned int q = 0; q < w.size (); ++q)
      {
        const dealii::Point<3> x = mapping.transform_unit_to_real_cell (cell, quadrature.point (q));
        w[q] = weight (base::Vec3{x[0], x[1], x[2]});
      }
    return w;
  }

  /** Whether every entry of @p w is @p value. */
  inline bool
  all_equal (const std::vector<double> &w, const double value)
  {
    for (const double x : w)
      if (x != value)
        return false;
    return true;
  }
} // namespace spall::fem
