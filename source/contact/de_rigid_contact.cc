#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/contact/de_rigid_contact.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/reductions.h>
#include <spall/rigid/rigid_bodies.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace spall::contact
{
  using base::Vec3;

  namespace
  {
    struct PairSettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_string (prm, "Parts", "DEM, Rigid body",
                              "The two parts in contact, by their subsections: a 'Rigid body [N]' (a projectile, "
                              "a support, a platen) and 'DEM' (the DEs), 'Solid' (the FE solid's nodes), 'Shell' "
                              "(the shell's nodes) or another body; 'DEM' and 'Solid' or 'Shell' (the DEs on the "
                              "faces); 'Shell, Shell' (the shell's self-contact: folds).");
        base::declare_double (prm, "Friction coefficient", 0.45, 0., 10., "-",
                              "Coulomb friction between the two (steel on concrete: 0.45).");
        base::declare_double (prm, "Stiffness factor", 1., 1e-6, 1e6, "-",
                              "Contact stiffness over the reference: with the DEs a link of the DE to its mirror "
                              "image, with the solid's or the shell's nodes 0.2 m omega_e^2 at a node of mass m "
                              "(omega_e = 2/dt of its elements), in the shell's self-contact 0.025 m_min omega_e^2 (m_min its lightest node); the "
                              "time step follows the stiffest contact.");
      }
    };
  } // namespace

  void
  ContactSettings::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<PairSettings> (prm, contents, "", "Contact");
  }

  std::vector<ContactSettings>
  ContactSettings::parse_all (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                              const std::string &scene_file)
  {
    std::vector<ContactSettings> all;
    base::for_each_instance (prm, contents, "", "Contact", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               ContactSettings s;
                               s.name = name;
                               s.where = where;
                               const auto parts = dealii::Utilities::split_string_list (prm.get ("Parts"), ',');
                               base::check_input (parts.size () == 2, where + ", entry 'Parts': name two parts, "
                                                                              "as 'DEM, Rigid body 2' (got '" +
                                                                        prm.get ("Parts") + "')");
                               s.first = parts[0];
                               s.second = parts[1];
                               s.friction_coefficient = prm.get_double ("Friction coefficient");
                               s.stiffness_factor = prm.get_double ("Stiffness factor");
                               all.push_back (s);
                             });
    return all;
  }

  DeRigidContact::DeRigidContact (const std::vector<ContactSettings> &settings,
                                  const std::vector<std::size_t> &body_of_pair, time::PointPart &des,
                                  const dem::MicroMacro &law, rigid::RigidBodies &bodies)
    : des (des), law (law), bodies (bodies), seen_layout (des.layout ())
  {
    for (std::size_t p = 0; p < settings.size (); ++p)
      {
        Pair pair;
        pair.name = settings[p].name;
        pair.body = body_of_pair[p];
        pair.friction = {law.stiffness_ratio (), settings[p].friction_coefficient};
        pair.stiffness_factor = settings[p].stiffness_factor;
        pairs.push_back (std::move (pair));
      }
    bodies.receive_point_forces ();
  }

  void
  DeRigidContact::describe (std::ostream &out) const
  {
    for (const Pair &pair : pairs)
      out << pair.name << ": the DEs and " << bodies.body (pair.body).name << ", friction coefficient "
          << pair.friction.tan_friction << ", stiffness factor " << pair.stiffness_factor << '\n';
  }

  double
  DeRigidContact::critical_time_step () const
  {
    const time::PointView p = des.points ();
    const double r = law.stiffness_ratio ();
    double dt = std::numeric_limits<double>::max ();
    for (const Pair &pair : pairs)
      for (std::size_t i = 0; i < p.n_owned; ++i)
        if (p.inverse_mass[i] > 0.)
          {
            const double inverse = 1. / des.physical_mass (i) + 1. / bodies.body (pair.body).mass;
            dt = std::min (dt, 2. / std::sqrt (std::max (1., 3.5 * r) * stiffness (pair, p.radius[i]) * inverse));
          }
    return dt;
  }

  void
  DeRigidContact::prepare (const time::StepTime &)
  {
    if (des.layout () == seen_layout)
      return;
    // The DEs changed ranks: their friction forces go with them.
    seen_layout = des.layout ();
    const time::PointView p = des.points ();
    for (Pair &pair : pairs)
      pair.memory.redistribute (p.global_id, p.n_owned);
  }

  void
  DeRigidContact::add_forces (const time::StepTime &step)
  {
    for (Pair &pair : pairs)
      add_pair_forces (pair, step);
  }

  void
  DeRigidContact::add_pair_forces (Pair &pair, const time::StepTime &step)
  {
    const time::PointView p = des.points (), body_view = bodies.points ();
    const std::size_t b = pair.body;
    const rigid::RigidBody &body = bodies.body (b);
    const Vec3 centre = bodies.position (b), v_body = bodies.velocity (b), w_body = bodies.angular_velocity (b);
    const rigid::Quaternion to_body = rigid::conjugate (bodies.orientation (b));
    const double reach = body.shape.bounding_radius ();
    const double dt = step.increment ();
    pair.accounts.start_step ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        const Vec3 offset = p.position[i] - centre;
        if (norm_square (offset) >= (reach + p.radius[i]) * (reach + p.radius[i]))
          continue;
        const dem::SurfacePoint surface = body.shape.locate (bars::rotate (to_body, offset));
        const double overlap = p.radius[i] - surface.distance;
        if (overlap <= 0.)
          continue;
        const Vec3 normal = bars::rotate (bodies.orientation (b), surface.normal);
        const Vec3 arm = -surface.distance * normal; // DE centre to the contact point on the surface
        const Vec3 at_body = offset + arm;           // body centre to it
        const Vec3 slip = p.velocity[i] + cross (p.angular_velocity[i], arm) - v_body - cross (w_body, at_body);
        const double k = stiffness (pair, p.radius[i]);
        const dem::SurfaceContactForce c =
          dem::surface_contact_force (pair.friction, normal, overlap, k, pair.memory.shear_of (p.global_id[i]), slip, dt);
        pair.memory.keep (p.global_id[i], c.shear);
        time::add_point_force (p, i, c.force);
        p.moment[i] += cross (arm, c.force);
        pair.accounts.record (c, overlap, body_view, b, at_body);
      }
    pair.memory.finish_step ();
  }

  void
  DeRigidContact::add_energies (time::EnergyLedger &ledger) const
  {
    add_pair_energies (pairs, ledger);
  }

  std::vector<std::string>
  DeRigidContact::history_columns () const
  {
    return pair_columns (pairs);
  }

  void
  DeRigidContact::add_history_values (std::vector<double> &values) const
  {
    add_pair_values (pairs, values);
  }

  void
  DeRigidContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("contact");
    for (const Pair &pair : pairs)
      {
        io::JsonObject &o = s.child (pair.name);
        o.set ("body", bodies.body (pair.body).name);
        o.set ("with", "DEM");
        o.set ("friction coefficient", pair.friction.tan_friction);
        o.set ("stiffness factor", pair.stiffness_factor);
        pair.accounts.add_summary (o);
      }
  }

  void
  DeRigidContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("contact");
    for (const Pair &pair : pairs)
      {
        pair.memory.save (out);
        ContactAccounts::transfer (pair.accounts, out);
      }
  }

  void
  DeRigidContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("contact");
    for (Pair &pair : pairs)
      {
        pair.memory.load (in);
        ContactAccounts::transfer (pair.accounts, in);
      }
    // Each rank keeps the friction forces of the DEs it holds after the restart.
    seen_layout = des.layout ();
    const time::PointView p = des.points ();
    for (Pair &pair : pairs)
      pair.memory.redistribute (p.global_id, p.n_owned);
  }
} // namespace spall::contact
