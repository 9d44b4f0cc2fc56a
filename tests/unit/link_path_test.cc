// One bonded pair driven along a path by prescribed positions (MODEL §2.3, [fracture]):
// compressed and slid, the shear force sits on the Mohr-Coulomb cap F_N tan(phi_i) +
// S C0; pulled into tension, it drops to the smaller cap at once; pulled to rupture, the
// link carries nothing; pushed back into overlap and slid, the contact that takes over
// pushes with k overlap and rubs at tan(phi_c) F_N. Each to 1e-12 of the force.
#include <spall/dem/cohesive_links.h>
#include <spall/dem/contact_links.h>
#include <spall/dem/micro_macro.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using namespace spall::dem;

  const double radius = 0.005, dt = 1e-7;

  struct DrivenPair
  {
    ParticleStore p;
    MicroMacro law{30e9, 0.2};
    CohesiveLinks links;
    ContactLinks contacts{law, 30. * M_PI / 180., 0.5 * radius};
    CohesiveStrength strength;

    DrivenPair ()
    {
      p.add (0, {0., 0., 0.}, radius);
      p.add (1, {2. * radius, 0., 0.}, radius);
      p.set_material (2500., 1.);
      links.create (p, 1.05, law);
      strength.tensile_strength = 3e6;
      strength.cohesion = 6e6;
      strength.tan_friction = std::tan (15. * M_PI / 180.);
      strength.softening = 4.;
      links.set_strength (strength);
      contacts.rebuild (p, links.bonded_pair_keys (), {});
    }

    double k_n () const { return links.normal_stiffness[0]; }
    double k_s () const { return links.shear_stiffness[0]; }
    double surface () const { return M_PI * radius * radius; }
    double elastic_limit () const { return surface () * strength.tensile_strength / k_n (); }

    /** Moves DE 1 to @p x over one step (velocity = displacement / dt) and computes the forces on it. */
    Vec3
    step_to (const Vec3 &x)
    {
      p.velocity[1] = (1. / dt) * (x - p.position[1]);
      p.position[1] = x;
      p.force[0] = p.force[1] = p.moment[0] = p.moment[1] = Vec3{};
      links.add_forces (p, dt);
      contacts.add_candidates (p, links.newly_broken ());
      contacts.add_forces (p, dt);
      return p.force[1];
    }

    /** Moves DE 1 from where it is to @p x in @p n equal steps; returns the last force. */
    Vec3
    move_to (const Vec3 &x, const int n)
    {
      const Vec3 from = p.position[1];
      Vec3 f;
      for (int k = 1; k <= n; ++k)
        f = step_to (from + (double (k) / n) * (x - from));
      return f;
    }
  };

  /** The tangential part of @p f for the pair's current normal. */
  Vec3
  tangential (const DrivenPair &pair, const Vec3 &f)
  {
    const Vec3 n = (1. / norm (pair.p.position[1])) * pair.p.position[1];
    return f - dot (f, n) * n;
  }

  TEST (LinkPath, MohrCoulombCapRuptureAndContactFriction)
  {
    DrivenPair pair;
    const double d0 = 2. * radius, e = pair.elastic_limit (), peak = pair.surface () * 3e6;
    const double cap_compressed = 0.5 * peak * pair.strength.tan_friction + pair.surface () * 6e6;

    // Compressed by delta_e / 2, then slid along y three elastic shear limits: on the cap.
    pair.move_to ({d0 - 0.5 * e, 0., 0.}, 50);
    const double slide = 3. * cap_compressed / pair.k_s ();
    Vec3 f = pair.move_to ({d0 - 0.5 * e, slide, 0.}, 300);
    const double distance = norm (pair.p.position[1]);
    const double f_n = -pair.k_n () * (distance - d0); // compression positive
    const double cap = f_n * pair.strength.tan_friction + pair.surface () * 6e6;
    EXPECT_NEAR (norm (tangential (pair, f)), cap, 1e-12 * cap);
    EXPECT_LT (tangential (pair, f).y, 0.); // opposes the slide
    EXPECT_EQ (pair.links.state[0], LinkState::intact);

    // Pulled into tension (still elastic, F_N = -S T / 2 about): the cap shrinks and the
    // shear force with it.
    f = pair.move_to ({d0 + 0.5 * e, slide, 0.}, 50);
    const double f_n_tension = -pair.k_n () * (norm (pair.p.position[1]) - d0);
    const double cap_tension = f_n_tension * pair.strength.tan_friction + pair.surface () * 6e6;
    ASSERT_LT (f_n_tension, 0.);
    EXPECT_NEAR (norm (tangential (pair, f)), cap_tension, 1e-12 * cap_tension);

    // Pulled to 6 delta_e: past (1 + zeta) delta_e the link breaks and carries nothing.
    f = pair.move_to ({d0 + 6. * e, slide, 0.}, 200);
    EXPECT_EQ (pair.links.state[0], LinkState::broken);
    EXPECT_EQ (norm (f), 0.);

    // Pushed back into an overlap of 1 um and slid: the contact pushes with k overlap and
    // rubs at tan(30 deg) of it.
    const double overlap = 1e-6;
    const double x = std::sqrt (std::pow (d0 - overlap, 2) - slide * slide);
    pair.move_to ({x, slide, 0.}, 200);
    const double k_c = pair.law.normal_stiffness (radius, radius, d0);
    const double contact_cap = std::tan (30. * M_PI / 180.) * k_c * overlap;
    f = pair.move_to ({x, slide + 3. * contact_cap / (pair.law.stiffness_ratio () * k_c), 0.}, 300);
    const double now_overlap = d0 - norm (pair.p.position[1]);
    const Vec3 n = (1. / norm (pair.p.position[1])) * pair.p.position[1];
    EXPECT_NEAR (dot (f, n), k_c * now_overlap, 1e-12 * k_c * overlap);
    EXPECT_NEAR (norm (tangential (pair, f)), std::tan (30. * M_PI / 180.) * k_c * now_overlap,
                 1e-12 * contact_cap);
    std::cout << "caps: compressed " << cap << " N, in tension " << cap_tension << " N, contact " << contact_cap
              << " N\n";
  }
} // namespace
