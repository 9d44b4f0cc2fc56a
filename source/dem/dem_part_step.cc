// The explicit step of the DE assembly, its energies and its power iteration (DemPart,
// see dem_part.h).
#include <spall/dem/dem_part.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  void
  DemPart::predict_positions (const double dt)
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      particles.position[i] += dt * particles.velocity[i];
  }

  void
  DemPart::prepare (const time::StepTime &)
  {
    update_distribution ();
  }

  void
  DemPart::zero_forces ()
  {
    std::fill (particles.force.begin (), particles.force.end (), Vec3{});
    std::fill (particles.moment.begin (), particles.moment.end (), Vec3{});
  }

  void
  DemPart::add_internal_forces (const time::StepTime &step)
  {
    force_time = step.time;
    {
      base::ScopedPhase phase (kernel_time, "cohesive links");
      cohesive.add_forces (particles, step.increment ());
    }
    if (contacts)
      {
        base::ScopedPhase phase (kernel_time, "contacts");
        // A pair whose link broke may touch again before the next rebuild of the list.
        contacts->add_candidates (particles, cohesive.newly_broken ());
        contacts->add_forces (particles, step.increment ());
      }
    for (auto &wall : walls)
      wall.add_forces (particles, step.time, step.increment ());
  }

  void
  DemPart::add_external_forces (const time::StepTime &step)
  {
    if (gravity)
      gravity->add_forces (particles, step.increment ());
    for (auto &load : point_loads)
      load.add_forces (particles, step.time, step.increment ());
    if (mass_damping > 0.)
      add_damping_forces ();
  }

  void
  DemPart::add_damping_forces ()
  {
    // -alpha m v and -alpha I omega with the half-step velocities, explicitly (as the
    // bars' and the solid's), on the free DEs: a force like any other, so that what
    // reads the forces (the coupling's work, a reaction) sees it.
    ParticleStore &p = particles;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        if (p.inv_mass[i] > 0.)
          p.force[i] -= (mass_damping * p.mass[i]) * p.velocity[i];
        if (p.inv_inertia[i] > 0.)
          p.moment[i] -= (mass_damping * p.inertia[i]) * p.angular_velocity[i];
      }
  }

  void
  DemPart::start_half_step (const double dt)
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        particles.velocity[i] -= (0.5 * dt * particles.inv_mass[i]) * particles.force[i];
        particles.angular_velocity[i] -= (0.5 * dt * particles.inv_inertia[i]) * particles.moment[i];
      }
    // Imposed motions are defined for t < 0 too (a time function is constant before its
    // first point), so their kinetic energy is part of the initial state.
    for (auto &motion : imposed)
      motion.constrain (particles, {-dt, dt, false});
  }

  void
  DemPart::update_velocities (const double dt)
  {
    ParticleStore &p = particles;
    previous_velocity.resize (p.n_owned);
    previous_angular_velocity.resize (p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        previous_velocity[i] = p.velocity[i];
        previous_angular_velocity[i] = p.angular_velocity[i];
        p.velocity[i] += (dt * p.inv_mass[i]) * p.force[i];
        p.angular_velocity[i] += (dt * p.inv_inertia[i]) * p.moment[i];
      }
  }

  void
  DemPart::constrain_velocities (const time::StepTime &step)
  {
    for (auto &motion : imposed)
      motion.constrain (particles, step);
  }

  void
  DemPart::close_step (const time::StepTime &step)
  {
    const ParticleStore &p = particles;
    // ½ m v^{n-1/2}·v^{n+1/2}: the kinetic energy that central differences conserve.
    double ke_t = 0., ke_r = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        ke_t += p.mass[i] * dot (previous_velocity[i], p.velocity[i]);
        ke_r += p.inertia[i] * dot (previous_angular_velocity[i], p.angular_velocity[i]);
      }
    kinetic_translational = 0.5 * ke_t;
    kinetic_rotational = 0.5 * ke_r;
    if (mass_damping > 0.)
      {
        // The damping force's work over the step, with the mean of the step's velocities.
        double power = 0.;
        for (std::size_t i = 0; i < p.n_owned; ++i)
          {
            if (p.inv_mass[i] > 0.)
              power += p.mass[i] * dot (previous_velocity[i], previous_velocity[i] + p.velocity[i]);
            if (p.inv_inertia[i] > 0.)
              power += p.inertia[i] * dot (previous_angular_velocity[i], previous_angular_velocity[i] + p.angular_velocity[i]);
          }
        damped += 0.5 * step.dt * mass_damping * power;
      }
    for (auto &motion : imposed)
      motion.record_reactions (particles, previous_velocity, previous_angular_velocity, step);
  }

  void
  DemPart::add_energies (time::EnergyLedger &ledger) const
  {
    ledger.kinetic_translational += kinetic_translational;
    ledger.kinetic_rotational += kinetic_rotational;
    ledger.elastic += cohesive.elastic_energy (particles);
    ledger.dissipate (time::Dissipation::fracture, cohesive.fracture_energy (particles));
    ledger.dissipate (time::Dissipation::friction, cohesive.slip_energy ());
    ledger.dissipate (time::Dissipation::damping, damped);
    if (contacts)
      {
        ledger.elastic += contacts->elastic_energy (particles);
        ledger.dissipate (time::Dissipation::friction, contacts->dissipated_energy ());
      }
    if (gravity)
      ledger.external_work += gravity->work.work_done ();
    for (const auto &load : point_loads)
      ledger.external_work += load.work.work_done ();
    for (const auto &motion : imposed)
      ledger.external_work += motion.reaction.work_done ();
    for (const auto &wall : walls)
      {
        ledger.elastic += wall.elastic_energy ();
        ledger.dissipate (time::Dissipation::friction, wall.dissipated_energy ());
        ledger.external_work += wall.work ();
      }
  }

  bool
  DemPart::state_is_finite () const
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      if (!std::isfinite (norm_square (particles.position[i]) + norm_square (particles.velocity[i]) +
                          norm_square (particles.angular_velocity[i])))
        return false;
    return true;
  }

  time::FastestPoint
  DemPart::fastest_point () const
  {
    time::FastestPoint fastest;
    std::size_t at = particles.n_owned;
    for (std::size_t i = 0; i < particles.n_owned && std::isfinite (fastest.kinetic_energy); ++i)
      {
        const double energy = 0.5 * particles.mass[i] * norm_square (particles.velocity[i]);
        if (fastest.is_exceeded_by (energy))
          {
            fastest.kinetic_energy = energy;
            at = i;
          }
      }
    if (at < particles.n_owned)
      {
        fastest.speed = norm (particles.velocity[at]);
        fastest.position = particles.position[at];
        fastest.kind = time::FastestPoint::Kind::de;
        fastest.id = particles.global_id[at];
      }
    return fastest;
  }

  time::PointView
  DemPart::points ()
  {
    ParticleStore &p = particles;
    time::PointView view;
    view.n_owned = p.n_owned;
    view.n_held = p.size ();
    view.global_id = p.global_id.data ();
    view.position = p.position.data ();
    view.initial_position = p.initial_position.data ();
    view.velocity = p.velocity.data ();
    view.angular_velocity = p.angular_velocity.data ();
    view.force = p.force.data ();
    view.moment = p.moment.data ();
    view.radius = p.radius.data ();
    view.mass = p.mass.data ();
    view.inverse_mass = p.inv_mass.data ();
    view.inertia = p.inertia.data ();
    view.inverse_inertia = p.inv_inertia.data ();
    view.host_cell = p.host_cell.data ();
    return view;
  }

  void
  DemPart::apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const
  {
    std::vector<Vec3> du, dtheta, f (particles.size ()), m (particles.size ());
    power_displacements (x, du, dtheta);
    cohesive.add_stiffness_action (particles, du, dtheta, f, m);
    if (contacts)
      contacts->add_stiffness_action (particles, du, dtheta, f, m);
    // The stiffness action adds -K s; the operator is +K.
    std::fill (y.begin (), y.end (), 0.);
    add_power_forces (f, m, y);
  }

  void
  DemPart::power_iteration_start (std::vector<double> &x) const
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      for (unsigned int c = 0; c < 6; ++c)
        x[6 * i + c] = time::power_iteration_value (0x5DEECE66DULL, 6 * particles.global_id[i] + c);
  }

  void
  DemPart::power_displacements (const std::vector<double> &x, std::vector<Vec3> &displacement,
                                std::vector<Vec3> &rotation) const
  {
    displacement.assign (particles.size (), Vec3{});
    rotation.assign (particles.size (), Vec3{});
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        displacement[i] = std::sqrt (particles.inv_mass[i]) * Vec3{x[6 * i], x[6 * i + 1], x[6 * i + 2]};
        rotation[i] = std::sqrt (particles.inv_inertia[i]) * Vec3{x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]};
      }
    ghosts.update (displacement);
    ghosts.update (rotation);
  }

  void
  DemPart::add_power_forces (const std::vector<Vec3> &force, const std::vector<Vec3> &moment,
                             std::vector<double> &y) const
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        const double sm = std::sqrt (particles.inv_mass[i]), si = std::sqrt (particles.inv_inertia[i]);
        for (unsigned int d = 0; d < 3; ++d)
          {
            y[6 * i + d] -= sm * force[i][d];
            y[6 * i + 3 + d] -= si * moment[i][d];
          }
      }
  }
} // namespace spall::dem
