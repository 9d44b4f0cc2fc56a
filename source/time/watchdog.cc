#include <spall/base/exceptions.h>
#include <spall/time/watchdog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::time
{
  Watchdog::Watchdog (const double tolerance, const double time_step_factor)
    : tolerance (tolerance), time_step_factor (time_step_factor)
  {}

  void
  Watchdog::set_initial (const EnergyLedger &ledger)
  {
    initial = ledger.mechanical ();
    scale = std::abs (initial);
  }

  void
  Watchdog::check (const EnergyLedger &ledger, const bool state_finite, const unsigned long step,
                   const double time)
  {
    const double error = ledger.balance_error (initial);
    scale = std::max ({scale, std::abs (ledger.mechanical ()), std::abs (ledger.external_work),
                       std::abs (ledger.dissipated)});
    const bool finite = state_finite && std::isfinite (error);
    const double relative = scale > 0. ? std::abs (error) / scale : 0.;
    // The first steps of a run that starts from rest carry a start-up offset of the
    // balance (the first half step of an imposed motion), constant in size while the
    // energies grow, so that its relative size falls as 1/n^2: judge it from step
    // start_up_steps on. A real instability takes longer to show, and NaN is caught at once.
    if (finite && step < start_up_steps)
      return;
    if (finite)
      worst = std::max (worst, relative);
    if (finite && relative <= tolerance)
      return;
    std::ostringstream message;
    message << "the run went unstable at step " << step << " (t = " << time << " s): ";
    if (!finite)
      message << "the state or the energies are no longer finite (NaN or Inf). ";
    else
      message << "the energy balance error is " << relative * 100.
              << " % of the energy of the run, above the watchdog tolerance of "
              << tolerance * 100. << " %. ";
    message << "The time step factor c_stab = " << time_step_factor
            << " (entry 'Time step factor' in subsection 'Simulation') is the likely cause: "
               "an isolated link is stable up to c_stab = 1, an assembly often below; "
               "reduce it (0.2 is the default) or check the stiffnesses and loads of the "
               "scene.";
    throw base::UnstableRun (message.str ());
  }
} // namespace spall::time
