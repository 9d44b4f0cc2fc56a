#include <deal.II/base/parameter_handler.h>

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

  void
  Specimen::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_double (prm, "Young's modulus", 35e9, 1e3, 1e13, "Pa", "Target E.");
    base::declare_double (prm, "Poisson's ratio", 0.2, 0., 0.499, "-", "Target nu.");
    base::declare_double (prm, "Density", 2400., 1., 1e5, "kg/m^3", "Density (sets the time scale only).");
    base::declare_vec3 (prm, "Prism size", {0.04, 0.04, 0.08}, 1e-6, 1e3, "m",
                        "Sides of the prism; loaded along z.");
    base::declare_integer (prm, "Layers", 4, 2, 40,
                           "Resolution: the mean DE radius is the smallest side / (5 layers), "
                           "i.e. 2.5 mean diameters per layer (4 layers: 10 diameters across, "
                           "as in the thesis's 4-tetrahedra samples, MODEL 2).");
    base::declare_double (prm, "Radius ratio", 3., 1., 10., "-", "R_max / R_min of the packing.");
    base::declare_double (prm, "Target compactness", 0.62, 0.3, 0.7, "-", "Of the dense packing.");
    base::declare_integer (prm, "Seed", 1, 0, 2147483647, "Seed of the packing.");
    base::declare_double (prm, "Time step factor", 0.3, 1e-3, 1., "-", "c_stab of the runs.");
    base::declare_double (prm, "Surface stiffness correction", 0., 0., 5., "-",
                          "Exponent p of DEM/Surface stiffness correction in the runs (0: none).");
  }

  unsigned int
  Specimen::parse_parameters (dealii::ParameterHandler &prm)
  {
    law.youngs_modulus = prm.get_double ("Young's modulus");
    law.poisson_ratio = prm.get_double ("Poisson's ratio");
    density = prm.get_double ("Density");
    size = base::get_vec3 (prm, "Prism size");
    const auto layers = static_cast<unsigned int> (prm.get_integer ("Layers"));
    radius = std::min ({size.x, size.y, size.z}) / (5. * layers);
    radius_ratio = prm.get_double ("Radius ratio");
    target_compactness = prm.get_double ("Target compactness");
    seed = static_cast<unsigned int> (prm.get_integer ("Seed"));
    time_step_factor = prm.get_double ("Time step factor");
    surface_correction = prm.get_double ("Surface stiffness correction");
    return layers;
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
      << "  set Surface stiffness correction = " << exact_text (surface_correction) << "\n";
    if (contact_friction_angle < 0.)
      s << "  set Contacts                = false\n";
    else
      s << "  set Contacts                = true\n"
        << "  set Contact friction angle  = " << exact_text (contact_friction_angle) << "\n";
    s << "  subsection Packing\n";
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
  scene_tail (const double history_interval)
  {
    return "end\nsubsection Output\n  set History interval = " + exact_text (history_interval) + "\nend\n";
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
