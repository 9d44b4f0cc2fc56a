#include <spall/contact/de_face_contact.h>
#include <spall/contact/facet_grid.h>
#include <spall/contact/facet_touches.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>

namespace spall::contact
{
  DeFaceContact::DeFaceContact (const ContactSettings &pair, time::PointPart &des, const dem::MicroMacro &law,
                                std::unique_ptr<ContactSurface> faces)
    : pair_name (pair.name), part_name (pair.first == "DEM" ? pair.second : pair.first), des (des), law (law),
      surface (std::move (faces)), friction{law.stiffness_ratio (), pair.friction_coefficient},
      stiffness_factor (pair.stiffness_factor), seen_des (des.layout ()), seen_part (surface->part ().layout ())
  {
    // The DEs' extremes, over the ranks: the densest layer a facet can carry and its
    // stiffest, lightest DE (critical_time_step).
    const time::PointView p = des.points ();
    double smallest = std::numeric_limits<double>::max (), largest = 0., lightest = smallest;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        smallest = std::min (smallest, p.radius[i]);
        largest = std::max (largest, p.radius[i]);
        lightest = std::min (lightest, des.physical_mass (i));
      }
    smallest = parallel::min (smallest);
    stiffest = stiffness (parallel::max (largest));
    lightest_de = parallel::min (lightest);
    // Circles of the smallest radius packed hexagonally: 1 / (2 sqrt(3) R²) per unit
    // area, on each side of a shell.
    des_per_area = (surface->largest_half_thickness () > 0. ? 2. : 1.) / (2. * std::sqrt (3.) * smallest * smallest);
  }

  void
  DeFaceContact::describe (std::ostream &out) const
  {
    out << pair_name << ": the DEs and the " << (part_name == "Shell" ? "shell's cells (" : "solid's faces (")
        << surface->n_facets () << " facets), friction coefficient "
        << friction.tan_friction << ", stiffness factor " << stiffness_factor << '\n';
  }

  double
  DeFaceContact::critical_time_step () const
  {
    return step_at (surface->part ().critical_time_step ());
  }

  double
  DeFaceContact::current_critical_time_step () const
  {
    const double dt_e = surface->part ().current_critical_time_step ();
    return dt_e > 0. ? step_at (dt_e) : 0.;
  }

  double
  DeFaceContact::step_at (const double dt_e) const
  {
    // Gershgorin's bound on each side of the springs, in mass-scaled terms: a DE
    // k (max(1, 3.5 r) / m + 1 / sqrt(m M)), a node its element's ω_e² and the springs
    // of a layer of the smallest DEs over the area it answers for.
    const time::PointView p = des.points ();
    const double r = law.stiffness_ratio (), node = surface->lightest_node ();
    const double omega_node_squared =
      4. / (dt_e * dt_e) + stiffest * des_per_area *
                             (surface->largest_area_per_mass () + surface->largest_area_per_root_mass () / std::sqrt (lightest_de));
    double dt = 2. / std::sqrt (omega_node_squared);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.inverse_mass[i] > 0.)
        {
          const double m = des.physical_mass (i);
          const double omega_squared = stiffness (p.radius[i]) * (std::max (1., 3.5 * r) / m + 1. / std::sqrt (m * node));
          dt = std::min (dt, 2. / std::sqrt (omega_squared));
        }
    return dt;
  }

  void
  DeFaceContact::refresh_layouts ()
  {
    if (des.layout () != seen_des)
      {
        // The DEs changed ranks: their friction forces go with them.
        seen_des = des.layout ();
        const time::PointView p = des.points ();
        memory.redistribute (p.global_id, p.n_owned);
      }
    if (surface->part ().layout () != seen_part)
      {
        seen_part = surface->part ().layout ();
        surface->index ();
      }
  }

  void
  DeFaceContact::prepare (const time::StepTime &)
  {
    refresh_layouts ();
  }

  void
  DeFaceContact::add_forces (const time::StepTime &step)
  {
    const time::PointView p = des.points ();
    Box mine;
    double reach = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        mine.extend (p.position[i]);
        reach = std::max (reach, p.radius[i]);
      }
    mine.inflate (reach);
    const std::vector<Facet> facets = surface->facets_near (parallel::all_gather (std::vector<Box>{mine}));
    const FacetGrid grid (facets, reach);
    accounts.start_step ();
    std::vector<std::uint32_t> candidates;
    std::vector<Touch> touches;
    for (std::size_t i = 0; i < p.n_owned && !facets.empty (); ++i)
      {
        grid.near (p.position[i], candidates);
        find_touches (facets, candidates, p.position[i], p.radius[i], slots, touches);
        for (std::size_t s = 0; s < touches.size (); ++s)
          {
            const Touch &t = touches[s];
            const Facet &facet = facets[t.facet];
            const Vec3 arm = t.point - p.position[i]; // DE centre to the contact point
            const Vec3 slip = p.velocity[i] + cross (p.angular_velocity[i], arm) - velocity_at (facet, t.at);
            const std::uint64_t id = p.global_id[i] * slots + s;
            const dem::SurfaceContactForce c = dem::surface_contact_force (
              friction, t.normal, t.overlap, stiffness (p.radius[i]), memory.shear_of (id), slip, step.increment ());
            memory.keep (id, c.shear);
            time::add_point_force (p, i, c.force);
            p.moment[i] += cross (arm, c.force);
            surface->add_reaction (facet, t.at, -1. * c.force);
            accounts.book (c, t.overlap);
          }
      }
    memory.finish_step ();
    surface->send_reactions ();
  }

  void
  DeFaceContact::add_energies (time::EnergyLedger &ledger) const
  {
    accounts.add_energies (ledger);
  }

  std::vector<std::string>
  DeFaceContact::history_columns () const
  {
    std::vector<std::string> names;
    ContactAccounts::add_columns (pair_name, names);
    return names;
  }

  void
  DeFaceContact::add_history_values (std::vector<double> &values) const
  {
    accounts.add_values (values);
  }

  void
  DeFaceContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &o = summary.child ("contact").child (pair_name);
    o.set ("body", part_name);
    o.set ("with", "DEM");
    o.set ("facets", static_cast<double> (surface->n_facets ()));
    o.set ("friction coefficient", friction.tan_friction);
    o.set ("stiffness factor", stiffness_factor);
    accounts.add_summary (o);
  }

  void
  DeFaceContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("face contact");
    memory.save (out);
    ContactAccounts::transfer (accounts, out);
  }

  void
  DeFaceContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("face contact");
    memory.load (in);
    ContactAccounts::transfer (accounts, in);
    // Each rank keeps the friction forces of the DEs it holds after the restart, and
    // the facets of the cells it owns.
    seen_des = des.layout ();
    seen_part = surface->part ().layout ();
    const time::PointView p = des.points ();
    memory.redistribute (p.global_id, p.n_owned);
    surface->index ();
  }
} // namespace spall::contact
