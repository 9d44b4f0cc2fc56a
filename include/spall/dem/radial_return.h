#pragma once

#include <spall/base/vec3.h>

#include <cmath>

namespace spall::dem
{
  /**
   * Returns the trial force (or moment) @p f of a spring of stiffness @p k radially to
   * |f| <= @p cap (a cap <= 0 gives 0) and returns the energy this dissipates.
   *
   * The trial is @p carried (the force of the last step, carried into the current
   * plane) plus the elastic increment k Delta. Over the step the DEs do the work
   * ½ (F_old + F_new).Delta on the spring (trapezoidal, as for an elastic spring in the
   * leapfrog scheme); what its elastic energy did not gain is dissipated:
   * ½ (trial - F_new).(F_old + F_new) / k. This is cap times the slip when the cap
   * holds still, and stays exact when it drops within a step, as a Coulomb cap does
   * when the normal force falls to zero.
   */
  inline double
  radial_return (base::Vec3 &f, const base::Vec3 &carried, const double cap, const double k)
  {
    const double trial_norm = norm (f);
    if (trial_norm <= cap)
      return 0.;
    const base::Vec3 trial = f;
    f = cap > 0. ? (cap / trial_norm) * trial : base::Vec3{};
    return k > 0. ? 0.5 * dot (trial - f, carried + f) / k : 0.;
  }
} // namespace spall::dem
