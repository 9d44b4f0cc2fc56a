#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/calibration/fracture_calibration.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace spall::calibration
{
  using base::exact_text;

  namespace
  {
    /**
     * Solves f(x) = target for x > 0 when f is roughly a power of x: Newton steps on
     * ln f(ln x), the exponent from the last two points (1 for the first step), kept
     * in [0.2, 3] so that noise cannot throw the iteration far.
     */
    class LogSecant
    {
    public:
      double
      next (const double x, const double f, const double target)
      {
        if (previous_x > 0. && std::abs (std::log (x / previous_x)) > 1e-6)
          exponent = std::clamp (std::log (f / previous_f) / std::log (x / previous_x), 0.2, 3.);
        previous_x = x, previous_f = f;
        return x * std::pow (target / f, 1. / exponent);
      }

    private:
      double previous_x = 0., previous_f = 0., exponent = 1.;
    };

    double
    misfit (const double measured, const double target)
    {
      return measured / target - 1.;
    }

    std::string
    describe (const FractureIteration &it, const double fracture_energy)
    {
      std::ostringstream s;
      s << std::setprecision (4) << "T = " << it.law.tensile_strength * 1e-6
        << " MPa, C0 = " << it.law.cohesion * 1e-6 << " MPa, zeta = " << it.law.softening
        << ": f_t = " << it.tension.peak_stress * 1e-6 << " MPa, f_c = " << it.compression.peak_stress * 1e-6
        << " MPa";
      if (fracture_energy > 0.)
        s << ", G_F = " << it.tension.dissipated_per_area << " J/m^2";
      s << " (" << std::setprecision (3) << it.tension.wall_time + it.compression.wall_time << " s)";
      return s.str ();
    }
  } // namespace

  void
  FractureCalibrationSettings::declare_parameters (dealii::ParameterHandler &prm)
  {
    prm.enter_subsection ("Fracture calibration");
    Specimen::declare_parameters (prm);
    const dem::MicroMacro defaults;
    base::declare_double (prm, "Micro-macro alpha", defaults.alpha, 1e-3, 1e3, "-",
                          "Of the packings (spall calibrate elastic).");
    base::declare_double (prm, "Micro-macro beta", defaults.beta, 1e-3, 1e3, "-", "");
    base::declare_double (prm, "Micro-macro gamma", defaults.gamma, 1e-3, 1e3, "-", "");
    base::declare_double (prm, "Target tensile strength", 3.5e6, 1e3, 1e9, "Pa", "f_t of the direct tension.");
    base::declare_double (prm, "Target compressive strength", 35e6, 1e3, 1e10, "Pa",
                          "f_c of the uniaxial compression.");
    base::declare_double (prm, "Target fracture energy", 0., 0., 1e6, "J/m^2",
                          "G_F: energy dissipated by the direct tension per unit section; 0: "
                          "keep the softening coefficient as given.");
    base::declare_double (prm, "Internal friction angle", 15., 0., 80., "deg", "phi_i (little influence, MODEL 2.3).");
    base::declare_double (prm, "Contact friction angle", 15., 0., 89., "deg", "phi_c.");
    base::declare_double (prm, "Softening coefficient", 10., 1e-3, 1e3, "-",
                          "zeta, or its starting value when a fracture energy is a target.");
    base::declare_double (prm, "Tension strain rate", 0.6, 1e-3, 1e3, "1/s",
                          "Nominal strain rate of the direct tension (quasi-static by the "
                          "rate study of doc/fracture.md).");
    base::declare_double (prm, "Compression strain rate", 2., 1e-3, 1e3, "1/s",
                          "Nominal strain rate of the uniaxial compression.");
    base::declare_double (prm, "Tension final strain", 6., 1.5, 100., "f_t/E",
                          "End of the tension, in multiples of the elastic strain at f_t.");
    base::declare_double (prm, "Compression final strain", 2.5, 1.2, 100., "f_c/E",
                          "End of the compression, in multiples of the elastic strain at f_c.");
    base::declare_double (prm, "Tolerance", 0.03, 1e-4, 0.5, "-", "Largest relative misfit accepted.");
    base::declare_integer (prm, "Maximum iterations", 8, 1, 100, "Pairs of tests at most.");
    prm.leave_subsection ();
  }

  void
  FractureCalibrationSettings::parse_parameters (dealii::ParameterHandler &prm, const std::string &where)
  {
    prm.enter_subsection ("Fracture calibration");
    layers = specimen.parse_parameters (prm);
    specimen.law.alpha = prm.get_double ("Micro-macro alpha");
    specimen.law.beta = prm.get_double ("Micro-macro beta");
    specimen.law.gamma = prm.get_double ("Micro-macro gamma");
    base::check_input (specimen.law.poisson_ratio * specimen.law.alpha <= 1.,
                       where + ": Poisson's ratio exceeds 1 / Micro-macro alpha, the largest the "
                               "bonded-sphere model can represent (MODEL 2.2)");
    specimen.contact_friction_angle = prm.get_double ("Contact friction angle");
    tensile_strength = prm.get_double ("Target tensile strength");
    compressive_strength = prm.get_double ("Target compressive strength");
    base::check_input (compressive_strength > tensile_strength,
                       where + ": 'Target compressive strength' must exceed 'Target tensile strength'");
    fracture_energy = prm.get_double ("Target fracture energy");
    internal_friction_angle = prm.get_double ("Internal friction angle");
    softening = prm.get_double ("Softening coefficient");
    const double e = specimen.law.youngs_modulus;
    tension = {Loading::tension, prm.get_double ("Tension strain rate"),
               prm.get_double ("Tension final strain") * tensile_strength / e, 5.};
    compression = {Loading::compression, prm.get_double ("Compression strain rate"),
                   prm.get_double ("Compression final strain") * compressive_strength / e, 5.};
    tolerance = prm.get_double ("Tolerance");
    max_iterations = static_cast<unsigned int> (prm.get_integer ("Maximum iterations"));
    prm.leave_subsection ();
  }

  FractureCalibration
  calibrate_fracture (const FractureCalibrationSettings &settings, const std::string &directory, std::ostream &log)
  {
    const auto start = std::chrono::steady_clock::now ();
    const std::string runs = directory + "/runs";
    std::filesystem::create_directories (runs);
    FractureCalibration result;
    result.n_des = settings.specimen.pack (runs, "prism.pack", log).spheres.size ();

    // Start from the thesis's ratios: f_t / T about 1.3, C0 / T about 2 (MODEL 2.3 table).
    dem::CohesiveStrength law;
    law.tensile_strength = settings.tensile_strength / 1.3;
    law.cohesion = 2. * law.tensile_strength;
    law.tan_friction = std::tan (settings.internal_friction_angle * M_PI / 180.);
    law.softening = settings.softening;
    LogSecant on_tension, on_compression;
    for (unsigned int n = 1; n <= settings.max_iterations; ++n)
      {
        FractureIteration it;
        it.law = law;
        const std::string tag = std::to_string (n);
        it.tension = load_prism_to_failure (settings.specimen, law, settings.tension, "prism.pack", runs, "tension_" + tag);
        it.compression = load_prism_to_failure (settings.specimen, law, settings.compression, "prism.pack", runs,
                                                "compression_" + tag);
        result.iterations.push_back (it);
        log << "iteration " << n << ": " << describe (it, settings.fracture_energy) << "\n";
        const double f_t = it.tension.peak_stress, f_c = it.compression.peak_stress, g_f = it.tension.dissipated_per_area;
        base::check_input (f_t > 0. && f_c > 0., "the virtual tests measured no strength (f_t = " + exact_text (f_t) +
                                                   " Pa, f_c = " + exact_text (f_c) + " Pa)");
        result.law = law;
        const bool energy_met = settings.fracture_energy <= 0. ||
                                std::abs (misfit (g_f, settings.fracture_energy)) <= settings.tolerance;
        if (std::abs (misfit (f_t, settings.tensile_strength)) <= settings.tolerance &&
            std::abs (misfit (f_c, settings.compressive_strength)) <= settings.tolerance && energy_met)
          {
            result.converged = true;
            break;
          }
        const double t_old = law.tensile_strength;
        law.tensile_strength = on_tension.next (t_old, f_t, settings.tensile_strength);
        const double q = on_compression.next (law.cohesion / t_old, f_c / t_old,
                                              settings.compressive_strength / law.tensile_strength);
        law.cohesion = q * law.tensile_strength;
        if (settings.fracture_energy > 0.)
          law.softening = std::max (0.1, (1. + law.softening) * settings.fracture_energy / g_f *
                                             std::pow (t_old / law.tensile_strength, 2) - 1.);
      }
    result.wall_time = std::chrono::duration<double> (std::chrono::steady_clock::now () - start).count ();
    return result;
  }

  namespace
  {
    std::string
    fracture_prm (const FractureCalibrationSettings &s, const FractureCalibration &c)
    {
      const FractureIteration &it = c.last ();
      std::ostringstream t;
      t << "# Cohesive law by `spall calibrate fracture` (MODEL 2.3), for E = " << s.specimen.law.youngs_modulus
        << " Pa, nu = " << s.specimen.law.poisson_ratio << "\n# and micro-macro constants " << s.specimen.law.alpha
        << ", " << s.specimen.law.beta << ", " << s.specimen.law.gamma << ", on a " << s.layers << "-layer prism of "
        << c.n_des << " DEs (mean radius " << exact_text (s.specimen.radius) << " m).\n"
        << "# Measured: f_t = " << it.tension.peak_stress << " Pa (target " << s.tensile_strength
        << "), f_c = " << it.compression.peak_stress << " Pa (target " << s.compressive_strength << "), G_F = "
        << it.tension.dissipated_per_area << " J/m^2" << (c.converged ? "" : "; NOT CONVERGED") << ".\n"
        << "# The reference radius rescales zeta to other resolutions (eq. 2.12). Use it with:  include fracture.prm\n"
        << "subsection DEM\n"
        << "  set Contact friction angle = " << exact_text (s.specimen.contact_friction_angle) << "\n";
      std::string law = cohesive_law_text (c.law);
      law.insert (law.rfind ("  end\n"), "    set Reference radius        = " + exact_text (s.specimen.radius) + "\n");
      t << law << "end\n";
      return t.str ();
    }

    std::string
    curve_csv (const FailureCurve &curve)
    {
      std::ostringstream t;
      t << "strain,stress\n";
      for (std::size_t k = 0; k < curve.strain.size (); ++k)
        t << exact_text (curve.strain[k]) << "," << exact_text (curve.stress[k]) << "\n";
      return t.str ();
    }

    void
    add_law (io::JsonObject &json, const dem::CohesiveStrength &law)
    {
      json.set ("T", law.tensile_strength);
      json.set ("C0", law.cohesion);
      json.set ("phi_i", std::atan (law.tan_friction) * 180. / M_PI);
      json.set ("zeta", law.softening);
    }
  } // namespace

  void
  write_fracture_calibration (const FractureCalibrationSettings &s, const FractureCalibration &c,
                              const std::string &directory)
  {
    io::write_file_atomically (directory + "/fracture.prm", fracture_prm (s, c));
    io::write_file_atomically (directory + "/tension.csv", curve_csv (c.last ().tension));
    io::write_file_atomically (directory + "/compression.csv", curve_csv (c.last ().compression));
    std::ostringstream rows;
    rows << "iteration,T,C0,zeta,f_t,f_c,G_F,wall_time\n";
    for (std::size_t n = 0; n < c.iterations.size (); ++n)
      {
        const FractureIteration &it = c.iterations[n];
        rows << n + 1 << "," << exact_text (it.law.tensile_strength) << "," << exact_text (it.law.cohesion) << ","
             << exact_text (it.law.softening) << "," << exact_text (it.tension.peak_stress) << ","
             << exact_text (it.compression.peak_stress) << "," << exact_text (it.tension.dissipated_per_area) << ","
             << exact_text (it.tension.wall_time + it.compression.wall_time) << "\n";
      }
    io::write_file_atomically (directory + "/iterations.csv", rows.str ());

    io::JsonObject json;
    io::JsonObject &target = json.child ("target");
    target.set ("f_t", s.tensile_strength);
    target.set ("f_c", s.compressive_strength);
    target.set ("G_F", s.fracture_energy);
    target.set ("E", s.specimen.law.youngs_modulus);
    target.set ("nu", s.specimen.law.poisson_ratio);
    io::JsonObject &prism = json.child ("prism");
    prism.set ("DEs", static_cast<double> (c.n_des));
    prism.set ("mean radius", s.specimen.radius);
    prism.set ("layers", static_cast<double> (s.layers));
    add_law (json.child ("law"), c.law);
    json.child ("law").set ("phi_c", s.specimen.contact_friction_angle);
    io::JsonObject &measured = json.child ("measured");
    measured.set ("f_t", c.last ().tension.peak_stress);
    measured.set ("f_c", c.last ().compression.peak_stress);
    measured.set ("G_F", c.last ().tension.dissipated_per_area);
    measured.set ("tension residual stress ratio", c.last ().tension.residual_ratio ());
    measured.set ("compression residual stress ratio", c.last ().compression.residual_ratio ());
    json.set ("converged", c.converged);
    json.set ("iterations", static_cast<double> (c.iterations.size ()));
    json.set ("wall time", c.wall_time);
    io::write_file_atomically (directory + "/fracture.json", json.to_string () + "\n");
  }
} // namespace spall::calibration
