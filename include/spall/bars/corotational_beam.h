#pragma once

#include <spall/bars/rotation.h>
#include <spall/base/vec3.h>

namespace spall::bars
{
  /** A beam element as it was made: its length and its frame (axis e1, section axes e2, e3). */
  struct BeamReference
  {
    double length = 0.;
    Mat3 frame;
  };

  /** The reference of the element from node @p a to node @p b (e2 any normal to the axis). */
  BeamReference beam_reference (const base::Vec3 &a, const base::Vec3 &b);

  /**
   * What deforms an element once its rigid motion is taken away (co-rotational
   * formulation, MODEL §3): the elongation and each node's rotation relative to the
   * element's current frame, in that frame's components. A rigid motion, however
   * large, gives zeros to round-off.
   */
  struct BeamDeformation
  {
    Mat3 frame;
    double length = 0., elongation = 0.;
    base::Vec3 rotation_a, rotation_b;
  };

  /**
   * The current frame has e1 along the chord from a to b and e2 the mean of the two
   * nodes' rotated reference e2, made normal to e1: symmetric in the two nodes, so
   * neither end is privileged.
   */
  BeamDeformation beam_deformation (const base::Vec3 &xa, const base::Vec3 &xb, const Quaternion &qa,
                                    const Quaternion &qb, const BeamReference &reference);

  /** The forces and moments an element exerts on its nodes: M a = f_ext + f. */
  struct BeamNodalForces
  {
    base::Vec3 force_a, force_b, moment_a, moment_b;
  };

  /**
   * From the element's axial force @p axial (tension positive) and the end moments
   * @p moment_a, @p moment_b conjugate to the relative rotations (frame components):
   * the moments in global axes, the axial force along the chord, and the shear forces
   * that balance the moments. The forces sum to zero and their moment about any point
   * is zero, for any configuration, so the element conserves momentum and angular
   * momentum (the failure of thesis §3.2 was a model that does not).
   */
  BeamNodalForces beam_nodal_forces (const BeamDeformation &deformation, double axial, const base::Vec3 &moment_a,
                                     const base::Vec3 &moment_b);
} // namespace spall::bars
