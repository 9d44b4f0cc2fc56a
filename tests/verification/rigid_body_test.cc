// Rigid bodies and their contact with the DEs ([impact]): a body's flight against the
// closed forms (a parabola, a symmetric top's precession), a sphere bouncing off a lone
// DE as two masses on a spring, off a bonded block with the momentum kept to
// round-off, and a DE sliding and rolling down a held box's face at the rates of
// Coulomb friction.
#include <spall/contact/de_rigid_contact.h>
#include <spall/dem/dem_part.h>
#include <spall/rigid/rigid_bodies.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "scene_runner.h"

namespace
{
  using spall::base::Vec3;
  using spall::testing::read_scene;
  using spall::testing::SceneRun;
  using spall::testing::with_block;
  using spall::testing::with_entry;

  double
  energy_error (const SceneRun &run)
  {
    return run.column ("energy balance error").back ();
  }

  double
  incident_energy (const SceneRun &run)
  {
    return run.column ("kinetic translational").front () + run.column ("kinetic rotational").front ();
  }

  TEST (RigidBody, SphereBouncesOffADeAsTwoMassesOnASpring)
  {
    SceneRun run ("sphere_hits_de", read_scene ("sphere_hits_de.prm"));
    run.run ();
    const auto &des = run.scene->find_part<spall::dem::DemPart> ();
    const auto &bodies = run.scene->find_part<spall::rigid::RigidBodies> ();
    const double m = des.store ().mass[0], M = bodies.body (0).mass, V = -2.;
    const double radius = des.store ().radius[0];
    const double k = des.elastic_law ().normal_stiffness (radius, radius, radius);
    const double reduced = m * M / (m + M), duration = M_PI * std::sqrt (reduced / k);
    const auto t = run.column ("time"), contacts = run.column ("contact: Contact contacts");
    const double dt = t[1] - t[0];
    const double steps_in_contact = static_cast<double> (std::count (contacts.begin (), contacts.end (), 1.));
    const double body_v = run.column ("rigid: Rigid body velocity z").back ();
    const double de_p = run.column ("dem: momentum z").back ();
    std::cout << "contact " << steps_in_contact * dt << " s against pi sqrt(m*/k) = " << duration << " s; body "
              << body_v << " m/s against " << (M - m) / (M + m) * V << "; DE " << de_p / m << " against "
              << 2. * M / (M + m) * V << "; momentum " << M * body_v + de_p << " against " << M * V
              << "; energy error " << energy_error (run) / incident_energy (run) << " of the impact's\n";
    EXPECT_NEAR (steps_in_contact * dt, duration, 0.05 * duration);
    EXPECT_NEAR (body_v, (M - m) / (M + m) * V, 1e-3 * std::abs (V));
    EXPECT_NEAR (de_p / m, 2. * M / (M + m) * V, 1e-3 * std::abs (V));
    // Action equals reaction: the momentum of the two to round-off.
    EXPECT_NEAR (M * body_v + de_p, M * V, 1e-14 * M * std::abs (V));
    // The penalty contact's energy is the step's: it opens and closes within a step.
    EXPECT_LT (std::abs (energy_error (run)), 5e-4 * incident_energy (run));
  }

  /** The sphere on the bonded block at time step factor @p c: checks, and gives the energy error over the impact's. */
  double
  sphere_on_block (const std::string &name, const std::string &c)
  {
    SceneRun run (name, with_entry (read_scene ("sphere_on_block.prm"), "Time step factor", c));
    run.run ();
    const double M = run.scene->find_part<spall::rigid::RigidBodies> ().body (0).mass;
    const auto intact = run.column ("dem: intact links");
    EXPECT_EQ (intact.front (), intact.back ()) << "the test wants an elastic bounce";
    for (const char axis : {'x', 'y', 'z'})
      {
        const std::string c_name (1, axis);
        const double p_des = run.column ("dem: momentum " + c_name).back ();
        const double v_body = run.column ("rigid: Rigid body velocity " + c_name).back ();
        const double impulse = run.column ("rigid: Rigid body impulse " + c_name).back ();
        const double p0 = M * run.column ("rigid: Rigid body velocity " + c_name).front ();
        EXPECT_NEAR (p_des + M * v_body, p0, 1e-13 * 5. * M) << axis;
        // What the body took is what the DEs gave (the impulse of the contact forces).
        EXPECT_NEAR (impulse, -p_des, 1e-13 * 5. * M) << axis;
      }
    EXPECT_GT (run.column ("rigid: Rigid body velocity z").back (), 0.) << "the sphere bounces back";
    return energy_error (run) / incident_energy (run);
  }

  TEST (RigidBody, SphereOnABondedBlockKeepsMomentumAndTheStepsEnergy)
  {
    const double coarse = sphere_on_block ("sphere_on_block", "0.2"), fine = sphere_on_block ("sphere_on_block_fine", "0.1");
    std::cout << "energy error over the impact's: " << coarse << " at c = 0.2, " << fine << " at c = 0.1\n";
    EXPECT_LT (std::abs (coarse), 1e-4);
    // Second order: a quarter with half the step (2.5 allows for the phase of the contact's start).
    EXPECT_GT (std::abs (coarse / fine), 2.5);
  }

  /** Hertz's duration of a contact of reduced mass @p m, radius R* @p radius, modulus E* @p modulus at closing speed @p v. */
  double
  hertz_duration (const double m, const double radius, const double modulus, const double v)
  {
    const double deepest = std::pow (15. * m * v * v / (16. * modulus * std::sqrt (radius)), 0.4);
    return 2.9432751844 * deepest / v; // 2 ∫0^1 dx / sqrt(1 − x^(5/2))
  }

  /** Steel on steel: E* = E / (2 (1 − ν²)). */
  const double steel_modulus = 210e9 / (2. * (1. - 0.09)), steel_sphere = 7850. * 4. / 3. * M_PI * 1e-6;

  double
  contact_time (const SceneRun &run)
  {
    const auto t = run.column ("time"), contacts = run.column ("contact: Contact contacts");
    return static_cast<double> (std::count (contacts.begin (), contacts.end (), 1.)) * (t[1] - t[0]);
  }

  TEST (RigidBody, SphereBouncesOffARigidPlaneAsHertzSays)
  {
    SceneRun run ("sphere_on_plane", read_scene ("sphere_on_plane.prm"));
    run.run ();
    const double expected = hertz_duration (steel_sphere, 0.01, steel_modulus, 1.);
    const double v = run.column ("rigid: Rigid body velocity z").back ();
    std::cout << "sphere on a plane: contact " << contact_time (run) << " s against Hertz's " << expected
              << " s; rebound " << v << " m/s; energy error " << energy_error (run) / incident_energy (run)
              << " of the impact's\n";
    EXPECT_NEAR (contact_time (run), expected, 0.05 * expected);
    EXPECT_NEAR (v, 1., 1e-3);
    EXPECT_LT (std::abs (energy_error (run)), 1e-4 * incident_energy (run));
  }

  TEST (RigidBody, TwoSpheresExchangeTheirVelocities)
  {
    std::string text = read_scene ("sphere_on_plane.prm");
    text = text.substr (0, text.find ("subsection Rigid body 2")) +
           "subsection Rigid body 2\n set Shape = sphere\n set Radius = 0.01\n set Position = 0.01, 0.01, -0.0101\n"
           " set Velocity = 0.3, 0, 0.5\nend\n" + text.substr (text.find ("subsection Contact"));
    text = with_entry (text, "Velocity", "0.3, 0, -0.5");
    SceneRun run ("spheres_collide", text);
    run.run ();
    // Head-on along z at 1 m/s, drifting together along x: the z velocities swap.
    const double expected = hertz_duration (0.5 * steel_sphere, 0.005, steel_modulus, 1.);
    const double v1 = run.column ("rigid: Rigid body velocity z").back (), v2 = run.column ("rigid: Rigid body 2 velocity z").back ();
    const double px = steel_sphere * (run.column ("rigid: Rigid body velocity x").back () +
                                      run.column ("rigid: Rigid body 2 velocity x").back ());
    std::cout << "two spheres: contact " << contact_time (run) << " s against Hertz's " << expected << " s; after "
              << v1 << " and " << v2 << " m/s; momentum z " << steel_sphere * (v1 + v2) << ", x " << px
              << " against " << steel_sphere * 0.6 << "\n";
    EXPECT_NEAR (contact_time (run), expected, 0.05 * expected);
    EXPECT_NEAR (v1, 0.5, 1e-3);
    EXPECT_NEAR (v2, -0.5, 1e-3);
    EXPECT_NEAR (steel_sphere * (v1 + v2), 0., 1e-15);
    EXPECT_NEAR (px, steel_sphere * 0.6, 1e-15);
    EXPECT_LT (std::abs (energy_error (run)), 1e-4 * incident_energy (run));
  }

  TEST (RigidBody, ASphereThrownSlidingRollsAtFiveSevenths)
  {
    std::string text = read_scene ("sphere_on_plane.prm");
    text = with_entry (with_entry (text, "Friction coefficient", "0.3"), "End time", "0.15");
    text = with_entry (with_entry (text, "Position", "0.01, 0.01, 0.01"), "Velocity", "1, 0, 0");
    text = with_entry (with_entry (text, "Watchdog interval", "100"), "Time step factor", "0.3");
    text = with_block (text, "Rigid body", " set Gravity = 0, 0, -9.81\n");
    SceneRun run ("sphere_rolls", text);
    run.run ();
    const auto &bodies = run.scene->find_part<spall::rigid::RigidBodies> ();
    const double v = bodies.velocity (0).x, spin = bodies.angular_velocity (0).y;
    const double friction = run.column ("dissipated: friction").back ();
    std::cout << "thrown sliding: rolls at " << v << " m/s against 5/7 = " << 5. / 7. << ", spin " << spin * 0.01
              << " m/s at the rim; friction work " << friction << " J against m v0^2 / 7 = " << steel_sphere / 7.
              << " J\n";
    EXPECT_NEAR (v, 5. / 7., 0.01 * 5. / 7.);
    EXPECT_NEAR (spin * 0.01, v, 0.01 * v);
    EXPECT_NEAR (friction, steel_sphere / 7., 0.02 * steel_sphere / 7.);
  }

  TEST (RigidBody, FlightIsExactForAParabolaAndASymmetricTop)
  {
    SceneRun run ("rigid_flight", read_scene ("rigid_flight.prm"));
    run.run ();
    const auto &bodies = run.scene->find_part<spall::rigid::RigidBodies> ();
    const auto t = run.column ("time"), z = run.column ("rigid: Rigid body z");
    double worst = 0.;
    for (std::size_t row = 0; row < t.size (); ++row)
      worst = std::max (worst, std::abs (z[row] - (3. * t[row] - 0.5 * 9.81 * t[row] * t[row])));
    EXPECT_LT (worst, 1e-12) << "the centre under gravity: x0 + v0 t + g t^2 / 2";

    // The cylinder (J1 = J2): q(t) = exp(t L / J1) q0 exp(t (1/J3 - 1/J1) l3 e3), l3 = J3 w3(0).
    const Vec3 J = bodies.body (0).moments, L = bodies.angular_momentum (0);
    const double T = t.back ();
    const spall::rigid::Quaternion exact =
      spall::bars::quaternion_from_rotation_vector ((T / J.x) * L) *
      spall::bars::quaternion_from_rotation_vector (Vec3{0., 0., T * (1. / J.z - 1. / J.x) * J.z * 173.2});
    const spall::rigid::Quaternion &q = bodies.orientation (0);
    const double difference = std::min (norm (Vec3{q.w - exact.w, 0., 0.}) + norm (q.v - exact.v),
                                        std::abs (q.w + exact.w) + norm (q.v + exact.v));
    std::cout << "symmetric top after " << T << " s (" << norm (L) / J.x * T / (2. * M_PI)
              << " turns about L): orientation off the closed form by " << difference << "\n";
    EXPECT_LT (difference, 1e-9);

    // The held spin: exp(t w) q0, whatever the box's inertia.
    const spall::rigid::Quaternion turned = spall::bars::quaternion_from_rotation_vector (T * Vec3{3., 4., 12.});
    const spall::rigid::Quaternion &q3 = bodies.orientation (2);
    const double held = std::min (std::abs (q3.w - turned.w) + norm (q3.v - turned.v),
                                  std::abs (q3.w + turned.w) + norm (q3.v + turned.v));
    std::cout << "imposed spin: orientation off exp(t w) by " << held << "\n";
    EXPECT_LT (held, 1e-9);

    for (const std::string body : {"Rigid body", "Rigid body 2"})
      {
        const auto energy = run.column ("rigid: " + body + " kinetic energy");
        const auto lx = run.column ("rigid: " + body + " angular momentum x"),
                   ly = run.column ("rigid: " + body + " angular momentum y"),
                   lz = run.column ("rigid: " + body + " angular momentum z");
        double energy_drift = 0., momentum_drift = 0.;
        const double l0 = std::hypot (lx[0], ly[0], lz[0]);
        for (std::size_t row = 0; row < t.size (); ++row)
          {
            momentum_drift =
              std::max (momentum_drift, std::hypot (lx[row] - lx[0], ly[row] - ly[0], lz[row] - lz[0]) / l0);
            energy_drift = std::max (energy_drift, std::abs (energy[row] - energy[0]) / energy[0]);
          }
        std::cout << body << ": angular momentum kept to " << momentum_drift << ", energy to " << energy_drift << "\n";
        EXPECT_LT (momentum_drift, 1e-13) << body;
        if (body == "Rigid body 2")
          {
            EXPECT_LT (energy_drift, 1e-6) << "the box's spin energy: the splitting's error, bounded";
          }
      }
  }

  TEST (Contact, AHeldBoxIsTheWallOfItsFace)
  {
    // wall_impact.prm's block thrown at the wall x = -0.5 mm (friction 30 degrees), and
    // the same block at a held box whose face is that plane: one law, the same bounce.
    const std::string scene = read_scene ("wall_impact.prm");
    SceneRun wall ("wall_as_wall", scene);
    wall.run ();
    std::string text = scene;
    const auto from = text.find ("  subsection Wall"), to = text.find ("  end\n", from) + 6;
    text.erase (from, to - from);
    text += "subsection Rigid body\n set Shape = box\n set Half size = 0.05, 1, 1\n"
            " set Position = -0.0505, 0.027, 0.027\n set Imposed components = x, y, z\n set Rotation = imposed\nend\n"
            "subsection Contact\n set Parts = DEM, Rigid body\n set Friction coefficient = 0.57735026918962573\nend\n";
    SceneRun body ("wall_as_body", text);
    body.run ();
    const auto t_wall = wall.column ("time"), t_body = body.column ("time");
    ASSERT_EQ (t_wall.size (), t_body.size ());
    EXPECT_EQ (t_wall.back (), t_body.back ()) << "the same step";
    for (const std::string c : {"dem: momentum x", "dem: momentum y", "dissipated: friction", "kinetic rotational"})
      {
        const auto a = wall.column (c), b = body.column (c);
        double scale = 0., worst = 0.;
        for (std::size_t row = 0; row < a.size (); ++row)
          {
            scale = std::max (scale, std::abs (a[row]));
            worst = std::max (worst, std::abs (a[row] - b[row]));
          }
        std::cout << c << ": wall and held box differ by " << worst / scale << " of its largest value\n";
        EXPECT_LT (worst, 1e-9 * scale) << c;
      }
    // Both columns are the DEs' force on the surface.
    const auto f_wall = wall.column ("dem: Wall force x"), f_body = body.column ("contact: Contact force x");
    const double peak = *std::min_element (f_wall.begin (), f_wall.end ());
    EXPECT_NEAR (peak, *std::min_element (f_body.begin (), f_body.end ()), 1e-9 * std::abs (peak));
  }

  TEST (Contact, ASphereBouncesOffAnFeBlockKeepingTheMomentum)
  {
    SceneRun run ("sphere_on_fe_block", read_scene ("sphere_on_fe_block.prm"));
    run.run ();
    const double M = run.scene->find_part<spall::rigid::RigidBodies> ().body (0).mass, V = -2.;
    const double v_body = run.column ("rigid: Rigid body velocity z").back ();
    const double p_solid = run.column ("solid: momentum z").back ();
    const double impulse = run.column ("rigid: Rigid body impulse z").back ();
    const auto contacts = run.column ("contact: Contact contacts");
    std::cout << "sphere on the FE block: body " << v_body << " m/s, block momentum " << p_solid
              << " against the impulse " << -impulse << "; total " << M * v_body + p_solid << " against " << M * V
              << "; up to " << *std::max_element (contacts.begin (), contacts.end ())
              << " nodes in contact; energy error " << energy_error (run) / incident_energy (run) << "\n";
    EXPECT_NEAR (M * v_body + p_solid, M * V, 1e-13 * M * std::abs (V));
    EXPECT_NEAR (p_solid, -impulse, 1e-13 * M * std::abs (V));
    EXPECT_GT (v_body, 0.) << "it bounces";
    EXPECT_LT (std::abs (energy_error (run)), 1e-3 * incident_energy (run));
  }

  TEST (Contact, AnFeBlockSlidesDownAnInclineAtTheCoulombRate)
  {
    SceneRun run ("fe_block_on_incline", read_scene ("fe_block_on_incline.prm"));
    run.run ();
    const double g = 9.81, sine = 0.5, cosine = std::sqrt (0.75), mu = 0.2, mass = 2500. * 0.04 * 0.04 * 0.02;
    const auto t = run.column ("time"), px = run.column ("solid: momentum x");
    const std::size_t from = t.size () / 4;
    const double a = (px.back () - px[from]) / (t.back () - t[from]) / mass;
    const double scale = run.column ("kinetic translational").back () + run.column ("dissipated: friction").back ();
    std::cout << "FE block: a = " << a << " m/s^2 against g (sin - mu cos) = " << g * (sine - mu * cosine)
              << "; ledger " << energy_error (run) / scale << " of its energy\n";
    EXPECT_NEAR (a, g * (sine - mu * cosine), 0.01 * g * (sine - mu * cosine));
    // The nodes' contacts open and close as the block rocks (each a step's error: 1.6e-3
    // of its energy at c = 0.2, 3.0e-4 at c = 0.1).
    EXPECT_LT (std::abs (energy_error (run)), 5e-3 * scale);
  }

  /** The DE on the incline with friction coefficient @p mu: its centre's acceleration, and its spin at the end. */
  std::pair<double, double>
  incline (const std::string &name, const std::string &mu)
  {
    SceneRun run (name, with_entry (read_scene ("de_on_incline.prm"), "Friction coefficient", mu));
    run.run ();
    const auto &p = run.scene->find_part<spall::dem::DemPart> ().store ();
    const auto t = run.column ("time"), px = run.column ("dem: momentum x");
    const std::size_t from = t.size () / 4;
    const double scale = run.column ("kinetic translational").back () + run.column ("dissipated: friction").back ();
    EXPECT_LT (std::abs (energy_error (run)), 1e-6 * scale) << "friction booked in the ledger";
    return {(px.back () - px[from]) / (t.back () - t[from]) / p.mass[0], p.angular_velocity[0].y};
  }

  TEST (Contact, ABoxReadFromAGmshFileIsTheBox)
  {
    // The held plate of de_on_incline.prm as a surface mesh (held_plate.msh, 12 triangles):
    // the same sliding DE to round-off.
    const std::string text = with_entry (read_scene ("de_on_incline.prm"), "Friction coefficient", "0.1");
    SceneRun exact ("incline_on_a_box", text);
    exact.run ();
    SceneRun mesh ("incline_on_a_mesh", with_block (with_entry (text, "Shape", "mesh"), "Rigid body",
                                                     " set Mesh file = " SPALL_TEST_DIR "/held_plate.msh\n"));
    mesh.run ();
    const auto &a = exact.scene->find_part<spall::dem::DemPart> ().store ();
    const auto &b = mesh.scene->find_part<spall::dem::DemPart> ().store ();
    std::cout << "on the mesh: velocity " << b.velocity[0].x << " against the box's " << a.velocity[0].x << ", spin "
              << b.angular_velocity[0].y << " against " << a.angular_velocity[0].y << "\n";
    EXPECT_NEAR (b.velocity[0].x, a.velocity[0].x, 1e-9 * std::abs (a.velocity[0].x));
    EXPECT_NEAR (b.angular_velocity[0].y, a.angular_velocity[0].y, 1e-9 * std::abs (a.angular_velocity[0].y));
  }

  TEST (Contact, DeSlidesDownAnInclineAtTheCoulombRate)
  {
    const double g = 9.81, sine = 0.5, cosine = std::sqrt (0.75), R = 0.002, mu = 0.1;
    const auto [a, spin] = incline ("de_slides", "0.1");
    // Slipping from the start (tan 30 > 3.5 mu): friction mu N throughout.
    const double spin_expected = 5. * mu * g * cosine / (2. * R) * 2e-2;
    std::cout << "sliding: a = " << a << " m/s^2 against g (sin - mu cos) = " << g * (sine - mu * cosine)
              << "; spin " << spin << " rad/s against " << spin_expected << "\n";
    EXPECT_NEAR (a, g * (sine - mu * cosine), 0.01 * g * (sine - mu * cosine));
    EXPECT_NEAR (spin, spin_expected, 0.01 * spin_expected);
  }

  TEST (Contact, DeRollsDownAnInclineWithoutSlipping)
  {
    const double g = 9.81, sine = 0.5;
    const auto [a, spin] = incline ("de_rolls", "0.3");
    std::cout << "rolling: a = " << a << " m/s^2 against 5/7 g sin = " << 5. / 7. * g * sine << "\n";
    EXPECT_NEAR (a, 5. / 7. * g * sine, 0.01 * 5. / 7. * g * sine);
  }
} // namespace
