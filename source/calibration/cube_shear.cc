#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/calibration/cube_shear.h>

#include <cmath>
#include <sstream>

namespace spall::calibration
{
  using base::exact_text;
  using base::Vec3;

  namespace
  {
    /** An imposed-velocity subsection following the affine shear field at @p rate. */
    std::string
    affine_shear (const std::string &name, const std::string &region, const Vec3 &centre,
                  const double rate, const double ramp_time)
    {
      std::ostringstream s;
      s << "  subsection " << name << "\n"
        << "    set Region              = " << region << "\n"
        << "    set Velocity gradient x = 0, 0, " << exact_text (0.5 * rate) << "\n"
        << "    set Velocity gradient z = " << exact_text (0.5 * rate) << ", 0, 0\n"
        << "    set Gradient origin     = " << base::to_string (centre) << "\n"
        << "    set Time function       = table 0:0, " << exact_text (ramp_time) << ":1\n"
        << "  end\n";
      return s.str ();
    }
  } // namespace

  ShearResult
  shear_cube (const Specimen &specimen, const std::string &packing_file, const std::string &directory,
              const std::string &name, const double shear_strain)
  {
    const Vec3 l = specimen.size, centre = 0.5 * l;
    const double r = specimen.radius, skin = 1.5 * r;
    const double t = specimen.loading_time ();
    // Ramp over t/2, then constant: the engineering strain reaches rate (t/4 + t/2).
    const double rate = shear_strain / (0.75 * t);
    const std::string inside = box_region ({skin, skin, skin}, l - Vec3{skin, skin, skin});
    std::ostringstream s;
    s << specimen.scene_head (t, packing_file)
      << affine_shear ("Imposed velocity", "all minus " + inside, centre, rate, 0.5 * t);

    const double margin = 0.25 * std::min ({l.x, l.y, l.z}), w = 3. * r;
    const Vec3 core_low = Vec3{margin, margin, margin}, core_high = l - core_low;
    unsigned int number = 1;
    const Vec3 core = core_high - core_low;
    s << probe_text (number++, "mean stress xz", "all minus " + inside, "reaction stress", "xz", l.x * l.y * l.z)
      << probe_text (number++, "core stress xz", box_region (core_low, core_high), "stress", "xz",
                     core.x * core.y * core.z)
      << gauge_band (number, "z low", box_region (core_low, {core_high.x, core_high.y, core_low.z + w}), "x", "z")
      << gauge_band (number, "z high", box_region ({core_low.x, core_low.y, core_high.z - w}, core_high), "x", "z")
      << gauge_band (number, "x low", box_region (core_low, {core_low.x + w, core_high.y, core_high.z}), "z", "x")
      << gauge_band (number, "x high", box_region ({core_high.x - w, core_low.y, core_low.z}, core_high), "z", "x")
      << scene_tail (t / 20.);

    const GeneratedRun run = run_generated_scene (s.str (), directory, name);
    const io::History &h = run.history;
    const auto tau = h.column ("dem: mean stress xz"), tau_core = h.column ("dem: core stress xz");
    const auto core_strain = [&] (const std::size_t row) {
      return gauge_strain (h, "z low", "z high", row) + gauge_strain (h, "x low", "x high", row);
    };
    // The imposed strain at a row: the time integral of the ramped rate.
    const auto time = h.column ("time");
    const auto imposed_strain = [&] (const std::size_t row) {
      const double s = time[row], ramp = 0.5 * t;
      return rate * (s < ramp ? 0.5 * s * s / ramp : s - 0.5 * ramp);
    };
    ShearResult result;
    const std::size_t last = h.rows.size () - 1;
    result.shear_strain = imposed_strain (last);
    result.shear_modulus = tau[last] / result.shear_strain;
    result.shear_modulus_half = tau[last / 2] / imposed_strain (last / 2);
    result.core_shear_strain = core_strain (last);
    result.core_shear_modulus = tau_core[last] / result.core_shear_strain;
    result.wall_time = run.wall_time;
    return result;
  }
} // namespace spall::calibration
