#pragma once

#include <spall/bars/beam_section.h>
#include <spall/bars/corotational_beam.h>
#include <spall/bars/steel.h>

namespace spall::bars
{
  /** Sections per element where the fibres are integrated: Gauss–Lobatto (Simpson). */
  constexpr unsigned int n_section_points = 3;

  /** The generalised forces of an element, conjugate to its deformation. */
  struct BeamResponse
  {
    /** Axial force (tension positive), end moments in the element's frame. */
    double axial = 0.;
    base::Vec3 moment_a, moment_b;
    /** Elastic energy of the fibres and of torsion. */
    double elastic_energy = 0.;
    /** Sections whose every fibre is broken (the bar is cut there). */
    bool cut = false;
  };

  /**
   * The response of an Euler–Bernoulli element of reference length @p length to
   * @p deformation: axial strain e0 = elongation / length, curvatures linear along the
   * element (cubic Hermite deflection between the relative end rotations), fibre
   * strain e0 − y kz + z ky at the end and middle sections, stresses by fibre_stress,
   * and the generalised forces by virtual work with Simpson's weights (exact for the
   * elastic element: EA/l, 4EI/l, 2EI/l). Torsion is elastic, GJ/l: the fibres carry
   * the axial stress only, so yield is axial and bending plasticity (MODEL §3).
   *
   * @p fibres holds the n_section_points × fibres-per-section states at the start of
   * the step; the advanced ones go to @p advanced when it is not null (a trial
   * evaluation, for the power iteration, passes null).
   */
  BeamResponse beam_response (const BeamDeformation &deformation, double length, const CircularSection &section,
                              const Steel &steel, const FibreState *fibres, FibreState *advanced);
} // namespace spall::bars
