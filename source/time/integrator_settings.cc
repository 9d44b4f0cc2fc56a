#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/time/integrator_settings.h>

namespace spall::time
{
  void
  IntegratorSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Simulation");
    base::declare_double (prm, "End time", 1e-3, 0., 1e3, "s", "Simulated duration.");
    base::declare_double (prm, "Time step factor", 0.2, 1e-6, 10., "-",
                          "c_stab: the step is c_stab times the smallest critical step of "
                          "every link and element. Central differences are stable for "
                          "c_stab <= 1 on an isolated link; 0.2 gives about 1 % period "
                          "error. Values above 1 need 'Allow unstable time step'.");
    base::declare_bool (prm, "Allow unstable time step", false,
                        "Accept a time step factor above 1 (stability studies only); "
                        "the watchdog still stops the run when it diverges.");
    base::declare_double (prm, "Watchdog tolerance", 0.05, 1e-12, 1e6, "-",
                          "Relative energy balance error (of the largest energy of the "
                          "run) beyond which the run is stopped as unstable.");
    base::declare_integer (prm, "Watchdog interval", 10, 1, 1000000,
                           "[steps] How often the energy balance is checked.");
    base::declare_double (prm, "Speed limit", 0., 0., 1e6, "m/s",
                          "Stop the run when a DE or an FE node moves faster than this "
                          "(e.g. a few times the impact velocity); 0: no limit but the "
                          "energy bound, which stops the run when one DE has more kinetic "
                          "energy than the whole run has received.");
    base::declare_bool (prm, "Estimate eigenfrequency", false,
                        "Estimate the largest eigenfrequency of the assembled scene by "
                        "power iteration at start and print the true safety margin of "
                        "the step.");
    base::declare_integer (prm, "Power iterations", 200, 1, 100000,
                           "Largest number of power iterations for that estimate.");
    base::declare_double (prm, "Progress interval", 5., 0., 1e6, "s",
                          "Wall time between two progress lines on rank 0.");
    prm.leave_subsection ();
  }

  void
  IntegratorSettings::parse_parameters (dealii::ParameterHandler &prm, const char *scene_file)
  {
    prm.enter_subsection ("Simulation");
    end_time = prm.get_double ("End time");
    time_step_factor = prm.get_double ("Time step factor");
    allow_unstable_time_step = prm.get_bool ("Allow unstable time step");
    watchdog_tolerance = prm.get_double ("Watchdog tolerance");
    watchdog_interval = static_cast<unsigned int> (prm.get_integer ("Watchdog interval"));
    speed_limit = prm.get_double ("Speed limit");
    estimate_eigenfrequency = prm.get_bool ("Estimate eigenfrequency");
    power_iterations = static_cast<unsigned int> (prm.get_integer ("Power iterations"));
    progress_interval = prm.get_double ("Progress interval");
    prm.leave_subsection ();
    base::check_input (time_step_factor <= 1. || allow_unstable_time_step,
                       std::string (scene_file) +
                         ": entry 'Time step factor' in subsection 'Simulation' is " +
                         std::to_string (time_step_factor) +
                         ", above the stability limit 1 of central differences. Allowed: "
                         "(0, 1]; set 'Allow unstable time step = true' to run it anyway.");
  }
} // namespace spall::time
