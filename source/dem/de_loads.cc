#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <spall/base/component_list.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/dem/de_loads.h>
#include <spall/mesh/region.h>
#include <spall/parallel/reductions.h>

#include <array>
#include <random>

namespace spall::dem
{
  namespace
  {
    const char *region_doc = "DEs whose centre lies in this region: 'all', 'box X0 Y0 Z0 X1 Y1 "
                             "Z1', 'sphere X Y Z R', 'cylinder X0 Y0 Z0 X1 Y1 Z1 R' or "
                             "'material ID' (m).";

    mesh::Region
    checked_group_region (const std::string &spec, const std::string &where,
                          const mesh::HostMesh &mesh)
    {
      return mesh::Region::parse (spec, where + ", entry 'Region'", mesh);
    }

    void
    check_not_empty (const DeGroup &group, const std::string &where)
    {
      base::check_input (group.size () > 0, where + ": region '" + group.region +
                                                    "' holds no DE; widen it or move it");
    }
  } // namespace

  void
  InitialVelocity::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", region_doc);
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Translation velocity V.");
    base::declare_vec3 (prm, "Angular velocity", {}, -1e7, 1e7, "rad/s",
                        "Rigid rotation rate w: v = V + w x (x - c), and every DE spins at w.");
    base::declare_vec3 (prm, "Rotation centre", {}, -1e4, 1e4, "m", "Centre c of the rotation and of the strain rate.");
    base::declare_vec3 (prm, "Strain rate", {}, -1e6, 1e6, "1/s",
                        "Principal strain rates D along x, y, z about the centre: v += D o (x - c), a uniform "
                        "stretching (a patch test, a ring under expansion).");
    base::declare_double (prm, "Random amplitude", 0., 0., 1e5, "m/s",
                          "Adds to each velocity component a uniform random value in [-a, a].");
    base::declare_integer (prm, "Random seed", 1, 0, 2147483647, "Seed of the random velocities.");
  }

  void
  InitialVelocity::parse_parameters (dealii::ParameterHandler &prm, const std::string &where,
                                     const mesh::HostMesh &host)
  {
    region = prm.get ("Region");
    checked_group_region (region, where, host);
    motion.velocity = base::get_vec3 (prm, "Velocity");
    motion.angular_velocity = base::get_vec3 (prm, "Angular velocity");
    motion.centre = base::get_vec3 (prm, "Rotation centre");
    motion.strain_rate = base::get_vec3 (prm, "Strain rate");
    random_amplitude = prm.get_double ("Random amplitude");
    seed = static_cast<unsigned int> (prm.get_integer ("Random seed"));
    mesh = &host;
  }

  void
  InitialVelocity::apply (ParticleStore &p) const
  {
    const auto r = mesh::Region::parse (region, "Initial velocity", *mesh);
    // Random numbers are drawn per global id so the result does not depend on the order
    // or the distribution of the DEs.
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        if (!r.contains (p.position[i]))
          continue;
        Vec3 v = motion.at (p.position[i]);
        if (random_amplitude > 0.)
          {
            std::mt19937_64 random (seed * 0x9E3779B97F4A7C15ULL + p.global_id[i]);
            std::uniform_real_distribution<double> unit (-random_amplitude, random_amplitude);
            for (unsigned int d = 0; d < 3; ++d)
              v[d] += unit (random);
          }
        p.velocity[i] = v;
        p.angular_velocity[i] = motion.angular_velocity;
      }
  }

  void
  Gravity::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_vec3 (prm, "Acceleration", {0., 0., -9.81}, -1e6, 1e6, "m/s^2",
                        "Gravitational acceleration.");
  }

  void
  Gravity::parse_parameters (dealii::ParameterHandler &prm)
  {
    acceleration = base::get_vec3 (prm, "Acceleration");
  }

  void
  Gravity::add_forces (ParticleStore &p, const double dt_work)
  {
    double power = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        const Vec3 f = p.mass[i] * acceleration;
        p.force[i] += f;
        power += dot (f, p.velocity[i]);
      }
    work.add (1., power, dt_work);
  }

  void
  ImposedMotion::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", region_doc);
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s",
                        "Imposed velocity V (0 fixes the DEs).");
    for (const char *component : {"x", "y", "z"})
      base::declare_vec3 (prm, std::string ("Velocity gradient ") + component, {}, -1e9, 1e9,
                          "1/s",
                          std::string ("Row of the velocity gradient L for v_") + component +
                            ": d v_" + component + " / d(x, y, z); v = (V + L (x0 - c)) f(t).");
    base::declare_vec3 (prm, "Gradient origin", {}, -1e4, 1e4, "m",
                        "Point c where the gradient term vanishes.");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier f(t) of the velocity: " + base::TimeFunction::syntax () + ".");
    base::declare_string (prm, "Free components", "none",
                          "'none', or some of x, y, z (comma-separated): along them the group "
                          "is a rigid platen moved by the assembly's force and 'Applied force' "
                          "(force control); V f(0) is its initial velocity there.");
    base::declare_choice (prm, "Rotations", "blocked", "blocked|free",
                          "blocked: the DEs do not turn; free: only their translations are imposed, they "
                          "turn under their moments (a pin or a roller support).");
    base::declare_vec3 (prm, "Applied force", {}, -1e12, 1e12, "N",
                        "Force P on the platen along its free components.");
    base::declare_string (prm, "Force function", "constant",
                          "Multiplier g(t) of P: " + base::TimeFunction::syntax () + ".");
  }

  void
  ImposedMotion::parse_parameters (dealii::ParameterHandler &prm, const std::string &place)
  {
    where = place;
    region_spec = prm.get ("Region");
    velocity = base::get_vec3 (prm, "Velocity");
    const char *components[] = {"x", "y", "z"};
    for (unsigned int i = 0; i < 3; ++i)
      {
        const Vec3 row = base::get_vec3 (prm, std::string ("Velocity gradient ") + components[i]);
        for (unsigned int j = 0; j < 3; ++j)
          gradient_columns[j][i] = row[j];
      }
    gradient_origin = base::get_vec3 (prm, "Gradient origin");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    const std::array<bool, 3> listed =
      base::parse_component_list (prm.get ("Free components"), where + ", entry 'Free components'");
    for (unsigned int c = 0; c < 3; ++c)
      free[c] = listed[c];
    rotations_free = prm.get ("Rotations") == "free";
    applied_force = base::get_vec3 (prm, "Applied force");
    force_function = base::TimeFunction::parse (prm.get ("Force function"), where + ", entry 'Force function'");
    const Vec3 initial = function.value (0.) * velocity;
    for (unsigned int c = 0; c < 3; ++c)
      {
        base::check_input (free[c] || applied_force[c] == 0.,
                           where + ", entry 'Applied force': it acts along free components only; add " +
                             std::string (1, char ('x' + c)) + " to 'Free components'");
        free_velocity[c] = free[c] ? initial[c] : 0.;
      }
  }

  void
  ImposedMotion::advance_free_velocity (const ParticleStore &p, const double time, const double dt)
  {
    // Force on the group and its mass, over the ranks, in exact sums: the platen moves
    // the same for any number of ranks.
    std::vector<base::ExactSum> exact (4);
    for (const std::uint32_t i : group.members)
      {
        for (unsigned int c = 0; c < 3; ++c)
          exact[c].add (p.force[i][c]);
        exact[3].add (p.mass[i]);
      }
    parallel::sum_in_place (exact);
    const double sums[4] = {exact[0].value (), exact[1].value (), exact[2].value (), exact[3].value ()};
    const Vec3 load = force_function.value (time) * applied_force;
    for (unsigned int c = 0; c < 3; ++c)
      if (free[c])
        free_velocity[c] += dt * (sums[c] + load[c]) / sums[3];
  }

  void
  ImposedMotion::select (ParticleStore &p, const mesh::HostMesh &host, const int group_index)
  {
    group = DeGroup::select (p, checked_group_region (region_spec, where, host));
    check_not_empty (group, where);
    for (const std::uint32_t i : group.members)
      base::check_input (p.motion_group[i] < 0,
                         where + ": a DE of region '" + region_spec +
                           "' is already driven by another imposed velocity; regions of "
                           "imposed velocities must not overlap");
    for (const std::uint32_t i : group.members)
      p.motion_group[i] = group_index;
  }

  void
  ImposedMotion::constrain (ParticleStore &p, const time::StepTime &step)
  {
    if (has_free_component () && step.advancing)
      advance_free_velocity (p, step.time, step.dt);
    for (const std::uint32_t i : group.members)
      {
        p.velocity[i] = velocity_at (step.middle (), p.initial_position[i]);
        if (!rotations_free)
          p.angular_velocity[i] = Vec3{};
      }
  }

  void
  ImposedMotion::record_reactions (ParticleStore &p, const std::vector<Vec3> &before,
                                   const std::vector<Vec3> &spin_before, const time::StepTime &step)
  {
    // What must be added to the computed force to produce the imposed acceleration:
    // m dv/dt - f (and I dw/dt - M, w imposed to 0).
    const double dt = step.increment ();
    reaction.start ();
    for (const std::uint32_t i : group.members)
      {
        reaction.add (time::imposed_reaction (p.mass[i], before[i], p.velocity[i], p.force[i], dt), p.reaction[i],
                      before[i]);
        if (!rotations_free)
          reaction.add_moment (time::imposed_reaction (p.inertia[i], spin_before[i], Vec3{}, p.moment[i], dt),
                               p.reaction_moment[i], spin_before[i]);
      }
    reaction.finish (dt);
  }

  void
  PointLoad::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_string (prm, "Region", "all", region_doc);
    base::declare_vec3 (prm, "Force", {}, -1e12, 1e12, "N",
                        "Total force F, shared equally by the DEs of the region.");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier f(t) of F: " + base::TimeFunction::syntax () + ".");
  }

  void
  PointLoad::parse_parameters (dealii::ParameterHandler &prm, const std::string &place)
  {
    where = place;
    region_spec = prm.get ("Region");
    force = base::get_vec3 (prm, "Force");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
  }

  void
  PointLoad::select (const ParticleStore &p, const mesh::HostMesh &host)
  {
    group = DeGroup::select (p, checked_group_region (region_spec, where, host));
    check_not_empty (group, where);
  }

  void
  PointLoad::add_forces (ParticleStore &p, const double time, const double dt)
  {
    const double factor = function.value (time);
    const Vec3 unit_share = (1. / static_cast<double> (group.size ())) * force;
    double unit_power = 0.;
    for (const std::uint32_t i : group.members)
      {
        p.force[i] += factor * unit_share;
        unit_power += dot (unit_share, p.velocity[i]);
      }
    work.add (factor, unit_power, dt);
  }
} // namespace spall::dem
