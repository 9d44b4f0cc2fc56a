#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/calibration/elastic_calibration.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace spall::calibration
{
  using base::exact_text;

  namespace
  {
    /** The link law of a sweep run: NETGEN constants, nu chosen so that K_S / K_N = r. */
    dem::MicroMacro
    sweep_law (const double youngs_modulus, const double r)
    {
      dem::MicroMacro law = dem::MicroMacro::netgen (youngs_modulus, 0.);
      law.poisson_ratio = model_poisson_ratio (law.alpha, r);
      return law;
    }

    /** e = E D0 / (S K_N), with K_N = E_in S / D0 (alpha + r) / (beta + gamma r). */
    double
    reduced_modulus (const dem::MicroMacro &law, const double measured_modulus)
    {
      const double r = law.stiffness_ratio ();
      return measured_modulus / law.youngs_modulus * (law.beta + law.gamma * r) / (law.alpha + r);
    }

    std::string
    describe (const CompressionResult &c)
    {
      std::ostringstream s;
      s << "E = " << std::setprecision (4) << c.youngs_modulus * 1e-9 << " GPa, nu = " << c.poisson_ratio
        << " (half load: " << std::abs (c.youngs_modulus_half / c.youngs_modulus - 1.) * 100.
        << " % on E), " << std::setprecision (3) << c.wall_time << " s";
      return s.str ();
    }

    dem::MicroMacro
    law_of (const Specimen &target, const MicroMacroFit &fit)
    {
      dem::MicroMacro law = target.law;
      law.alpha = fit.alpha, law.beta = fit.beta, law.gamma = fit.gamma;
      return law;
    }
  } // namespace

  void
  ElasticCalibrationSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Elastic calibration");
    Specimen::declare_parameters (prm);
    base::declare_string (prm, "Stiffness ratios", "0, 0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1",
                          "[-] The ratios r = K_S / K_N of the sweep, each in [0, 1], three or more.");
    base::declare_double (prm, "Axial strain", 2e-4, 1e-7, 1e-2, "-", "Nominal strain of each compression.");
    base::declare_double (prm, "Loading transits", 30., 2., 1e4, "-",
                          "Loading time in wave transits along the prism (quasi-static when "
                          "the modulus at half load agrees with the one at full load).");
    prm.leave_subsection ();
  }

  void
  ElasticCalibrationSettings::parse_parameters (dealii::ParameterHandler &prm, const std::string &where)
  {
    prm.enter_subsection ("Elastic calibration");
    layers = specimen.parse_parameters (prm);
    stiffness_ratios.clear ();
    for (const std::string &item : dealii::Utilities::split_string_list (prm.get ("Stiffness ratios"), ','))
      {
        double r = 0.;
        base::check_input (base::read_number (item, r) && r >= 0. && r <= 1.,
                           where + ", entry 'Stiffness ratios': '" + item + "' is not a number in [0, 1]");
        stiffness_ratios.push_back (r);
      }
    base::check_input (stiffness_ratios.size () >= 3,
                       where + ", entry 'Stiffness ratios': give three ratios or more");
    axial_strain = prm.get_double ("Axial strain");
    specimen.loading_transits = prm.get_double ("Loading transits");
    prm.leave_subsection ();
  }

  ElasticCalibration
  calibrate_elastic (const ElasticCalibrationSettings &settings, const std::string &directory,
                     std::ostream &log)
  {
    const auto start = std::chrono::steady_clock::now ();
    const std::string runs = directory + "/runs";
    std::filesystem::create_directories (runs);
    ElasticCalibration result;
    const dem::ZonePacking packing = settings.specimen.pack (runs, "prism.pack", log);
    result.n_des = packing.spheres.size ();
    result.lambda = packing.report ? packing.report->lambda : 0.;
    result.compactness = packing.report ? packing.report->compactness : 0.;

    Specimen specimen = settings.specimen;
    std::vector<ElasticSample> samples;
    for (const double r : settings.stiffness_ratios)
      {
        specimen.law = sweep_law (settings.specimen.law.youngs_modulus, r);
        SweepPoint point;
        point.stiffness_ratio = r;
        point.compression = compress_prism (specimen, "prism.pack", runs, "r_" + exact_text (r), settings.axial_strain);
        point.sample = {r, reduced_modulus (specimen.law, point.compression.youngs_modulus),
                        point.compression.poisson_ratio};
        samples.push_back (point.sample);
        result.sweep.push_back (point);
        log << "r = " << r << ": " << describe (point.compression) << "\n";
      }
    result.fit = fit_micro_macro (samples);
    log << "fit: alpha = " << result.fit.alpha << ", beta = " << result.fit.beta
        << ", gamma = " << result.fit.gamma << " (rms misfit: nu " << result.fit.rms_poisson
        << ", E " << result.fit.rms_modulus * 100. << " %)\n";
    const double nu = settings.specimen.law.poisson_ratio;
    base::check_input (nu * result.fit.alpha <= 1.,
                       "the target Poisson's ratio " + exact_text (nu) + " exceeds 1/alpha = " +
                         exact_text (1. / result.fit.alpha) + " of these packings");

    specimen.law = law_of (settings.specimen, result.fit);
    result.check = compress_prism (specimen, "prism.pack", runs, "check", settings.axial_strain);
    result.scale = result.check.youngs_modulus / settings.specimen.law.youngs_modulus;
    log << "check at the target: " << describe (result.check) << "; beta and gamma scaled by "
        << result.scale << "\n";
    result.constants = result.fit;
    result.constants.beta *= result.scale;
    result.constants.gamma *= result.scale;

    specimen.law = law_of (settings.specimen, result.constants);
    result.verification = compress_prism (specimen, "prism.pack", runs, "verification", settings.axial_strain);
    log << "verification: " << describe (result.verification) << "\n";
    result.wall_time = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    return result;
  }

  namespace
  {
    void
    add_compression (io::JsonObject &json, const CompressionResult &c)
    {
      json.set ("E", c.youngs_modulus);
      json.set ("nu", c.poisson_ratio);
      json.set ("E at half load", c.youngs_modulus_half);
      json.set ("nu at half load", c.poisson_ratio_half);
      json.set ("axial strain", c.axial_strain);
      json.set ("wall time", c.wall_time);
    }

    std::string
    calibration_prm (const ElasticCalibrationSettings &s, const ElasticCalibration &c)
    {
      const Specimen &p = s.specimen;
      const double e = c.verification.youngs_modulus / p.law.youngs_modulus - 1.;
      const double n = c.verification.poisson_ratio / p.law.poisson_ratio - 1.;
      std::ostringstream t;
      t << "# Micro-macro constants of spall's dense packings";
      if (p.surface_correction > 0.)
        t << " with the surface stiffness correction\n# p = " << p.surface_correction << " (doc/packing.md),";
      t << " by `spall calibrate elastic`\n"
        << "# (MODEL 2.2). Identified on a " << s.layers << "-layer prism " << p.size.x << " x "
        << p.size.y << " x " << p.size.z << " m, " << c.n_des << " DEs\n"
        << "# (mean radius " << exact_text (p.radius) << " m, R_max/R_min " << p.radius_ratio << ", seed "
        << p.seed << ", lambda " << c.lambda << ", compactness " << c.compactness << ").\n"
        << "# Verification at E = " << p.law.youngs_modulus << " Pa, nu = " << p.law.poisson_ratio
        << ": error on E " << e * 100. << " %, on nu " << n * 100. << " %.\n"
        << "# Use it in a scene with the line:  include calibration.prm\n"
        << "subsection Concrete\n"
        << "  set Micro-macro alpha = " << exact_text (c.constants.alpha) << "\n"
        << "  set Micro-macro beta  = " << exact_text (c.constants.beta) << "\n"
        << "  set Micro-macro gamma = " << exact_text (c.constants.gamma) << "\n"
        << "end\n";
      if (p.surface_correction > 0.)
        t << "subsection DEM\n"
          << "  set Surface stiffness correction = " << p.surface_correction << "\n"
          << "end\n";
      return t.str ();
    }

    /** E/E0 normalised by its value at r = 1 (thesis eq. 2.8), for the plot. */
    std::string
    curves_csv (const MicroMacroFit &fit)
    {
      std::ostringstream t;
      t << "r,E_over_E0,nu\n";
      const double e1 = model_reduced_modulus (fit, 1.);
      for (int k = 0; k <= 100; ++k)
        {
          const double r = 0.01 * k;
          t << r << "," << model_reduced_modulus (fit, r) / e1 << "," << model_poisson_ratio (fit.alpha, r) << "\n";
        }
      return t.str ();
    }
  } // namespace

  void
  write_calibration (const ElasticCalibrationSettings &settings, const ElasticCalibration &c,
                     const std::string &directory)
  {
    io::write_file_atomically (directory + "/calibration.prm", calibration_prm (settings, c));
    io::write_file_atomically (directory + "/curves.csv", curves_csv (c.fit));

    std::ostringstream sweep;
    sweep << "r,E,nu,reduced_modulus,E_over_E0,E_half_load\n";
    double e1 = 0.;
    for (const auto &p : c.sweep)
      if (p.stiffness_ratio == 1.)
        e1 = p.sample.reduced_modulus;
    if (e1 == 0.)
      e1 = model_reduced_modulus (c.fit, 1.);
    for (const auto &p : c.sweep)
      sweep << exact_text (p.stiffness_ratio) << "," << exact_text (p.compression.youngs_modulus) << ","
            << exact_text (p.compression.poisson_ratio) << "," << exact_text (p.sample.reduced_modulus) << ","
            << exact_text (p.sample.reduced_modulus / e1) << "," << exact_text (p.compression.youngs_modulus_half)
            << "\n";
    io::write_file_atomically (directory + "/sweep.csv", sweep.str ());

    io::JsonObject json;
    const Specimen &s = settings.specimen;
    io::JsonObject &prism = json.child ("prism");
    prism.set ("size x", s.size.x), prism.set ("size y", s.size.y), prism.set ("size z", s.size.z);
    prism.set ("layers", static_cast<double> (settings.layers));
    prism.set ("mean radius", s.radius);
    prism.set ("radius ratio", s.radius_ratio);
    prism.set ("seed", static_cast<double> (s.seed));
    prism.set ("DEs", static_cast<double> (c.n_des));
    prism.set ("lambda", c.lambda);
    prism.set ("compactness", c.compactness);
    io::JsonObject &target = json.child ("target");
    target.set ("E", s.law.youngs_modulus);
    target.set ("nu", s.law.poisson_ratio);
    io::JsonObject &fit = json.child ("fit");
    fit.set ("alpha", c.fit.alpha), fit.set ("beta", c.fit.beta), fit.set ("gamma", c.fit.gamma);
    fit.set ("rms misfit nu", c.fit.rms_poisson);
    fit.set ("rms relative misfit E", c.fit.rms_modulus);
    io::JsonObject &constants = json.child ("constants");
    constants.set ("alpha", c.constants.alpha), constants.set ("beta", c.constants.beta);
    constants.set ("gamma", c.constants.gamma), constants.set ("scale on E", c.scale);
    add_compression (json.child ("check"), c.check);
    add_compression (json.child ("verification"), c.verification);
    json.child ("verification").set ("relative error E", c.verification.youngs_modulus / s.law.youngs_modulus - 1.);
    json.child ("verification").set ("relative error nu", c.verification.poisson_ratio / s.law.poisson_ratio - 1.);
    io::JsonObject &points = json.child ("sweep");
    for (const auto &p : c.sweep)
      {
        io::JsonObject &point = points.child ("r = " + exact_text (p.stiffness_ratio));
        add_compression (point, p.compression);
        point.set ("reduced modulus", p.sample.reduced_modulus);
      }
    json.set ("wall time", c.wall_time);
    io::write_file_atomically (directory + "/calibration.json", json.to_string () + "\n");
  }
} // namespace spall::calibration
