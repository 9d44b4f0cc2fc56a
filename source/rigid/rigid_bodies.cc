#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <spall/base/component_list.h>
#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/base/text.h>
#include <spall/rigid/rigid_bodies.h>
#include <spall/rigid/triangle_surface.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>

namespace spall::rigid
{
  namespace
  {
    std::string
    vec_text (const Vec3 &v)
    {
      return base::exact_text (v.x) + ", " + base::exact_text (v.y) + ", " + base::exact_text (v.z);
    }

    struct BodySettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_choice (prm, "Shape", "sphere", "sphere|box|cylinder|mesh",
                              "sphere of Radius; box of Half size; cylinder of Radius and Length along the "
                              "body's axis, with its Nose at +Axis; mesh: the closed surface of Mesh file.");
        base::declare_string (prm, "Mesh file", "",
                              "Shape = mesh: a gmsh file (format 2.2 or 4.1, ASCII) of the body's closed "
                              "surface, triangles or quadrilaterals, relative to the scene; its frame is the "
                              "body's, turned so that its z axis lies along Axis.");
        base::declare_double (prm, "Mesh scale", 1., 1e-9, 1e9, "-",
                              "Shape = mesh: the factor from the file's units to metres (1e-3 for mm).");
        base::declare_double (prm, "Radius", 0.05, 0., 1e3, "m", "Sphere, cylinder: its radius.");
        base::declare_vec3 (prm, "Half size", {0.05, 0.05, 0.05}, 0., 1e3, "m",
                            "Box: half its sides along the body's axes x, y, z.");
        base::declare_double (prm, "Length", 0.2, 0., 1e3, "m", "Cylinder: its length, nose included.");
        base::declare_choice (prm, "Nose", "flat", "flat|hemispherical|ogive",
                              "Cylinder: its end at +Axis (the tail is flat): flat, a hemisphere of the "
                              "cylinder's radius, or a tangent ogive of radius Ogive CRH x the diameter.");
        base::declare_double (prm, "Ogive CRH", 3., 0.5, 100., "calibres",
                              "Nose = ogive: the ogive's radius over the cylinder's diameter (calibre radius "
                              "head; 0.5 is a hemisphere).");
        base::declare_double (prm, "Density", 7850., 1., 1e5, "kg/m^3",
                              "Density of the body's material, for the mass and moments when Mass = 0.");
        base::declare_double (prm, "Mass", 0., 0., 1e9, "kg",
                              "Its mass; 0: the shape's volume times Density. Given, the moments of the "
                              "shape are scaled to it (a hollow missile of uniform density).");
        base::declare_vec3 (prm, "Principal moments", {}, 0., 1e12, "kg m^2",
                            "Its moments of inertia about the centre of mass along the body's axes x, y, "
                            "z; 0, 0, 0: those of the shape for its mass.");
        base::declare_vec3 (prm, "Position", {}, -1e4, 1e4, "m", "Its centre of mass at t = 0.");
        base::declare_vec3 (prm, "Axis", {0., 0., 1.}, -1e4, 1e4, "-",
                            "The body's z axis in space at t = 0 (a cylinder's axis, towards its nose); its x "
                            "axis is the global x projected normal to it (y where x is along it).");
        base::declare_vec3 (prm, "Velocity", {}, -1e5, 1e5, "m/s", "Velocity of its centre of mass at t = 0.");
        base::declare_vec3 (prm, "Angular velocity", {}, -1e6, 1e6, "rad/s", "Its spin at t = 0, in space.");
        base::declare_vec3 (prm, "Gravity", {}, -1e3, 1e3, "m/s^2", "Acceleration of gravity on it.");
        base::declare_string (prm, "Imposed components", "none",
                              "The components of its translation that follow Imposed velocity f(t) "
                              "(a support: all at 0; a platen): 'none' or a list of x, y, z.");
        base::declare_vec3 (prm, "Imposed velocity", {}, -1e5, 1e5, "m/s",
                            "V of the imposed components (the others are ignored).");
        base::declare_string (prm, "Time function", "constant",
                              "Multiplier f(t) of Imposed velocity: " + base::TimeFunction::syntax () + ".");
        base::declare_choice (prm, "Rotation", "free", "free|imposed",
                              "free: it turns under the moments on it; imposed: it keeps its Angular velocity.");
        base::declare_double (prm, "Young's modulus", 210e9, 1e6, 1e13, "Pa",
                              "Its material's, for the Hertz contact with another rigid body (steel: 210e9).");
        base::declare_double (prm, "Poisson's ratio", 0.3, 0., 0.5, "-",
                              "Its material's, for the Hertz contact with another rigid body.");
      }
    };

    /** The body's axes in space: z along @p axis, x the global x (or y) projected normal to it. */
    Quaternion
    orientation_from_axis (const Vec3 &axis)
    {
      const Vec3 z = (1. / norm (axis)) * axis;
      const Vec3 trial = std::abs (z.x) < 0.9 ? Vec3{1., 0., 0.} : Vec3{0., 1., 0.};
      const Vec3 x = (1. / norm (trial - dot (trial, z) * z)) * (trial - dot (trial, z) * z);
      return bars::quaternion_from_rotation_vector (
        bars::rotation_vector (bars::Mat3::from_columns (x, cross (z, x), z)));
    }

    BodyShape
    read_shape (dealii::ParameterHandler &prm, const std::string &where, const std::string &scene_file)
    {
      const std::string kind = prm.get ("Shape");
      if (kind == "mesh")
        {
          const std::string file = prm.get ("Mesh file");
          base::check_input (!file.empty (), where + ", entry 'Mesh file': 'Shape = mesh' needs the gmsh file of "
                                                     "the body's surface");
          const std::filesystem::path path = std::filesystem::path (file).is_absolute ()
                                               ? std::filesystem::path (file)
                                               : std::filesystem::path (scene_file).parent_path () / file;
          std::vector<Vec3> corners;
          std::vector<std::array<std::uint32_t, 3>> triangles;
          const std::string entry = where + ", entry 'Mesh file'";
          read_gmsh_surface (path.string (), prm.get_double ("Mesh scale"), entry, corners, triangles);
          return BodyShape::mesh (
            std::make_shared<TriangleSurface> (std::move (corners), std::move (triangles), entry + " ('" + file + "')"),
            file);
        }
      if (kind == "box")
        {
          const Vec3 h = base::get_vec3 (prm, "Half size");
          base::check_input (h.x > 0. && h.y > 0. && h.z > 0.,
                             where + ", entry 'Half size': each half side must be > 0 (got " + vec_text (h) + ")");
          return BodyShape::box (h);
        }
      const double radius = prm.get_double ("Radius");
      base::check_input (radius > 0., where + ", entry 'Radius': a " + kind + " needs a radius > 0");
      if (kind == "sphere")
        return BodyShape::sphere (radius);
      const double length = prm.get_double ("Length"), crh = prm.get_double ("Ogive CRH");
      const std::string nose_name = prm.get ("Nose");
      const BodyShape::Nose nose = nose_name == "flat"            ? BodyShape::Nose::flat
                                   : nose_name == "hemispherical" ? BodyShape::Nose::hemispherical
                                                                  : BodyShape::Nose::ogive;
      const double rho = 2. * crh * radius;
      const double nose_length = nose == BodyShape::Nose::flat            ? 0.
                                 : nose == BodyShape::Nose::hemispherical ? radius
                                                                          : std::sqrt (rho * rho - (rho - radius) * (rho - radius));
      base::check_input (length > nose_length,
                         where + ", entry 'Length': the cylinder must be longer than its nose (" +
                           base::exact_text (nose_length) + " m for Radius " + base::exact_text (radius) + " m and Nose " +
                           nose_name + "); got " + base::exact_text (length) + " m");
      return BodyShape::cylinder (radius, length, nose, crh);
    }
  } // namespace

  void
  RigidBodies::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<BodySettings> (prm, contents, "", "Rigid body");
  }

  RigidBodies::RigidBodies (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                            const std::string &scene_file)
    : root (dealii::Utilities::MPI::this_mpi_process (MPI_COMM_WORLD) == 0)
  {
    base::for_each_instance (prm, contents, "", "Rigid body", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               read_body (prm, name, where, scene_file);
                             });
  }

  void
  RigidBodies::read_body (dealii::ParameterHandler &prm, const std::string &name, const std::string &where,
                          const std::string &scene_file)
  {
    RigidBody b;
    b.name = name;
    b.shape = read_shape (prm, where, scene_file);
    const MassProperties unit = b.shape.unit_density_properties ();
    b.shape.centre_on_mass ();
    const double given_mass = prm.get_double ("Mass");
    b.mass = given_mass > 0. ? given_mass : prm.get_double ("Density") * unit.volume;
    b.moments = (b.mass / unit.volume) * unit.principal_moments;
    const Vec3 given = base::get_vec3 (prm, "Principal moments");
    if (norm (given) > 0.)
      {
        // A rigid body's moments obey J_i <= J_j + J_k (its mass is not negative anywhere).
        bool valid = given.x > 0. && given.y > 0. && given.z > 0.;
        for (unsigned int i = 0; i < 3; ++i)
          valid = valid && given[i] <= (given[(i + 1) % 3] + given[(i + 2) % 3]) * (1. + 1e-12);
        base::check_input (valid, where + ", entry 'Principal moments': each must be > 0 and at most the sum of the "
                                          "other two (got " + vec_text (given) + ")");
        b.moments = given;
      }
    const Vec3 axis = base::get_vec3 (prm, "Axis");
    base::check_input (norm (axis) > 0., where + ", entry 'Axis': the direction must not be zero");
    b.gravity = base::get_vec3 (prm, "Gravity");
    b.imposed = base::parse_component_list (prm.get ("Imposed components"), where + ", entry 'Imposed components'");
    b.imposed_velocity = base::get_vec3 (prm, "Imposed velocity");
    b.function = base::TimeFunction::parse (prm.get ("Time function"), where + ", entry 'Time function'");
    b.rotation_imposed = prm.get ("Rotation") == "imposed";
    b.imposed_spin = base::get_vec3 (prm, "Angular velocity");
    b.youngs_modulus = prm.get_double ("Young's modulus");
    b.poisson_ratio = prm.get_double ("Poisson's ratio");
    b.reaction = time::ReactionRecord (name);
    bodies.push_back (b);

    owner.push_back (0);
    initial_centre.push_back (base::get_vec3 (prm, "Position"));
    centre.push_back (initial_centre.back ());
    velocities.push_back (base::get_vec3 (prm, "Velocity"));
    previous_velocity.push_back (velocities.back ());
    // The body's frame is its shape's principal one: a mesh's lies turned in its file.
    const bars::Mat3 frame = b.shape.frame_axes ();
    attitude.push_back (orientation_from_axis (axis) *
                        bars::quaternion_from_rotation_vector (bars::rotation_vector (frame)));
    spin.push_back (b.imposed_spin);
    momentum.push_back (momentum_of_spin (bodies.size () - 1, b.imposed_spin));
    previous_momentum.push_back (momentum.back ());
    force.emplace_back ();
    moment.emplace_back ();
    shared_force.emplace_back ();
    shared_moment.emplace_back ();
    mass.push_back (b.mass);
    inverse_mass.push_back (1. / b.mass);
  }

  Vec3
  RigidBodies::momentum_of_spin (const std::size_t b, const Vec3 &omega) const
  {
    const Quaternion &q = attitude[b];
    const Vec3 w = bars::rotate (conjugate (q), omega), &J = bodies[b].moments;
    return bars::rotate (q, Vec3{J.x * w.x, J.y * w.y, J.z * w.z});
  }

  std::size_t
  RigidBodies::find (const std::string &subsection) const
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      if (bodies[b].name == subsection)
        return b;
    return bodies.size ();
  }

  double
  RigidBodies::critical_time_step () const
  {
    // A rigid body has no stiffness: its contacts set its step.
    return std::numeric_limits<double>::max ();
  }

  void
  RigidBodies::describe (std::ostream &out) const
  {
    for (std::size_t b = 0; b < bodies.size (); ++b)
      {
        const RigidBody &body = bodies[b];
        out << body.name << ": " << body.shape.describe () << ", mass " << body.mass << " kg, principal moments "
            << body.moments.x << ", " << body.moments.y << ", " << body.moments.z << " kg m^2, centre of mass at ("
            << centre[b].x << ", " << centre[b].y << ", " << centre[b].z << ") m, velocity (" << velocities[b].x
            << ", " << velocities[b].y << ", " << velocities[b].z << ") m/s";
        if (body.imposed[0] || body.imposed[1] || body.imposed[2])
          out << ", translation imposed in " << (body.imposed[0] ? "x" : "") << (body.imposed[1] ? "y" : "")
              << (body.imposed[2] ? "z" : "");
        if (body.rotation_imposed)
          out << ", rotation imposed";
        out << '\n';
      }
  }
} // namespace spall::rigid
