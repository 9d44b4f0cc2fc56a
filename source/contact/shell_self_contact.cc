#include <spall/contact/facet_grid.h>
#include <spall/contact/facet_touches.h>
#include <spall/contact/shell_self_contact.h>
#include <spall/fem/shell_part.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>

namespace spall::contact
{
  ShellSelfContact::ShellSelfContact (const ContactSettings &pair, fem::ShellPart &shell)
    : pair_name (pair.name), shell (shell), surface (shell), friction{1., pair.friction_coefficient},
      stiffness_factor (reference_share * pair.stiffness_factor)
  {
    const double dt_e = shell.critical_time_step ();
    omega_squared = 4. / (dt_e * dt_e);
    index_nodes ();
    const time::DofView d = surface.dofs ();
    double smallest = std::numeric_limits<double>::max (), half = 0.;
    for (const Node &n : nodes)
      {
        smallest = std::min (smallest, d.mass[n.node.dofs[0]]);
        half = std::max (half, n.node.half_thickness);
      }
    lightest = parallel::min (smallest);
    thickest = parallel::max (half);
  }

  void
  ShellSelfContact::index_nodes ()
  {
    const auto &partitioner = *shell.displacement_vector ().get_partitioner ();
    // The nodes of each owned node's cells (owned or ghost: all of them are here).
    std::map<std::uint64_t, std::vector<std::uint64_t>> ring_of;
    std::map<std::uint64_t, unsigned int> vertex_of;
    for (const auto &cell : shell.dof_handler_of ().active_cell_iterators ())
      if (cell->is_locally_owned () || cell->is_ghost ())
        for (unsigned int k = 0; k < 4; ++k)
          if (partitioner.in_local_range (cell->vertex_dof_index (k, 0)))
            {
              vertex_of[cell->vertex_dof_index (k, 0)] = cell->vertex_index (k);
              for (unsigned int j = 0; j < 4; ++j)
                ring_of[cell->vertex_dof_index (k, 0)].push_back (cell->vertex_dof_index (j, 0));
            }
    nodes.clear ();
    for (const ContactNode &n : surface.owned_nodes ())
      {
        Node node;
        node.node = n;
        const std::uint64_t first_dof = partitioner.local_to_global (n.dofs[0]);
        node.vertex = vertex_of.at (first_dof);
        node.ring = ring_of[first_dof];
        std::sort (node.ring.begin (), node.ring.end ());
        node.ring.erase (std::unique (node.ring.begin (), node.ring.end ()), node.ring.end ());
        nodes.push_back (std::move (node));
      }
  }

  bool
  ShellSelfContact::is_neighbour (const Node &node, const Facet &facet)
  {
    for (unsigned int k = 0; k < facet.n_nodes (); ++k)
      if (std::binary_search (node.ring.begin (), node.ring.end (), facet.dofs[k][0]))
        return true;
    return false;
  }

  void
  ShellSelfContact::describe (std::ostream &out) const
  {
    out << pair_name << ": the shell on itself (" << surface.n_facets () << " facets, nodes against cells "
        << "beyond their neighbours'), friction coefficient " << friction.tan_friction << ", stiffness "
        << stiffness_factor << " m_min omega_e^2 (the shell's step over " << std::sqrt (step_bound ()) << ")\n";
  }

  double
  ShellSelfContact::step_bound () const
  {
    return 1. + 8. * stiffness_factor;
  }

  double
  ShellSelfContact::critical_time_step () const
  {
    return 2. / std::sqrt (omega_squared * step_bound ());
  }

  double
  ShellSelfContact::current_critical_time_step () const
  {
    // The element's frequency now, the springs' as set (their k stays).
    const double dt_e = shell.current_critical_time_step ();
    return dt_e > 0. ? 2. / std::sqrt (4. / (dt_e * dt_e) + omega_squared * (step_bound () - 1.)) : 0.;
  }

  void
  ShellSelfContact::add_forces (const time::StepTime &step)
  {
    const time::DofView d = surface.dofs ();
    Box mine;
    for (const Node &n : nodes)
      mine.extend (n.node.position + Vec3{d.displacement[n.node.dofs[0]], d.displacement[n.node.dofs[1]],
                                          d.displacement[n.node.dofs[2]]});
    mine.inflate (thickest);
    const std::vector<Facet> facets = surface.facets_near (parallel::all_gather (std::vector<Box>{mine}));
    const FacetGrid grid (facets, thickest);
    accounts.start_step ();
    const double k = stiffness_factor * lightest * omega_squared;
    std::vector<std::uint32_t> candidates;
    std::vector<Touch> touches;
    for (const Node &n : nodes)
      {
        const auto &dofs = n.node.dofs;
        const Vec3 x = n.node.position + Vec3{d.displacement[dofs[0]], d.displacement[dofs[1]], d.displacement[dofs[2]]};
        grid.near (x, candidates);
        candidates.erase (std::remove_if (candidates.begin (), candidates.end (),
                                          [&] (const std::uint32_t f) { return is_neighbour (n, facets[f]); }),
                          candidates.end ());
        if (candidates.empty ())
          continue;
        find_touches (facets, candidates, x, n.node.half_thickness, slots, touches);
        const Vec3 v = {d.velocity[dofs[0]], d.velocity[dofs[1]], d.velocity[dofs[2]]};
        for (std::size_t s = 0; s < touches.size (); ++s)
          {
            const Touch &t = touches[s];
            const Facet &facet = facets[t.facet];
            const std::uint64_t id = n.vertex * slots + s;
            const dem::SurfaceContactForce c = dem::surface_contact_force (
              friction, t.normal, t.overlap, k, memory.shear_of (id), v - velocity_at (facet, t.at), step.increment ());
            memory.keep (id, c.shear);
            for (unsigned int i = 0; i < 3; ++i)
              d.force[dofs[i]] += c.force[i];
            surface.add_reaction (facet, t.at, -1. * c.force);
            accounts.book (c, t.overlap);
          }
      }
    memory.finish_step ();
    surface.send_reactions ();
  }

  void
  ShellSelfContact::add_energies (time::EnergyLedger &ledger) const
  {
    accounts.add_energies (ledger);
  }

  std::vector<std::string>
  ShellSelfContact::history_columns () const
  {
    std::vector<std::string> names;
    ContactAccounts::add_columns (pair_name, names);
    return names;
  }

  void
  ShellSelfContact::add_history_values (std::vector<double> &values) const
  {
    accounts.add_values (values);
  }

  void
  ShellSelfContact::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &o = summary.child ("contact").child (pair_name);
    o.set ("body", "Shell");
    o.set ("with", "Shell");
    o.set ("facets", static_cast<double> (surface.n_facets ()));
    o.set ("friction coefficient", friction.tan_friction);
    o.set ("stiffness factor", stiffness_factor / reference_share);
    accounts.add_summary (o);
  }

  void
  ShellSelfContact::save_state (io::ArchiveWriter &out) const
  {
    out.section ("self contact");
    memory.save (out);
    ContactAccounts::transfer (accounts, out);
  }

  void
  ShellSelfContact::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("self contact");
    memory.load (in);
    ContactAccounts::transfer (accounts, in);
    // Each rank keeps the friction forces of the nodes it owns after the restart.
    std::vector<std::uint64_t> owned;
    for (const Node &n : nodes)
      owned.push_back (n.vertex);
    memory.redistribute (owned.data (), owned.size ());
  }
} // namespace spall::contact
