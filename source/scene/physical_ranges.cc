#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/scene/physical_ranges.h>

#include <cmath>
#include <sstream>

namespace spall::scene
{
  namespace
  {
    constexpr double slowest_wave = 100., fastest_wave = 2e4;
    constexpr double weakest_strength = 1e-6, strongest_strength = 0.1;
    const char *bypass = " If the values are meant, set 'Check physical ranges = false' in subsection 'Simulation'.";

    void
    check_wave_speed (dealii::ParameterHandler &prm, const std::string &subsection, const std::string &where)
    {
      prm.enter_subsection (subsection);
      const double e = prm.get_double ("Young's modulus"), rho = prm.get_double ("Density");
      prm.leave_subsection ();
      const double c = std::sqrt (e / rho);
      if (c >= slowest_wave && c <= fastest_wave)
        return;
      std::ostringstream m;
      m << where << ", subsection '" << subsection << "': 'Young's modulus' = " << e << " Pa and 'Density' = " << rho
        << " kg/m^3 give a wave speed sqrt(E / rho) of " << c << " m/s, outside the " << slowest_wave << " to "
        << fastest_wave << " m/s of solids (concrete 3000 to 4500). Are the units Pa and kg/m^3 (30 GPa is "
        << "30e9, 2400 kg/m^3 is 2400)?" << bypass;
      throw base::InputError (m.str ());
    }

    void
    check_strengths (dealii::ParameterHandler &prm, const std::string &where)
    {
      prm.enter_subsection ("Concrete");
      const double e = prm.get_double ("Young's modulus");
      prm.leave_subsection ();
      prm.enter_subsection ("DEM");
      prm.enter_subsection ("Cohesive law");
      for (const char *entry : {"Tensile strength", "Cohesion"})
        {
          const double s = prm.get_double (entry);
          if ((s >= weakest_strength * e && s <= strongest_strength * e) || (s == 0. && entry[0] == 'C'))
            continue;
          std::ostringstream m;
          m << where << ", subsection 'DEM/Cohesive law': '" << entry << "' = " << s << " Pa is " << s / e
            << " of the Young's modulus " << e << " Pa (subsection 'Concrete'); allowed: " << weakest_strength
            << " to " << strongest_strength << " of it (concrete: about 1e-4). Are both in Pa (3 MPa is 3e6)?"
            << bypass;
          throw base::InputError (m.str ());
        }
      prm.leave_subsection ();
      prm.leave_subsection ();
    }
  } // namespace

  void
  declare_physical_range_check (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Simulation");
    base::declare_bool (prm, "Check physical ranges", true,
                        "Refuse material values whose combination suggests a wrong unit "
                        "(wave speed sqrt(E / rho) outside 100 to 20000 m/s, cohesive "
                        "strengths outside 1e-6 to 0.1 of E).");
    prm.leave_subsection ();
  }

  void
  check_physical_ranges (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                         const std::string &scene_file)
  {
    prm.enter_subsection ("Simulation");
    const bool wanted = prm.get_bool ("Check physical ranges");
    prm.leave_subsection ();
    if (!wanted)
      return;
    if (contents.has ("DEM"))
      check_wave_speed (prm, "Concrete", scene_file);
    if (contents.has ("Solid"))
      check_wave_speed (prm, "Solid", scene_file);
    if (contents.has ("DEM/Cohesive law"))
      check_strengths (prm, scene_file);
  }
} // namespace spall::scene
