#pragma once

#include <spall/base/vec3.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/zone_packing.h>
#include <spall/io/history_writer.h>

#include <ostream>
#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::calibration
{
  /**
   * A virtual laboratory specimen: a box of spall's dense packing (MODEL §2) bonded
   * with the linear elastic link law, loaded slowly enough to be quasi-static. The
   * virtual tests (prism_compression.h, cube_shear.h) write it as an ordinary scene,
   * kept beside their results so that any point of a calibration can be rerun by hand.
   */
  struct Specimen
  {
    base::Vec3 size{0.04, 0.04, 0.08};
    /** Mean radius, R_max / R_min, packing target and seed (DEM/Packing). */
    double radius = 0.002, radius_ratio = 3., target_compactness = 0.62;
    unsigned int seed = 1;
    double density = 2400.;
    /** E, nu and the micro-macro constants that set the link stiffnesses. */
    dem::MicroMacro law{35e9, 0.2};
    double time_step_factor = 0.3;
    /** Loading time in transits of a compression wave along the longest side. */
    double loading_transits = 30.;
    /** Friction angle [deg] of the contacts between DEs; negative: no contacts. */
    double contact_friction_angle = -1.;
    /** Exponent of DEM/Surface stiffness correction (0: none). */
    double surface_correction = 0.;

    /**
     * Declares, in the current subsection, the entries that describe a specimen: the
     * target E and nu, density, prism size, layers, radius ratio, compactness, seed and
     * time step factor.
     */
    static void declare_parameters (dealii::ParameterHandler &prm);
    /**
     * Reads them; returns the layers across the smallest side, which set the mean radius
     * (that side / (5 layers)).
     */
    unsigned int parse_parameters (dealii::ParameterHandler &prm);

    /** Longest side / sqrt(E / rho): the time a wave takes to cross the specimen. */
    double transit_time () const;
    double loading_time () const { return loading_transits * transit_time (); }

    /**
     * The scene text from `subsection Simulation` to the packing inside `subsection
     * DEM`, which it leaves open: the dense packing, or @p packing_file (relative to
     * the scene) when not empty. Interaction coefficient and compactness are 'auto',
     * contacts as contact_friction_angle says.
     */
    std::string scene_head (double end_time, const std::string &packing_file) const;

    /**
     * Packs the specimen once with `spall pack` into DIRECTORY/FILE, which the tests
     * then read (`scene_head (t, FILE)`); the pack report goes to @p log.
     */
    dem::ZonePacking pack (const std::string &directory, const std::string &file, std::ostream &log) const;
  };

  /** Closes the `subsection DEM` of scene_head() and sets the history interval [s]: the end of a generated scene. */
  std::string scene_tail (double history_interval);

  /** A box region as scene text. */
  std::string box_region (const base::Vec3 &lower, const base::Vec3 &upper);

  /** A probe subsection `Probe N` as scene text (@p volume: for a stress, if positive). */
  std::string probe_text (unsigned int number, const std::string &name, const std::string &region,
                          const std::string &quantity, const std::string &component, double volume = 0.);

  /**
   * A strain gauge band as scene text: probes `NAME u`, the mean displacement along
   * @p displacement, and `NAME x`, the mean position along @p across (the direction
   * in which two bands are apart), of the DEs of @p region, numbered from @p number on
   * (which it advances).
   */
  std::string gauge_band (unsigned int &number, const std::string &name, const std::string &region,
                          const std::string &displacement, const std::string &across);

  /**
   * Strain between two gauge bands at row @p row of a history: the difference of their
   * mean displacements over the difference of their initial mean positions.
   */
  double gauge_strain (const io::History &history, const std::string &low, const std::string &high,
                       std::size_t row);

  /** What running a generated scene gives: its history and wall time. */
  struct GeneratedRun
  {
    io::History history;
    double wall_time = 0.;
  };

  /**
   * Writes @p text to DIRECTORY/NAME.prm, runs it with its output in DIRECTORY/NAME
   * and its log in DIRECTORY/NAME/log.txt, and reads the history back.
   */
  GeneratedRun run_generated_scene (const std::string &text, const std::string &directory,
                                    const std::string &name);
} // namespace spall::calibration
