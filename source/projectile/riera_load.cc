#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/projectile/riera_load.h>

#include <algorithm>
#include <cmath>
#include <ostream>

namespace spall::projectile
{
  namespace
  {
    struct MissileSettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_string (prm, "Footprint", "all",
                              "The DEs that take the load: those in this region (" + mesh::Region::syntax () +
                                "), the missile's section on the target's face.");
        base::declare_vec3 (prm, "Direction", {0., 0., -1.}, -1e4, 1e4, "-", "The missile's direction of travel.");
        base::declare_double (prm, "Initial velocity", 100., 0., 1e4, "m/s", "Its speed at t = 0, along Direction.");
        base::declare_string (prm, "Mass per length", "0:10, 1:10",
                              "mu(x) [kg/m] against the length x [m] from the nose, 'x0:mu0, x1:mu1, ...' "
                              "from x0 = 0, piecewise linear; its last x is the missile's length.");
        base::declare_string (prm, "Crushing force", "0:0",
                              "P_c(x) [N] against the crushed length x [m], 'x0:P0, x1:P1, ...', piecewise "
                              "linear, constant past its ends.");
        base::declare_double (prm, "Alpha", 1., 0., 2., "-",
                              "The share of the crushed mass's momentum the target takes (Riera's alpha).");
      }
    };

    /** A table 'x0:v0, x1:v1, ...' of entry @p entry, read as a piecewise linear function of x. */
    base::TimeFunction
    read_table (dealii::ParameterHandler &prm, const std::string &entry, const std::string &where)
    {
      const std::string text = prm.get (entry);
      const std::string at = where + ", entry '" + entry + "'";
      base::check_input (text.find (':') != std::string::npos,
                         at + ": '" + text + "' is not a table 'x0:v0, x1:v1, ...' (lengths in m, increasing)");
      return base::TimeFunction::parse ("table " + text, at);
    }

    /** The last abscissa of a table text 'x0:v0, ..., xn:vn'. */
    double
    last_abscissa (const std::string &text)
    {
      const auto colon = text.rfind (':'), comma = text.rfind (',', colon);
      double x = 0.;
      base::read_number (text.substr (comma == std::string::npos ? 0 : comma + 1,
                                      colon - (comma == std::string::npos ? 0 : comma + 1)),
                         x);
      return x;
    }

    /** P_c / M_u of the uncrushed part once @p x is crushed. */
    double
    deceleration_at (const RieraMissile &missile, const double x)
    {
      return missile.crushing_force.value (x) / missile.uncrushed_mass (x);
    }
  } // namespace

  void
  RieraLoad::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<MissileSettings> (prm, contents, "", "Riera load");
  }

  RieraLoad::RieraLoad (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                        const mesh::HostMesh &mesh, time::PointPart &target, const std::string &scene_file)
    : target (target), seen_layout (target.layout ())
  {
    base::for_each_instance (prm, contents, "", "Riera load", scene_file, [&] (const std::string &name, const std::string &where) {
      RieraMissile m;
      m.name = name;
      footprints.emplace_back (mesh::Region::parse (prm.get ("Footprint"), where + ", entry 'Footprint'", mesh));
      const Vec3 direction = base::get_vec3 (prm, "Direction");
      base::check_input (norm (direction) > 0., where + ", entry 'Direction': the direction must not be zero");
      m.direction = (1. / norm (direction)) * direction;
      m.initial_velocity = prm.get_double ("Initial velocity");
      base::check_input (m.initial_velocity > 0., where + ", entry 'Initial velocity': the missile must move (> 0 m/s)");
      m.mass_per_length = read_table (prm, "Mass per length", where);
      m.crushing_force = read_table (prm, "Crushing force", where);
      m.length = last_abscissa (prm.get ("Mass per length"));
      base::check_input (m.length > 0. && std::abs (m.mass_per_length.integral (0.)) == 0.,
                         where + ", entry 'Mass per length': the table must start at x = 0 and end at the "
                                 "missile's length > 0 (got '" + prm.get ("Mass per length") + "')");
      m.mass = m.mass_per_length.integral (m.length);
      base::check_input (m.mass > 0., where + ", entry 'Mass per length': the missile has no mass");
      m.alpha = prm.get_double ("Alpha");
      missiles.push_back (m);
      State s;
      s.velocity = m.initial_velocity;
      states.push_back (s);
    });
    for (std::size_t m = 0; m < missiles.size (); ++m)
      {
        footprints[m].find (target);
        base::check_input (footprints[m].size () > 0., scene_file + ", subsection '" + missiles[m].name +
                                                         "', entry 'Footprint': no DE of the target lies in it");
      }
    target.receive_point_forces ();
  }

  void
  RieraLoad::prepare (const time::StepTime &)
  {
    if (target.layout () == seen_layout)
      return;
    seen_layout = target.layout ();
    for (Footprint &footprint : footprints)
      footprint.find (target);
  }

  void
  RieraLoad::add_forces (const time::StepTime &step)
  {
    const time::PointView p = target.points ();
    const double dt = step.increment ();
    for (std::size_t m = 0; m < missiles.size (); ++m)
      {
        const RieraMissile &missile = missiles[m];
        State &s = states[m];
        const double v_target = footprints[m].mean_velocity (p, missile.direction), last_force = s.force;
        if (!s.finished)
          {
            s.crushed = std::min (missile.length, s.crushed + dt * (s.velocity - v_target));
            // The speed at the step, half a step of deceleration after v^{n-1/2} (second
            // order); at t = 0 the velocity is v0 itself.
            const bool crushing = step.advancing && s.crushed < missile.length;
            const double w = s.velocity - (crushing ? 0.5 * step.dt * deceleration_at (missile, s.crushed) : 0.) - v_target;
            s.finished = s.crushed >= missile.length || (dt > 0. && w <= 0.);
            s.force = s.finished ? 0. : missile.crushing_force.value (s.crushed) +
                                          missile.alpha * missile.mass_per_length.value (s.crushed) * w * w;
          }
        // The trapezoid of the target's work, as its kinetic energy takes it.
        s.work += 0.5 * (last_force + s.force) * dt * v_target;
        s.impulse += (step.advancing ? step.dt : 0.5 * step.dt) * s.force;
        footprints[m].push (p, s.force * missile.direction);
        if (s.finished)
          continue;
        // The uncrushed part, slowed by the crushing force: v^{n+1/2} from v^{n-1/2}.
        const double uncrushed = missile.uncrushed_mass (s.crushed);
        const double deceleration = deceleration_at (missile, s.crushed);
        if (!step.advancing)
          {
            const double before = s.velocity + 0.5 * step.dt * deceleration;
            s.velocity -= 0.5 * step.dt * deceleration;
            s.kinetic = s.initial_kinetic = 0.5 * uncrushed * before * s.velocity;
          }
        else
          {
            const double before = s.velocity;
            s.velocity -= dt * deceleration;
            s.kinetic = 0.5 * uncrushed * before * s.velocity;
          }
      }
  }

  void
  RieraLoad::add_energies (time::EnergyLedger &ledger) const
  {
    // Every rank holds the missiles: rank 0 counts them.
    if (parallel::this_rank () != 0)
      return;
    for (const State &s : states)
      {
        ledger.kinetic_translational += s.kinetic;
        // What the missile lost and did not give the target went into its crushing.
        ledger.dissipate (time::Dissipation::plasticity, s.initial_kinetic - s.kinetic - s.work);
      }
  }

  void
  RieraLoad::describe (std::ostream &out) const
  {
    for (std::size_t m = 0; m < missiles.size (); ++m)
      out << missiles[m].name << ": a missile of " << missiles[m].mass << " kg and " << missiles[m].length
          << " m at " << missiles[m].initial_velocity << " m/s on " << footprints[m].size ()
          << " DEs of its footprint, alpha " << missiles[m].alpha << '\n';
  }

  std::vector<std::string>
  RieraLoad::history_columns () const
  {
    std::vector<std::string> names;
    for (const RieraMissile &m : missiles)
      for (const char *c : {" force", " crushed length", " velocity", " impulse"})
        names.push_back (m.name + c);
    return names;
  }

  void
  RieraLoad::add_history_values (std::vector<double> &values) const
  {
    for (const State &s : states)
      values.insert (values.end (), {s.force, s.crushed, s.velocity, s.impulse});
  }

  void
  RieraLoad::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &o = summary.child ("riera");
    for (std::size_t m = 0; m < missiles.size (); ++m)
      {
        io::JsonObject &s = o.child (missiles[m].name);
        s.set ("mass", missiles[m].mass);
        s.set ("length", missiles[m].length);
        s.set ("crushed length", states[m].crushed);
        s.set ("velocity", states[m].velocity);
        s.set ("impulse", states[m].impulse);
        s.set ("footprint DEs", footprints[m].size ());
        s.set ("finished", states[m].finished);
      }
  }

  void
  RieraLoad::save_state (io::ArchiveWriter &out) const
  {
    out.section ("riera");
    out.put (states);
  }

  void
  RieraLoad::load_state (io::ArchiveReader &in, const std::string &)
  {
    in.section ("riera");
    in.get (states);
    seen_layout = target.layout ();
    for (Footprint &footprint : footprints)
      footprint.find (target);
  }
} // namespace spall::projectile
