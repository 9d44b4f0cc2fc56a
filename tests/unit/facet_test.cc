// The nearest point of an FE face (contact::closest_point): on a flat square, over its
// edge and corner, on a warped bilinear face against a search of its parameter plane,
// and on a curved biquadratic face against the closed form.
#include <spall/contact/facet.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  using spall::base::Vec3;
  using spall::contact::closest_point;
  using spall::contact::Facet;
  using spall::contact::FacetPoint;

  /** A facet of @p side nodes a side whose node (i, j) is at @p at(i/p, j/p). */
  template <typename Position>
  Facet
  facet_of (const unsigned int side, const Position &at)
  {
    Facet f;
    f.side = side;
    for (unsigned int j = 0; j < side; ++j)
      for (unsigned int i = 0; i < side; ++i)
        f.x[i + side * j] = at (i / double (side - 1), j / double (side - 1));
    return f;
  }

  TEST (Facet, NearestPointOfAFlatSquareInsideOverAnEdgeAndACorner)
  {
    const Facet f = facet_of (2, [] (double a, double b) { return Vec3{2. * a, 2. * b, 1.}; });
    const FacetPoint inside = closest_point (f, {0.5, 1.5, 3.});
    EXPECT_TRUE (inside.interior);
    EXPECT_NEAR (inside.x.x, 0.5, 1e-15);
    EXPECT_NEAR (inside.x.y, 1.5, 1e-15);
    EXPECT_NEAR (inside.normal.z, 1., 1e-15) << "orientation +1: along x_a × x_b";
    double sum = 0.;
    for (unsigned int k = 0; k < 4; ++k)
      sum += inside.shape[k];
    EXPECT_NEAR (sum, 1., 1e-15);

    const FacetPoint edge = closest_point (f, {2.5, 0.7, 1.2});
    EXPECT_FALSE (edge.interior);
    EXPECT_EQ (edge.a, 1.);
    EXPECT_NEAR (edge.x.y, 0.7, 1e-14);

    const FacetPoint corner = closest_point (f, {-1., 3., 0.});
    EXPECT_FALSE (corner.interior);
    EXPECT_EQ (corner.a, 0.);
    EXPECT_EQ (corner.b, 1.);
  }

  TEST (Facet, NearestPointOfAWarpedFaceIsTheSearchsMinimum)
  {
    // A bilinear face with one corner lifted: its nearest point to y against the best of
    // a 2001 x 2001 grid of (a, b).
    Facet f = facet_of (2, [] (double a, double b) { return Vec3{a, b, 0.}; });
    f.x[3].z = 0.4;
    const Vec3 y{0.7, 0.55, 0.6};
    const FacetPoint p = closest_point (f, y);
    double best = 1e300;
    std::array<double, Facet::max_nodes> n;
    for (int i = 0; i <= 2000; ++i)
      for (int j = 0; j <= 2000; ++j)
        {
          spall::contact::facet_shapes (f, i / 2000., j / 2000., n);
          Vec3 x;
          for (unsigned int k = 0; k < 4; ++k)
            x += n[k] * f.x[k];
          best = std::min (best, norm (x - y));
        }
    EXPECT_TRUE (p.interior);
    EXPECT_LE (norm (p.x - y), best + 1e-12);
    EXPECT_GT (norm (p.x - y), best - 1e-6);
  }

  TEST (Facet, NearestPointOfACurvedQuadraticFace)
  {
    // z = c a (1 - a): a parabolic cylinder that FE_Q(2)'s face holds exactly. Seen
    // from its axis' side at height h above the crown, the nearest point is the crown.
    const double c = 0.5;
    const Facet f = facet_of (3, [c] (double a, double b) { return Vec3{a, b, c * a * (1. - a)}; });
    const FacetPoint crown = closest_point (f, {0.5, 0.3, 1.});
    EXPECT_NEAR (crown.a, 0.5, 1e-12);
    EXPECT_NEAR (crown.x.z, c / 4., 1e-14);
    // Off the crown, the normal at the nearest point runs through y: y − x ∥ n.
    const Vec3 y{0.9, 0.4, 0.5};
    const FacetPoint p = closest_point (f, y);
    const Vec3 r = y - p.x;
    EXPECT_LT (norm (cross (r, p.normal)), 1e-12 * norm (r));
    EXPECT_GT (dot (r, p.normal), 0.);
  }
} // namespace
