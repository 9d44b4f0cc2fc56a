#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/calibration/specimen.h>
#include <spall/scene/pack_command.h>
#include <spall/scene/scene.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace spall::calibration
{
  using base::exact_text;

  double
  Specimen::transit_time () const
  {
    const double longest = std::max ({size.x, size.y, size.z});
    return longest / std::sqrt (law.youngs_modulus / density);
  }

  std::string
  Specimen::scene_head (const double end_time, const std::string &packing_file) const
  {
    std::ostringstream s;
    s << "subsection Simulation\n"
      << "  set End time         = " << exact_text (end_time) << "\n"
      << "  set Time step factor = " << exact_text (time_step_factor) << "\n"
      << "end\n"
      << "subsection Mesh\n"
      << "  set Lower corner = 0, 0, 0\n"
      << "  set Upper corner = " << base::to_string (size) << "\n"
      << "end\n"
      << "subsection Concrete\n"
      << "  set Density           = " << exact_text (density) << "\n"
      << "  set Young's modulus   = " << exact_text (law.youngs_modulus) << "\n"
      << "  set Poisson's ratio   = " << exact_text (law.poisson_ratio) << "\n"
      << "  set Micro-macro alpha = " << exact_text (law.alpha) << "\n"
      << "  set Micro-macro beta  = " << exact_text (law.beta) << "\n"
      << "  set Micro-macro gamma = " << exact_text (law.gamma) << "\n"
      << "end\n"
      << "subsection DEM\n"
      << "  set Interaction coefficient = auto\n"
      << "  set Compactness             = auto\n"
      << "  set Contacts                = false\n"
      << "  subsection Packing\n";
    if (packing_file.empty ())
      s << "    set Type               = dense\n"
        << "    set Radius             = " << exact_text (radius) << "\n"
        << "    set Radius ratio       = " << exact_text (radius_ratio) << "\n"
        << "    set Target compactness = " << exact_text (target_compactness) << "\n"
        << "    set Seed               = " << seed << "\n";
    else
      s << "    set Type = file\n"
        << "    set File = " << packing_file << "\n";
    s << "  end\n";
    return s.str ();
  }

  dem::ZonePacking
  Specimen::pack (const std::string &directory, const std::string &file, std::ostream &log) const
  {
    const std::string scene = directory + "/" + file + ".prm";
    std::ofstream (scene) << scene_head (0., "") << "end\n";
    return scene::pack_scene (scene::SceneFile (scene), directory + "/" + file, log);
  }

  std::string
  box_region (const base::Vec3 &lower, const base::Vec3 &upper)
  {
    std::ostringstream s;
    s << "box";
    for (const double x : {lower.x, lower.y, lower.z, upper.x, upper.y, upper.z})
      s << " " << exact_text (x);
    return s.str ();
  }

  std::string
  probe_text (const unsigned int number, const std::string &name, const std::string &region,
              const std::string &quantity, const std::string &component, const double volume)
  {
    std::ostringstream s;
    s << "  subsection Probe " << number << "\n"
      << "    set Name      = " << name << "\n"
      << "    set Region    = " << region << "\n"
      << "    set Quantity  = " << quantity << "\n"
      << "    set Component = " << component << "\n";
    if (volume > 0.)
      s << "    set Volume    = " << exact_text (volume) << "\n";
    s << "  end\n";
    return s.str ();
  }

  std::string
  gauge_band (unsigned int &number, const std::string &name, const std::string &region,
              const std::string &displacement, const std::string &across)
  {
    const std::string u = probe_text (number, name + " u", region, "displacement", displacement);
    const std::string x = probe_text (number + 1, name + " x", region, "position", across);
    number += 2;
    return u + x;
  }

  double
  gauge_strain (const io::History &h, const std::string &low, const std::string &high, const std::size_t row)
  {
    const auto initial = [&] (const std::string &band) {
      return h.column ("dem: " + band + " x")[0] - h.column ("dem: " + band + " u")[0];
    };
    const double du = h.column ("dem: " + high + " u")[row] - h.column ("dem: " + low + " u")[row];
    return du / (initial (high) - initial (low));
  }

  GeneratedRun
  run_generated_scene (const std::string &text, const std::string &directory, const std::string &name)
  {
    const std::string output = directory + "/" + name, path = directory + "/" + name + ".prm";
    std::filesystem::create_directories (output);
    std::ofstream (path) << text;
    std::ostringstream log;
    const auto start = std::chrono::steady_clock::now ();
    scene::SceneFile file (path);
    scene::Scene scene (file, output, log);
    scene.run ();
    GeneratedRun run;
    run.wall_time = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    std::ofstream (output + "/log.txt") << log.str ();
    run.history = io::read_history (output + "/history.csv");
    return run;
  }
} // namespace spall::calibration
