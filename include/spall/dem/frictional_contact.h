#pragma once

#include <spall/base/vec3.h>
#include <spall/dem/radial_return.h>

namespace spall::dem
{
  /**
   * The frictional contact law of MODEL §2, for a DE touching another DE it has no link
   * with (ContactLinks) and a DE touching a wall (RigidWall): the normal force
   * K_N δ of the overlap δ (no tension: the contact opens), and Coulomb friction: the
   * shear force carried from the last step, less K_S times the tangential displacement
   * of the contact point over the step, capped at tan(phi_c) F_N by radial return.
   */
  struct FrictionalContactLaw
  {
    /** K_S / K_N of the assembly (MicroMacro::stiffness_ratio). */
    double stiffness_ratio = 0.;
    double tan_friction = 0.;

    /**
     * Sets @p shear to the friction force after a step @p dt in which the contact point
     * slid at the tangential velocity @p slip_velocity, from @p carried (the last
     * step's force, carried into the current tangent plane), for a normal force
     * @p normal_force on a spring of normal stiffness @p k_n. Returns the energy the
     * cap dissipated over the step.
     */
    double
    update_shear (base::Vec3 &shear, const base::Vec3 &carried, const base::Vec3 &slip_velocity, const double dt,
                  const double k_n, const double normal_force) const
    {
      const double k_s = stiffness_ratio * k_n;
      shear = carried;
      shear -= (k_s * dt) * slip_velocity;
      return radial_return (shear, carried, tan_friction * normal_force, k_s);
    }
  };
} // namespace spall::dem
