#include <spall/bars/corotational_beam.h>

#include <cmath>

namespace spall::bars
{
  namespace
  {
    base::Vec3
    unit (const base::Vec3 &v)
    {
      return (1. / base::norm (v)) * v;
    }
  } // namespace

  BeamReference
  beam_reference (const base::Vec3 &a, const base::Vec3 &b)
  {
    BeamReference reference;
    reference.length = base::norm (b - a);
    const base::Vec3 e1 = unit (b - a);
    // The global axis least aligned with e1 gives a well-conditioned normal.
    base::Vec3 helper{1., 0., 0.};
    if (std::abs (e1.y) < std::abs (e1.x) && std::abs (e1.y) <= std::abs (e1.z))
      helper = {0., 1., 0.};
    else if (std::abs (e1.z) < std::abs (e1.x) && std::abs (e1.z) < std::abs (e1.y))
      helper = {0., 0., 1.};
    const base::Vec3 e3 = unit (base::cross (e1, helper));
    reference.frame = Mat3::from_columns (e1, base::cross (e3, e1), e3);
    return reference;
  }

  BeamDeformation
  beam_deformation (const base::Vec3 &xa, const base::Vec3 &xb, const Quaternion &qa, const Quaternion &qb,
                    const BeamReference &reference)
  {
    BeamDeformation deformation;
    const base::Vec3 chord = xb - xa;
    deformation.length = base::norm (chord);
    deformation.elongation = deformation.length - reference.length;
    const base::Vec3 e1 = (1. / deformation.length) * chord;
    const base::Vec3 e2_reference = reference.frame.column (1);
    const base::Vec3 mean = rotate (qa, e2_reference) + rotate (qb, e2_reference);
    const base::Vec3 e3 = unit (base::cross (e1, mean));
    deformation.frame = Mat3::from_columns (e1, base::cross (e3, e1), e3);
    // Relative rotation of node i: frame^T R_i frame_0, a rotation of the element's axes.
    deformation.rotation_a =
      rotation_vector (transpose_times (deformation.frame, rotation_matrix (qa)) * reference.frame);
    deformation.rotation_b =
      rotation_vector (transpose_times (deformation.frame, rotation_matrix (qb)) * reference.frame);
    return deformation;
  }

  BeamNodalForces
  beam_nodal_forces (const BeamDeformation &deformation, const double axial, const base::Vec3 &moment_a,
                     const base::Vec3 &moment_b)
  {
    const base::Vec3 e1 = deformation.frame.column (0);
    BeamNodalForces f;
    // The moments resist the relative rotations; shear forces V, -V at b and a make the
    // element's moment vanish: l e1 × V = M_a + M_b.
    f.moment_a = -1. * (deformation.frame * moment_a);
    f.moment_b = -1. * (deformation.frame * moment_b);
    const base::Vec3 shear = (1. / deformation.length) * base::cross (e1, f.moment_a + f.moment_b);
    f.force_b = -axial * e1 + shear;
    f.force_a = axial * e1 - shear;
    return f;
  }
} // namespace spall::bars
