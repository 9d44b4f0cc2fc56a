#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/base/parameters.h>
#include <spall/dem/cohesive_law_settings.h>
#include <spall/dem/dem_part.h>
#include <spall/dem/surface_correction.h>
#include <spall/dem/test_packings.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>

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

  } // namespace

  void
  DemPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    // Its density and elastic constants are the scene's concrete (Scene::declare_parameters).
    prm.enter_subsection ("Concrete");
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
    base::declare_double (prm, "Mass damping", 0., 0., 1e9, "1/s",
                          "Mass-proportional damping alpha of the DEs (force -alpha m v, moment -alpha I omega), "
                          "for quasi-static loading (MODEL 1); 0 (none) by default. Its work is the ledger's "
                          "'damping'.");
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

  void
  DemPart::read_law (dealii::ParameterHandler &prm, const base::ElasticMaterial &concrete, const std::string &scene_file)
  {
    density = concrete.density;
    law.youngs_modulus = concrete.youngs_modulus;
    law.poisson_ratio = concrete.poisson_ratio;
    prm.enter_subsection ("Concrete");
    law.alpha = prm.get_double ("Micro-macro alpha");
    law.beta = prm.get_double ("Micro-macro beta");
    law.gamma = prm.get_double ("Micro-macro gamma");
    prm.leave_subsection ();
    base::check_input (law.poisson_ratio * law.alpha <= 1.,
                       scene_file + ": subsection 'Concrete': Poisson's ratio " +
                         std::to_string (law.poisson_ratio) + " exceeds 1/alpha = " +
                         std::to_string (1. / law.alpha) +
                         ", the largest the bonded-sphere model can represent (MODEL 2.2)");
  }

  DemPart::DemPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                    const mesh::HostMesh &mesh, const std::string &scene_file, const base::ElasticMaterial &concrete)
    : host (&mesh), is_root (parallel::this_rank () == 0)
  {
    read_law (prm, concrete, scene_file);
    prm.enter_subsection ("DEM");
    const std::string where = scene_file + ", subsection 'DEM'";
    const auto lambda_given = number_or_auto (prm, "Interaction coefficient", 1., 3., where);
    const auto compactness_given = number_or_auto (prm, "Compactness", 0.05, 1., where);
    write_links = prm.get_bool ("Write links");
    mass_damping = prm.get_double ("Mass damping");
    surface_correction.exponent = prm.get_double ("Surface stiffness correction");
    const MicroMacro uncorrected;
    base::check_input (surface_correction.exponent == 0. || law.alpha != uncorrected.alpha ||
                         law.beta != uncorrected.beta || law.gamma != uncorrected.gamma,
                       where + ", entry 'Surface stiffness correction': the micro-macro constants of "
                               "subsection 'Concrete' are the defaults, identified without the "
                               "correction (E would come out about 8 % high); include "
                               "prm/calibration/dense_packing_surface.prm, or constants of your own "
                               "'spall calibrate elastic' with the correction");
    place_packing (prm, scene_file, lambda_given, compactness_given);

    base::for_each_instance (prm, contents, "DEM", "Imposed velocity", scene_file,
                             [&] (const std::string &name, const std::string &at) {
                               ImposedMotion &motion = imposed.emplace_back ();
                               motion.name = name;
                               motion.parse_parameters (prm, at);
                               motion.select (particles, mesh, static_cast<int> (imposed.size () - 1));
                             });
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
    particles.release_spare_capacity ();
    cohesive.create (particles, lambda, law);
    if (surface_correction.exponent != 0.)
      {
        // The owned DEs' factors, and through the ghost layer their copies'.
        surface_factors.resize (particles.size (), 1.);
        ghosts.update (surface_factors);
        cohesive.scale_stiffnesses (surface_factors);
        surface_factors = {};
      }
    read_link_laws (prm, contents, scene_file);
    positions_at_build = particles.owned_positions ();
    locate_host_cells ();
    read_loads_and_probes (prm, contents, scene_file);
    prm.leave_subsection ();
  }

  void
  DemPart::read_link_laws (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                           const std::string &scene_file)
  {
    if (contents.has ("DEM/Cohesive law"))
      {
        prm.enter_subsection ("Cohesive law");
        cohesive.set_strength (
          parse_cohesive_law_parameters (prm, mean_radius, scene_file + ", subsection 'DEM/Cohesive law'"));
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
      contacts = std::make_unique<ContactLinks> (law, prm.get_double ("Contact friction angle") * M_PI / 180., skin);
    if (contacts && rolling)
      contacts->set_rolling_resistance (*rolling);
    // Build the candidate list now, so that its pairs enter the critical time step.
    if (contacts)
      contacts->rebuild (particles, bonded_keys, {});
  }

  void
  DemPart::read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                  const std::string &scene_file)
  {
    if (contents.has ("DEM/Initial velocity"))
      {
        prm.enter_subsection ("Initial velocity");
        InitialVelocity initial;
        initial.parse_parameters (prm, scene_file + ", subsection 'DEM/Initial velocity'", *host);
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
    base::for_each_instance (prm, contents, "DEM", "Point load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               PointLoad &load = point_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                               load.select (particles, *host);
                             });
    base::for_each_instance (prm, contents, "DEM", "Wall", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               RigidWall &wall = walls.emplace_back ();
                               wall.name = name;
                               wall.parse_parameters (prm, where, law);
                               check_wall_side (wall, where);
                             });
    base::for_each_instance (prm, contents, "DEM", "Probe", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               DemProbe &probe = probes.emplace_back ();
                               probe.parse_parameters (prm, where, name);
                               probe.select (particles, *host);
                             });
  }

  void
  DemPart::check_wall_side (const RigidWall &wall, const std::string &where) const
  {
    // With every DE behind it the wall pushes the whole assembly through itself at
    // once, and the run blows up a few steps later with nothing to say why.
    const double behind = parallel::sum (static_cast<double> (wall.count_behind (particles)));
    const double all = parallel::sum (static_cast<double> (particles.n_owned));
    base::check_input (all == 0. || behind < all,
                       where + ": every DE starts behind the wall (its centre past the surface): a plane's "
                               "'Normal' must point towards the DEs (flip its sign), and a box or a sphere must "
                               "lie outside the DEs, a cylinder too unless 'Side = inside'");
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
    // Measured on 2 ranks (doc/parallel.md, "How many ranks"): 397 DEs ran slower than
    // on one rank, 520 faster, 2,240 1.75 times faster.
    const double per_rank = static_cast<double> (n_global) / parallel::n_ranks ();
    if (parallel::n_ranks () > 1 && per_rank < min_des_per_rank)
      out << "dem: warning: " << per_rank << " DEs per rank: below about " << min_des_per_rank
          << " a rank the exchanges cost about what the ranks share; fewer ranks may be faster\n";
  }

  double
  DemPart::link_updates_per_step () const
  {
    return static_cast<double> (parallel::sum (
      cohesive.n_counted (particles) + (contacts ? contacts->n_counted_candidates (particles) : 0)));
  }
} // namespace spall::dem
