#include <spall/base/text.h>
#include <spall/calibration/prism_compression.h>

#include <cmath>
#include <sstream>

namespace spall::calibration
{
  using base::Vec3;

  double
  CompressionResult::quasi_static_error () const
  {
    return std::abs (youngs_modulus_half / youngs_modulus - 1.);
  }

  CompressionResult
  compress_prism (const Specimen &specimen, const std::string &packing_file,
                  const std::string &directory, const std::string &name, const double axial_strain)
  {
    const Vec3 l = specimen.size;
    const double r = specimen.radius, far = 1e3 * std::max ({l.x, l.y, l.z});
    const double t = specimen.loading_time ();
    // Ramp over t/2, then constant: the top moves by v (t/4 + t/2).
    const double speed = axial_strain * l.z / (0.75 * t);
    std::ostringstream s;
    s << specimen.scene_head (t, packing_file);
    s << "  subsection Imposed velocity\n"
      << "    set Region = " << box_region ({-far, -far, -far}, {far, far, 1.5 * r}) << "\n"
      << "  end\n"
      << "  subsection Imposed velocity 2\n"
      << "    set Region        = " << box_region ({-far, -far, l.z - 1.5 * r}, {far, far, far}) << "\n"
      << "    set Velocity      = 0, 0, " << base::exact_text (-speed) << "\n"
      << "    set Time function = table 0:0, " << base::exact_text (0.5 * t) << ":1\n"
      << "  end\n";
    unsigned int number = 1;
    const double z0 = 0.375 * l.z, z1 = 0.625 * l.z, w = 3. * r;
    s << gauge_band (number, "z low", box_region ({-far, -far, 0.3375 * l.z - 0.5 * w}, {far, far, 0.3375 * l.z + 0.5 * w}), "z", "z")
      << gauge_band (number, "z high", box_region ({-far, -far, 0.6625 * l.z - 0.5 * w}, {far, far, 0.6625 * l.z + 0.5 * w}), "z", "z")
      << gauge_band (number, "x low", box_region ({-far, -far, z0}, {w, far, z1}), "x", "x")
      << gauge_band (number, "x high", box_region ({l.x - w, -far, z0}, {far, far, z1}), "x", "x")
      << gauge_band (number, "y low", box_region ({-far, -far, z0}, {far, w, z1}), "y", "y")
      << gauge_band (number, "y high", box_region ({-far, l.y - w, z0}, {far, far, z1}), "y", "y");
    s << scene_tail (t / 20.);

    const GeneratedRun run = run_generated_scene (s.str (), directory, name);
    const io::History &h = run.history;
    const auto force = h.column ("dem: Imposed velocity 2 reaction z");
    const auto measure = [&] (const std::size_t row, double &youngs, double &poisson) {
      const double ez = gauge_strain (h, "z low", "z high", row);
      const double stress = -force[row] / (l.x * l.y);
      youngs = stress / -ez;
      poisson = -0.5 * (gauge_strain (h, "x low", "x high", row) + gauge_strain (h, "y low", "y high", row)) / ez;
      return ez;
    };
    CompressionResult result;
    const std::size_t last = h.rows.size () - 1;
    result.axial_strain = measure (last, result.youngs_modulus, result.poisson_ratio);
    measure (last / 2, result.youngs_modulus_half, result.poisson_ratio_half);
    result.wall_time = run.wall_time;
    return result;
  }
} // namespace spall::calibration
