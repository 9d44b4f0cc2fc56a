#pragma once

namespace dealii
{
  class ParameterHandler;
}

namespace spall::time
{
  /** Subsection `Simulation` of a scene: how long, how fine, how guarded. */
  struct IntegratorSettings
  {
    double end_time = 1e-3;
    /** c_stab: dt = c_stab × min over links and elements of dt_crit. */
    double time_step_factor = 0.2;
    /** c_stab > 1 is refused unless this is set (stability studies do it on purpose). */
    bool allow_unstable_time_step = false;
    double watchdog_tolerance = 0.05;
    unsigned int watchdog_interval = 10;
    /** Largest speed a DE or FE node may reach [m/s]; 0: no limit but the energy bound. */
    double speed_limit = 0.;
    bool estimate_eigenfrequency = false;
    unsigned int power_iterations = 200;
    double progress_interval = 5.;

    static void declare_parameters (dealii::ParameterHandler &prm);
    /** Reads the subsection; throws base::InputError on inconsistent values. */
    void parse_parameters (dealii::ParameterHandler &prm, const char *scene_file);
  };
} // namespace spall::time
