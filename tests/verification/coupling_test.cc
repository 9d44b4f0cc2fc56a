// The DEM–FE coupling ([coupling], COUPLING.md §5) on a 1D-like bar: a DE chain whose
// second half overlaps a column of hexahedra of its own stiffness and mass
// (coupled_chain.prm), a pulse sent down the chain through the band.
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/coupling/dem_fe_coupling.h>
#include <spall/dem/dem_part.h>
#include <spall/fem/solid_part.h>

#include <gtest/gtest.h>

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

  /** The chain's link stiffness and DE mass, and the long-wave speed d sqrt(k / m). */
  struct ChainLaw
  {
    double k, m, c;
  };

  ChainLaw
  chain_law ()
  {
    SceneRun run ("coupling_law", without_section (aligned_chain ("coupling_law", zone_end), "Coupling"));
    const auto &dem = run.scene->find_part<spall::dem::DemPart> ();
    const double k = dem.links ().normal_stiffness[0], m = dem.store ().mass[1];
    return {k, m, d * std::sqrt (k / m)};
  }

  /**
   * The chain of run @p name, on the planes of nodes (@p aligned) or at the cells' centres
   * (the lattice), with the solid made of the chain's material.
   */
  std::string
  matched_scene (const std::string &name, const ChainLaw &law, const bool aligned)
  {
    std::string text = aligned ? aligned_chain (name, zone_end) : read_scene ("coupled_chain.prm");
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
              const std::string &multipliers = "exact", const bool aligned = true)
  {
    const double period = wavelength / law.c;
    // The pulse's tail a little past the band, its reflection still in the DE zone.
    const double end = 6.2 * period + zone_end / law.c;
    const std::string name = "coupling_pulse_" + std::to_string (int (wavelength / d + 0.5)) + weights + multipliers +
                             (aligned ? "" : "_centred");
    std::string text = with_entry (matched_scene (name, law, aligned), "End time", std::to_string (end));
    text = with_entry (text, "Time function", pulse_table (law, wavelength));
    text = with_block (text, "Coupling", "  set Weights = " + weights + "\n  set Multipliers = " + multipliers + "\n");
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
    // ones less. With the DEs at the cells' centres, each tied to two planes of nodes,
    // the lumped multipliers lose energy and the ledger books the loss as the coupling's
    // (on the planes of nodes lumping is exact: a DE moves one plane).
    const ChainLaw law = chain_law ();
    const Crossing linear = cross_band (law, 10. * d), constant = cross_band (law, 10. * d, "constant"),
                   cubic = cross_band (law, 10. * d, "cubic");
    const Crossing exact = cross_band (law, 10. * d, "linear", "exact", false),
                   lumped = cross_band (law, 10. * d, "linear", "lumped", false);
    std::cout << "coupling: lambda = 10 d: reflected " << 100. * linear.reflected << " % (linear), "
              << 100. * cubic.reflected << " % (cubic), " << 100. * constant.reflected
              << " % (constant); DEs at the cells' centres: exact " << 100. * exact.reflected << " % reflected, "
              << 100. * exact.coupling_loss << " % dissipated; lumped " << 100. * lumped.reflected
              << " % reflected, " << 100. * lumped.coupling_loss << " % dissipated, ledger error "
              << lumped.balance << "\n";
    EXPECT_GT (constant.reflected, 100. * linear.reflected);
    EXPECT_LT (cubic.reflected, linear.reflected);
    EXPECT_LT (std::abs (exact.reflected), 1e-3);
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
