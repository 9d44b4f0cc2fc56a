#include <deal.II/base/mpi.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/coupling/dem_fe_coupling.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>
#include <spall/io/archive.h>
#include <spall/io/vtu_writer.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/time/eigenfrequency_estimate.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <tuple>

namespace spall::coupling
{
  namespace
  {
    /** The mean DE radius over the ranks, an exact sum: the band, and every weight, the same for any ranks. Collective. */
    double
    mean_radius (const dem::ParticleStore &p)
    {
      std::vector<base::ExactSum> sum (1);
      for (std::size_t i = 0; i < p.n_owned; ++i)
        sum[0].add (p.radius[i]);
      parallel::sum_in_place (sum);
      const double n = static_cast<double> (parallel::sum (p.n_owned));
      return n > 0. ? sum[0].value () / n : 0.;
    }

    BandWeights
    make_band (const CouplingSettings &settings, const dem::DemPart &dem, const mesh::Region &zone,
               const mesh::HostMesh &host, const std::string &where)
    {
      const double radius = mean_radius (dem.store ()), width = settings.width_in_m (radius);
      std::ostringstream message;
      message << where << ", entry 'Band width': " << width << " m is narrower than 2 mean DE diameters ("
              << 4. * radius << " m); the DEs of a narrower band cannot follow the FE field (COUPLING §3)";
      base::check_input (width >= 4. * radius * (1. - 1e-12), message.str ());
      return BandWeights (zone, host.lower_corner (), host.upper_corner (), width, settings.weights, 2. * radius, 3. * radius,
                          where + ", the DEM zone '" + zone.description () + "'");
    }

    /**
     * The largest edge of the band DEs' host cells: along each axis the smallest gap
     * between the distinct coordinates of a DE's nodes (a DE on a face has the nodes of
     * both cells), the largest over the axes and the DEs.
     */
    double
    largest_cell (const std::vector<base::Vec3> &nodes, const std::vector<std::uint32_t> &start,
                  const std::vector<BandSystem::Shape> &shapes)
    {
      double largest = 0.;
      for (std::size_t k = 0; k + 1 < start.size (); ++k)
        for (unsigned int axis = 0; axis < 3; ++axis)
          {
            std::vector<double> at;
            for (std::uint32_t a = start[k]; a < start[k + 1]; ++a)
              at.push_back (nodes[shapes[a].node][axis]);
            std::sort (at.begin (), at.end ());
            double gap = 0.;
            for (std::size_t i = 1; i < at.size (); ++i)
              if (at[i] - at[i - 1] > 1e-9 * (std::abs (at[i]) + 1e-3) && (gap == 0. || at[i] - at[i - 1] < gap))
                gap = at[i] - at[i - 1];
            largest = std::max (largest, gap);
          }
      return largest;
    }

    /** |a − b| / b. */
    double
    relative_difference (const double a, const double b)
    {
      return std::abs (a - b) / b;
    }
  } // namespace

  DemFeCoupling::DemFeCoupling (const CouplingSettings &settings, dem::DemPart &dem, fem::SolidPart &solid,
                                const mesh::Region &zone, const mesh::HostMesh &host,
                                const base::ElasticMaterial &concrete, const base::ElasticMaterial &solid_material,
                                const std::string &scene_file)
    : settings (settings), dem (dem), solid (solid),
      band (make_band (settings, dem, zone, host, scene_file + ", subsection 'Coupling'")),
      where (scene_file + ", subsection 'Coupling'")
  {
    const BandWeights weights = band;
    dem.weight_for_coupling ([weights] (const base::Vec3 &x) { return weights.dem (x); }, settings.mass_floor);
    solid.weight_for_coupling ([weights] (const base::Vec3 &x) { return weights.fe (x); }, settings.mass_floor);
    build_band_system (gather_band_des (where), where);
    last_de_reaction.assign (band_ids.size (), base::Vec3{});
    last_node_reaction.assign (node_positions.size (), base::Vec3{});
    index_owned_des ();
    n_band_links = parallel::sum (static_cast<double> (owned_band_links.size ()));
    check_band_cells (mean_radius (dem.store ()));
    for (const auto &[name, a, b] :
         {std::make_tuple ("Young's modulus", solid_material.youngs_modulus, concrete.youngs_modulus),
          std::make_tuple ("density", solid_material.density, concrete.density)})
      if (relative_difference (a, b) > settings.mismatch_warning)
        {
          std::ostringstream text;
          text << "the solid's " << name << " (" << a << ") differs from the DEs' concrete (" << b << ") by "
               << 100. * relative_difference (a, b) << " %: waves reflect at the band (COUPLING §3); give them "
               << "the same material, or raise 'Material mismatch warning'";
          warnings.push_back (text.str ());
        }
  }

  void
  DemFeCoupling::check_band_cells (const double radius)
  {
    // COUPLING §3: the band should be two cells wide at least (W >= 2 h), with cells of
    // 1–2 DE diameters (a wave shorter than 3 h reflects whatever the weights).
    std::ostringstream size;
    size << "the band's FE cells are up to " << band_cell_size << " m (" << band_cell_size / (2. * radius)
         << " mean DE diameters) for a band " << band.width () << " m wide";
    base::check_input (band_cell_size <= band.width () * (1. + 1e-9),
                       where + ", entry 'Band width': " + size.str () +
                         ": a band narrower than one cell cannot carry the weights; refine the mesh at the DEM "
                         "zone's surface (cells of 1-2 DE diameters) or widen the band");
    if (band_cell_size > 0.5 * band.width () * (1. + 1e-3))
      warnings.push_back (size.str () + ": fewer than two cells across it (COUPLING §3: W >= 2 h); widen the band "
                                        "or refine the mesh there");
    if (band_cell_size > 4. * radius * (1. + 1e-3))
      warnings.push_back (size.str () + ": waves shorter than 3 cells reflect at the band (COUPLING §3); cells of "
                                        "1-2 DE diameters there keep them");
  }

  std::vector<double>
  DemFeCoupling::gather_band_des (const std::string &where)
  {
    const time::PointView view = dem.points ();
    std::vector<double> mine;
    // One past the id of a band DE with an imposed motion, told to every rank.
    std::size_t imposed = 0;
    for (std::size_t i = 0; i < view.n_owned; ++i)
      if (band.band_coordinate (view.initial_position[i]) > 0.)
        {
          if (view.inverse_mass[i] == 0.)
            imposed = std::max<std::size_t> (imposed, view.global_id[i] + 1);
          const base::Vec3 &x = view.initial_position[i];
          mine.insert (mine.end (), {static_cast<double> (view.global_id[i]), x.x, x.y, x.z, view.mass[i]});
        }
    imposed = parallel::max (imposed);
    if (imposed > 0)
      throw base::InputError (where + ": DE " + std::to_string (imposed - 1) +
                              " has an imposed motion and lies in the coupling band, where the FE field moves it; "
                              "move the imposed motion's region out of the band");
    std::vector<std::tuple<std::uint64_t, base::Vec3, double>> all;
    for (const auto &from_rank : dealii::Utilities::MPI::all_gather (MPI_COMM_WORLD, mine))
      for (std::size_t j = 0; j + 5 <= from_rank.size (); j += 5)
        all.emplace_back (static_cast<std::uint64_t> (from_rank[j]),
                          base::Vec3{from_rank[j + 1], from_rank[j + 2], from_rank[j + 3]}, from_rank[j + 4]);
    std::sort (all.begin (), all.end (),
               [] (const auto &a, const auto &b) { return std::get<0> (a) < std::get<0> (b); });
    std::vector<double> masses;
    for (const auto &[id, x, m] : all)
      {
        band_index.emplace (id, static_cast<std::uint32_t> (band_ids.size ()));
        band_ids.push_back (id);
        band_positions.push_back (x);
        masses.push_back (m);
      }
    return masses;
  }

  void
  DemFeCoupling::build_band_system (std::vector<double> de_masses, const std::string &where)
  {
    std::vector<unsigned int> n_cells;
    const std::vector<time::PointShape> shapes = solid.locate (band_positions, n_cells);
    for (std::size_t k = 0; k < n_cells.size (); ++k)
      if (n_cells[k] == 0)
        throw base::InputError (where + ": the band DE " + std::to_string (band_ids[k]) + " at " +
                                base::to_string (band_positions[k]) + " lies in no cell of the solid");
    // Every rank's (DE, node, N) of its nodes, one entry per node (component 0).
    std::vector<double> mine;
    for (const time::PointShape &s : shapes)
      if (s.component == 0)
        mine.insert (mine.end (), {static_cast<double> (s.point), s.node.x, s.node.y, s.node.z, s.value});
    using Key = std::array<double, 3>;
    std::vector<std::tuple<std::uint32_t, Key, double>> entries;
    std::map<Key, std::uint32_t> node_of;
    for (const auto &from_rank : dealii::Utilities::MPI::all_gather (MPI_COMM_WORLD, mine))
      for (std::size_t j = 0; j + 5 <= from_rank.size (); j += 5)
        {
          const Key key{{from_rank[j + 1], from_rank[j + 2], from_rank[j + 3]}};
          entries.emplace_back (static_cast<std::uint32_t> (from_rank[j]), key, from_rank[j + 4]);
          node_of.emplace (key, 0);
        }
    // Nodes numbered in the order of their positions, the same for any partition.
    for (auto &[key, J] : node_of)
      {
        J = static_cast<std::uint32_t> (node_positions.size ());
        node_positions.push_back ({key[0], key[1], key[2]});
      }
    std::vector<std::vector<BandSystem::Shape>> of_de (band_ids.size ());
    for (const auto &[k, key, value] : entries)
      of_de[k].push_back ({node_of[key], value});
    std::vector<std::uint32_t> start{0};
    std::vector<BandSystem::Shape> all_shapes;
    for (auto &list : of_de)
      {
        // A DE on a face has a share from each cell around it, all from the node's owner
        // in the order of the cells (locate): summed in that order, the same on any ranks.
        std::stable_sort (list.begin (), list.end (), [] (const auto &a, const auto &b) { return a.node < b.node; });
        for (std::size_t a = 0; a < list.size (); ++a)
          if (all_shapes.size () > start.back () && all_shapes.back ().node == list[a].node)
            all_shapes.back ().value += list[a].value;
          else
            all_shapes.push_back (list[a]);
        start.push_back (static_cast<std::uint32_t> (all_shapes.size ()));
      }
    index_owned_nodes (shapes);
    // The nodes' masses and imposed components, from their owners.
    const time::DofView dofs = solid.dofs ();
    std::vector<double> node_data (4 * node_positions.size (), 0.);
    for (const auto &[J, dof] : owned_nodes)
      {
        node_data[4 * J] = dofs.mass[dof[0]];
        for (unsigned int c = 0; c < 3; ++c)
          node_data[4 * J + 1 + c] = dofs.inverse_mass[dof[c]] == 0. ? 1. : 0.;
      }
    parallel::sum_in_place (node_data);
    std::vector<double> node_mass (node_positions.size ());
    fixed.assign (3 * node_positions.size (), 0);
    for (std::size_t J = 0; J < node_positions.size (); ++J)
      {
        node_mass[J] = node_data[4 * J];
        for (unsigned int c = 0; c < 3; ++c)
          fixed[3 * J + c] = node_data[4 * J + 1 + c] != 0. ? 1 : 0;
      }
    band_cell_size = largest_cell (node_positions, start, all_shapes);
    condensed.build (std::move (de_masses), std::move (start), std::move (all_shapes), std::move (node_mass));
  }

  void
  DemFeCoupling::index_owned_nodes (const std::vector<time::PointShape> &shapes)
  {
    std::map<std::array<double, 3>, std::uint32_t> node_of;
    for (std::size_t J = 0; J < node_positions.size (); ++J)
      node_of.emplace (std::array<double, 3>{{node_positions[J].x, node_positions[J].y, node_positions[J].z}},
                       static_cast<std::uint32_t> (J));
    std::map<std::uint32_t, std::array<std::uint32_t, 3>> dofs;
    for (const time::PointShape &s : shapes)
      {
        const auto found = node_of.find (std::array<double, 3>{{s.node.x, s.node.y, s.node.z}});
        if (found != node_of.end ())
          dofs[found->second][s.component] = s.dof;
      }
    owned_nodes.assign (dofs.begin (), dofs.end ());
    solid_layout = solid.layout ();
  }

  void
  DemFeCoupling::take_final_node_masses ()
  {
    if (node_masses_final)
      return;
    node_masses_final = true;
    const time::DofView dofs = solid.dofs ();
    std::vector<double> mass (node_positions.size (), 0.);
    for (const auto &[J, dof] : owned_nodes)
      mass[J] = dofs.mass[dof[0]];
    parallel::sum_in_place (mass);
    if (mass != condensed.node_masses ())
      condensed.set_node_masses (std::move (mass));
  }

  void
  DemFeCoupling::index_owned_des ()
  {
    const time::PointView view = dem.points ();
    owned_des.clear ();
    for (std::size_t i = 0; i < view.n_owned; ++i)
      {
        const auto found = band_index.find (view.global_id[i]);
        if (found != band_index.end ())
          owned_des.emplace_back (found->second, static_cast<std::uint32_t> (i));
      }
    const dem::CohesiveLinks &links = dem.links ();
    owned_band_links.clear ();
    if (!links.weight.empty ())
      for (std::size_t l = 0; l < links.size (); ++l)
        if (links.weight[l] < 1. && links.first[l] < view.n_owned)
          owned_band_links.push_back (static_cast<std::uint32_t> (l));
    dem_layout = dem.layout ();
  }

  void
  DemFeCoupling::prepare (const time::StepTime &)
  {
    if (dem.layout () != dem_layout)
      index_owned_des ();
    if (solid.layout () != solid_layout)
      {
        std::vector<unsigned int> n_cells;
        index_owned_nodes (solid.locate (band_positions, n_cells));
      }
  }

  template <typename DeValue, typename NodeValue>
  double
  DemFeCoupling::gather_band (const DeValue &de_value, const NodeValue &node_value, const double extra)
  {
    // Each entry has one contributor, its owner, and zeros elsewhere: the sum is exact.
    const std::size_t n_des = band_ids.size (), n_nodes = node_positions.size ();
    std::vector<double> &state = now.gathered;
    state.assign (3 * (n_des + n_nodes) + 1, 0.);
    for (const auto &[k, i] : owned_des)
      for (unsigned int c = 0; c < 3; ++c)
        state[3 * k + c] = de_value (i, c);
    for (const auto &[J, dof] : owned_nodes)
      for (unsigned int c = 0; c < 3; ++c)
        state[3 * (n_des + J) + c] = node_value (dof[c]);
    state.back () = extra;
    parallel::sum_in_place (state);
    now.de_trial.resize (n_des);
    now.node_trial.resize (n_nodes);
    for (std::size_t k = 0; k < n_des; ++k)
      now.de_trial[k] = {state[3 * k], state[3 * k + 1], state[3 * k + 2]};
    for (std::size_t J = 0; J < n_nodes; ++J)
      now.node_trial[J] = {state[3 * (n_des + J)], state[3 * (n_des + J) + 1], state[3 * (n_des + J) + 2]};
    return state.back ();
  }

  double
  DemFeCoupling::gather_trial_state ()
  {
    const time::PointView view = dem.points ();
    const time::DofView dofs = solid.dofs ();
    const dem::CohesiveLinks &links = dem.links ();
    double broken = 0.;
    for (const std::uint32_t l : owned_band_links)
      broken += links.state[l] == dem::LinkState::broken ? 1. : 0.;
    return gather_band ([&view] (const std::uint32_t i, const unsigned int c) { return view.velocity[i][c]; },
                        [&dofs] (const std::uint32_t dof) { return dofs.velocity[dof]; }, broken);
  }

  unsigned int
  DemFeCoupling::project_band (const bool warm_start)
  {
    // The correction V − V* changes little from one step to the next: the last one is
    // the conjugate gradients' start (the same tolerance; 20.9 iterations a step on the
    // slab of bench/coupling/slab.prm, 22.3 from V*). The factor needs no guess.
    now.node_velocity = now.node_trial;
    const bool iterated =
      settings.multipliers == MultiplierSolve::exact && settings.solver == BandSolver::conjugate_gradients;
    const bool guessed = iterated && warm_start && last_correction.size () == now.node_trial.size ();
    const unsigned int iterations =
      condensed.solve (now.de_trial, now.node_velocity, fixed, settings.multipliers, settings.solver,
                       settings.solver_tolerance, guessed ? &last_correction : nullptr);
    if (iterated && warm_start)
      {
        last_correction.resize (now.node_trial.size ());
        for (std::size_t J = 0; J < now.node_trial.size (); ++J)
          last_correction[J] = now.node_velocity[J] - now.node_trial[J];
      }
    now.de_velocity.resize (band_ids.size ());
    for (std::size_t k = 0; k < band_ids.size (); ++k)
      now.de_velocity[k] = condensed.interpolate (k, now.node_velocity);
    return iterations;
  }

  void
  DemFeCoupling::constrain_velocities (const time::StepTime &step)
  {
    const auto start = std::chrono::steady_clock::now ();
    take_final_node_masses ();
    const double n_broken = gather_trial_state ();
    last_iterations = project_band (true);
    iterations_total += last_iterations;
    iterations_max = std::max (iterations_max, last_iterations);
    solves += 1.;
    dissipation += constraint_work (step);
    const time::DofView dofs = solid.dofs ();
    for (const auto &[J, dof] : owned_nodes)
      for (unsigned int c = 0; c < 3; ++c)
        if (fixed[3 * J + c] == 0)
          dofs.velocity[dof[c]] = now.node_velocity[J][c];
    const time::PointView view = dem.points ();
    for (const auto &[k, i] : owned_des)
      view.velocity[i] = now.de_velocity[k];
    check_breakage (n_broken, step.time);
    seconds += std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
  }

  void
  DemFeCoupling::project_scaled (time::PowerIterate &iterate)
  {
    // y = M^{1/2} v: to velocities, the step's mass-orthogonal projection, and back. The
    // DEs' rotations stay free, as in the step.
    take_final_node_masses ();
    std::vector<double> &de = iterate.y (dem), &fe = iterate.y (solid);
    const time::PointView view = dem.points ();
    const time::DofView dofs = solid.dofs ();
    gather_band (
      [&] (const std::uint32_t i, const unsigned int c) { return de[6 * i + c] * std::sqrt (view.inverse_mass[i]); },
      [&] (const std::uint32_t dof) { return fe[dof] * std::sqrt (dofs.inverse_mass[dof]); }, 0.);
    project_band (false);
    for (const auto &[J, dof] : owned_nodes)
      for (unsigned int c = 0; c < 3; ++c)
        if (fixed[3 * J + c] == 0)
          fe[dof[c]] = std::sqrt (dofs.mass[dof[c]]) * now.node_velocity[J][c];
    for (const auto &[k, i] : owned_des)
      for (unsigned int c = 0; c < 3; ++c)
        de[6 * i + c] = std::sqrt (view.mass[i]) * now.de_velocity[k][c];
  }

  double
  DemFeCoupling::constraint_work (const time::StepTime &step)
  {
    const std::vector<base::Vec3> &de_trial = now.de_trial, &de_velocity = now.de_velocity,
                                  &node_trial = now.node_trial, &node_velocity = now.node_velocity;
    // The constraint's forces R = m (v − v*) / dt, as the reactions of an imposed motion,
    // and their work as the ledger counts every load, ½ dt (R^{n−1} + R^n)·v^{n−1/2}
    // (time::ReactionRecord), with v^{n−1/2} = v* − dt f / m on this rank's points. The
    // exact solve is the mass-orthogonal projection onto the constrained velocities,
    // which hold v^{n−1/2}: its forces do no work (to the solver's tolerance). The lumped
    // one's do, and take energy. (COUPLING §2's ΔD, the half-step kinetic energy
    // ½ m |v*|² − ½ m |v|², measures the impulses, not a loss of this ledger's energy.)
    const double inverse_dt = 1. / step.dt;
    double power = 0.;
    const time::PointView view = dem.points ();
    std::vector<base::Vec3> &de_reaction = now.de_reaction, &node_reaction = now.node_reaction;
    de_reaction.resize (de_trial.size ());
    for (std::size_t k = 0; k < de_trial.size (); ++k)
      de_reaction[k] = (condensed.de_masses ()[k] * inverse_dt) * (de_velocity[k] - de_trial[k]);
    for (const auto &[k, i] : owned_des)
      {
        const base::Vec3 before = de_trial[k] - (step.dt * view.inverse_mass[i]) * view.force[i];
        power += base::dot (de_reaction[k] + last_de_reaction[k], before);
      }
    node_reaction.resize (node_trial.size ());
    for (std::size_t J = 0; J < node_trial.size (); ++J)
      node_reaction[J] = (condensed.node_masses ()[J] * inverse_dt) * (node_velocity[J] - node_trial[J]);
    const time::DofView dofs = solid.dofs ();
    for (const auto &[J, dof] : owned_nodes)
      for (unsigned int c = 0; c < 3; ++c)
        if (fixed[3 * J + c] == 0)
          {
            const double before = node_trial[J][c] - step.dt * dofs.inverse_mass[dof[c]] * dofs.force[dof[c]];
            power += (node_reaction[J][c] + last_node_reaction[J][c]) * before;
          }
    last_de_reaction.swap (de_reaction);
    last_node_reaction.swap (node_reaction);
    return -0.5 * step.increment () * power;
  }

  void
  DemFeCoupling::check_breakage (const double n_broken, const double time)
  {
    broken_share = n_band_links > 0. ? n_broken / n_band_links : 0.;
    if (broken_share >= settings.breakage_stop && settings.breakage_stop < 1.)
      {
        std::ostringstream message;
        message << "coupling: " << n_broken << " of the band's " << n_band_links << " cohesive links ("
                << 100. * broken_share << " %) have broken at t = " << time << " s, past 'Band breakage stop' = "
                << settings.breakage_stop << " (" << where << "): the band's DEs follow the FE field and cannot "
                << "crack; enlarge the DEM zone so that the damage stays out of the band, or widen the band";
        throw base::UnstableRun (message.str ());
      }
    if (broken_share >= settings.breakage_warning && settings.breakage_warning < 1. && warning_time < 0.)
      {
        warning_time = time;
        if (parallel::this_rank () == 0)
          std::cerr << "coupling: warning: " << n_broken << " of the band's " << n_band_links
                    << " cohesive links have broken at t = " << time << " s, past 'Band breakage warning' = "
                    << settings.breakage_warning << ": damage is reaching the band\n";
      }
  }

  void
  DemFeCoupling::add_energies (time::EnergyLedger &ledger) const
  {
    ledger.dissipate (time::Dissipation::coupling, dissipation);
  }

  void
  DemFeCoupling::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    io::PointsAndLines grid;
    io::DataArray kind{"kind (0 DE, 1 node)", 1, {}}, weight{"weight", 1, {}}, coordinate{"band coordinate", 1, {}},
      force{"constraint force", 3, {}};
    auto add = [&] (const base::Vec3 &x, const base::Vec3 &x0, const double k, const base::Vec3 &f) {
      grid.points.push_back (x);
      kind.values.push_back (k);
      weight.values.push_back (k == 0. ? band.dem (x0) : band.fe (x0));
      coordinate.values.push_back (band.band_coordinate (x0));
      force.values.insert (force.values.end (), {f.x, f.y, f.z});
    };
    const time::PointView view = dem.points ();
    for (const auto &[k, i] : owned_des)
      add (view.position[i], band_positions[k], 0., last_de_reaction[k]);
    const time::DofView dofs = solid.dofs ();
    for (const auto &[J, dof] : owned_nodes)
      {
        const base::Vec3 u{dofs.displacement[dof[0]], dofs.displacement[dof[1]], dofs.displacement[dof[2]]};
        add (node_positions[J] + u, node_positions[J], 1., last_node_reaction[J]);
      }
    grid.point_data = {kind, weight, coordinate, force};
    io::write_parallel_frame (frames, directory, index, time, grid, parallel::this_rank (), parallel::n_ranks ());
  }

  std::vector<std::string>
  DemFeCoupling::history_columns () const
  {
    return {"iterations", "band links broken"};
  }

  void
  DemFeCoupling::add_history_values (std::vector<double> &values) const
  {
    values.push_back (last_iterations);
    values.push_back (broken_share);
  }

  void
  DemFeCoupling::describe (std::ostream &out) const
  {
    if (parallel::this_rank () != 0)
      return;
    out << "coupling: band " << band.width () << " m wide, "
        << (band.shape () == WeightShape::linear  ? "linear"
            : band.shape () == WeightShape::cubic ? "cubic"
                                                  : "constant")
        << " weights, " << band_ids.size () << " band DEs on " << node_positions.size () << " FE nodes, "
        << n_band_links << " band links, "
        << (settings.multipliers == MultiplierSolve::lumped                ? "lumped multipliers"
            : settings.solver == BandSolver::factorization ? "exact multipliers (a Cholesky factor)"
                                                            : "exact multipliers (conjugate gradients)")
        << "\n";
    for (const std::string &w : warnings)
      out << "coupling: warning: " << w << "\n";
  }

  void
  DemFeCoupling::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("coupling");
    s.set ("band width", band.width ());
    s.set ("band DEs", static_cast<double> (band_ids.size ()));
    s.set ("band nodes", static_cast<double> (node_positions.size ()));
    s.set ("band cell size", band_cell_size);
    s.set ("band links", n_band_links);
    s.set ("multipliers", settings.multipliers == MultiplierSolve::exact ? "exact" : "lumped");
    s.set ("band solver", settings.solver == BandSolver::factorization ? "factorization" : "cg");
    s.set ("factor entries", static_cast<double> (condensed.factor_size ()));
    s.set ("mean iterations", solves > 0. ? iterations_total / solves : 0.);
    s.set ("largest iterations", iterations_max);
    s.set ("dissipated", parallel::sum (dissipation));
    s.set ("band links broken", broken_share);
    s.set ("breakage warned", warned ());
    s.set ("seconds", parallel::max (seconds));
  }

  void
  DemFeCoupling::save_state (io::ArchiveWriter &out) const
  {
    out.section ("coupling");
    for (const double value : {dissipation, broken_share, warning_time, iterations_total, solves, iterations_max,
                               last_iterations})
      out.put (value);
    out.put (last_de_reaction);
    out.put (last_node_reaction);
    out.put (last_correction);
    frames.transfer (out);
  }

  void
  DemFeCoupling::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("coupling");
    for (double *value : {&dissipation, &broken_share, &warning_time, &iterations_total, &solves, &iterations_max,
                          &last_iterations})
      in.get (*value);
    in.get (last_de_reaction);
    in.get (last_node_reaction);
    in.get (last_correction);
    frames.transfer (in);
    frames.rewrite (output_directory);
  }
} // namespace spall::coupling
