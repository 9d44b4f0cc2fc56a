#include <spall/contact/body_body_contact.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/rigid/rigid_bodies.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace spall::contact
{
  BodyBodyContact::BodyBodyContact (const std::vector<ContactSettings> &settings,
                                    const std::vector<std::array<std::size_t, 2>> &bodies_of_pair,
                                    rigid::RigidBodies &bodies)
    : bodies (bodies), root (parallel::this_rank () == 0)
  {
    for (std::size_t p = 0; p < settings.size (); ++p)
      {
        Pair pair;
        pair.name = settings[p].name;
        pair.sphere = bodies_of_pair[p][0];
        pair.other = bodies_of_pair[p][1];
        const rigid::RigidBody &a = bodies.body (pair.sphere), &b = bodies.body (pair.other);
        pair.effective_modulus = 1. / ((1. - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                                       (1. - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
        const double r_a = a.shape.bounding_radius (), r_b = b.shape.bounding_radius ();
        pair.effective_radius = b.shape.kind () == rigid::BodyShape::Kind::sphere ? r_a * r_b / (r_a + r_b) : r_a;
        const double nu = 0.5 * (a.poisson_ratio + b.poisson_ratio);
        pair.friction = {2. * (1. - nu) / (2. - nu), settings[p].friction_coefficient};
        pairs.push_back (std::move (pair));
      }
    bodies.receive_point_forces ();
  }

  void
  BodyBodyContact::describe (std::ostream &out) const
  {
    for (const Pair &pair : pairs)
      out << pair.name << ": " << bodies.body (pair.sphere).name << " and " << bodies.body (pair.other).name
          << ", Hertz with E* = " << pair.effective_modulus << " Pa, R* = " << pair.effective_radius
          << " m, friction coefficient " << pair.friction.tan_friction << '\n';
  }

  double
  BodyBodyContact::critical_time_step () const
  {
    // What a body adds to 1/m*: its mass and, through the arm of a friction force, its
    // smallest moment; nothing where it is held.
    auto share = [this] (const std::size_t b, const double arm) {
      const rigid::RigidBody &body = bodies.body (b);
      const double smallest = std::min ({body.moments.x, body.moments.y, body.moments.z});
      return (body.held () ? 0. : 1. / body.mass) + (body.rotation_imposed ? 0. : arm * arm / smallest);
    };
    double dt = std::numeric_limits<double>::max ();
    for (const Pair &pair : pairs)
      {
        const double k = 2. * pair.effective_modulus * pair.effective_radius * std::sqrt (reference_overlap);
        const double inverse = share (pair.sphere, bodies.body (pair.sphere).shape.bounding_radius ()) +
                               share (pair.other, bodies.body (pair.other).shape.bounding_radius ());
        if (inverse > 0.)
          dt = std::min (dt, 2. / std::sqrt (k * inverse));
      }
    return dt;
  }

  void
  BodyBodyContact::add_forces (const time::StepTime &step)
  {
    for (Pair &pair : pairs)
      add_pair_forces (pair, step);
  }

  void
  BodyBodyContact::add_pair_forces (Pair &pair, const time::StepTime &step)
  {
    pair.accounts.start_step ();
    const std::size_t a = pair.sphere, b = pair.other;
    const double radius = bodies.body (a).shape.bounding_radius ();
    const Vec3 offset = bodies.position (a) - bodies.position (b);
    const double reach = radius + bodies.body (b).shape.bounding_radius ();
    dem::SurfacePoint surface{1., {}};
    if (norm_square (offset) < reach * reach)
      surface = bodies.body (b).shape.locate (bars::rotate (rigid::conjugate (bodies.orientation (b)), offset));
    const double overlap = radius - surface.distance;
    if (overlap <= 0.)
      {
        pair.shear = Vec3{};
        return;
      }
    const Vec3 normal = bars::rotate (bodies.orientation (b), surface.normal); // from b towards the sphere
    // The contact point: midway into the overlap, on the line of centres' normal.
    const Vec3 arm_a = -(radius - 0.5 * overlap) * normal, arm_b = offset + arm_a;
    const Vec3 slip = bodies.velocity (a) + cross (bodies.angular_velocity (a), arm_a) - bodies.velocity (b) -
                      cross (bodies.angular_velocity (b), arm_b);
    const double f_n = 4. / 3. * pair.effective_modulus * std::sqrt (pair.effective_radius * overlap) * overlap;
    // The secant stiffness gives the Hertz force; the energy is Hertz's, not the spring's.
    const double k = f_n / overlap;
    dem::SurfaceContactForce c =
      dem::surface_contact_force (pair.friction, normal, overlap, k, pair.shear, slip, step.increment ());
    const double k_s = pair.friction.stiffness_ratio * k;
    c.elastic = 0.4 * f_n * overlap + (k_s > 0. ? 0.5 * norm_square (c.shear) / k_s : 0.);
    pair.shear = c.shear;
    if (!root)
      return;
    const time::PointView view = bodies.points ();
    view.shared_force[a].add (c.force);
    view.shared_moment[a].add (cross (arm_a, c.force));
    pair.accounts.record (c, overlap, view, b, arm_b);
  }

  void
  BodyBodyContact::add_energies (time::EnergyLedger &ledger) const
  {
    add_pair_energies (pairs, ledger);
  }

  std::vector<std::string>
  BodyBodyContact::history_columns () const
  {
    return pair_columns (pairs);
  }

  void
  BodyBodyContact::add_history_values (std::vector<double> &values) const
  {
    add_pair_values (pairs, values);
  }

  void
  BodyBodyContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("contact");
    for (const Pair &pair : pairs)
      {
        io::JsonObject &o = s.child (pair.name);
        o.set ("body", bodies.body (pair.other).name);
        o.set ("with", bodies.body (pair.sphere).name);
        o.set ("effective modulus", pair.effective_modulus);
        o.set ("effective radius", pair.effective_radius);
        o.set ("friction coefficient", pair.friction.tan_friction);
        pair.accounts.add_summary (o);
      }
  }

  void
  BodyBodyContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("body contact");
    for (const Pair &pair : pairs)
      {
        out.field (pair.shear);
        ContactAccounts::transfer (pair.accounts, out);
      }
  }

  void
  BodyBodyContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("body contact");
    for (Pair &pair : pairs)
      {
        in.field (pair.shear);
        ContactAccounts::transfer (pair.accounts, in);
      }
  }
} // namespace spall::contact
