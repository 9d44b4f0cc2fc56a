#include <spall/base/exceptions.h>
#include <spall/base/progress_line.h>
#include <spall/io/archive.h>
#include <spall/parallel/reductions.h>
#include <spall/time/explicit_integrator.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace spall::time
{
  ExplicitIntegrator::ExplicitIntegrator (const IntegratorSettings &settings,
                                          std::vector<std::unique_ptr<Part>> &parts,
                                          std::vector<std::unique_ptr<Interaction>> &interactions,
                                          std::ostream &log, const bool log_active)
    : settings (settings), parts (parts), interactions (interactions), log (log),
      log_active (log_active),
      guard (settings.watchdog_tolerance, settings.time_step_factor, settings.speed_limit)
  {}

  namespace
  {
    unsigned long
    steps_to (const double end_time, const double dt)
    {
      return static_cast<unsigned long> (std::ceil (end_time / dt - 1e-9));
    }
  } // namespace

  EnergyLedger
  ExplicitIntegrator::ledger () const
  {
    EnergyLedger sum;
    for (const auto &part : parts)
      part->add_energies (sum);
    for (const auto &interaction : interactions)
      interaction->add_energies (sum);
    std::vector<double> v = {sum.kinetic_translational, sum.kinetic_rotational, sum.elastic, sum.external_work};
    v.insert (v.end (), sum.dissipated_by.begin (), sum.dissipated_by.end ());
    parallel::sum_in_place (v);
    EnergyLedger total{v[0], v[1], v[2], v[3]};
    std::copy (v.begin () + 4, v.end (), total.dissipated_by.begin ());
    return total;
  }

  void
  ExplicitIntegrator::prepare (const StepTime &step)
  {
    base::ScopedPhase phase (phases, "prepare");
    for (auto &part : parts)
      part->prepare (step);
    if (partition)
      partition->rebalance ();
    for (auto &interaction : interactions)
      interaction->prepare (step);
  }

  void
  ExplicitIntegrator::compute_forces (const StepTime &step)
  {
    {
      base::ScopedPhase phase (phases, "forces: internal");
      for (auto &part : parts)
        {
          part->zero_forces ();
          part->add_internal_forces (step);
        }
    }
    {
      base::ScopedPhase phase (phases, "forces: interactions");
      for (auto &interaction : interactions)
        interaction->add_forces (step);
    }
    base::ScopedPhase phase (phases, "forces: external");
    for (auto &part : parts)
      {
        part->add_external_forces (step);
        part->finish_forces ();
      }
    for (auto &interaction : interactions)
      interaction->carry_forces (step);
  }

  void
  ExplicitIntegrator::update_velocities (const StepTime &step)
  {
    base::ScopedPhase phase (phases, "update velocities");
    for (auto &part : parts)
      part->update_velocities (step.dt);
    // Each part's own constraints first, then the interactions' in the order of the
    // wiring table: a tie takes the velocities of a solid whose imposed dofs are set.
    for (auto &part : parts)
      part->constrain_velocities (step);
    for (auto &interaction : interactions)
      interaction->constrain_velocities (step);
    for (auto &part : parts)
      part->close_step (step);
  }

  void
  ExplicitIntegrator::initialize ()
  {
    base::ScopedPhase phase (phases, "initialize");
    dt_crit = 1e300;
    for (const auto &part : parts)
      dt_crit = std::min (dt_crit, part->critical_time_step ());
    for (const auto &interaction : interactions)
      dt_crit = std::min (dt_crit, interaction->critical_time_step ());
    dt_crit = parallel::min (dt_crit);
    base::check_input (dt_crit < 1e299,
                       "the scene has no link or element that sets a time step: nothing "
                       "to integrate (is the DEM zone empty?)");
    dt = settings.time_step_factor * dt_crit;
    n_steps = steps_to (settings.end_time, dt);
    if (log_active)
      log << "time step: dt = " << dt << " s = " << settings.time_step_factor
          << " x smallest critical step " << dt_crit << " s; " << n_steps << " steps\n";
    if (settings.estimate_eigenfrequency)
      {
        eigen = estimate_largest_eigenfrequency (parts, interactions, settings.power_iterations);
        if (log_active && eigen.omega_max > 0.)
          log << "power iteration (" << eigen.iterations
              << " iterations): omega_max = " << eigen.omega_max
              << " rad/s, true critical step " << 2. / eigen.omega_max
              << " s; dt is " << dt * eigen.omega_max / 2.
              << " of it (stable below 1)\n";
      }
    step = 0;
    // The state at t = 0: forces that advance no history, then the half-step start
    // through the ordinary velocity update.
    const StepTime start{0., dt, false};
    prepare (start);
    compute_forces (start);
    for (auto &part : parts)
      part->start_half_step (dt);
    update_velocities (start);
    guard.set_initial (ledger ());
    notify_observers ({0, 0., dt, n_steps == 0});
  }

  void
  ExplicitIntegrator::notify_observers (const StepState &state)
  {
    base::ScopedPhase phase (phases, "observers");
    bool ledger_needed = state.step % settings.watchdog_interval == 0 || state.last;
    for (const StepObserver *o : observers)
      ledger_needed = ledger_needed || o->wants (state);
    if (!ledger_needed)
      return;
    const EnergyLedger energies = ledger ();
    bool finite = true;
    for (const auto &part : parts)
      finite = finite && part->state_is_finite ();
    finite = parallel::all (finite);
    for (StepObserver *o : observers)
      if (o->wants (state))
        o->observe (state, energies);
    guard.check (energies, finite, fastest_point (), state.step, state.time);
    check_current_step (state);
  }

  void
  ExplicitIntegrator::check_current_step (const StepState &state) const
  {
    // Central differences go unstable past the critical step, and a deformed part's may
    // have fallen below the run's: stop before the energy does, saying what to change.
    // Only where it has fallen by more than 2 % since the start: the estimate is a
    // scaling of the start's (a shell's cell lengths), and a run set at a factor near or
    // above 1 on purpose (`spall study stability`) is the watchdog's to judge.
    double now = std::numeric_limits<double>::max ();
    unsigned int which = 0;
    for (unsigned int k = 0; k < parts.size () + interactions.size (); ++k)
      {
        const bool is_part = k < parts.size ();
        const double step = is_part ? parts[k]->current_critical_time_step ()
                                    : interactions[k - parts.size ()]->current_critical_time_step ();
        if (step <= 0. || step >= now || step >= dt)
          continue;
        const double start = is_part ? parts[k]->critical_time_step () : interactions[k - parts.size ()]->critical_time_step ();
        if (step < shortened_step_share * start)
          {
            now = step;
            which = k;
          }
      }
    parallel::broadcast (which, parallel::rank_of_max (-now));
    now = parallel::min (now);
    if (now >= dt)
      return;
    const std::string what = which < parts.size () ? "the " + parts[which]->name () + "'s elements"
                                                    : "the " + interactions[which - parts.size ()]->name () +
                                                        " of a deformed part";
    std::ostringstream message;
    message << "the run would go unstable at step " << state.step << " (t = " << state.time << " s): the critical step "
            << "of " << what << " has fallen to " << now << " s as the part deformed (it was " << dt_crit
            << " s for the scene at the start), below the step dt = " << dt << " s. Lower 'Time step factor' in "
            << "subsection 'Simulation' (now " << settings.time_step_factor << ") below "
            << settings.time_step_factor * now / dt << " and run again: a crushed shell's cells keep shortening.";
    throw base::UnstableRun (message.str ());
  }

  FastestPoint
  ExplicitIntegrator::fastest_point () const
  {
    FastestPoint fastest;
    for (const auto &part : parts)
      {
        const FastestPoint p = part->fastest_point ();
        if (fastest.is_exceeded_by (p.kinetic_energy))
          fastest = p;
      }
    // The rank holding the largest tells the others what and where it is.
    parallel::broadcast (fastest, parallel::rank_of_max (fastest.kinetic_energy));
    return fastest;
  }

  void
  ExplicitIntegrator::save_state (io::ArchiveWriter &out) const
  {
    out.section ("integrator");
    out.put (static_cast<std::uint64_t> (step));
    for (const double value : {dt, dt_crit, eigen.omega_max})
      out.put (value);
    out.put (static_cast<std::uint64_t> (eigen.iterations));
    guard.save (out);
  }

  void
  ExplicitIntegrator::resume (io::ArchiveReader &in)
  {
    in.section ("integrator");
    std::uint64_t saved_step = 0, iterations = 0;
    in.get (saved_step);
    for (double *value : {&dt, &dt_crit, &eigen.omega_max})
      in.get (*value);
    in.get (iterations);
    eigen.iterations = static_cast<unsigned int> (iterations);
    guard.load (in);
    step = saved_step;
    n_steps = steps_to (settings.end_time, dt);
    if (log_active)
      log << "restart at step " << step << " (t = " << time () << " s), dt = " << dt << " s; "
          << (n_steps > step ? n_steps - step : 0) << " steps to go\n";
  }

  void
  ExplicitIntegrator::advance ()
  {
    {
      base::ScopedPhase phase (phases, "predict");
      for (auto &part : parts)
        part->predict_positions (dt);
    }
    ++step;
    const StepTime now{time (), dt, true};
    prepare (now);
    compute_forces (now);
    update_velocities (now);
  }

  void
  ExplicitIntegrator::run ()
  {
    base::ProgressLine progress (log, log_active, settings.progress_interval);
    while (step < n_steps)
      {
        advance ();
        const StepState state{step, time (), dt, step == n_steps};
        notify_observers (state);
        progress.update (state.time, settings.end_time, step, dt, state.last);
        if (control && control->after_step (state))
          return;
      }
  }
} // namespace spall::time
