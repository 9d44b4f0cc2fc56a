#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/reductions.h>
#include <spall/rigid/rigid_bodies.h>

#include <cmath>

namespace spall::rigid
{
  void
  RigidBodies::predict_positions (const double dt)
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        centre[b] += dt * velocities[b];
        if (bodies[b].rotation_imposed)
          {
            // A held spin turns the body at its angular velocity, whatever its inertia.
            attitude[b] = bars::normalised (bars::quaternion_from_rotation_vector (dt * bodies[b].imposed_spin) * attitude[b]);
            momentum[b] = momentum_of_spin (b, bodies[b].imposed_spin);
          }
        else
          attitude[b] = advance_free_rotation (attitude[b], momentum[b], bodies[b].moments, dt);
        spin[b] = rigid::angular_velocity (attitude[b], bodies[b].moments, momentum[b]);
      }
  }

  void
  RigidBodies::zero_forces ()
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        force[b] = Vec3{};
        moment[b] = Vec3{};
        shared_force[b].clear ();
        shared_moment[b].clear ();
      }
  }

  void
  RigidBodies::add_external_forces (const time::StepTime &step)
  {
    // Gravity's work over the step: m g . dt v^{n+1/2} (LoadWork's trapezoid of a constant load).
    for (std::size_t b = 0; b < bodies.size (); ++b)
      bodies[b].gravity_work.add (1., mass[b] * dot (bodies[b].gravity, velocities[b]), step.increment ());
  }

  void
  RigidBodies::finish_forces ()
  {
    // The interactions' shares from every rank, exactly: the same totals on all of them.
    parallel::sum_in_place (shared_force);
    parallel::sum_in_place (shared_moment);
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        force[b] = shared_force[b].value () + mass[b] * bodies[b].gravity;
        moment[b] = shared_moment[b].value ();
      }
  }

  void
  RigidBodies::update_velocities (const double dt)
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        previous_velocity[b] = velocities[b];
        previous_momentum[b] = momentum[b];
        for (unsigned int c = 0; c < 3; ++c)
          if (!bodies[b].imposed[c])
            velocities[b][c] += dt * inverse_mass[b] * force[b][c];
        if (!bodies[b].rotation_imposed)
          momentum[b] += dt * moment[b];
        spin[b] = rigid::angular_velocity (attitude[b], bodies[b].moments, momentum[b]);
        bodies[b].impulse += dt * shared_force[b].value ();
      }
  }

  void
  RigidBodies::impose (const std::size_t b, const double t)
  {
    RigidBody &body = bodies[b];
    const double factor = body.function.value (t);
    for (unsigned int c = 0; c < 3; ++c)
      if (body.imposed[c])
        velocities[b][c] = factor * body.imposed_velocity[c];
    if (body.rotation_imposed)
      {
        momentum[b] = momentum_of_spin (b, body.imposed_spin);
        spin[b] = body.imposed_spin;
      }
  }

  void
  RigidBodies::constrain_velocities (const time::StepTime &step)
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      impose (b, step.middle ());
  }

  void
  RigidBodies::close_step (const time::StepTime &step)
  {
    const double dt = step.increment ();
    kinetic_translational = kinetic_rotational = 0.;
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        RigidBody &body = bodies[b];
        kinetic_translational += 0.5 * mass[b] * dot (previous_velocity[b], velocities[b]);
        kinetic_rotational += spin_energy (attitude[b], body.moments, previous_momentum[b], momentum[b]);
        Vec3 reaction = time::imposed_reaction (mass[b], previous_velocity[b], velocities[b], force[b], dt);
        for (unsigned int c = 0; c < 3; ++c)
          reaction[c] = body.imposed[c] ? reaction[c] : 0.;
        body.reaction.start ();
        body.reaction.add (reaction, body.last_reaction, previous_velocity[b]);
        if (body.rotation_imposed)
          body.reaction.add_moment (time::imposed_reaction (1., previous_momentum[b], momentum[b], moment[b], dt),
                                    body.last_reaction_moment, body.imposed_spin);
        body.reaction.finish (dt);
      }
  }

  void
  RigidBodies::start_half_step (const double dt)
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        for (unsigned int c = 0; c < 3; ++c)
          velocities[b][c] -= 0.5 * dt * inverse_mass[b] * force[b][c];
        momentum[b] -= (0.5 * dt) * moment[b];
        impose (b, -0.5 * dt);
        bodies[b].impulse = Vec3{};
      }
  }

  void
  RigidBodies::add_energies (time::EnergyLedger &ledger) const
  {
    // Every rank holds the same bodies: rank 0 counts them.
    if (!root)
      return;
    ledger.kinetic_translational += kinetic_translational;
    ledger.kinetic_rotational += kinetic_rotational;
    for (const RigidBody &body : bodies)
      ledger.external_work += body.gravity_work.work_done () + body.reaction.work_done ();
  }

  bool
  RigidBodies::state_is_finite () const
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      if (!std::isfinite (norm_square (centre[b]) + norm_square (velocities[b]) + norm_square (momentum[b])))
        return false;
    return true;
  }

  time::FastestPoint
  RigidBodies::fastest_point () const
  {
    time::FastestPoint fastest;
    for (std::size_t b = 0; b < bodies.size () && root; ++b)
      {
        const double energy = 0.5 * mass[b] * norm_square (velocities[b]);
        if (fastest.is_exceeded_by (energy))
          fastest = {energy, norm (velocities[b]), centre[b], time::FastestPoint::Kind::rigid_body, b};
      }
    return fastest;
  }

  time::PointView
  RigidBodies::points ()
  {
    time::PointView view;
    view.n_owned = root ? bodies.size () : 0;
    view.n_held = bodies.size ();
    view.whole_arrays = true;
    view.owner = owner.data ();
    view.position = centre.data ();
    view.initial_position = initial_centre.data ();
    view.velocity = velocities.data ();
    view.angular_velocity = spin.data ();
    view.force = force.data ();
    view.moment = moment.data ();
    view.shared_force = shared_force.data ();
    view.shared_moment = shared_moment.data ();
    view.mass = mass.data ();
    view.inverse_mass = inverse_mass.data ();
    return view;
  }

  void
  RigidBodies::power_displacements (const std::vector<double> &, std::vector<base::Vec3> &displacement,
                                    std::vector<base::Vec3> &rotation) const
  {
    // No degree of freedom in the iteration: the bodies stand still in it.
    displacement.assign (bodies.size (), Vec3{});
    rotation.assign (bodies.size (), Vec3{});
  }

  void
  RigidBodies::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    if (!root)
      return;
    io::PointsAndLines grid;
    grid.with_vertex_cells = false;
    io::DataArray speed{"velocity", 3, {}}, which{"body", 1, {}};
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        std::vector<Vec3> corners;
        std::vector<std::array<std::uint32_t, 3>> triangles;
        bodies[b].shape.surface (corners, triangles);
        const auto offset = static_cast<std::uint32_t> (grid.points.size ());
        for (const Vec3 &corner : corners)
          {
            const Vec3 arm = bars::rotate (attitude[b], corner), v = velocities[b] + cross (spin[b], arm);
            grid.points.push_back (centre[b] + arm);
            speed.values.insert (speed.values.end (), {v.x, v.y, v.z});
          }
        for (const auto &t : triangles)
          {
            grid.triangles.push_back ({{t[0] + offset, t[1] + offset, t[2] + offset}});
            which.values.push_back (static_cast<double> (b));
          }
      }
    grid.point_data = {speed};
    grid.cell_data = {which};
    io::write_whole_frame (frames, directory, index, time, grid);
  }

  std::vector<std::string>
  RigidBodies::history_columns () const
  {
    std::vector<std::string> names;
    for (const RigidBody &body : bodies)
      {
        for (const char *c : {" x", " y", " z", " velocity x", " velocity y", " velocity z", " force x", " force y",
                              " force z", " impulse x", " impulse y", " impulse z", " angular momentum x",
                              " angular momentum y", " angular momentum z", " kinetic energy"})
          names.push_back (body.name + c);
        if (body.imposed[0] || body.imposed[1] || body.imposed[2])
          for (const std::string &c : time::reaction_columns (body.name))
            names.push_back (c);
      }
    return names;
  }

  void
  RigidBodies::add_history_values (std::vector<double> &values) const
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        const RigidBody &body = bodies[b];
        const Vec3 f = shared_force[b].value ();
        for (const Vec3 &v : {centre[b], velocities[b], f, body.impulse, momentum[b]})
          values.insert (values.end (), {v.x, v.y, v.z});
        values.push_back (0.5 * mass[b] * norm_square (velocities[b]) +
                          spin_energy (attitude[b], body.moments, momentum[b], momentum[b]));
        if (body.imposed[0] || body.imposed[1] || body.imposed[2])
          {
            // Rank 0's record is the body's: the others hold the same.
            const Vec3 r = root ? body.reaction.total () : Vec3{};
            const Vec3 total = parallel::sum (r);
            values.insert (values.end (), {total.x, total.y, total.z});
          }
      }
  }

  void
  RigidBodies::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("rigid bodies");
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        const RigidBody &body = bodies[b];
        io::JsonObject &o = s.child (body.name);
        o.set ("shape", body.shape.describe ());
        o.set ("mass", body.mass);
        for (unsigned int c = 0; c < 3; ++c)
          {
            const std::string axis (1, static_cast<char> ('x' + c));
            o.set ("principal moment " + axis, body.moments[c]);
            o.set ("position " + axis, centre[b][c]);
            o.set ("velocity " + axis, velocities[b][c]);
            o.set ("impulse " + axis, body.impulse[c]);
            o.set ("nose tip " + axis, (centre[b] + bars::rotate (attitude[b], body.shape.nose_tip ()))[c]);
          }
        o.set ("kinetic energy", 0.5 * mass[b] * norm_square (velocities[b]) +
                                   spin_energy (attitude[b], body.moments, momentum[b], momentum[b]));
      }
  }

  template <typename Self, typename Archive>
  void
  RigidBodies::transfer_state (Self &self, Archive &archive)
  {
    archive.field (self.centre).field (self.velocities).field (self.previous_velocity).field (self.spin);
    archive.field (self.momentum).field (self.previous_momentum).field (self.attitude);
    archive.field (self.force).field (self.moment).field (self.shared_force).field (self.shared_moment);
    archive.field (self.kinetic_translational).field (self.kinetic_rotational);
    self.frames.transfer (archive);
    for (auto &body : self.bodies)
      {
        time::LoadWork::transfer (body.gravity_work, archive);
        time::ReactionRecord::transfer (body.reaction, archive);
        archive.field (body.last_reaction).field (body.last_reaction_moment).field (body.impulse);
      }
  }

  void
  RigidBodies::save_state (io::ArchiveWriter &out) const
  {
    out.section ("rigid bodies");
    transfer_state (*this, out);
  }

  void
  RigidBodies::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("rigid bodies");
    transfer_state (*this, in);
    if (root)
      frames.rewrite (output_directory);
  }
} // namespace spall::rigid
