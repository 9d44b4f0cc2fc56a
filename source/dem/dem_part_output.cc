// The output of the DE assembly: VTU frames, history columns and summary (DemPart, see
// dem_part.h).
#include <spall/dem/dem_part.h>
#include <spall/dem/fragments.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  io::PointsAndLines
  DemPart::particle_grid (const std::vector<std::uint64_t> &fragment) const
  {
    const ParticleStore &p = particles;
    io::PointsAndLines grid;
    grid.points = p.owned_positions ();
    io::DataArray radius{"radius", 1, {}}, id{"id", 1, {}}, links{"link count", 1, {}},
      damage{"damage ratio", 1, {}}, displacement{"displacement", 3, {}}, velocity{"velocity", 3, {}},
      spin{"angular velocity", 3, {}}, fragment_id{"fragment", 1, {}};
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        radius.values.push_back (p.radius[i]);
        id.values.push_back (static_cast<double> (p.global_id[i]));
        fragment_id.values.push_back (static_cast<double> (fragment[i]));
        links.values.push_back (p.n_intact_links[i]);
        damage.values.push_back (p.n_initial_links[i] > 0
                                   ? 1. - double (p.n_intact_links[i]) / p.n_initial_links[i]
                                   : 0.);
        for (unsigned int d = 0; d < 3; ++d)
          {
            displacement.values.push_back (p.position[i][d] - p.initial_position[i][d]);
            velocity.values.push_back (p.velocity[i][d]);
            spin.values.push_back (p.angular_velocity[i][d]);
          }
      }
    grid.point_data = {radius, id, links, damage, displacement, velocity, spin, fragment_id};
    return grid;
  }

  io::PointsAndLines
  DemPart::link_grid () const
  {
    // Each link is written once, by the rank owning its first DE; its points are this
    // rank's owned DEs and ghosts.
    io::PointsAndLines grid;
    grid.points = particles.position;
    grid.with_vertex_cells = false;
    // Cell data "state" (MODEL §6): 0 intact, 1 damaged, 2 broken with its DEs touching,
    // 3 broken and separated, 4 contact (a pair without link pressed together).
    io::DataArray normal{"normal force", 1, {}}, shear{"shear force", 3, {}}, state{"state", 1, {}};
    const auto add_line = [&] (const std::uint32_t i, const std::uint32_t j, const double f_n, const Vec3 &f_s,
                               const double code) {
      grid.lines.emplace_back (i, j);
      normal.values.push_back (f_n);
      for (unsigned int d = 0; d < 3; ++d)
        shear.values.push_back (f_s[d]);
      state.values.push_back (code);
    };
    const ParticleStore &p = particles;
    for (std::size_t l = 0; l < cohesive.size (); ++l)
      {
        const std::uint32_t i = cohesive.first[l], j = cohesive.second[l];
        if (i >= p.n_owned)
          continue;
        double code = static_cast<double> (cohesive.state[l]);
        if (cohesive.state[l] == LinkState::broken && norm (p.position[j] - p.position[i]) > p.radius[i] + p.radius[j])
          code = 3.;
        add_line (i, j, cohesive.normal_force[l], cohesive.shear_force[l], code);
      }
    if (contacts)
      contacts->for_each_active ([&] (const std::uint32_t i, const std::uint32_t j, const ContactLinks::State &c) {
        if (i < p.n_owned)
          add_line (i, j, c.normal_force, c.shear_force, 4.);
      });
    grid.cell_data = {normal, shear, state};
    return grid;
  }

  void
  DemPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    const unsigned int rank = parallel::this_rank (), n_ranks = parallel::n_ranks ();
    io::write_parallel_frame (particle_frames, directory, index, time,
                              particle_grid (fragment_labels (particles, cohesive, ghosts)), rank, n_ranks);
    if (write_links)
      io::write_parallel_frame (link_frames, directory, index, time, link_grid (), rank, n_ranks);
  }

  std::vector<std::string>
  DemPart::history_columns () const
  {
    std::vector<std::string> names = {"intact links", "max link force", "max link strain",
                                      "momentum x", "momentum y", "momentum z",
                                      "angular momentum x", "angular momentum y",
                                      "angular momentum z"};
    for (const auto &probe : probes)
      names.push_back (probe.name);
    for (const auto &motion : imposed)
      for (const std::string &c : time::reaction_columns (motion.name))
        names.push_back (c);
    for (const auto &wall : walls)
      for (const char *c : {" force x", " force y", " force z", " displacement"})
        names.push_back (wall.name + c);
    return names;
  }

  void
  DemPart::add_history_values (std::vector<double> &values) const
  {
    const ParticleStore &p = particles;
    double strain = 0.;
    for (std::size_t l = 0; l < cohesive.size (); ++l)
      {
        if (!bonds (cohesive.state[l]))
          continue;
        const double d = norm (p.position[cohesive.second[l]] - p.position[cohesive.first[l]]);
        strain = std::max (strain, std::abs (d - cohesive.initial_distance[l]) /
                                     cohesive.initial_distance[l]);
      }
    // Momenta at the half step, about the origin, orbital plus spin: central differences
    // conserve them exactly when the forces are balanced.
    Vec3 momentum, angular;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        momentum += p.mass[i] * p.velocity[i];
        angular += p.mass[i] * cross (p.position[i], p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
      }
    // Sums first, in one reduction; the probes reduce themselves.
    std::vector<double> sums = {static_cast<double> (cohesive.n_counted (p)), momentum.x, momentum.y,
                                momentum.z, angular.x, angular.y, angular.z};
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (motion.reaction.total ()[d]);
    for (const auto &wall : walls)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (-wall.force ()[d]); // the DEs' force on the wall
    parallel::sum_in_place (sums);
    values.insert (values.end (), {sums[0], parallel::max (cohesive.max_force_norm ()),
                                   parallel::max (strain)});
    values.insert (values.end (), sums.begin () + 1, sums.begin () + 7);
    for (const auto &probe : probes)
      values.push_back (probe.value (p, cohesive, contacts.get (), compactness));
    values.insert (values.end (), sums.begin () + 7, sums.begin () + 7 + 3 * imposed.size ());
    for (std::size_t w = 0; w < walls.size (); ++w)
      {
        const auto force = sums.begin () + 7 + 3 * (imposed.size () + w);
        values.insert (values.end (), force, force + 3);
        values.push_back (walls[w].normal_displacement (force_time));
      }
  }

  void
  DemPart::add_memory_account (io::JsonObject &memory, const double n_links) const
  {
    base::MemoryAccount account;
    particles.account_memory (account);
    cohesive.account_memory (account);
    if (contacts)
      contacts->account_memory (account);
    ghosts.account_memory (account);
    account.add ("part/positions at build", positions_at_build);
    account.add ("part/previous velocity", previous_velocity);
    account.add ("part/previous angular velocity", previous_angular_velocity);
    account.add ("part/bonded keys", bonded_keys);
    account.add ("part/surface factors", surface_factors);
    std::vector<double> bytes;
    for (const auto &entry : account.entries ())
      bytes.push_back (entry.second);
    parallel::sum_in_place (bytes); // every rank lists the same arrays in the same order
    double total = 0.;
    for (std::size_t k = 0; k < bytes.size (); ++k)
      {
        const std::string &name = account.entries ()[k].first;
        const std::size_t slash = name.find ('/');
        memory.child (name.substr (0, slash)).set (name.substr (slash + 1), bytes[k]);
        total += bytes[k];
      }
    memory.set ("total", total);
    memory.set ("bytes per cohesive link", n_links > 0. ? total / n_links : 0.);
  }

  void
  DemPart::add_summary (io::JsonObject &summary) const
  {
    const double n_links = static_cast<double> (parallel::sum (cohesive.n_counted (particles)));
    const std::vector<Fragment> fragments =
      collect_fragments (particles, fragment_labels (particles, cohesive, ghosts));
    io::JsonObject &s = summary.child ("dem");
    s.set ("DEs", static_cast<double> (n_global));
    s.set ("cohesive links", n_links);
    if (cohesive.is_nonlinear ())
      {
        const auto states = cohesive.count_states (particles);
        io::JsonObject &l = s.child ("link states");
        l.set ("intact", static_cast<double> (parallel::sum (states[0])));
        l.set ("damaged", static_cast<double> (parallel::sum (states[1])));
        l.set ("broken", static_cast<double> (parallel::sum (states[2])));
      }
    s.set ("mean coordination", 2. * n_links / static_cast<double> (n_global));
    s.set ("mean radius", mean_radius);
    s.set ("DEs dropped without link", static_cast<double> (n_dropped));
    s.set ("max link force", parallel::max (cohesive.max_force_norm ()));
    if (contacts)
      {
        s.set ("contact candidates",
               static_cast<double> (parallel::sum (contacts->n_counted_candidates (particles))));
        s.set ("active contacts", static_cast<double> (parallel::sum (contacts->n_active (particles))));
        // Those a serial run makes too: the list is also rebuilt after repartitions.
        s.set ("contact list rebuilds", static_cast<double> (1 + skin_rebuilds));
      }
    // Parts of the step's "forces: internal" (the rest: the walls), in seconds on the
    // slowest rank.
    io::JsonObject &kernels = s.child ("wall time per kernel");
    for (const char *phase : {"cohesive links", "contacts"})
      kernels.set (phase, parallel::max (kernel_time.seconds (phase)));
    add_memory_account (s.child ("memory"), n_links);
    s.set ("interaction coefficient", lambda);
    s.set ("compactness for the mass correction", compactness);
    if (packing_report)
      packing_report->add_to (s.child ("packing"));
    io::JsonObject &f = s.child ("fragments");
    f.set ("count", static_cast<double> (fragments.size ()));
    // The largest ones, by mass: a full list can hold one entry per DE.
    for (std::size_t k = 0; k < std::min<std::size_t> (fragments.size (), 10); ++k)
      {
        io::JsonObject &one = f.child ("largest " + std::to_string (k + 1));
        one.set ("DEs", static_cast<double> (fragments[k].n_des));
        one.set ("mass", fragments[k].mass);
        const Vec3 v = (1. / fragments[k].mass) * fragments[k].momentum;
        one.set ("velocity x", v.x);
        one.set ("velocity y", v.y);
        one.set ("velocity z", v.z);
      }
    io::JsonObject &par = s.child ("parallel");
    par.set ("ranks", static_cast<double> (parallel::n_ranks ()));
    par.set ("redistributions", static_cast<double> (redistributions));
    par.set ("DE migrations", static_cast<double> (parallel::sum (migrations)));
    par.set ("ghost DEs", static_cast<double> (parallel::sum (particles.n_ghosts ())));
    // Checksums of which links and DEs exist, exact in a double: a link lost or counted
    // twice across ranks changes them.
    std::size_t links_sum = 0, ids_sum = 0;
    for (std::size_t l = 0; l < cohesive.size (); ++l)
      if (cohesive.first[l] < particles.n_owned && bonds (cohesive.state[l]))
        links_sum += (cohesive.key[l] * 0x9E3779B97F4A7C15ULL) >> 12;
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      ids_sum += particles.global_id[i];
    par.set ("link checksum", static_cast<double> (parallel::sum (links_sum) & ((1ULL << 52) - 1)));
    par.set ("DE id checksum", static_cast<double> (parallel::sum (ids_sum)));
    for (const char *phase : {"ghost refresh", "redistribution"})
      {
        const double seconds = distribution_time.seconds (phase);
        par.set (std::string ("seconds: ") + phase + " (slowest rank)", parallel::max (seconds));
        par.set (std::string ("seconds: ") + phase + " (fastest rank)", parallel::min (seconds));
      }
    const double load = local_load ();
    par.set ("load imbalance (max/mean)",
             parallel::max (load) / std::max (1e-300, parallel::sum (load) / parallel::n_ranks ()));
  }

} // namespace spall::dem
