#include <deal.II/base/parameter_handler.h>

#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/dem/radial_return.h>
#include <spall/dem/rigid_wall.h>
#include <spall/parallel/exchange.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  void
  RigidWall::declare_parameters (dealii::ParameterHandler &prm)
  {
    base::declare_choice (prm, "Shape", "plane", "plane|box|cylinder|sphere",
                          "plane: through Point, normal Normal; box: a rigid block centred at "
                          "Point with half sides Half size, the DEs outside; cylinder: infinite, "
                          "axis Axis through Point, radius Radius, the DEs on its Side; sphere: "
                          "centre Point, radius Radius, the DEs outside (a projectile).");
    base::declare_vec3 (prm, "Point", {}, -1e4, 1e4, "m", "Reference point of the shape at t = 0.");
    base::declare_vec3 (prm, "Normal", {0., 0., 1.}, -1e4, 1e4, "-",
                        "Plane: its normal, towards the DEs it holds back (normalised).");
    base::declare_vec3 (prm, "Half size", {0.01, 0.01, 0.01}, 0., 1e4, "m", "Box: half its sides along x, y, z.");
    base::declare_vec3 (prm, "Axis", {0., 0., 1.}, -1e4, 1e4, "-", "Cylinder: direction of its axis.");
    base::declare_double (prm, "Radius", 0.01, 0., 1e4, "m", "Cylinder, sphere: its radius.");
    base::declare_choice (prm, "Side", "outside", "outside|inside",
                          "Cylinder: the DEs stay outside it (a roller) or inside (a tube).");
    base::declare_choice (prm, "Motion", "velocity", "velocity|displacement",
                          "velocity: the wall moves at V f(t); displacement: it is displaced by "
                          "D f(t) (a displacement history).");
    base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Velocity V of the wall (Motion = velocity).");
    base::declare_vec3 (prm, "Displacement", {}, -1e4, 1e4, "m",
                        "Displacement D of the wall (Motion = displacement).");
    base::declare_string (prm, "Time function", "constant",
                          "Multiplier f(t) of V or D: " + base::TimeFunction::syntax () + ".");
    base::declare_double (prm, "Friction angle", 15., 0., 89., "deg",
                          "Coulomb friction between the wall and the DEs.");
    base::declare_double (prm, "Stiffness factor", 1., 1e-6, 1e6, "-",
                          "Contact stiffness of the wall over that of a link to the DE's mirror "
                          "image (1): below 1 a softer pad, above 1 a stiffer body; the time "
                          "step follows the stiffest contact.");
  }

  namespace
  {
    Vec3
    unit (const Vec3 &v, const std::string &where, const std::string &entry)
    {
      base::check_input (norm (v) > 0., where + ", entry '" + entry + "': the direction must not be zero");
      return (1. / norm (v)) * v;
    }
  } // namespace

  void
  RigidWall::parse_parameters (dealii::ParameterHandler &prm, const std::string &where, const MicroMacro &link_law)
  {
    point = base::get_vec3 (prm, "Point");
    const std::string kind = prm.get ("Shape");
    if (kind == "plane")
      shape.direction = unit (base::get_vec3 (prm, "Normal"), where, "Normal");
    else if (kind == "box")
      {
        shape.kind = WallShape::Kind::box;
        shape.half_size = base::get_vec3 (prm, "Half size");
      }
    else if (kind == "sphere")
      {
        shape.kind = WallShape::Kind::sphere;
        shape.radius = prm.get_double ("Radius");
        base::check_input (shape.radius > 0., where + ", entry 'Radius': a sphere needs a radius > 0");
      }
    else
      {
        shape.kind = WallShape::Kind::cylinder;
        shape.direction = unit (base::get_vec3 (prm, "Axis"), where, "Axis");
        shape.radius = prm.get_double ("Radius");
        shape.inside = prm.get ("Side") == "inside";
        base::check_input (shape.radius > 0. || !shape.inside,
                           where + ", entry 'Radius': a cylinder with the DEs inside needs a radius > 0");
      }
    by_displacement = prm.get ("Motion") == "displacement";
    motion = base::get_vec3 (prm, by_displacement ? "Displacement" : "Velocity");
    function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    friction = {link_law.stiffness_ratio (), std::tan (prm.get_double ("Friction angle") * M_PI / 180.)};
    stiffness_factor = prm.get_double ("Stiffness factor");
    law = link_law;
  }

  double
  RigidWall::normal_displacement (const double time) const
  {
    const Vec3 moved = point_at (time) - point;
    if (shape.kind == WallShape::Kind::plane)
      return dot (moved, shape.direction);
    return norm (motion) > 0. ? dot (moved, (1. / norm (motion)) * motion) : 0.;
  }

  namespace
  {
    /**
     * Mean of max(delta, 0) over a step along which the overlap delta goes linearly from
     * @p before to @p after: with it, k times this mean times the wall's normal advance
     * is the exact work of the normal spring, also in the step where a contact closes
     * or opens (where the trapezoid rule would count force before the contact).
     */
    double
    mean_overlap (const double before, const double after)
    {
      if (before >= 0. && after >= 0.)
        return 0.5 * (before + after);
      if (after > 0.)
        return 0.5 * after * after / (after - before);
      if (before > 0.)
        return 0.5 * before * before / (before - after);
      return 0.;
    }
  } // namespace

  void
  RigidWall::add_forces (ParticleStore &p, const double time, const double dt)
  {
    const Vec3 at = point_at (time), advance = at - point_at (time - dt);
    // The DEs' velocities are those of the half step before: compare with the wall's
    // over the same step.
    const Vec3 wall_velocity = dt > 0. ? (1. / dt) * advance : Vec3{};
    total_force = Vec3{};
    elastic = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        const SurfacePoint surface = shape.locate (p.position[i], at);
        const double distance = surface.distance, overlap = p.radius[i] - distance;
        const Vec3 &normal = surface.normal;
        // Over the step the DE moved by dt v (its half-step velocity), the wall by advance.
        const double overlap_before = overlap + dt * dot (p.velocity[i], normal) - dot (advance, normal);
        if (overlap <= 0. && overlap_before <= 0.)
          continue;
        const double k = stiffness (p.radius[i]);
        work_done += k * mean_overlap (overlap_before, overlap) * dot (advance, normal);
        if (overlap <= 0.)
          continue; // opened during the step
        const Vec3 f_s_before = memory.shear_of (p.global_id[i]);
        const Vec3 arm = -distance * normal; // centre to the contact point on the surface
        const Vec3 v_c = p.velocity[i] + cross (p.angular_velocity[i], arm) - wall_velocity;
        const SurfaceContactForce c = surface_contact_force (friction, normal, overlap, k, f_s_before, v_c, dt);
        friction_work += c.friction_work;
        if (dt != 0.)
          work_done += 0.5 * dot (f_s_before + c.shear, advance - dot (advance, normal) * normal);
        memory.keep (p.global_id[i], c.shear);
        p.force[i] += c.force;
        p.moment[i] += cross (arm, c.force);
        total_force += c.force;
        elastic += c.elastic;
      }
    memory.finish_step ();
  }

  std::size_t
  RigidWall::count_behind (const ParticleStore &p) const
  {
    std::size_t behind = 0;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      behind += shape.locate (p.position[i], point_at (0.)).distance < 0. ? 1 : 0;
    return behind;
  }

  double
  RigidWall::critical_time_step (const ParticleStore &p) const
  {
    // Normal spring k on the mass, and the shear spring r k at arm R on a sphere
    // (I = 0.4 m R^2): omega^2 = (1 + 2.5) r k / m.
    const double r = law.stiffness_ratio ();
    double dt = 1e300;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (p.inv_mass[i] > 0.)
        dt = std::min (dt, 2. / std::sqrt (std::max (1., 3.5 * r) * stiffness (p.radius[i]) * p.inv_mass[i]));
    return dt;
  }

  void
  RigidWall::save (io::ArchiveWriter &out) const
  {
    memory.save (out);
    out.put (total_force);
    out.put (elastic);
    out.put (friction_work);
    out.put (work_done);
  }

  void
  RigidWall::load (io::ArchiveReader &in)
  {
    memory.load (in);
    in.get (total_force);
    in.get (elastic);
    in.get (friction_work);
    in.get (work_done);
  }

  void
  RigidWall::redistribute (const ParticleStore &p)
  {
    memory.redistribute (p.global_id.data (), p.n_owned);
  }
} // namespace spall::dem
