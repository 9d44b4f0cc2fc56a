#include <spall/base/text.h>
#include <spall/calibration/prism_failure.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::calibration
{
  using base::exact_text;
  using base::Vec3;

  std::string
  cohesive_law_text (const dem::CohesiveStrength &law)
  {
    std::ostringstream s;
    s << "  subsection Cohesive law\n"
      << "    set Tensile strength        = " << exact_text (law.tensile_strength) << "\n"
      << "    set Cohesion                = " << exact_text (law.cohesion) << "\n"
      << "    set Internal friction angle = " << exact_text (std::atan (law.tan_friction) * 180. / M_PI) << "\n"
      << "    set Softening coefficient   = " << exact_text (law.softening) << "\n"
      << "    set Cohesion follows damage = " << (law.cohesion_follows_damage ? "true" : "false") << "\n"
      << "  end\n";
    return s.str ();
  }

  FailureCurve
  load_prism_to_failure (const Specimen &specimen, const dem::CohesiveStrength &law, const FailureLoading &loading,
                         const std::string &packing_file, const std::string &directory, const std::string &name)
  {
    const Vec3 l = specimen.size;
    const double r = specimen.radius, far = 1e3 * std::max ({l.x, l.y, l.z});
    const double sign = loading.direction == Loading::tension ? 1. : -1.;
    const double speed = loading.strain_rate * l.z, ramp = loading.ramp_transits * specimen.transit_time ();
    // The ramp covers half its length at full speed.
    const double end_time = loading.final_strain / loading.strain_rate + 0.5 * ramp;
    const std::string top = box_region ({-far, -far, l.z - 1.5 * r}, {far, far, far});
    std::ostringstream s;
    s << specimen.scene_head (end_time, packing_file) << cohesive_law_text (law)
      << "  subsection Imposed velocity\n"
      << "    set Region = " << box_region ({-far, -far, -far}, {far, far, 1.5 * r}) << "\n"
      << "  end\n"
      << "  subsection Imposed velocity 2\n"
      << "    set Region        = " << top << "\n"
      << "    set Velocity      = 0, 0, " << exact_text (sign * speed) << "\n"
      << "    set Time function = table 0:0, " << exact_text (ramp) << ":1\n"
      << "  end\n"
      << probe_text (1, "top", top, "displacement", "z") << scene_tail (end_time / 200.);

    const GeneratedRun run = run_generated_scene (s.str (), directory, name);
    const io::History &h = run.history;
    const auto force = h.column ("dem: Imposed velocity 2 reaction z"), u = h.column ("dem: top");
    FailureCurve curve;
    for (std::size_t row = 0; row < force.size (); ++row)
      {
        curve.strain.push_back (sign * u[row] / l.z);
        curve.stress.push_back (sign * force[row] / (l.x * l.y));
      }
    const auto peak = std::max_element (curve.stress.begin (), curve.stress.end ());
    curve.peak_stress = *peak;
    curve.peak_strain = curve.strain[static_cast<std::size_t> (peak - curve.stress.begin ())];
    curve.dissipated = h.column ("dissipated").back ();
    curve.dissipated_per_area = curve.dissipated / (l.x * l.y);
    curve.wall_time = run.wall_time;
    return curve;
  }
} // namespace spall::calibration
