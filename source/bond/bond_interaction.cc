#include <deal.II/base/exceptions.h>

#include <spall/bars/bar_part.h>
#include <spall/base/exceptions.h>
#include <spall/bond/bar_surface.h>
#include <spall/bond/bond_geometry.h>
#include <spall/bond/bond_interaction.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/time/eigenfrequency_estimate.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <tuple>
#include <unordered_map>

namespace spall::bond
{
  namespace
  {
    /** The order of the links on every rank: by DE, then element. */
    bool
    link_order (const BondLink &a, const BondLink &b)
    {
      return std::tie (a.de_id, a.element) < std::tie (b.de_id, b.element);
    }
  } // namespace

  BondInteraction::BondInteraction (const BondSettings &settings, time::PointPart &des, bars::BarPart &bars,
                                    const std::string &scene_file)
    : des (des), bars (bars), normal_law (settings.normal), tangential_law (*settings.curve),
      write_links (settings.write_links)
  {
    create_links (settings);
    n_links = static_cast<std::size_t> (parallel::sum (static_cast<double> (links.size ())));
    base::check_input (n_links > 0,
                       scene_file + ", subsection 'Bond': no DE lies within the creation distance of a bar; "
                                    "check that the bars run through the DEM zone");
    bars.receive_point_forces ();
    index_owned_des ();
    compute_time_step ();
    // The damping coefficients need the masses of compute_time_step's pass.
    for (auto &link : links)
      {
        link.c_n *= settings.damping_ratio;
        link.c_s *= settings.damping_ratio;
      }
    if (settings.damping_ratio > 0.)
      link_time_step *= std::sqrt (1. + settings.damping_ratio * settings.damping_ratio) - settings.damping_ratio;
  }

  void
  BondInteraction::create_links (const BondSettings &settings)
  {
    const time::PointView de = des.points ();
    // A rank without DEs has empty arrays, and null pointers in its view.
    Assert (de.radius != nullptr || de.n_held == 0, dealii::ExcMessage ("the bond needs points with radii"));
    double smallest_radius = std::numeric_limits<double>::max ();
    for (std::size_t i = 0; i < de.n_owned; ++i)
      smallest_radius = std::min (smallest_radius, de.radius[i]);
    smallest_radius = parallel::min (smallest_radius);
    const auto &x = bars.positions ();
    const auto &nodes = bars.element_nodes ();
    // Elements by the cells of a grid that their creation cylinders touch.
    std::vector<double> reach (nodes.size ());
    double cell = 0.;
    for (std::size_t e = 0; e < nodes.size (); ++e)
      {
        const double bar_radius = 0.5 * bars.element_diameter (e);
        const double lambda = settings.creation_factor ? *settings.creation_factor
                                                       : bond_creation_coefficient (bar_radius, smallest_radius);
        lambda_used = std::max (lambda_used, lambda);
        reach[e] = lambda * bar_radius;
        cell = std::max ({cell, reach[e], base::norm (x[nodes[e][1]] - x[nodes[e][0]])});
      }
    auto cell_of = [cell] (const base::Vec3 &p) {
      return std::make_tuple (std::llround (std::floor (p.x / cell)), std::llround (std::floor (p.y / cell)),
                              std::llround (std::floor (p.z / cell)));
    };
    std::map<std::tuple<long long, long long, long long>, std::vector<std::uint32_t>> grid;
    for (std::size_t e = 0; e < nodes.size (); ++e)
      {
        const base::Vec3 a = x[nodes[e][0]], b = x[nodes[e][1]];
        const base::Vec3 low{std::min (a.x, b.x) - reach[e], std::min (a.y, b.y) - reach[e], std::min (a.z, b.z) - reach[e]};
        const base::Vec3 high{std::max (a.x, b.x) + reach[e], std::max (a.y, b.y) + reach[e],
                              std::max (a.z, b.z) + reach[e]};
        const auto [i0, j0, k0] = cell_of (low);
        const auto [i1, j1, k1] = cell_of (high);
        for (long long i = i0; i <= i1; ++i)
          for (long long j = j0; j <= j1; ++j)
            for (long long k = k0; k <= k1; ++k)
              grid[{i, j, k}].push_back (static_cast<std::uint32_t> (e));
      }
    // For each owned DE, the nearest element of each bar it projects on within reach.
    std::vector<BondLink> mine;
    for (std::size_t i = 0; i < de.n_owned; ++i)
      {
        const auto found = grid.find (cell_of (de.position[i]));
        if (found == grid.end ())
          continue;
        std::map<std::uint32_t, std::pair<double, std::uint32_t>> nearest_by_bar;
        for (const std::uint32_t e : found->second)
          {
            const BondKinematics k = bond_kinematics (x[nodes[e][0]], x[nodes[e][1]], de.position[i]);
            if (k.projection < 0. || k.projection > k.length || k.distance > reach[e])
              continue;
            const std::uint32_t bar = bars.element_bars ()[e];
            const auto known = nearest_by_bar.find (bar);
            if (known == nearest_by_bar.end () || k.distance < known->second.first)
              nearest_by_bar[bar] = {k.distance, e};
          }
        for (const auto &[bar, nearest] : nearest_by_bar)
          {
            const std::uint32_t e = nearest.second;
            const BondKinematics k = bond_kinematics (x[nodes[e][0]], x[nodes[e][1]], de.position[i]);
            BondLink link;
            link.de_id = de.global_id[i];
            link.element = link.normal_element = e;
            link.s0 = k.projection;
            link.d0 = k.length;
            link.h0 = k.distance;
            link.radius = de.radius[i];
            link.surface = interaction_surface (de.radius[i]);
            // A DE centred nearer the axis than its radius gets the stiffness at h = R:
            // K_N = E S / h0 would grow without bound, and the step would vanish.
            link.k_n = normal_law.stiffness (link.surface, std::max (k.distance, de.radius[i]));
            link.k_s = tangential_law.stiffness (link.surface);
            mine.push_back (link);
          }
      }
    links = std::move (mine);
    std::sort (links.begin (), links.end (), link_order);
    share_bar_surface (settings.share_bar_surface);
  }

  void
  BondInteraction::share_bar_surface (const bool apply)
  {
    std::vector<double> diameters (bars.element_nodes ().size ());
    for (std::size_t e = 0; e < diameters.size (); ++e)
      diameters[e] = bars.element_diameter (e);
    // An element's factor depends on the links of every rank around it: at set-up
    // each rank takes every link (at t = 0 the bar positions are whole everywhere) and
    // finds the same factors and ratio, summed in the same order.
    std::vector<BondLink> all = parallel::n_ranks () > 1 ? parallel::all_gather (links) : links;
    std::sort (all.begin (), all.end (), link_order);
    const std::vector<double> factor =
      bar_surface_factors (all, {bars.positions (), bars.element_nodes (), bars.element_neighbours (), diameters});
    double sampled = 0., shared = 0.;
    for (const auto &link : all)
      {
        sampled += link.surface;
        shared += factor[link.element] * link.surface;
      }
    if (apply)
      for (auto &link : links)
        {
          // Both stiffnesses and strengths are proportional to S_int.
          const double f = factor[link.element];
          link.surface *= f;
          link.k_n *= f;
          link.k_s *= f;
        }
    surface_ratio = shared > 0. ? sampled / shared : 0.;
    surface_shared = apply;
  }

  std::unordered_map<std::uint64_t, std::uint32_t>
  BondInteraction::owned_des () const
  {
    const time::PointView de = des.points ();
    std::unordered_map<std::uint64_t, std::uint32_t> owned;
    owned.reserve (de.n_owned);
    for (std::size_t i = 0; i < de.n_owned; ++i)
      owned.emplace (de.global_id[i], static_cast<std::uint32_t> (i));
    return owned;
  }

  void
  BondInteraction::index_owned_des ()
  {
    const std::unordered_map<std::uint64_t, std::uint32_t> owned = owned_des ();
    local_de.assign (links.size (), not_here);
    // The nodes of each link's element and of its neighbours, where the normal spring
    // may go (normal_element_of).
    const auto &nodes = bars.element_nodes ();
    const auto &next = bars.element_neighbours ();
    std::vector<std::uint32_t> read;
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const auto found = owned.find (links[l].de_id);
        Assert (found != owned.end (), dealii::ExcMessage ("a bond link is kept by a rank not owning its DE"));
        local_de[l] = found->second;
        const std::uint32_t e = links[l].element;
        for (const std::uint32_t near : {e, next[e][0], next[e][1]})
          if (near != bars::BarPart::no_element)
            read.insert (read.end (), nodes[near].begin (), nodes[near].end ());
      }
    std::sort (read.begin (), read.end ());
    read.erase (std::unique (read.begin (), read.end ()), read.end ());
    bars.read_nodes (std::move (read));
    indexed_layout = des.layout ();
  }

  void
  BondInteraction::follow_des ()
  {
    // The links whose DE this rank no longer owns go to every rank, which keeps those
    // of the DEs it owns now: a message the size of what moved.
    const std::unordered_map<std::uint64_t, std::uint32_t> owned = owned_des ();
    std::vector<BondLink> kept, leaving;
    for (const BondLink &link : links)
      (owned.count (link.de_id) ? kept : leaving).push_back (link);
    for (const BondLink &link : parallel::all_gather (leaving))
      if (owned.count (link.de_id))
        kept.push_back (link);
    std::sort (kept.begin (), kept.end (), link_order);
    links = std::move (kept);
    Assert (static_cast<std::size_t> (parallel::sum (static_cast<double> (links.size ()))) == n_links,
            dealii::ExcMessage ("bond links were lost in a redistribution of the DEs"));
  }

  void
  BondInteraction::compute_time_step ()
  {
    // Each spring between its DE and the bar side (bond_bar_mass: the two nodes with
    // the weights of the foot, or of the anchor and the lever h/D of the couple). A DE
    // of a coupling band counts with its whole mass: the FE field it follows carries
    // what the band's weight took from it.
    const auto &m = bars.masses ();
    const auto &nodes = bars.element_nodes ();
    link_time_step = std::numeric_limits<double>::max ();
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        BondLink &link = links[l];
        const double m_c = des.physical_mass (local_de[l]);
        const double m_a = m[nodes[link.element][0]], m_b = m[nodes[link.element][1]];
        const double w = link.s0 / link.d0;
        const double normal_side = bond_bar_mass (m_a, m_b, w);
        const double tangential_side = bond_bar_mass (m_a, m_b, w, link.h0 / link.d0);
        link_time_step = std::min ({link_time_step, bond_critical_step (link.k_n, m_c, normal_side),
                                    bond_critical_step (link.k_s, m_c, tangential_side)});
        // 2 sqrt(k m_eff), times xi in the constructor.
        link.c_n = 2. * std::sqrt (link.k_n / (1. / m_c + 1. / normal_side));
        link.c_s = 2. * std::sqrt (link.k_s / (1. / m_c + 1. / tangential_side));
      }
  }

  std::uint32_t
  BondInteraction::normal_element_of (const BondLink &link, const base::Vec3 &c) const
  {
    const auto &x = bars.positions ();
    const auto &nodes = bars.element_nodes ();
    const auto &next = bars.element_neighbours ();
    std::uint32_t e = link.normal_element;
    // At most two hand-overs: from a neighbour across the element to the other neighbour.
    for (unsigned int hop = 0; hop < 3; ++hop)
      {
        const BondKinematics k = bond_kinematics (x[nodes[e][0]], x[nodes[e][1]], c);
        const std::uint32_t candidate =
          k.projection < 0. ? next[e][0] : (k.projection > k.length ? next[e][1] : e);
        if (candidate == e)
          return e;
        // Past a bar end by less than the DE's radius: still held by the end element
        // (a DE created right at the end would otherwise let go at the first tremor).
        const double overshoot = k.projection < 0. ? -k.projection : k.projection - k.length;
        if (candidate == bars::BarPart::no_element && overshoot < link.radius)
          return e;
        const bool neighbourhood = candidate == link.element || candidate == next[link.element][0] ||
                                   candidate == next[link.element][1];
        if (candidate == bars::BarPart::no_element || !neighbourhood)
          return not_here;
        e = candidate;
      }
    return e;
  }

  std::pair<double, double>
  BondInteraction::rates (const BondLink &link, const base::Vec3 &v_c, const BondKinematics &anchor,
                          const BondKinematics &foot, const double s) const
  {
    // Half-step velocities. The slip u_s = d - s also changes when the element turns:
    // d(d)/dt has the term (h/D) e_n · (v_B - v_A).
    const auto &v = bars.velocities ();
    const auto &nodes = bars.element_nodes ();
    const auto [a, b] = nodes[link.element];
    const auto [an, bn] = nodes[link.normal_element];
    const double wn = foot.projection / foot.length, ws = s / anchor.length;
    const double h_rate = base::dot (v_c - ((1. - wn) * v[an] + wn * v[bn]), foot.e_n);
    const double slip_rate = base::dot (v_c - ((1. - ws) * v[a] + ws * v[b]), anchor.e_t) +
                             anchor.distance / anchor.length * base::dot (v[b] - v[a], anchor.e_n);
    return {h_rate, slip_rate};
  }

  void
  BondInteraction::let_go (BondLink &link, const double u_s, const base::Vec3 &c)
  {
    // The springs' forces fall to 0 over this step: close their work (trapezoid rule).
    const auto &x = bars.positions ();
    const auto [an, bn] = bars.element_nodes ()[link.normal_element];
    const double opening = bond_kinematics (x[an], x[bn], c).distance - link.h0;
    link.tangential.work -= 0.5 * link.tangential.force * (u_s - link.tangential.slip);
    link.normal.work -= 0.5 * link.normal.force * (opening - link.normal.opening);
    link.tangential.force = link.normal.force = 0.;
    link.tangential.slip = u_s;
    link.normal.opening = opening;
  }

  void
  BondInteraction::prepare (const time::StepTime &)
  {
    // The DEs were redistributed: their former owners hold the links' current states.
    if (des.layout () != indexed_layout)
      {
        follow_des ();
        index_owned_des ();
      }
  }

  void
  BondInteraction::add_forces (const time::StepTime &step)
  {
    const time::PointView de = des.points (), bar = bars.points ();
    const base::Vec3 *x = bar.position;
    const auto &nodes = bars.element_nodes ();
    const bool advance = step.advancing;
    const double dt_increment = step.increment ();
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const std::uint32_t i = local_de[l];
        if (links[l].detached)
          continue;
        Assert (i < de.n_owned, dealii::ExcMessage ("a bond link indexes a DE this rank does not own"));
        // At t = 0 (no increment) the forces are evaluated on a copy: the states stay.
        BondLink trial;
        BondLink &link = advance ? links[l] : (trial = links[l]);
        const base::Vec3 c = de.position[i];
        const auto [a, b] = nodes[link.element];
        const BondKinematics anchor = bond_kinematics (x[a], x[b], c);
        const double s = anchor_coordinate (anchor, link.s0, link.d0);
        const double u_s = anchor.projection - s;
        const std::uint32_t e_n = normal_element_of (link, c);
        if (e_n == not_here)
          {
            if (advance)
              let_go (link, u_s, c);
            link.detached = true;
            continue;
          }
        link.normal_element = e_n;
        const auto [an, bn] = nodes[e_n];
        const BondKinematics foot = bond_kinematics (x[an], x[bn], c);
        double f_s = tangential_law.update (u_s, link.surface, link.tangential);
        double f_n = normal_law.update (foot.distance - link.h0, link.k_n, link.surface, link.normal);
        if (link.c_n > 0.)
          {
            const auto [h_rate, slip_rate] = rates (link, de.velocity[i], anchor, foot, s);
            // A broken normal spring that has opened leaves C free to go: no damper.
            const double damping_n = link.normal.broken && foot.distance > link.h0 ? 0. : -link.c_n * h_rate;
            const double damping_s = -link.c_s * slip_rate;
            if (advance)
              damped -= 0.5 * dt_increment *
                        (link.damping_n * (link.rate_n + h_rate) + link.damping_s * (link.rate_s + slip_rate));
            // The forces of this step, and their rates, for the work closed at the next one;
            // the t = 0 forces act from the half-step start, where the rate before is 0.
            BondLink &kept = links[l];
            kept.damping_n = damping_n;
            kept.damping_s = damping_s;
            kept.rate_n = advance ? h_rate : 0.;
            kept.rate_s = advance ? slip_rate : 0.;
            f_n += damping_n;
            f_s += damping_s;
          }
        const BondForces tangential = bond_forces (anchor, s, 0., f_s);
        const BondForces normal = bond_forces (foot, s, f_n, 0.);
        de.force[i] += tangential.on_c + normal.on_c;
        // Each link's forces on a node in one term where both springs act on the same
        // element (the usual case): a sum that does not depend on the ranks either.
        if (an == a && bn == b)
          {
            time::add_point_force (bar, a, tangential.on_a + normal.on_a);
            time::add_point_force (bar, b, tangential.on_b + normal.on_b);
          }
        else
          {
            time::add_point_force (bar, a, tangential.on_a);
            time::add_point_force (bar, b, tangential.on_b);
            time::add_point_force (bar, an, normal.on_a);
            time::add_point_force (bar, bn, normal.on_b);
          }
      }
  }

  void
  BondInteraction::add_energies (time::EnergyLedger &ledger) const
  {
    for (const BondLink &link : links)
      {
        const double elastic = normal_law.elastic_energy (link.k_n, link.normal) +
                               tangential_law.elastic_energy (link.surface, link.tangential);
        const double work = link.normal.work + link.tangential.work;
        // A detached link let go of what it held: all its work is spent.
        ledger.elastic += link.detached ? 0. : elastic;
        ledger.dissipate (time::Dissipation::bond, link.detached ? work : work - elastic);
      }
    ledger.dissipate (time::Dissipation::damping, damped);
  }

  void
  BondInteraction::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("bond");
    double detached = 0., ruptured = 0., largest_slip = 0.;
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        detached += links[l].detached ? 1. : 0.;
        ruptured += links[l].normal.broken ? 1. : 0.;
        largest_slip = std::max (largest_slip, links[l].tangential.max_slip);
      }
    s.set ("links", static_cast<double> (n_links));
    s.set ("normal springs broken", parallel::sum (ruptured));
    s.set ("detached", parallel::sum (detached));
    s.set ("largest slip", parallel::max (largest_slip));
    s.set ("creation factor lambda_a", lambda_used);
    s.set ("bonded surface over bar surface", surface_ratio);
    s.set ("critical time step", parallel::min (link_time_step));
  }

  void
  BondInteraction::describe (std::ostream &out) const
  {
    const double dt = parallel::min (link_time_step);
    // A bar that no DE holds is likely misplaced (outside the DEM zone, or a typo in its ends).
    std::vector<double> per_bar;
    for (const std::uint32_t bar : bars.element_bars ())
      per_bar.resize (std::max<std::size_t> (per_bar.size (), bar + 1));
    for (const auto &link : links)
      ++per_bar[bars.element_bars ()[link.element]];
    parallel::sum_in_place (per_bar);
    if (parallel::this_rank () != 0)
      return;
    out << "bond: " << n_links << " steel-concrete links (lambda_a = " << lambda_used
        << "), bonded pi R^2 " << surface_ratio << " times the bar surface they cover"
        << (surface_shared ? " (shared out to it: 'Bond surface = bar surface')" : "")
        << ", K_S from the first point of the bond-slip curve (" << tangential_law.curve ().elastic_slip ()
        << " m, " << tangential_law.curve ().elastic_stress () << " Pa); critical step " << dt << " s\n";
    for (std::size_t bar = 0; bar < per_bar.size (); ++bar)
      if (per_bar[bar] == 0)
        out << "bond: warning: bar '" << bars.bar_name (bar) << "' has no bond link: no DE lies within the "
            << "creation distance of it; is it outside the DEM zone?\n";
  }

  void
  BondInteraction::add_scaled_stiffness (time::PowerIterate &iterate) const
  {
    // Each link's springs at their elastic stiffness along the gradients of their
    // lengths h and u_s (bond_forces at a unit force): K = k_n g_n g_n^T + k_s g_s g_s^T.
    std::vector<base::Vec3> du_c, dr_c, du_b, dr_b;
    des.power_displacements (iterate.x (des), du_c, dr_c);
    bars.power_displacements (iterate.x (bars), du_b, dr_b);
    std::vector<base::Vec3> f_c (du_c.size ()), m_c (du_c.size ()), f_b (du_b.size ()), m_b (du_b.size ());
    const time::PointView de = des.points ();
    const auto &x = bars.positions ();
    const auto &nodes = bars.element_nodes ();
    auto spring = [&] (const std::size_t i, const std::array<std::uint32_t, 2> &ends, const BondForces &g,
                       const double k) {
      const auto [a, b] = ends;
      const double stretch = base::dot (g.on_c, du_c[i]) + base::dot (g.on_a, du_b[a]) + base::dot (g.on_b, du_b[b]);
      f_c[i] -= (k * stretch) * g.on_c;
      f_b[a] -= (k * stretch) * g.on_a;
      f_b[b] -= (k * stretch) * g.on_b;
    };
    for (std::size_t l = 0; l < links.size (); ++l)
      if (!links[l].detached)
        {
          const BondLink &link = links[l];
          const std::uint32_t i = local_de[l];
          const auto ends = nodes[link.element], foot_ends = nodes[link.normal_element];
          const BondKinematics anchor = bond_kinematics (x[ends[0]], x[ends[1]], de.position[i]);
          const BondKinematics foot = bond_kinematics (x[foot_ends[0]], x[foot_ends[1]], de.position[i]);
          const double s = anchor_coordinate (anchor, link.s0, link.d0);
          spring (i, ends, bond_forces (anchor, s, 0., 1.), link.k_s);
          spring (i, foot_ends, bond_forces (foot, s, 1., 0.), link.k_n);
        }
    des.add_power_forces (f_c, m_c, iterate.y (des));
    bars.add_power_forces (f_b, m_b, iterate.y (bars));
  }

  io::PointsAndLines
  BondInteraction::link_grid ()
  {
    // Each link once, by the owner of its DE: the DE's centre and its anchor on the bar.
    const time::PointView de = des.points ();
    const auto &x = bars.positions ();
    const auto &nodes = bars.element_nodes ();
    io::PointsAndLines grid;
    grid.with_vertex_cells = false;
    io::DataArray slip{"slip", 1, {}}, opening{"opening", 1, {}}, shear{"tangential force", 1, {}},
      normal{"normal force", 1, {}}, state{"state", 1, {}};
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        const BondLink &link = links[l];
        const base::Vec3 c = de.position[local_de[l]];
        const auto [a, b] = nodes[link.element];
        const BondKinematics anchor = bond_kinematics (x[a], x[b], c);
        const auto first = static_cast<std::uint32_t> (grid.points.size ());
        grid.points.push_back (c);
        grid.points.push_back (x[a] + anchor_coordinate (anchor, link.s0, link.d0) * anchor.e_t);
        grid.lines.emplace_back (first, first + 1);
        slip.values.push_back (link.tangential.slip);
        opening.values.push_back (link.normal.opening);
        shear.values.push_back (link.tangential.force);
        normal.values.push_back (link.normal.force);
        // 0 bonded, 1 normal spring broken, 2 detached (past the neighbours of its element).
        state.values.push_back (link.detached ? 2. : (link.normal.broken ? 1. : 0.));
      }
    grid.cell_data = {slip, opening, shear, normal, state};
    return grid;
  }

  void
  BondInteraction::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    if (write_links)
      io::write_parallel_frame (frames, directory, index, time, link_grid (), parallel::this_rank (),
                                parallel::n_ranks ());
  }

  std::vector<std::string>
  BondInteraction::history_columns () const
  {
    return {"detached links", "broken normal springs", "largest slip"};
  }

  void
  BondInteraction::add_history_values (std::vector<double> &values) const
  {
    std::vector<double> counts = {0., 0.};
    double largest_slip = 0.;
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        counts[0] += links[l].detached ? 1. : 0.;
        counts[1] += links[l].normal.broken ? 1. : 0.;
        if (!links[l].detached)
          largest_slip = std::max (largest_slip, std::abs (links[l].tangential.slip));
      }
    parallel::sum_in_place (counts);
    values.insert (values.end (), {counts[0], counts[1], parallel::max (largest_slip)});
  }

  void
  BondInteraction::save_state (io::ArchiveWriter &out) const
  {
    out.section ("bond");
    out.put (links);
    out.put (damped);
    frames.transfer (out);
  }

  void
  BondInteraction::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("bond");
    in.get (links);
    const auto saved = static_cast<std::size_t> (parallel::sum (static_cast<double> (links.size ())));
    base::check_input (saved == n_links, "checkpoint file '" + in.source () + "' holds " + std::to_string (saved) +
                                           " bond links over the ranks, the scene " + std::to_string (n_links));
    in.get (damped);
    frames.transfer (in);
    frames.rewrite (output_directory);
    // This rank's file holds the current states of the links of the DEs it owns.
    index_owned_des ();
  }
} // namespace spall::bond
