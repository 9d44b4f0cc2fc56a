#include <spall/contact/facet.h>

#include <algorithm>
#include <cmath>

namespace spall::contact
{
  namespace
  {
    /** The 1D Lagrange polynomials on the nodes 0, 1/p, …, 1 (@p side = p + 1 of them) at @p t, and their derivatives. */
    void
    lagrange (const unsigned int side, const double t, double *value, double *derivative, double *second)
    {
      if (side == 2)
        {
          value[0] = 1. - t;
          value[1] = t;
          derivative[0] = -1.;
          derivative[1] = 1.;
          second[0] = second[1] = 0.;
          return;
        }
      value[0] = (2. * t - 1.) * (t - 1.);
      value[1] = 4. * t * (1. - t);
      value[2] = t * (2. * t - 1.);
      derivative[0] = 4. * t - 3.;
      derivative[1] = 4. - 8. * t;
      derivative[2] = 4. * t - 1.;
      second[0] = second[2] = 4.;
      second[1] = -8.;
    }

    /** x(a, b), its tangents and its second derivatives. */
    struct Surface
    {
      Vec3 x, x_a, x_b, x_aa, x_ab, x_bb;
    };

    Surface
    evaluate (const Facet &facet, const double a, const double b, std::array<double, Facet::max_nodes> &shape)
    {
      double la[3], da[3], sa[3], lb[3], db[3], sb[3];
      lagrange (facet.side, a, la, da, sa);
      lagrange (facet.side, b, lb, db, sb);
      Surface s;
      for (unsigned int j = 0; j < facet.side; ++j)
        for (unsigned int i = 0; i < facet.side; ++i)
          {
            const unsigned int k = i + facet.side * j;
            const Vec3 &x = facet.x[k];
            shape[k] = la[i] * lb[j];
            s.x += shape[k] * x;
            s.x_a += (da[i] * lb[j]) * x;
            s.x_b += (la[i] * db[j]) * x;
            s.x_aa += (sa[i] * lb[j]) * x;
            s.x_ab += (da[i] * db[j]) * x;
            s.x_bb += (la[i] * sb[j]) * x;
          }
      return s;
    }

    double
    clamp_unit (const double t)
    {
      return std::min (1., std::max (0., t));
    }
  } // namespace

  void
  facet_shapes (const Facet &facet, const double a, const double b, std::array<double, Facet::max_nodes> &value,
                std::array<double, Facet::max_nodes> *d_a, std::array<double, Facet::max_nodes> *d_b)
  {
    double la[3], da[3], sa[3], lb[3], db[3], sb[3];
    lagrange (facet.side, a, la, da, sa);
    lagrange (facet.side, b, lb, db, sb);
    for (unsigned int j = 0; j < facet.side; ++j)
      for (unsigned int i = 0; i < facet.side; ++i)
        {
          const unsigned int k = i + facet.side * j;
          value[k] = la[i] * lb[j];
          if (d_a)
            (*d_a)[k] = da[i] * lb[j];
          if (d_b)
            (*d_b)[k] = la[i] * db[j];
        }
  }

  FacetPoint
  closest_point (const Facet &facet, const Vec3 &y)
  {
    FacetPoint p;
    for (unsigned int iteration = 0; iteration < 20; ++iteration)
      {
        const Surface s = evaluate (facet, p.a, p.b, p.shape);
        const Vec3 r = s.x - y;
        const double g_a = dot (s.x_a, r), g_b = dot (s.x_b, r);
        // Newton's Hessian of |x − y|² / 2, or Gauss–Newton's where the curvature term
        // makes it indefinite (a point far on the concave side).
        double h_aa = dot (s.x_a, s.x_a), h_ab = dot (s.x_a, s.x_b), h_bb = dot (s.x_b, s.x_b);
        const double n_aa = h_aa + dot (r, s.x_aa), n_ab = h_ab + dot (r, s.x_ab), n_bb = h_bb + dot (r, s.x_bb);
        if (n_aa > 0. && n_aa * n_bb - n_ab * n_ab > 0.)
          {
            h_aa = n_aa;
            h_ab = n_ab;
            h_bb = n_bb;
          }
        const double det = h_aa * h_bb - h_ab * h_ab;
        double a = clamp_unit (p.a - (h_bb * g_a - h_ab * g_b) / det);
        double b = clamp_unit (p.b - (h_aa * g_b - h_ab * g_a) / det);
        // A coordinate held at a bound: the other's own Newton step (a point on an edge).
        const bool a_held = (a == 0. && g_a > 0.) || (a == 1. && g_a < 0.);
        const bool b_held = (b == 0. && g_b > 0.) || (b == 1. && g_b < 0.);
        if (a_held && !b_held)
          b = clamp_unit (p.b - g_b / h_bb);
        else if (b_held && !a_held)
          a = clamp_unit (p.a - g_a / h_aa);
        const double change = std::abs (a - p.a) + std::abs (b - p.b);
        p.a = a;
        p.b = b;
        if (change < 1e-14)
          break;
      }
    const Surface s = evaluate (facet, p.a, p.b, p.shape);
    p.x = s.x;
    const Vec3 n = facet.orientation * cross (s.x_a, s.x_b);
    p.normal = (1. / norm (n)) * n;
    constexpr double edge = 1e-10;
    p.interior = p.a > edge && p.a < 1. - edge && p.b > edge && p.b < 1. - edge;
    return p;
  }

  Vec3
  velocity_at (const Facet &facet, const FacetPoint &p)
  {
    Vec3 v;
    for (unsigned int k = 0; k < facet.n_nodes (); ++k)
      v += p.shape[k] * facet.v[k];
    return v;
  }
} // namespace spall::contact
