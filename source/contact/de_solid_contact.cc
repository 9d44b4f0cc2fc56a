#include <spall/contact/de_solid_contact.h>
#include <spall/contact/facet_grid.h>
#include <spall/fem/solid_part.h>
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
  DeSolidContact::DeSolidContact (const ContactSettings &pair, time::PointPart &des, const dem::MicroMacro &law,
                                  fem::SolidPart &solid)
    : pair_name (pair.name), des (des), law (law), solid (solid), surface (solid),
      friction{law.stiffness_ratio (), pair.friction_coefficient}, stiffness_factor (pair.stiffness_factor),
      seen_des (des.layout ()), seen_solid (solid.layout ())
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
    // Circles of the smallest radius packed hexagonally: 1 / (2 sqrt(3) R²) per unit area.
    des_per_area = 1. / (2. * std::sqrt (3.) * smallest * smallest);
  }

  void
  DeSolidContact::describe (std::ostream &out) const
  {
    out << pair_name << ": the DEs and the solid's faces (" << surface.n_facets () << " facets), friction coefficient "
        << friction.tan_friction << ", stiffness factor " << stiffness_factor << '\n';
  }

  double
  DeSolidContact::critical_time_step () const
  {
    // Gershgorin's bound on each side of the springs, in mass-scaled terms: a DE
    // k (max(1, 3.5 r) / m + 1 / sqrt(m M)), a node its element's ω_e² and the springs
    // of a layer of the smallest DEs over the area it answers for.
    const time::PointView p = des.points ();
    const double r = law.stiffness_ratio (), node = surface.lightest_node ();
    const double dt_e = solid.critical_time_step ();
    const double omega_node_squared =
      4. / (dt_e * dt_e) + stiffest * des_per_area *
                             (surface.largest_area_per_mass () + surface.largest_area_per_root_mass () / std::sqrt (lightest_de));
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
  DeSolidContact::refresh_layouts ()
  {
    if (des.layout () != seen_des)
      {
        // The DEs changed ranks: their friction forces go with them.
        seen_des = des.layout ();
        const time::PointView p = des.points ();
        memory.redistribute (p.global_id, p.n_owned);
      }
    if (solid.layout () != seen_solid)
      {
        seen_solid = solid.layout ();
        surface.index ();
      }
  }

  void
  DeSolidContact::prepare (const time::StepTime &)
  {
    refresh_layouts ();
  }

  void
  DeSolidContact::find_touches (const std::vector<Facet> &facets, const std::vector<std::uint32_t> &candidates,
                                const Vec3 &y, const double radius, std::vector<Touch> &touches) const
  {
    touches.clear ();
    for (const std::uint32_t f : candidates)
      {
        const FacetPoint at = closest_point (facets[f], y);
        const Vec3 r = y - at.x;
        double d = dot (r, at.normal);
        Vec3 normal = at.normal;
        if (!at.interior)
          {
            // At an edge or a corner, the normal runs from the point to the centre. A
            // centre behind the facet's plane there may lie outside the body (beyond
            // the facet's edge, over the next face): the next facet tells.
            if (d <= 0.)
              continue;
            d = norm (r);
            normal = (1. / d) * r;
          }
        if (d < radius && d > -radius)
          touches.push_back ({f, at, normal, radius - d});
      }
    // The deepest first (then by facet: an order that does not depend on the ranks).
    std::sort (touches.begin (), touches.end (), [] (const Touch &a, const Touch &b) {
      return a.overlap != b.overlap ? a.overlap > b.overlap : a.facet < b.facet;
    });
    const bool any_interior =
      std::any_of (touches.begin (), touches.end (), [] (const Touch &t) { return t.at.interior; });
    // A centre behind several faces (inside the body, past a convex edge) goes out
    // through the nearest alone, as a signed distance says: the least deep of those.
    double nearest_behind = -1.;
    for (const Touch &t : touches)
      if (t.at.interior && t.overlap > radius)
        nearest_behind = nearest_behind < 0. ? t.overlap : std::min (nearest_behind, t.overlap);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < touches.size () && kept < slots; ++t)
      {
        if ((any_interior && !touches[t].at.interior) || (touches[t].overlap > radius && touches[t].overlap != nearest_behind))
          continue;
        bool repeated = false;
        for (std::size_t s = 0; s < kept; ++s)
          repeated = repeated || dot (touches[s].normal, touches[t].normal) > same_direction;
        if (!repeated)
          touches[kept++] = touches[t];
      }
    touches.resize (kept);
  }

  void
  DeSolidContact::add_forces (const time::StepTime &step)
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
    const std::vector<Facet> facets = surface.facets_near (parallel::all_gather (std::vector<Box>{mine}));
    const FacetGrid grid (facets, reach);
    accounts.start_step ();
    std::vector<std::uint32_t> candidates;
    std::vector<Touch> touches;
    for (std::size_t i = 0; i < p.n_owned && !facets.empty (); ++i)
      {
        grid.near (p.position[i], candidates);
        find_touches (facets, candidates, p.position[i], p.radius[i], touches);
        for (std::size_t s = 0; s < touches.size (); ++s)
          {
            const Touch &t = touches[s];
            const Facet &facet = facets[t.facet];
            const Vec3 arm = t.at.x - p.position[i]; // DE centre to the contact point
            const Vec3 slip = p.velocity[i] + cross (p.angular_velocity[i], arm) - velocity_at (facet, t.at);
            const std::uint64_t id = p.global_id[i] * slots + s;
            const dem::SurfaceContactForce c = dem::surface_contact_force (
              friction, t.normal, t.overlap, stiffness (p.radius[i]), memory.shear_of (id), slip, step.increment ());
            memory.keep (id, c.shear);
            time::add_point_force (p, i, c.force);
            p.moment[i] += cross (arm, c.force);
            surface.add_reaction (facet, t.at, -1. * c.force);
            accounts.book (c, t.overlap);
          }
      }
    memory.finish_step ();
    surface.send_reactions ();
  }

  void
  DeSolidContact::add_energies (time::EnergyLedger &ledger) const
  {
    accounts.add_energies (ledger);
  }

  std::vector<std::string>
  DeSolidContact::history_columns () const
  {
    std::vector<std::string> names;
    ContactAccounts::add_columns (pair_name, names);
    return names;
  }

  void
  DeSolidContact::add_history_values (std::vector<double> &values) const
  {
    accounts.add_values (values);
  }

  void
  DeSolidContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &o = summary.child ("contact").child (pair_name);
    o.set ("body", "Solid");
    o.set ("with", "DEM");
    o.set ("facets", static_cast<double> (surface.n_facets ()));
    o.set ("friction coefficient", friction.tan_friction);
    o.set ("stiffness factor", stiffness_factor);
    accounts.add_summary (o);
  }

  void
  DeSolidContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("face contact");
    memory.save (out);
    ContactAccounts::transfer (accounts, out);
  }

  void
  DeSolidContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("face contact");
    memory.load (in);
    ContactAccounts::transfer (accounts, in);
    // Each rank keeps the friction forces of the DEs it holds after the restart, and
    // the facets of the cells it owns.
    seen_des = des.layout ();
    seen_solid = solid.layout ();
    const time::PointView p = des.points ();
    memory.redistribute (p.global_id, p.n_owned);
    surface.index ();
  }
} // namespace spall::contact
