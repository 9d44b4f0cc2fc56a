#include <spall/bars/beam_response.h>

namespace spall::bars
{
  BeamResponse
  beam_response (const BeamDeformation &deformation, const double length, const CircularSection &section,
                 const Steel &steel, const FibreState *fibres, FibreState *advanced)
  {
    constexpr double xi[n_section_points] = {0., 0.5, 1.};
    constexpr double weight[n_section_points] = {1. / 6., 4. / 6., 1. / 6.};
    const base::Vec3 &ta = deformation.rotation_a, &tb = deformation.rotation_b;
    const double axial_strain = deformation.elongation / length;
    const std::size_t n_fibres = section.fibres.size ();
    BeamResponse response;
    for (unsigned int q = 0; q < n_section_points; ++q)
      {
        // d(curvature)/d(end rotation) of the Hermite deflection: (6 xi - 4) / l, (6 xi - 2) / l.
        const double ba = (6. * xi[q] - 4.) / length, bb = (6. * xi[q] - 2.) / length;
        const double kz = ba * ta.z + bb * tb.z, ky = ba * ta.y + bb * tb.y;
        double normal = 0., moment_z = 0., moment_y = 0., energy = 0.;
        bool all_broken = true;
        for (std::size_t f = 0; f < n_fibres; ++f)
          {
            const Fibre &fibre = section.fibres[f];
            FibreState state = fibres[q * n_fibres + f];
            const double stress = fibre_stress (axial_strain - fibre.y * kz + fibre.z * ky, state, steel);
            if (advanced)
              advanced[q * n_fibres + f] = state;
            all_broken = all_broken && state.broken;
            normal += stress * fibre.area;
            moment_z -= stress * fibre.y * fibre.area;
            moment_y += stress * fibre.z * fibre.area;
            energy += stress * stress * fibre.area;
          }
        response.cut = response.cut || all_broken;
        const double w = weight[q] * length;
        response.axial += weight[q] * normal;
        response.moment_a.z += w * moment_z * ba;
        response.moment_b.z += w * moment_z * bb;
        response.moment_a.y += w * moment_y * ba;
        response.moment_b.y += w * moment_y * bb;
        response.elastic_energy += w * energy / (2. * steel.youngs_modulus);
      }
    if (response.cut)
      return BeamResponse{0., {}, {}, 0., true};
    const double torsion_stiffness = steel.shear_modulus () * section.polar_moment / length;
    const double torque = torsion_stiffness * (tb.x - ta.x);
    response.moment_a.x = -torque;
    response.moment_b.x = torque;
    response.elastic_energy += 0.5 * torque * torque / torsion_stiffness;
    return response;
  }
} // namespace spall::bars
