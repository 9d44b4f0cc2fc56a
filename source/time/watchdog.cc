#include <spall/base/exceptions.h>
#include <spall/io/archive.h>
#include <spall/time/watchdog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::time
{
  Watchdog::Watchdog (const double tolerance, const double time_step_factor, const double speed_limit)
    : tolerance (tolerance), time_step_factor (time_step_factor), speed_limit (speed_limit)
  {}

  void
  Watchdog::set_initial (const EnergyLedger &ledger)
  {
    initial = ledger.mechanical ();
    scale = std::abs (initial);
    budget = std::max (initial, 0.);
  }

  namespace
  {
    std::string
    point_text (const FastestPoint &p)
    {
      std::ostringstream text;
      text << (p.kind == FastestPoint::Kind::fe_dof     ? "FE degree of freedom "
               : p.kind == FastestPoint::Kind::bar_node ? "bar node "
               : p.kind == FastestPoint::Kind::rigid_body ? "rigid body "
                                                        : "DE ")
           << p.id << " at ("
           << p.position.x << ", " << p.position.y << ", " << p.position.z << ") m moves at " << p.speed << " m/s";
      return text.str ();
    }

    std::string
    time_step_knob (const double time_step_factor)
    {
      std::ostringstream text;
      text << " The time step factor c_stab = " << time_step_factor
           << " (entry 'Time step factor' in subsection 'Simulation') is the likely cause: an isolated link is "
              "stable up to c_stab = 1, an assembly often below; reduce it (0.2 is the default) or check the "
              "stiffnesses and loads of the scene.";
      return text.str ();
    }
  } // namespace

  std::string
  Watchdog::symptom (const bool finite, const double relative, const FastestPoint &fastest) const
  {
    // Twice the budget: the point's ½ m v² is taken at the half step, half a step ahead
    // of the budget, which near the start of a run from rest is a few per cent.
    const bool too_much_energy = fastest.kinetic_energy > 2. * (1. + tolerance) * budget;
    const bool too_fast = speed_limit > 0. && fastest.speed > speed_limit;
    if (finite && relative <= tolerance && !too_much_energy && !too_fast)
      return "";
    std::ostringstream message;
    if (!finite)
      message << "the state or the energies are no longer finite (NaN or Inf)." << time_step_knob (time_step_factor);
    else if (relative > tolerance)
      message << "the energy balance error is " << relative * 100. << " % of the energy of the run, above the "
              << "watchdog tolerance of " << tolerance * 100. << " %." << time_step_knob (time_step_factor);
    else if (too_much_energy)
      message << point_text (fastest) << ": its kinetic energy " << fastest.kinetic_energy
              << " J is more than twice all the energy the run has received (" << budget
              << " J, initial energy and work of the loads), which no physics allows. An instability local to it: "
                 "a link, contact or wall there is stiffer than the step allows (small DEs are the stiffest)."
              << time_step_knob (time_step_factor);
    else
      message << point_text (fastest) << ", above the speed limit of " << speed_limit
              << " m/s (entry 'Speed limit' in subsection 'Simulation'). If the loads or the impact make this "
                 "speed physical, raise the limit; otherwise lower c_stab = "
              << time_step_factor << " or check the loads and stiffnesses near that point.";
    return message.str ();
  }

  void
  Watchdog::check (const EnergyLedger &ledger, const bool state_finite, const FastestPoint &fastest,
                   const unsigned long step, const double time)
  {
    const double error = ledger.balance_error (initial);
    scale = std::max ({scale, std::abs (ledger.mechanical ()), std::abs (ledger.external_work),
                       std::abs (ledger.dissipated ())});
    // Energy a point may hold: what the run started with plus what the loads gave it,
    // the largest seen so far (loads may take it back later).
    budget = std::max (budget, std::max (initial, 0.) + ledger.external_work);
    const bool finite = state_finite && std::isfinite (error) && std::isfinite (fastest.kinetic_energy);
    const double relative = scale > 0. ? std::abs (error) / scale : 0.;
    // The first steps of a run that starts from rest carry a start-up offset of the
    // balance (the first half step of an imposed motion), constant in size while the
    // energies grow, so that its relative size falls as 1/n^2: judge it from step
    // start_up_steps on. A real instability takes longer to show, and NaN is caught at once.
    if (finite && step < start_up_steps)
      return;
    if (finite)
      worst = std::max (worst, relative);
    const std::string found = symptom (finite, relative, fastest);
    if (found.empty ())
      return;
    std::ostringstream message;
    message << "the run went unstable at step " << step << " (t = " << time << " s): " << found;
    throw base::UnstableRun (message.str ());
  }

  void
  Watchdog::save (io::ArchiveWriter &out) const
  {
    for (const double value : {initial, scale, worst, budget})
      out.put (value);
  }

  void
  Watchdog::load (io::ArchiveReader &in)
  {
    for (double *value : {&initial, &scale, &worst, &budget})
      in.get (*value);
  }
} // namespace spall::time
