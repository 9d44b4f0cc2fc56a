#include <spall/contact/fe_rigid_contact.h>
#include <spall/dem/surface_contact.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/rigid/rigid_bodies.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

namespace spall::contact
{
  using base::Vec3;

  FeRigidContact::FeRigidContact (const std::vector<ContactSettings> &settings, const std::vector<std::size_t> &body_of_pair,
                                  std::unique_ptr<ContactSurface> faces, rigid::RigidBodies &bodies)
    : surface (std::move (faces)), bodies (bodies), seen_layout (surface->part ().layout ())
  {
    const double dt_e = surface->part ().critical_time_step ();
    omega_squared = 4. / (dt_e * dt_e);
    for (std::size_t p = 0; p < settings.size (); ++p)
      {
        Pair pair;
        pair.name = settings[p].name;
        part_name = bodies.find (settings[p].first) < bodies.size () ? settings[p].second : settings[p].first;
        pair.body = body_of_pair[p];
        // No micro-macro ratio on an FE face: the friction spring is the normal one.
        pair.friction = {1., settings[p].friction_coefficient};
        pair.stiffness_factor = reference_share * settings[p].stiffness_factor;
        pairs.push_back (std::move (pair));
      }
    index_nodes ();
    bodies.receive_point_forces ();
  }

  void
  FeRigidContact::index_nodes ()
  {
    // The friction forces of the nodes before, by position, from every rank.
    struct Carried
    {
      Vec3 position, shear;
      std::uint32_t pair;
    };
    std::vector<Carried> before;
    for (std::uint32_t p = 0; p < pairs.size (); ++p)
      for (std::size_t n = 0; n < pairs[p].shear.size (); ++n)
        if (norm_square (pairs[p].shear[n]) > 0.)
          before.push_back ({nodes[n].position, pairs[p].shear[n], p});
    before = parallel::all_gather (before);

    nodes = surface->owned_nodes ();
    std::map<std::array<double, 3>, std::size_t> by_node;
    for (std::size_t n = 0; n < nodes.size (); ++n)
      by_node[{{nodes[n].position.x, nodes[n].position.y, nodes[n].position.z}}] = n;
    for (Pair &pair : pairs)
      pair.shear.assign (nodes.size (), Vec3{});
    for (const Carried &c : before)
      {
        const auto found = by_node.find ({{c.position.x, c.position.y, c.position.z}});
        if (found != by_node.end ())
          pairs[c.pair].shear[found->second] = c.shear;
      }
  }

  void
  FeRigidContact::describe (std::ostream &out) const
  {
    for (const Pair &pair : pairs)
      out << pair.name << ": the " << (part_name == "Shell" ? "shell" : "solid") << "'s nodes and "
          << bodies.body (pair.body).name << ", friction coefficient " << pair.friction.tan_friction << ", stiffness " << pair.stiffness_factor
          << " m omega_e^2 (the part's step over " << std::sqrt (1. + pair.stiffness_factor) << " where it touches)\n";
  }

  double
  FeRigidContact::critical_time_step () const
  {
    return step_at (omega_squared);
  }

  double
  FeRigidContact::current_critical_time_step () const
  {
    const double dt_e = surface->part ().current_critical_time_step ();
    return dt_e > 0. ? step_at (4. / (dt_e * dt_e)) : 0.;
  }

  double
  FeRigidContact::step_at (const double omega_now_squared) const
  {
    time::DofView d = surface->dofs ();
    double heaviest = 0.;
    for (const ContactNode &node : nodes)
      heaviest = std::max (heaviest, d.mass[node.dofs[0]]);
    double dt = std::numeric_limits<double>::max ();
    for (const Pair &pair : pairs)
      dt = std::min (dt, 2. / std::sqrt (omega_now_squared + omega_squared * pair.stiffness_factor *
                                                                 (1. + heaviest / bodies.body (pair.body).mass)));
    return dt;
  }

  void
  FeRigidContact::prepare (const time::StepTime &)
  {
    if (surface->part ().layout () == seen_layout)
      return;
    seen_layout = surface->part ().layout ();
    index_nodes ();
  }

  void
  FeRigidContact::add_forces (const time::StepTime &step)
  {
    for (Pair &pair : pairs)
      add_pair_forces (pair, step);
  }

  void
  FeRigidContact::add_pair_forces (Pair &pair, const time::StepTime &step)
  {
    time::DofView d = surface->dofs ();
    const time::PointView body_view = bodies.points ();
    const std::size_t b = pair.body;
    const rigid::RigidBody &body = bodies.body (b);
    const Vec3 centre = bodies.position (b), v_body = bodies.velocity (b), w_body = bodies.angular_velocity (b);
    const rigid::Quaternion to_body = rigid::conjugate (bodies.orientation (b));
    const double reach = body.shape.bounding_radius ();
    pair.accounts.start_step ();
    for (std::size_t n = 0; n < nodes.size (); ++n)
      {
        const auto &dofs = nodes[n].dofs;
        const Vec3 x = nodes[n].position + Vec3{d.displacement[dofs[0]], d.displacement[dofs[1]], d.displacement[dofs[2]]};
        const Vec3 offset = x - centre;
        const double h = nodes[n].half_thickness;
        dem::SurfacePoint on_body{std::numeric_limits<double>::max (), {}};
        if (norm_square (offset) < (reach + h) * (reach + h))
          on_body = body.shape.locate (bars::rotate (to_body, offset));
        if (on_body.distance >= h)
          {
            pair.shear[n] = Vec3{};
            continue;
          }
        const double overlap = h - on_body.distance;
        const Vec3 normal = bars::rotate (bodies.orientation (b), on_body.normal);
        const Vec3 at_body = offset - on_body.distance * normal; // body centre to the surface point
        const Vec3 v = {d.velocity[dofs[0]], d.velocity[dofs[1]], d.velocity[dofs[2]]};
        const Vec3 slip = v - v_body - cross (w_body, at_body);
        const double k = pair.stiffness_factor * d.mass[dofs[0]] * omega_squared;
        const dem::SurfaceContactForce c =
          dem::surface_contact_force (pair.friction, normal, overlap, k, pair.shear[n], slip, step.increment ());
        pair.shear[n] = c.shear;
        for (unsigned int i = 0; i < 3; ++i)
          d.force[dofs[i]] += c.force[i];
        pair.accounts.record (c, overlap, body_view, b, at_body);
      }
  }

  void
  FeRigidContact::add_energies (time::EnergyLedger &ledger) const
  {
    add_pair_energies (pairs, ledger);
  }

  std::vector<std::string>
  FeRigidContact::history_columns () const
  {
    return pair_columns (pairs);
  }

  void
  FeRigidContact::add_history_values (std::vector<double> &values) const
  {
    add_pair_values (pairs, values);
  }

  void
  FeRigidContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("contact");
    for (const Pair &pair : pairs)
      {
        io::JsonObject &o = s.child (pair.name);
        o.set ("body", bodies.body (pair.body).name);
        o.set ("with", part_name);
        o.set ("friction coefficient", pair.friction.tan_friction);
        o.set ("stiffness factor", pair.stiffness_factor / reference_share);
        pair.accounts.add_summary (o);
      }
  }

  void
  FeRigidContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("solid contact");
    for (const Pair &pair : pairs)
      {
        out.put (pair.shear);
        ContactAccounts::transfer (pair.accounts, out);
      }
  }

  void
  FeRigidContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("solid contact");
    index_nodes ();
    for (Pair &pair : pairs)
      {
        in.get (pair.shear);
        ContactAccounts::transfer (pair.accounts, in);
      }
    seen_layout = surface->part ().layout ();
  }
} // namespace spall::contact
