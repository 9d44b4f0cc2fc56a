// The DEM–FE coupling ([coupling], COUPLING.md §5) on a 1D-like bar: a DE chain whose
// second half overlaps a column of hexahedra of its own stiffness and mass
// (coupled_chain.prm), a pulse sent down the chain through the band.
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/coupling/dem_fe_coupling.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scene_runner.h"

namespace
{
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  const double d = 0.02, zone_end = 1.4, band_width = 4. * d;

  /** Replaces entry @p entry of subsection @p section (the first `set ENTRY` after it). */
  std::string
  with_section_entry (std::string text, const std::string &section, const std::string &entry, const std::string &value)
  {
    const auto from = text.find ("subsection " + section + "\n");
    const auto at = text.find ("set " + entry, from);
    const auto eq = text.find ('=', at), eol = text.find ('\n', at);
    return text.replace (eq + 1, eol - eq - 1, " " + value);
  }

  /** Removes subsection @p section (to its `end` at the start of a line). */
  std::string
  without_section (std::string text, const std::string &section)
  {
    const auto from = text.find ("subsection " + section + "\n");
    const auto to = text.find ("\nend\n", from);
    return text.erase (from, to + 5 - from);
  }

  /**
   * coupled_chain.prm with its DEs from a packing file that run @p name writes: centres on
   * the planes of nodes, x = d, 2 d, ... below @p x_end (a lattice packing would put them
   * at the cells' centres).
   */
  std::string
  aligned_chain (const std::string &name, const double x_end)
  {
    const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/" + name;
    std::filesystem::create_directories (dir);
    std::ofstream file (dir + "/chain.txt");
    file.precision (17);
    file << "# compactness 1\n";
    for (int i = 1; (i + 0.5) * d <= x_end; ++i)
      file << i * d << " " << 0.5 * d << " " << 0.5 * d << " " << 0.5 * d << "\n";
    std::string text = with_section_entry (read_scene ("coupled_chain.prm"), "Packing", "Type", "file");
    return with_section_entry (text, "Packing", "Radius", "0.01\n    set File = chain.txt");
  }

  /** @p name prefixed by the running test's: tests run at once must not share an output directory. */
  std::string
  in_this_test (const std::string &name)
  {
    return std::string (::testing::UnitTest::GetInstance ()->current_test_info ()->name ()) + "_" + name;
  }

  /** The chain's link stiffness and DE mass, and the long-wave speed d sqrt(k / m). */
  struct ChainLaw
  {
    double k, m, c;
  };

  ChainLaw
  chain_law ()
  {
    const std::string name = in_this_test ("coupling_law");
    SceneRun run (name, without_section (aligned_chain (name, zone_end), "Coupling"));
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    const double k = dem.links ().normal_stiffness[0], m = dem.store ().mass[1];
    return {k, m, d * std::sqrt (k / m)};
  }

  /**
   * The chain of run @p name, on the planes of nodes (@p aligned) or at the cells' centres
   * (the lattice), with the solid made of the chain's material.
   */
  std::string
  matched_scene (const std::string &name, const ChainLaw &law, const bool aligned, const double chain_end = zone_end)
  {
    std::string text = aligned ? aligned_chain (name, chain_end) : read_scene ("coupled_chain.prm");
    text = with_section_entry (text, "Solid", "Density", std::to_string (law.m / (d * d * d)));
    return with_section_entry (text, "Solid", "Young's modulus", std::to_string (law.k / d));
  }

  /** A Gaussian-modulated sine of wavelength @p wavelength, 3 periods either side of its peak, as a time table. */
  std::string
  pulse_table (const ChainLaw &law, const double wavelength)
  {
    const double period = wavelength / law.c, centre = 3. * period;
    std::ostringstream table;
    table.precision (17);
    table << "table ";
    const int n = 600;
    for (int i = 0; i <= n; ++i)
      {
        const double t = 2. * centre * i / n, phase = (t - centre) / period;
        table << t << ":" << std::sin (2. * M_PI * phase) * std::exp (-phase * phase) << ", ";
      }
    table << 2. * centre * (1. + 1e-3) << ":0";
    return table.str ();
  }

  /** Kinetic and elastic energy of the DEs and links at x < @p x_end (the DEM core). */
  double
  energy_before (const spall::dem::DemPart &dem, const double x_end)
  {
    const auto &p = dem.store ();
    const auto &links = dem.links ();
    double energy = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.initial_position[i].x < x_end)
        energy += 0.5 * p.mass[i] * spall::base::norm_square (p.velocity[i]);
    for (std::size_t l = 0; l < links.size (); ++l)
      if (p.initial_position[links.second[l]].x < x_end && p.initial_position[links.first[l]].x < x_end)
        energy += 0.5 * links.normal_force[l] * links.normal_force[l] / links.normal_stiffness[l];
    return energy;
  }

  /** What a pulse crossing the band leaves: reflection, ledger error, dissipation, all over the incident energy. */
  struct Crossing
  {
    double reflected, balance, coupling_loss, iterations;
  };

  Crossing
  cross_band (const ChainLaw &law, const double wavelength, const std::string &weights = "linear",
              const std::string &multipliers = "exact", const bool aligned = true,
              const std::string &solver = "factorization")
  {
    const double period = wavelength / law.c;
    // The pulse's tail a little past the band, its reflection still in the DE zone.
    const double end = 6.2 * period + zone_end / law.c;
    const std::string name = in_this_test ("pulse_") + std::to_string (int (wavelength / d + 0.5)) + weights + multipliers +
                             (aligned ? "" : "_centred") + (solver == "cg" ? "_cg" : "");
    std::string text = with_entry (matched_scene (name, law, aligned), "End time", std::to_string (end));
    text = with_entry (text, "Time function", pulse_table (law, wavelength));
    text = with_block (text, "Coupling", "  set Weights = " + weights + "\n  set Multipliers = " + multipliers +
                                           "\n  set Band solver = " + solver + "\n");
    SceneRun coupled (name, text);
    coupled.run ();
    // The same chain all DEs, the reference without a band.
    if (aligned)
      aligned_chain (name + "_pure", 2. * zone_end);
    SceneRun pure (name + "_pure", with_entry (without_section (without_section (text, "Coupling"), "Solid"), "Zone", "all"));
    pure.run ();
    const double x_end = zone_end - band_width;
    const double incident = pure.scene->integrator ().ledger ().external_work;
    const auto &coupling = coupled.scene->find_part<spall::coupling::DemFeCoupling> ();
    const auto ledger = coupled.scene->integrator ().ledger ();
    const double balance = ledger.balance_error (0.);
    const auto iterations = coupled.column ("coupling: iterations");
    return {(energy_before (coupled.scene->find_part<spall::dem::DemPart> (), x_end) -
             energy_before (pure.scene->find_part<spall::dem::DemPart> (), x_end)) /
              incident,
            balance / incident, coupling.dissipated () / incident, iterations.empty () ? 0. : iterations.back ()};
  }

  TEST (Coupling, PulseCrossesTheBandWithoutReflection)
  {
    // A1 (COUPLING §5), h = d, W = 4 d: R_E <= 0.4 % at lambda = 6 d, <= 0.1 % from 8 d
    // on; the ledger closes with the coupling in it (the exact solve takes nothing).
    const ChainLaw law = chain_law ();
    for (const double n : {6., 8., 10., 15., 20.})
      {
        const Crossing crossing = cross_band (law, n * d);
        std::cout << "coupling: lambda = " << n << " d: reflected " << 100. * crossing.reflected
                  << " %, ledger error " << crossing.balance << ", dissipated by the coupling "
                  << crossing.coupling_loss << " of the incident energy, " << crossing.iterations
                  << " CG iterations\n";
        EXPECT_LT (std::abs (crossing.reflected), n < 8. ? 4e-3 : 1e-3);
        EXPECT_LT (std::abs (crossing.balance), 1e-9);
        EXPECT_LT (std::abs (crossing.coupling_loss), 1e-12);
      }
  }

  TEST (Coupling, WeightsAndTheExactSolveMatter)
  {
    // A2 in spirit at h = d: constant weights reflect far more than linear ones, cubic
    // ones less; the band's factor and its conjugate gradients agree. With the DEs at the cells' centres, each tied to two planes of nodes,
    // the lumped multipliers lose energy and the ledger books the loss as the coupling's
    // (on the planes of nodes lumping is exact: a DE moves one plane).
    const ChainLaw law = chain_law ();
    const Crossing linear = cross_band (law, 10. * d), constant = cross_band (law, 10. * d, "constant"),
                   cubic = cross_band (law, 10. * d, "cubic");
    const Crossing exact = cross_band (law, 10. * d, "linear", "exact", false),
                   lumped = cross_band (law, 10. * d, "linear", "lumped", false),
                   iterated = cross_band (law, 10. * d, "linear", "exact", false, "cg");
    std::cout << "coupling: lambda = 10 d: reflected " << 100. * linear.reflected << " % (linear), "
              << 100. * cubic.reflected << " % (cubic), " << 100. * constant.reflected
              << " % (constant); DEs at the cells' centres: exact " << 100. * exact.reflected << " % reflected, "
              << 100. * exact.coupling_loss << " % dissipated; lumped " << 100. * lumped.reflected
              << " % reflected, " << 100. * lumped.coupling_loss << " % dissipated, ledger error "
              << lumped.balance << "\n";
    EXPECT_GT (constant.reflected, 100. * linear.reflected);
    EXPECT_LT (cubic.reflected, linear.reflected);
    EXPECT_LT (std::abs (exact.reflected), 1e-3);
    // The factor and the conjugate gradients (to 1e-13) solve the same system.
    std::cout << "coupling: the same by conjugate gradients: " << 100. * iterated.reflected << " % reflected, "
              << iterated.iterations << " iterations at the last step\n";
    EXPECT_NEAR (iterated.reflected, exact.reflected, 1e-9);
    EXPECT_LT (std::abs (exact.coupling_loss), 1e-12);
    EXPECT_GT (lumped.coupling_loss, 1e-3);
    EXPECT_LT (std::abs (lumped.balance), 1e-2 * lumped.coupling_loss);
  }

  /** The 3D bar of tests/mpi/coupled_bar.prm: FE, a band, DEs (fcc, h = 2 d), a band, FE. */
  std::string
  coupled_bar ()
  {
    return read_scene ("../mpi/coupled_bar.prm");
  }

  /** Σ m̃ v over the DEs and the FE nodes (this rank's; the tests run on one). */
  spall::base::Vec3
  momentum (const SceneRun &run)
  {
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    spall::base::Vec3 sum = run.scene->find_part<spall::fem::SolidPart> ().momentum ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      sum += p.mass[i] * p.velocity[i];
    return sum;
  }

  TEST (Coupling, WeightedMassesAddUpToThePhysicalMass)
  {
    // A8: Σ m̃ + Σ M̃ over the bar, the DEs' and nodes' masses weighted across the bands
    // (and the floors of the DEM core's idle nodes), against rho V.
    // A simple cubic lattice of d = 12.5 mm (a hair less, so that 8 rows fit in 0.1 m
    // against round-off) fills the zone's 0.2 x 0.1 x 0.1 m; of compactness pi / 6, each
    // DE weighs rho d^3. (The scene's fcc lattice leaves gaps along the bar's faces: its
    // DEs weigh 21 % less than the zone.)
    std::string text = with_entry (coupled_bar (), "Type", "simple cubic");
    text = with_entry (text, "Radius", "0.0062499");
    text = with_block (text, "DEM", "  set Compactness = 0.52359877559829887\n");
    SceneRun run ("coupling_mass", text);
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    const spall::time::DofView dofs = const_cast<spall::fem::SolidPart &> (run.scene->find_part<spall::fem::SolidPart> ()).dofs ();
    double de_mass = 0., fe_mass = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      de_mass += p.mass[i];
    for (std::size_t i = 0; i < dofs.n_owned; ++i)
      fe_mass += dofs.mass[i] / 3.;
    const double physical = 2400. * 0.6 * 0.1 * 0.1;
    std::cout << "coupling: DEs " << de_mass << " kg + nodes " << fe_mass << " kg = " << de_mass + fe_mass
              << " kg, rho V = " << physical << " kg\n";
    EXPECT_NEAR ((de_mass + fe_mass) / physical, 1., 5e-3);
  }

  TEST (Coupling, MomentumThroughTheBandsIsConserved)
  {
    // A6: the DEs set moving, the solid at rest: the band's impulses pass momentum to the
    // solid, and Σ m̃ v + Σ M̃ V stays what the DEs started with.
    std::string text = with_entry (coupled_bar (), "Pressure", "0");
    text = with_block (text, "DEM", "  subsection Initial velocity\n    set Velocity = 1, 0.5, -0.3\n  end\n");
    SceneRun run ("coupling_momentum", text);
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    spall::base::Vec3 start;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      start += p.mass[i] * spall::base::Vec3{1., 0.5, -0.3};
    run.run ();
    const spall::base::Vec3 end = momentum (run);
    const double scale = spall::base::norm (start);
    std::cout << "coupling: momentum " << spall::base::to_string (start) << " at the start, "
              << spall::base::to_string (end) << " after " << run.scene->integrator ().n_steps_done () << " steps\n";
    EXPECT_LT (spall::base::norm (end - start), 1e-12 * scale);
    // The solid has taken a share: the bands pass it on.
    EXPECT_GT (spall::base::norm (run.scene->find_part<spall::fem::SolidPart> ().momentum ()), 0.1 * scale);
  }

  /** The power iteration's largest eigenfrequency of scene @p text, with the integrator's critical step estimate. */
  struct Spectrum
  {
    double omega, estimated_dt, dt;
    unsigned int iterations;
    double last_change;
  };

  Spectrum
  spectrum (const std::string &name, const std::string &text)
  {
    std::string scene = with_entry (text, "End time", "1e-7");
    scene = with_block (scene, "Simulation", "  set Estimate eigenfrequency = true\n  set Power iterations = 3000\n");
    SceneRun run (name, scene);
    run.run ();
    const auto &integrator = run.scene->integrator ();
    return {integrator.eigenfrequency ().omega_max, integrator.smallest_critical_time_step (), integrator.time_step (),
            integrator.eigenfrequency ().iterations, integrator.eigenfrequency ().last_change};
  }

  TEST (Coupling, CoupledStableStepIsThatOfTheParts)
  {
    // A5: the true critical step 2 / omega_max of the coupled bar (power iteration on the
    // constrained operator, the DEs' rotations free) against those of its DEs alone and
    // of its solid alone: at least 0.97 of the smaller. The links' estimate is no bound
    // for an assembly (MODEL §1: hence the time step factor); the coupling leaves it the
    // margin it has for the DEs alone, and the scene's step (factor 0.3) is stable.
    const std::string bar = coupled_bar ();
    const Spectrum coupled = spectrum ("coupling_spectrum", bar);
    const Spectrum des = spectrum ("coupling_spectrum_dem", without_section (without_section (bar, "Coupling"), "Solid"));
    const Spectrum fe = spectrum ("coupling_spectrum_fe", without_section (without_section (bar, "Coupling"), "DEM"));
    const double parts_dt = 2. / std::max (des.omega, fe.omega), coupled_dt = 2. / coupled.omega;
    std::cout << "coupling: true critical step " << coupled_dt << " s coupled (" << coupled.iterations
              << " iterations, last change " << coupled.last_change << "), " << 2. / des.omega << " s DEs alone, "
              << 2. / fe.omega << " s solid alone: ratio " << coupled_dt / parts_dt << "; the links' estimate "
              << coupled.estimated_dt / coupled_dt << " of the true step coupled, " << des.estimated_dt * des.omega / 2.
              << " for the DEs alone; the scene's step " << coupled.dt / coupled_dt << " of it\n";
    EXPECT_GE (coupled_dt / parts_dt, 0.97);
    EXPECT_LE (coupled.estimated_dt / coupled_dt, 1.03 * des.estimated_dt * des.omega / 2.);
    EXPECT_LT (coupled.dt, coupled_dt);
  }

  /**
   * The aligned chain, its DEs up to @p last_de, in a DEM zone that ends at @p zone (the
   * band's outer edge 3 radii inside it), on @p cells FE cells along the bar, under a
   * uniform strain rate: every DE and node starts at v = rate (x − d), the first DE held
   * at rest and the far end pushed by the pressure of that strain, E rate t. The exact
   * motion keeps those velocities; returns the largest departure from them at the end,
   * over c epsilon.
   */
  double
  patch_test_error (const std::string &name, const ChainLaw &law, const double zone, const double last_de,
                    const int cells, const std::string &band)
  {
    const double rate = -1., end = 4e-4;
    std::string text = with_entry (matched_scene (name, law, true, last_de + 0.5 * d), "End time", std::to_string (end));
    text = with_entry (text, "Zone", "box -1 -1 -1 " + std::to_string (zone) + " 1 1");
    text = with_entry (text, "Subdivisions", std::to_string (cells) + ", 1, 1");
    text = with_entry (text, "Band width", band);
    text = with_entry (text, "Velocity", "0, 0, 0");
    text = with_block (text, "DEM", "  subsection Initial velocity\n    set Strain rate = " + std::to_string (rate) +
                                      ", 0, 0\n    set Rotation centre = 0.02, 0, 0\n  end\n");
    std::ostringstream solid;
    solid.precision (17);
    solid << "  set Initial strain rate = " << rate << ", 0, 0\n  set Rotation centre = 0.02, 0, 0\n"
          << "  subsection Surface load\n    set Region = box 2.799999 -1 -1 3 1 1\n    set Pressure = "
          << -rate * law.k / d << "\n    set Time function = table 0:0, 1:1\n  end\n";
    text = with_block (text, "Solid", solid.str ());
    SceneRun run (name, text);
    run.run ();
    double error = 0.;
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      error = std::max (error, spall::base::norm (p.velocity[i] - spall::base::Vec3{rate * (p.initial_position[i].x - d), 0., 0.}));
    auto &solid_part = const_cast<spall::fem::SolidPart &> (run.scene->find_part<spall::fem::SolidPart> ());
    const std::vector<spall::base::Vec3> nodes = solid_part.owned_dof_nodes ();
    const std::vector<unsigned int> component = solid_part.owned_components ();
    const spall::time::DofView dofs = solid_part.dofs ();
    for (std::size_t k = 0; k < nodes.size (); ++k)
      if (solid_part.share_at (nodes[k]) > 0.)
        error = std::max (error, std::abs (dofs.velocity[k] - (component[k] == 0 ? rate * (nodes[k].x - d) : 0.)));
    return error / (law.c * std::abs (rate) * end);
  }

  TEST (Coupling, UniformStrainPassesTheBandUnchanged)
  {
    // A3: with the DEs on the planes of nodes, linear weights and the band's edges on
    // planes of nodes too (the zone ends at 1.39 m: the band from 1.28 to 1.36 m, the
    // last DE at its outer edge), the band's ghost forces cancel: the spurious velocity
    // is round-off, <= 1e-10 c epsilon (the chain's own: 9e-11 in the DEM core, where a
    // link's D − D0 is taken from positions of 1 m; 6e-12 at the band). With the edges
    // inside cells (the zone of
    // coupled_chain.prm, ending at 1.4 m: Gauss points on either side of a kink of the
    // weight, and a link at the mass floor past the outer edge) and with h = 2.5 d (the
    // DEs off the nodes), <= 3 % c epsilon (COUPLING §3: 0.8-1.4 % in 1D).
    const ChainLaw law = chain_law ();
    const double aligned = patch_test_error ("coupling_patch_aligned", law, 1.39, 1.36, 140, "4 diameters");
    const double mid_cell = patch_test_error ("coupling_patch_mid_cell", law, zone_end, 1.38, 140, "4 diameters");
    const double coarse = patch_test_error ("coupling_patch_coarse", law, zone_end, 1.38, 56, "8 diameters");
    std::cout << "coupling: uniform strain, spurious velocity " << aligned << " c epsilon (h = d, the band's edges "
              << "on planes of nodes), " << mid_cell << " (its edges inside cells), " << coarse
              << " (h = 2.5 d, W = 8 d)\n";
    EXPECT_LT (aligned, 1e-10);
    EXPECT_LT (mid_cell, 3e-2);
    EXPECT_LT (coarse, 3e-2);
  }

  /** Σ (x − c) × m̃ v + I ω over the DEs and Σ (x − c) × M̃ V over the nodes, about @p c. */
  spall::base::Vec3
  angular_momentum (const SceneRun &run, const spall::base::Vec3 &c)
  {
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    spall::base::Vec3 sum = run.scene->find_part<spall::fem::SolidPart> ().angular_momentum (c);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      sum += p.mass[i] * spall::base::cross (p.position[i] - c, p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
    return sum;
  }

  TEST (Coupling, RigidRotationKeepsItsAngularMomentum)
  {
    // A6, the rotation: the whole bar, DEs and solid, set spinning about its centre as
    // one rigid body. The constraint keeps each band DE on the FE field, x_k = Σ N X,
    // so its forces have no moment: Σ m̃ v and the angular momentum stay what they
    // were. The rotation is small, 1.6e-7 rad over the run: the solid's small-strain
    // elasticity is not rotation-invariant, and its moments grow as the angle squared
    // (5e-12 of the angular momentum at 1.6e-6 rad).
    const spall::base::Vec3 centre{0.3, 0.05, 0.05}, spin{2e-4, -1e-4, 1.5e-4};
    std::ostringstream motion;
    motion.precision (17);
    motion << spin.x << ", " << spin.y << ", " << spin.z;
    std::ostringstream about;
    about << centre.x << ", " << centre.y << ", " << centre.z;
    std::string text = with_entry (coupled_bar (), "Pressure", "0");
    text = with_block (text, "DEM", "  subsection Initial velocity\n    set Angular velocity = " + motion.str () +
                                      "\n    set Rotation centre = " + about.str () + "\n  end\n");
    text = with_block (text, "Solid", "  set Initial angular velocity = " + motion.str () +
                                        "\n  set Rotation centre = " + about.str () + "\n");
    SceneRun run ("coupling_rotation", text);
    const spall::base::Vec3 start = angular_momentum (run, centre), linear_start = momentum (run);
    run.run ();
    const spall::base::Vec3 end = angular_momentum (run, centre), linear_end = momentum (run);
    std::cout << "coupling: angular momentum " << spall::base::to_string (start) << " at the start, "
              << spall::base::to_string (end) << " after " << run.scene->integrator ().n_steps_done ()
              << " steps; linear " << spall::base::to_string (linear_start) << ", "
              << spall::base::to_string (linear_end) << "\n";
    std::cout << "coupling: angular momentum kept to " << spall::base::norm (end - start) / spall::base::norm (start)
              << " relative\n";
    EXPECT_LT (spall::base::norm (end - start), 1e-12 * spall::base::norm (start));
    // A rigid rotation about the centre of mass has no linear momentum: it stays round-off.
    EXPECT_LT (spall::base::norm (linear_end - linear_start), 1e-12 * spall::base::norm (start) / 0.3);
  }

  /** E = k_N / d of the simple cubic lattice (d = 12.5 mm) of scene @p text, from its median link. */
  double
  lattice_modulus (const std::string &name, const std::string &text)
  {
    SceneRun lattice (in_this_test (name), without_section (without_section (text, "Coupling"), "Solid"));
    std::vector<double> stiffness = lattice.scene->find_part<spall::dem::DemPart> ().links ().normal_stiffness;
    std::nth_element (stiffness.begin (), stiffness.begin () + stiffness.size () / 2, stiffness.end ());
    return stiffness[stiffness.size () / 2] / 0.0125;
  }

  TEST (Coupling, BarCarriesItsForceThroughTheBand)
  {
    // Item 4 of [coupling]: a bar bonded in the DEM zone, the band included, and welded
    // to the solid past it (coupled_tie.prm), in a prism pulled at its FE end. The solid
    // is the lattice's material (E = k_N / d, the median link's). The bar's force runs
    // on through the band: at its inner edge, in it and just past the zone within 2 % of
    // the far field's; there the bar takes its share of the composite section,
    // E_s A_s / (E_s A_s + E_c A_c) of the pull (within 5 %: a weld to a line of nodes
    // of 25 mm cells is softer than the section).
    std::string text = read_scene ("coupled_tie.prm");
    const double modulus = lattice_modulus ("coupling_tie_lattice", without_section (text, "Tie"));
    text = with_section_entry (text, "Solid", "Young's modulus", std::to_string (modulus));
    SceneRun run ("coupling_tie", text);
    run.run ();
    auto last = [&run] (const std::string &probe) { return run.column ("bars: bar force " + probe).back (); };
    const double core = last ("in the core"), inner = last ("at the band's inner edge"), band = last ("in the band"),
                 past = last ("past the band"), far = last ("in the far field");
    const double steel = 200e9 * M_PI * 0.008 * 0.008, concrete = modulus * (0.01 - M_PI * 0.008 * 0.008);
    const double share = 20000. * steel / (steel + concrete);
    std::cout << "coupling: bar force " << core << " N in the core, " << inner << " N at the band's inner edge, "
              << band << " N in the band, " << past << " N past it, " << far << " N in the far field (the welded "
              << "composite's share " << share << " N); across the band " << 100. * (inner / far - 1.) << " %, "
              << 100. * (band / far - 1.) << " %, " << 100. * (past / far - 1.) << " % of the far field's\n";
    for (const double through : {inner, band, past})
      EXPECT_NEAR (through / far, 1., 0.02);
    EXPECT_NEAR (far / share, 1., 0.05);
  }

  /** coupled_prism.prm with the solid of the lattice's modulus (returned in @p modulus). */
  std::string
  matched_prism (double &modulus)
  {
    const std::string text = read_scene ("coupled_prism.prm");
    modulus = lattice_modulus ("coupling_prism_lattice", text);
    return with_section_entry (text, "Solid", "Young's modulus", std::to_string (modulus));
  }

  TEST (Coupling, StaticPrismMatchesTheContinuum)
  {
    // A4: the prism of coupled_prism.prm, DEs in its held half and FE in the other,
    // pushed by 2 MPa on its far face, every part mass-damped to rest. Its end moves
    // as the continuum's, P L / E with L from the held DE layer (x = R) to the face,
    // within 2 % (the lattice is exactly E = k_N / d); the DEs' mean stress in the core
    // is the pressure within 1 %.
    double modulus = 0.;
    std::string text = with_block (matched_prism (modulus), "DEM",
                                   "  subsection Probe\n    set Name = core stress\n    set Region = box 0.1 -1 -1 0.2 1 1\n"
                                   "    set Quantity = stress\n    set Component = xx\n    set Volume = 0.001\n  end\n");
    SceneRun run ("coupling_static_prism", text);
    run.run ();
    const double end = run.column ("solid: end displacement").back (), stress = run.column ("dem: core stress").back ();
    const double continuum = -2e6 * (0.6 - 0.0062499) / modulus;
    std::cout << "coupling: static prism, end displacement " << end << " m against " << continuum << " m ("
              << 100. * (end / continuum - 1.) << " %), the DEs' stress in the core " << stress << " Pa\n";
    EXPECT_NEAR (end / continuum, 1., 0.02);
    EXPECT_NEAR (stress / -2e6, 1., 0.01);
  }

  /** The Gaussian velocity pulse of A7: @p sigma wide, its peak at 4 sigma, as a time table. */
  std::string
  gaussian_pulse (const double sigma)
  {
    std::ostringstream table;
    table.precision (17);
    table << "table ";
    const int n = 200;
    for (int i = 0; i <= n; ++i)
      {
        const double t = 8. * sigma * i / n, phase = (t - 4. * sigma) / sigma;
        table << t << ":" << std::exp (-0.5 * phase * phase) << ", ";
      }
    table << 8. * sigma * (1. + 1e-3) << ":0";
    return table.str ();
  }

  TEST (Coupling, PulseFromTheDemHalfPassesIntoTheSolid)
  {
    // A7: a Gaussian velocity pulse (sigma 15 us: most of its energy at wavelengths above
    // 10 d and 5 h) from the held end of the prism, undamped, through the band into the
    // solid. Against the same prism all DEs, the energy left in the DEM core once the
    // pulse has passed is <= 1 % of the incident; against it all FE, the peak velocity
    // in the far field within 3 %; the ledger closes within 0.5 %.
    double modulus = 0.;
    std::string text = with_entry (with_entry (matched_prism (modulus), "End time", "2.3e-4"), "Pressure", "0");
    text = with_entry (with_entry (text, "Mass damping", "0"), "Rayleigh alpha", "0");
    const std::string pulse = gaussian_pulse (1.5e-5);
    text = with_entry (with_entry (text, "Velocity", "1, 0, 0"), "Time function", pulse);
    SceneRun coupled ("coupling_prism_pulse", text);
    coupled.run ();
    SceneRun des ("coupling_prism_pulse_dem", with_entry (without_section (without_section (text, "Coupling"), "Solid"),
                                                          "Zone", "all"));
    des.run ();
    std::string all_fe = without_section (without_section (text, "Coupling"), "DEM");
    all_fe = with_block (all_fe, "Solid", "  subsection Imposed velocity\n    set Region = box -1 -1 -1 1e-6 1 1\n"
                                           "    set Velocity = 1, 0, 0\n    set Time function = " + pulse + "\n  end\n");
    SceneRun fe ("coupling_prism_pulse_fe", all_fe);
    fe.run ();
    const double incident = des.scene->integrator ().ledger ().external_work;
    const double x_core = 0.3 - 3. * 0.0062499 - 0.05;
    const double left = (energy_before (coupled.scene->find_part<spall::dem::DemPart> (), x_core) -
                         energy_before (des.scene->find_part<spall::dem::DemPart> (), x_core)) /
                        incident;
    auto peak = [] (const std::vector<double> &v) { return *std::max_element (v.begin (), v.end ()); };
    const double coupled_peak = peak (coupled.column ("solid: velocity in the far field")),
                 fe_peak = peak (fe.column ("solid: velocity in the far field"));
    const double balance = coupled.scene->integrator ().ledger ().balance_error (0.) / incident;
    std::cout << "coupling: pulse from the DEs, " << 100. * left << " % of the incident energy left in the DEM core, "
              << "far-field peak " << coupled_peak << " m/s against " << fe_peak << " m/s all FE ("
              << 100. * (coupled_peak / fe_peak - 1.) << " %), ledger error " << balance << "\n";
    EXPECT_LT (std::abs (left), 1e-2);
    EXPECT_NEAR (coupled_peak / fe_peak, 1., 0.03);
    EXPECT_LT (std::abs (balance), 5e-3);
  }

  /** The bar with weak cohesive links and a strong pulse: links break in the bands. */
  std::string
  breaking_bar (const std::string &warning, const std::string &stop)
  {
    std::string text = with_entry (coupled_bar (), "Pressure", "3e7");
    text = with_block (text, "DEM", "  subsection Cohesive law\n    set Tensile strength = 2e5\n    set Cohesion = 4e5\n  end\n");
    return with_block (text, "Coupling", "  set Band breakage warning = " + warning + "\n  set Band breakage stop = " +
                                             stop + "\n");
  }

  TEST (Coupling, BrokenLinksInTheBandWarnThenStop)
  {
    // A10: past the warning threshold the run goes on, warned; past the stop it ends
    // with a message that names the band and the entry.
    {
      SceneRun run ("coupling_band_warning", breaking_bar ("0.001", "1"));
      run.run ();
      const auto &coupling = run.scene->find_part<spall::coupling::DemFeCoupling> ();
      std::cout << "coupling: " << 100. * coupling.broken_fraction () << " % of the band's links broken\n";
      EXPECT_TRUE (coupling.warned ());
      EXPECT_GT (coupling.broken_fraction (), 0.001);
    }
    SceneRun run ("coupling_band_stop", breaking_bar ("0.001", "0.002"));
    try
      {
        run.run ();
        ADD_FAILURE () << "the run did not stop";
      }
    catch (const spall::base::UnstableRun &e)
      {
        const std::string message = e.what ();
        EXPECT_NE (message.find ("Band breakage stop"), std::string::npos) << message;
        EXPECT_NE (message.find ("subsection 'Coupling'"), std::string::npos) << message;
      }
  }
} // namespace
