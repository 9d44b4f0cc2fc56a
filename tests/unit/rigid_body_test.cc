// The rigid bodies' geometry and rotation ([impact]): distances and mass properties of
// the shapes against closed forms, and the torque-free rotation's invariants (the
// refusals of bad bodies and contacts are in scene_errors_test.cc).
#include <spall/rigid/body_shape.h>
#include <spall/rigid/free_rotation.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using spall::base::Vec3;
  using spall::rigid::BodyShape;

  TEST (BodyShape, MassPropertiesMatchTheClosedForms)
  {
    const double R = 0.02, L = 0.15;
    const auto sphere = BodyShape::sphere (R).unit_density_properties ();
    EXPECT_NEAR (sphere.volume, 4. / 3. * M_PI * R * R * R, 1e-15);
    EXPECT_NEAR (sphere.principal_moments.x, 0.4 * sphere.volume * R * R, 1e-20);

    const auto box = BodyShape::box ({0.05, 0.03, 0.01}).unit_density_properties ();
    EXPECT_NEAR (box.volume, 0.1 * 0.06 * 0.02, 1e-17);
    EXPECT_NEAR (box.principal_moments.z, box.volume * (0.1 * 0.1 + 0.06 * 0.06) / 12., 1e-20);

    // A flat cylinder: its centre at L/2, J_axis = m R^2/2, J_transverse = m (3 R^2 + L^2)/12.
    BodyShape flat = BodyShape::cylinder (R, L, BodyShape::Nose::flat, 3.);
    const auto f = flat.unit_density_properties ();
    EXPECT_NEAR (f.volume, M_PI * R * R * L, 1e-16);
    EXPECT_NEAR (f.centroid.z, 0.5 * L, 1e-15);
    EXPECT_NEAR (f.principal_moments.z / (0.5 * f.volume * R * R), 1., 1e-13);
    EXPECT_NEAR (f.principal_moments.x / (f.volume * (3. * R * R + L * L) / 12.), 1., 1e-13);

    // A hemispherical nose: the cylinder of length L - R and half a sphere (centre 3R/8 from its base).
    const auto h = BodyShape::cylinder (R, L, BodyShape::Nose::hemispherical, 3.).unit_density_properties ();
    const double side = L - R, v_side = M_PI * R * R * side, v_cap = 2. / 3. * M_PI * R * R * R;
    EXPECT_NEAR (h.volume / (v_side + v_cap), 1., 1e-13);
    EXPECT_NEAR (h.centroid.z, (v_side * 0.5 * side + v_cap * (side + 3. * R / 8.)) / (v_side + v_cap), 1e-14);
    EXPECT_NEAR (h.principal_moments.z / (0.5 * v_side * R * R + 0.4 * v_cap * R * R), 1., 1e-13);

    // A tangent ogive of radius rho = 2 CRH R: V = pi [(rho^2 + a^2) l - l^3/3 - a (l w + rho^2 asin(l/rho))],
    // a = rho - R, l its length, w = sqrt(rho^2 - l^2).
    const double crh = 3., rho = 2. * crh * R, a = rho - R, l = std::sqrt (rho * rho - a * a), w = std::sqrt (rho * rho - l * l);
    const double v_ogive = M_PI * ((rho * rho + a * a) * l - l * l * l / 3. - a * (l * w + rho * rho * std::asin (l / rho)));
    const auto o = BodyShape::cylinder (R, L, BodyShape::Nose::ogive, crh).unit_density_properties ();
    EXPECT_NEAR (o.volume / (M_PI * R * R * (L - l) + v_ogive), 1., 1e-13);
  }

  TEST (BodyShape, DistancesAndNormalsOfACylinderWithANose)
  {
    const double R = 0.02, L = 0.15;
    BodyShape s = BodyShape::cylinder (R, L, BodyShape::Nose::hemispherical, 3.);
    const double c = s.unit_density_properties ().centroid.z;
    s.centre_on_mass ();
    EXPECT_NEAR (s.unit_density_properties ().centroid.z, 0., 1e-15);
    // Beside the side, behind the tail, in front of the nose tip, inside near the side.
    auto at = [c] (double x, double y, double z) { return Vec3{x, y, z - c}; };
    auto side = s.locate (at (0.03, 0., 0.05));
    EXPECT_NEAR (side.distance, 0.01, 1e-15);
    EXPECT_NEAR (side.normal.x, 1., 1e-15);
    auto tail = s.locate (at (0.005, 0.005, -0.01));
    EXPECT_NEAR (tail.distance, 0.01, 1e-15);
    EXPECT_NEAR (tail.normal.z, -1., 1e-15);
    auto tip = s.locate (at (0., 0., L + 0.004));
    EXPECT_NEAR (tip.distance, 0.004, 1e-15);
    EXPECT_NEAR (tip.normal.z, 1., 1e-15);
    // On the cap at 45 degrees, 3 mm out: the cap's centre is at z = L - R.
    const double r45 = (R + 0.003) / std::sqrt (2.);
    auto cap = s.locate (at (0., r45, L - R + r45));
    EXPECT_NEAR (cap.distance, 0.003, 1e-15);
    EXPECT_NEAR (cap.normal.y, 1. / std::sqrt (2.), 1e-15);
    auto inside = s.locate (at (0., -0.018, 0.07));
    EXPECT_NEAR (inside.distance, -0.002, 1e-15);
    EXPECT_NEAR (inside.normal.y, -1., 1e-15);
    // Past the tail's corner: the distance to the corner, along the diagonal.
    auto corner = s.locate (at (R + 0.003, 0., -0.004));
    EXPECT_NEAR (corner.distance, 0.005, 1e-15);
    EXPECT_NEAR (corner.normal.z, -0.8, 1e-14);
    EXPECT_GT (s.bounding_radius (), std::hypot (R, c));
  }

  TEST (BodyShape, TheSurfacesPicturesLieOnItAndFaceOutwards)
  {
    std::vector<BodyShape> shapes = {BodyShape::sphere (0.02), BodyShape::box ({0.05, 0.03, 0.01}),
                                     BodyShape::cylinder (0.02, 0.15, BodyShape::Nose::flat, 3.),
                                     BodyShape::cylinder (0.02, 0.15, BodyShape::Nose::hemispherical, 3.),
                                     BodyShape::cylinder (0.02, 0.15, BodyShape::Nose::ogive, 2.)};
    for (BodyShape &shape : shapes)
      {
        shape.centre_on_mass ();
        std::vector<Vec3> corners;
        std::vector<std::array<std::uint32_t, 3>> triangles;
        shape.surface (corners, triangles);
        for (const Vec3 &c : corners)
          EXPECT_LT (std::abs (shape.locate (c).distance), 1e-15) << shape.describe ();
        double area = 0.;
        for (const auto &t : triangles)
          {
            const Vec3 n = cross (corners[t[1]] - corners[t[0]], corners[t[2]] - corners[t[0]]);
            const Vec3 centre = (1. / 3.) * (corners[t[0]] + corners[t[1]] + corners[t[2]]);
            EXPECT_GT (dot (n, shape.locate (centre).normal), 0.) << shape.describe ();
            area += 0.5 * norm (n);
          }
        EXPECT_GT (area, 0.) << shape.describe ();
      }
  }

  TEST (FreeRotation, AnAsymmetricBodyKeepsItsMomentumAndBoundsItsEnergy)
  {
    // Near the intermediate axis: the tennis-racket flip over 2000 steps of 1e-3 s.
    const Vec3 J{1., 2., 3.}, L{0.01, 2., 0.01};
    spall::rigid::Quaternion q;
    const double e0 = spall::rigid::spin_energy (q, J, L, L);
    double worst = 0., lowest_l2 = 2.;
    for (int n = 0; n < 20000; ++n)
      {
        q = spall::rigid::advance_free_rotation (q, L, J, 1e-3);
        worst = std::max (worst, std::abs (spall::rigid::spin_energy (q, J, L, L) - e0) / e0);
        lowest_l2 = std::min (lowest_l2, spall::bars::rotate (spall::rigid::conjugate (q), L).y);
      }
    EXPECT_LT (worst, 1e-5) << "the splitting's energy error, O(h^2) and bounded";
    EXPECT_LT (lowest_l2, -1.9) << "the body flips about its intermediate axis";
  }
} // namespace
