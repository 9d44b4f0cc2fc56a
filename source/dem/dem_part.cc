#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/base/parameters.h>
#include <spall/dem/cohesive_law_settings.h>
#include <spall/dem/dem_part.h>
#include <spall/dem/fragments.h>
#include <spall/dem/surface_correction.h>
#include <spall/dem/test_packings.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace spall::dem
{
  namespace
  {
    /** An entry that holds a number in [lo, hi] or 'auto' (then: nullopt). */
    std::optional<double>
    number_or_auto (dealii::ParameterHandler &prm, const std::string &entry, const double lo,
                    const double hi, const std::string &where)
    {
      const std::string text = prm.get (entry);
      if (text == "auto")
        return std::nullopt;
      double value = 0.;
      base::check_input (base::read_number (text, value) && value >= lo && value <= hi,
                         where + ", entry '" + entry + "': '" + text + "' is neither 'auto' nor a number in [" +
                           std::to_string (lo) + ", " + std::to_string (hi) + "]");
      return value;
    }

    std::string
    frame_name (const std::string &stem, const unsigned int index)
    {
      char buffer[64];
      std::snprintf (buffer, sizeof buffer, "%s_%05u", stem.c_str (), index);
      return buffer;
    }

  } // namespace

  void
  DemPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    prm.enter_subsection ("Concrete");
    base::declare_double (prm, "Density", 2400., 1., 1e5, "kg/m^3", "Mass density rho.");
    base::declare_double (prm, "Young's modulus", 30e9, 1e3, 1e13, "Pa",
                          "Macroscopic Young's modulus E of the concrete.");
    base::declare_double (prm, "Poisson's ratio", 0.2, 0., 0.499, "-",
                          "Macroscopic Poisson's ratio nu, at most 1/alpha.");
    const MicroMacro spall_packings;
    base::declare_double (prm, "Micro-macro alpha", spall_packings.alpha, 1e-3, 100., "-",
                          "alpha of the Donze-Hentz relations (MODEL 2.2); default: spall's "
                          "dense packings (R_max/R_min = 3, lambda auto), as identified by "
                          "`spall calibrate elastic`. The thesis's NETGEN packings: 3.9.");
    base::declare_double (prm, "Micro-macro beta", spall_packings.beta, 1e-3, 100., "-",
                          "beta, idem. NETGEN: 3.03125.");
    base::declare_double (prm, "Micro-macro gamma", spall_packings.gamma, 0., 100., "-",
                          "gamma, idem. NETGEN: 4.8115.");
    prm.leave_subsection ();

    prm.enter_subsection ("DEM");
    base::declare_string (prm, "Zone", "all",
                          "The DEM zone: the part of the host mesh filled with DEs, as a "
                          "region ('all', 'box ...', 'sphere ...', 'cylinder ...', "
                          "'material ID').");
    base::declare_string (prm, "Interaction coefficient", "1.1",
                          "[-] lambda in [1, 3], or 'auto': DEs I, J are bonded at t = 0 when "
                          "their distance is at most lambda (R_I + R_J). 'auto' (dense "
                          "packings) takes the lambda that gives the interior DEs a mean "
                          "coordination of 12 (MODEL 2).");
    base::declare_string (prm, "Compactness", "1",
                          "[-] c in [0.05, 1], or 'auto': compactness of the packing for the "
                          "mass correction M = 4 rho pi R^3 / (3 c); 1 means no correction. "
                          "'auto' (dense packings) takes the measured one.");
    base::declare_choice (prm, "Rotations", "free", "free|blocked",
                          "'blocked': the DEs do not rotate (cheap, but too stiff in slender "
                          "bending; MODEL 2.4).");
    base::declare_bool (prm, "Contacts", true,
                        "Frictional contacts between non-bonded overlapping DEs.");
    base::declare_double (prm, "Contact friction angle", 15., 0., 89., "deg",
                          "phi_c of the contact Coulomb law.");
    base::declare_double (prm, "Verlet skin", 0.2, 0.01, 10., "mean radii",
                          "Skin of the contact candidate list; the list is rebuilt when a "
                          "DE has moved by half of it.");
    base::declare_bool (prm, "Write links", false, "Write the links as line cells (links_*.vtu).");
    base::declare_double (prm, "Surface stiffness correction", 0., 0., 5., "-",
                          "Exponent p of the correction of the links near free surfaces (0: none; "
                          "surface_correction.h): their stiffnesses are multiplied so that the layer "
                          "next to a surface is as stiff as the bulk. Needs micro-macro constants "
                          "identified with it: include prm/calibration/dense_packing_surface.prm, "
                          "which sets p = 0.7 and its constants.");
    declare_packing_parameters (prm);
    prm.enter_subsection ("Cohesive law");
    declare_cohesive_law_parameters (prm);
    prm.leave_subsection ();
    prm.enter_subsection ("Strain rate effect");
    declare_strain_rate_parameters (prm);
    prm.leave_subsection ();
    prm.enter_subsection ("Rolling resistance");
    declare_rolling_resistance_parameters (prm);
    prm.leave_subsection ();
    prm.enter_subsection ("Initial velocity");
    InitialVelocity::declare_parameters (prm);
    prm.leave_subsection ();
    prm.enter_subsection ("Gravity");
    Gravity::declare_parameters (prm);
    prm.leave_subsection ();
    base::declare_instances<ImposedMotion> (prm, contents, "DEM", "Imposed velocity");
    base::declare_instances<PointLoad> (prm, contents, "DEM", "Point load");
    base::declare_instances<DemProbe> (prm, contents, "DEM", "Probe");
    base::declare_instances<RigidWall> (prm, contents, "DEM", "Wall");
    prm.leave_subsection ();
  }

  DemPart::DemPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                    mesh::HostMesh &mesh, const std::string &scene_file,
                    const parallel::LoadBalanceSettings &balance)
    : host (&mesh), balance (balance), is_root (parallel::this_rank () == 0)
  {
    prm.enter_subsection ("Concrete");
    density = prm.get_double ("Density");
    law.youngs_modulus = prm.get_double ("Young's modulus");
    law.poisson_ratio = prm.get_double ("Poisson's ratio");
    law.alpha = prm.get_double ("Micro-macro alpha");
    law.beta = prm.get_double ("Micro-macro beta");
    law.gamma = prm.get_double ("Micro-macro gamma");
    prm.leave_subsection ();
    base::check_input (law.poisson_ratio * law.alpha <= 1.,
                       scene_file + ": subsection 'Concrete': Poisson's ratio " +
                         std::to_string (law.poisson_ratio) + " exceeds 1/alpha = " +
                         std::to_string (1. / law.alpha) +
                         ", the largest the bonded-sphere model can represent (MODEL 2.2)");

    prm.enter_subsection ("DEM");
    const std::string where = scene_file + ", subsection 'DEM'";
    const auto lambda_given = number_or_auto (prm, "Interaction coefficient", 1., 3., where);
    const auto compactness_given = number_or_auto (prm, "Compactness", 0.05, 1., where);
    write_links = prm.get_bool ("Write links");
    surface_correction.exponent = prm.get_double ("Surface stiffness correction");
    const MicroMacro uncorrected;
    base::check_input (surface_correction.exponent == 0. || law.alpha != uncorrected.alpha ||
                         law.beta != uncorrected.beta || law.gamma != uncorrected.gamma,
                       where + ", entry 'Surface stiffness correction': the micro-macro constants of "
                               "subsection 'Concrete' are the defaults, identified without the "
                               "correction (E would come out about 8 % high); include "
                               "prm/calibration/dense_packing_surface.prm, or constants of your own "
                               "'spall calibrate elastic' with the correction");
    const std::vector<Sphere> spheres = pack (prm, mesh, scene_file, lambda_given, compactness_given);
    take_owned (spheres);

    for (const auto &name : contents.instances ("DEM", "Imposed velocity"))
      {
        prm.enter_subsection (name);
        imposed.emplace_back ();
        imposed.back ().name = name;
        imposed.back ().parse_parameters (prm, scene_file + ", subsection 'DEM/" + name + "'");
        imposed.back ().select (particles, mesh, static_cast<int> (imposed.size () - 1));
        prm.leave_subsection ();
      }
    particles.set_material (density, compactness);
    for (const ImposedMotion &motion : imposed)
      if (!motion.blocks_rotations ())
        for (const std::uint32_t i : motion.group.members)
          particles.inv_inertia[i] = 1. / particles.inertia[i];
    rotations_blocked = prm.get ("Rotations") == "blocked";
    if (rotations_blocked)
      std::fill (particles.inv_inertia.begin (), particles.inv_inertia.end (), 0.);
    skin = prm.get_double ("Verlet skin") * mean_radius;
    built_reach = ghost_reach ();
    ghosts.build (particles, built_reach);
    cohesive.create (particles, lambda, law);
    if (!surface_factors.empty ())
      {
        cohesive.scale_stiffnesses (particles, surface_factors);
        surface_factors = {};
      }
    if (contents.has ("DEM/Cohesive law"))
      {
        prm.enter_subsection ("Cohesive law");
        cohesive.set_strength (parse_cohesive_law_parameters (prm, mean_radius, scene_file + ", subsection 'DEM/Cohesive law'"));
        prm.leave_subsection ();
      }
    if (contents.has ("DEM/Strain rate effect"))
      {
        base::check_input (contents.has ("DEM/Cohesive law"),
                           scene_file + ": subsection 'DEM/Strain rate effect' scales the strengths of "
                                        "the nonlinear law, which needs subsection 'DEM/Cohesive law'");
        prm.enter_subsection ("Strain rate effect");
        cohesive.set_rate_effect (parse_strain_rate_parameters (prm));
        prm.leave_subsection ();
      }
    std::optional<RollingResistance> rolling;
    if (contents.has ("DEM/Rolling resistance"))
      {
        base::check_input (!rotations_blocked, scene_file + ": subsection 'DEM/Rolling resistance' acts on "
                                                            "rotations, but 'DEM/Rotations' is 'blocked'");
        prm.enter_subsection ("Rolling resistance");
        rolling = parse_rolling_resistance_parameters (prm);
        cohesive.set_rolling_resistance (*rolling);
        prm.leave_subsection ();
      }
    bonded_keys = cohesive.bonded_pair_keys ();
    if (prm.get_bool ("Contacts"))
      contacts = std::make_unique<ContactLinks> (
        law, prm.get_double ("Contact friction angle") * M_PI / 180., skin);
    if (contacts && rolling)
      contacts->set_rolling_resistance (*rolling);
    // Build the candidate list now, so that its pairs enter the critical time step.
    if (contacts)
      contacts->rebuild (particles, bonded_keys, {});
    positions_at_build = particles.owned_positions ();
    balance_load ();

    if (contents.has ("DEM/Initial velocity"))
      {
        prm.enter_subsection ("Initial velocity");
        InitialVelocity initial;
        initial.parse_parameters (prm, scene_file + ", subsection 'DEM/Initial velocity'", mesh);
        initial.apply (particles);
        if (rotations_blocked)
          std::fill (particles.angular_velocity.begin (), particles.angular_velocity.end (), Vec3{});
        prm.leave_subsection ();
      }
    if (contents.has ("DEM/Gravity"))
      {
        prm.enter_subsection ("Gravity");
        gravity.emplace ();
        gravity->parse_parameters (prm);
        prm.leave_subsection ();
      }
    for (const auto &name : contents.instances ("DEM", "Point load"))
      {
        prm.enter_subsection (name);
        point_loads.emplace_back ();
        point_loads.back ().name = name;
        point_loads.back ().parse_parameters (prm, scene_file + ", subsection 'DEM/" + name + "'");
        point_loads.back ().select (particles, mesh);
        prm.leave_subsection ();
      }
    for (const auto &name : contents.instances ("DEM", "Wall"))
      {
        prm.enter_subsection (name);
        walls.emplace_back ();
        walls.back ().name = name;
        walls.back ().parse_parameters (prm, scene_file + ", subsection 'DEM/" + name + "'", law);
        prm.leave_subsection ();
      }
    for (const auto &name : contents.instances ("DEM", "Probe"))
      {
        prm.enter_subsection (name);
        probes.emplace_back ();
        probes.back ().parse_parameters (prm, scene_file + ", subsection 'DEM/" + name + "'", name);
        probes.back ().select (particles, mesh);
        prm.leave_subsection ();
      }
    prm.leave_subsection ();
  }

  std::vector<Sphere>
  DemPart::pack (dealii::ParameterHandler &prm, const mesh::HostMesh &mesh,
                 const std::string &scene_file, const std::optional<double> &lambda_given,
                 const std::optional<double> &compactness_given)
  {
    const std::string where = scene_file + ", subsection 'DEM'";
    ZonePacking packing = pack_zone (prm, mesh, scene_file);
    auto chosen = [&] (const std::optional<double> &given, const std::optional<double> &measured,
                       const char *entry) {
      base::check_input (given || measured, where + ", entry '" + entry + "': 'auto' needs a dense "
                                             "packing (Packing/Type = dense, or a file written by "
                                             "'spall pack') that measures it; lambda needs interior "
                                             "DEs, farther than 3 R_max from the surface");
      return given ? *given : *measured;
    };
    lambda = chosen (lambda_given, packing.lambda, "Interaction coefficient");
    compactness = chosen (compactness_given, packing.compactness, "Compactness");
    packing_report = packing.report;
    std::vector<Sphere> &spheres = packing.spheres;
    // A DE without any cohesive link would be a loose grain inside the concrete (and
    // flies off under any motion): such packing defects are dropped. Every rank packs
    // and checks the whole zone, so the global ids do not depend on the ranks.
    ParticleStore trial;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      trial.add (s, spheres[s].centre, spheres[s].radius);
    CohesiveLinks trial_links;
    trial_links.create (trial, lambda, law);
    std::vector<double> factors;
    if (surface_correction.exponent > 0.)
      {
        base::check_input (static_cast<bool> (packing.signed_distance),
                           where + ", entry 'Surface stiffness correction': it needs the surface of the "
                                   "DEM zone, which a gmsh mesh has only for a 'Zone' of boxes, spheres "
                                   "and cylinders");
        std::vector<double> depth (spheres.size ());
        for (std::size_t s = 0; s < spheres.size (); ++s)
          depth[s] = -packing.signed_distance (spheres[s].centre);
        factors = surface_stiffness_factors (trial, trial_links, compactness, depth, 3. * trial.max_radius (),
                                             surface_correction);
      }
    std::vector<Sphere> kept;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      if (trial.n_initial_links[s] > 0 || spheres.size () == 1)
        {
          kept.push_back (spheres[s]);
          if (!factors.empty ())
            surface_factors.push_back (factors[s]);
        }
    n_dropped = spheres.size () - kept.size ();
    return kept;
  }

  double
  DemPart::critical_time_step () const
  {
    double dt = cohesive.critical_time_step (particles);
    if (contacts)
      dt = std::min (dt, contacts->critical_time_step (particles));
    for (const auto &wall : walls)
      dt = std::min (dt, wall.critical_time_step (particles));
    return dt;
  }

  void
  DemPart::predict_positions (const double dt)
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      particles.position[i] += dt * particles.velocity[i];
  }

  void
  DemPart::zero_forces ()
  {
    std::fill (particles.force.begin (), particles.force.end (), Vec3{});
    std::fill (particles.moment.begin (), particles.moment.end (), Vec3{});
  }

  void
  DemPart::add_internal_forces (const double time, const double dt_increment)
  {
    force_time = time;
    update_distribution ();
    {
      base::ScopedPhase phase (kernel_time, "cohesive links");
      cohesive.add_forces (particles, dt_increment);
    }
    if (contacts)
      {
        base::ScopedPhase phase (kernel_time, "contacts");
        // A pair whose link broke may touch again before the next rebuild of the list.
        contacts->add_candidates (particles, cohesive.newly_broken ());
        contacts->add_forces (particles, dt_increment);
      }
    for (auto &wall : walls)
      wall.add_forces (particles, time, dt_increment);
  }

  void
  DemPart::add_external_forces (const double time, const double dt_work)
  {
    if (gravity)
      gravity->add_forces (particles, dt_work);
    for (auto &load : point_loads)
      load.add_forces (particles, time, dt_work);
    for (auto &motion : imposed)
      motion.add_reactions (particles, time, dt_work);
  }

  void
  DemPart::start_half_step (const double dt)
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        particles.velocity[i] -= (0.5 * dt * particles.inv_mass[i]) * particles.force[i];
        particles.angular_velocity[i] -= (0.5 * dt * particles.inv_inertia[i]) * particles.moment[i];
        // Imposed motions are defined for t < 0 too (a time function is constant before
        // its first point), so their kinetic energy is part of the initial state.
        if (particles.motion_group[i] >= 0)
          {
            const ImposedMotion &motion = imposed[particles.motion_group[i]];
            particles.velocity[i] = motion.velocity_at (-0.5 * dt, particles.initial_position[i]);
            if (motion.blocks_rotations ())
              particles.angular_velocity[i] = Vec3{};
          }
      }
  }

  void
  DemPart::update_velocities (const double time_mid, const double dt)
  {
    ParticleStore &p = particles;
    double ke_t = 0., ke_r = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        Vec3 v = p.velocity[i] + (dt * p.inv_mass[i]) * p.force[i];
        Vec3 w = p.angular_velocity[i] + (dt * p.inv_inertia[i]) * p.moment[i];
        if (p.motion_group[i] >= 0)
          {
            const ImposedMotion &motion = imposed[p.motion_group[i]];
            v = motion.velocity_at (time_mid, p.initial_position[i]);
            if (motion.blocks_rotations ())
              w = Vec3{};
          }
        // ½ m v^{n-1/2}·v^{n+1/2}: the kinetic energy that central differences conserve.
        ke_t += p.mass[i] * dot (p.velocity[i], v);
        ke_r += p.inertia[i] * dot (p.angular_velocity[i], w);
        p.velocity[i] = v;
        p.angular_velocity[i] = w;
      }
    kinetic_translational = 0.5 * ke_t;
    kinetic_rotational = 0.5 * ke_r;
  }

  void
  DemPart::add_energies (time::EnergyLedger &ledger) const
  {
    ledger.kinetic_translational += kinetic_translational;
    ledger.kinetic_rotational += kinetic_rotational;
    ledger.elastic += cohesive.elastic_energy (particles);
    ledger.dissipated += cohesive.dissipated_energy (particles);
    if (contacts)
      {
        ledger.elastic += contacts->elastic_energy (particles);
        ledger.dissipated += contacts->dissipated_energy ();
      }
    if (gravity)
      ledger.external_work += gravity->work;
    for (const auto &load : point_loads)
      ledger.external_work += load.work;
    for (const auto &motion : imposed)
      ledger.external_work += motion.work;
    for (const auto &wall : walls)
      {
        ledger.elastic += wall.elastic_energy ();
        ledger.dissipated += wall.dissipated_energy ();
        ledger.external_work += wall.work ();
      }
  }

  bool
  DemPart::state_is_finite () const
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      if (!std::isfinite (norm_square (particles.position[i]) + norm_square (particles.velocity[i]) +
                          norm_square (particles.angular_velocity[i])))
        return false;
    return true;
  }

  void
  DemPart::apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const
  {
    const std::size_t n = particles.n_owned;
    std::vector<Vec3> du (particles.size ()), dtheta (particles.size ()), f (particles.size ()),
      m (particles.size ());
    for (std::size_t i = 0; i < n; ++i)
      {
        const double sm = std::sqrt (particles.inv_mass[i]), si = std::sqrt (particles.inv_inertia[i]);
        du[i] = sm * Vec3{x[6 * i], x[6 * i + 1], x[6 * i + 2]};
        dtheta[i] = si * Vec3{x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]};
      }
    ghosts.update (du);
    ghosts.update (dtheta);
    cohesive.add_stiffness_action (particles, du, dtheta, f, m);
    if (contacts)
      contacts->add_stiffness_action (particles, du, dtheta, f, m);
    for (std::size_t i = 0; i < n; ++i)
      {
        const double sm = std::sqrt (particles.inv_mass[i]), si = std::sqrt (particles.inv_inertia[i]);
        for (unsigned int d = 0; d < 3; ++d)
          {
            // The stiffness action adds -K u; the operator is +K.
            y[6 * i + d] = -sm * f[i][d];
            y[6 * i + 3 + d] = -si * m[i][d];
          }
      }
  }

  void
  DemPart::power_iteration_start (std::vector<double> &x) const
  {
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      {
        std::mt19937_64 random (0x5DEECE66DULL + particles.global_id[i]);
        std::uniform_real_distribution<double> unit (-1., 1.);
        for (unsigned int c = 0; c < 6; ++c)
          x[6 * i + c] = unit (random);
      }
  }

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
    const unsigned int n_ranks = parallel::n_ranks ();
    auto write = [&] (const std::string &stem, const io::PointsAndLines &grid,
                      std::unique_ptr<io::PvdRecord> &pvd) {
      const std::string frame = frame_name (stem, index);
      io::write_vtu (directory + "/" + frame + "." + std::to_string (parallel::this_rank ()) + ".vtu", grid);
      if (!is_root)
        return;
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r)
        pieces.push_back (frame + "." + std::to_string (r) + ".vtu");
      io::write_pvtu (directory + "/" + frame + ".pvtu", pieces, grid);
      if (!pvd)
        pvd = std::make_unique<io::PvdRecord> (directory + "/" + stem + ".pvd");
      pvd->add (time, frame + ".pvtu");
    };
    write ("particles", particle_grid (fragment_labels (particles, cohesive, ghosts)), particles_pvd);
    if (write_links)
      write ("links", link_grid (), links_pvd);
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
      for (const char *c : {" reaction x", " reaction y", " reaction z"})
        names.push_back (motion.name + c);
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
        sums.push_back (motion.total_reaction[d]);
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
    // Parts of the step's "forces: internal" (the rest: ghost refresh, walls), in
    // seconds on the slowest rank.
    io::JsonObject &kernels = s.child ("wall time per kernel");
    for (const char *phase : {"cohesive links", "contacts"})
      kernels.set (phase, parallel::max (kernel_time.seconds (phase)));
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
    par.set ("repartitions", static_cast<double> (repartitions));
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

  void
  DemPart::describe (std::ostream &out) const
  {
    const double n_links = static_cast<double> (parallel::sum (cohesive.n_counted (particles)));
    const std::size_t n_ghosts = parallel::sum (particles.n_ghosts ());
    if (!is_root)
      return;
    out << "dem: " << n_global << " DEs, " << n_links << " cohesive links (mean coordination "
        << 2. * n_links / static_cast<double> (n_global) << "), mean radius " << mean_radius
        << " m, K_S/K_N = " << law.stiffness_ratio () << (contacts ? ", contacts on" : ", contacts off");
    if (n_dropped > 0)
      out << "; " << n_dropped << " DEs without any link dropped from the packing";
    if (packing_report)
      out << "\ndem: dense packing: " << packing_report->text () << "\ndem: lambda = " << lambda
          << ", compactness for the mass correction = " << compactness;
    if (parallel::n_ranks () > 1)
      out << "; " << parallel::n_ranks () << " ranks, " << n_ghosts << " ghost DEs";
    out << "\n";
  }

  double
  DemPart::link_updates_per_step () const
  {
    return static_cast<double> (parallel::sum (
      cohesive.n_counted (particles) + (contacts ? contacts->n_counted_candidates (particles) : 0)));
  }
} // namespace spall::dem
