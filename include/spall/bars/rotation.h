#pragma once

#include <spall/base/vec3.h>

#include <array>
#include <cmath>

namespace spall::bars
{
  /**
   * A 3 × 3 matrix, row-major. Used for orthonormal frames: the columns of a beam's
   * frame are its axis and the two section axes.
   */
  struct Mat3
  {
    std::array<double, 9> a{{1., 0., 0., 0., 1., 0., 0., 0., 1.}};

    double operator() (const unsigned int i, const unsigned int j) const { return a[3 * i + j]; }
    double &operator() (const unsigned int i, const unsigned int j) { return a[3 * i + j]; }

    static Mat3
    from_columns (const base::Vec3 &c0, const base::Vec3 &c1, const base::Vec3 &c2)
    {
      return Mat3{{{c0.x, c1.x, c2.x, c0.y, c1.y, c2.y, c0.z, c1.z, c2.z}}};
    }
    base::Vec3 column (const unsigned int j) const { return {a[j], a[3 + j], a[6 + j]}; }
  };

  /** M v. */
  inline base::Vec3
  operator* (const Mat3 &m, const base::Vec3 &v)
  {
    return {m (0, 0) * v.x + m (0, 1) * v.y + m (0, 2) * v.z, m (1, 0) * v.x + m (1, 1) * v.y + m (1, 2) * v.z,
            m (2, 0) * v.x + m (2, 1) * v.y + m (2, 2) * v.z};
  }

  /** M^T v: the components of a global vector in the frame M. */
  inline base::Vec3
  transpose_times (const Mat3 &m, const base::Vec3 &v)
  {
    return {m (0, 0) * v.x + m (1, 0) * v.y + m (2, 0) * v.z, m (0, 1) * v.x + m (1, 1) * v.y + m (2, 1) * v.z,
            m (0, 2) * v.x + m (1, 2) * v.y + m (2, 2) * v.z};
  }

  /** A B. */
  inline Mat3
  operator* (const Mat3 &a, const Mat3 &b)
  {
    Mat3 c;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        c (i, j) = a (i, 0) * b (0, j) + a (i, 1) * b (1, j) + a (i, 2) * b (2, j);
    return c;
  }

  /** A^T B. */
  inline Mat3
  transpose_times (const Mat3 &a, const Mat3 &b)
  {
    Mat3 c;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        c (i, j) = a (0, i) * b (0, j) + a (1, i) * b (1, j) + a (2, i) * b (2, j);
    return c;
  }

  /**
   * A unit quaternion (w, v): the orientation of a beam node. Quaternions, not matrices,
   * because renormalising one after each increment keeps it a rotation to round-off over
   * millions of steps, for four numbers.
   */
  struct Quaternion
  {
    double w = 1.;
    base::Vec3 v;
  };

  /** p q: first q, then p. */
  inline Quaternion
  operator* (const Quaternion &p, const Quaternion &q)
  {
    return {p.w * q.w - base::dot (p.v, q.v), p.w * q.v + q.w * p.v + base::cross (p.v, q.v)};
  }

  inline Quaternion
  normalised (const Quaternion &q)
  {
    const double s = 1. / std::sqrt (q.w * q.w + base::norm_square (q.v));
    return {s * q.w, s * q.v};
  }

  /** The rotation of angle |phi| about phi / |phi| (exponential map). */
  inline Quaternion
  quaternion_from_rotation_vector (const base::Vec3 &phi)
  {
    const double angle = base::norm (phi);
    // sin(a/2)/a by its series near 0, where the quotient loses digits.
    const double half_sinc = angle < 1e-4 ? 0.5 - angle * angle / 48. : std::sin (0.5 * angle) / angle;
    return {std::cos (0.5 * angle), half_sinc * phi};
  }

  /** q x q*. */
  inline base::Vec3
  rotate (const Quaternion &q, const base::Vec3 &x)
  {
    const base::Vec3 t = 2. * base::cross (q.v, x);
    return x + q.w * t + base::cross (q.v, t);
  }

  inline Mat3
  rotation_matrix (const Quaternion &q)
  {
    return Mat3::from_columns (rotate (q, {1., 0., 0.}), rotate (q, {0., 1., 0.}), rotate (q, {0., 0., 1.}));
  }

  /**
   * The rotation vector of a rotation matrix (logarithm), angle in [0, π]: through the
   * quaternion (Shepperd's largest-pivot choice), so that it is accurate at every angle.
   */
  inline base::Vec3
  rotation_vector (const Mat3 &r)
  {
    const double trace = r (0, 0) + r (1, 1) + r (2, 2);
    Quaternion q;
    if (trace >= r (0, 0) && trace >= r (1, 1) && trace >= r (2, 2))
      {
        const double s = 2. * std::sqrt (1. + trace);
        q = {0.25 * s, {(r (2, 1) - r (1, 2)) / s, (r (0, 2) - r (2, 0)) / s, (r (1, 0) - r (0, 1)) / s}};
      }
    else
      {
        unsigned int i = 0;
        if (r (1, 1) > r (i, i))
          i = 1;
        if (r (2, 2) > r (i, i))
          i = 2;
        const unsigned int j = (i + 1) % 3, k = (i + 2) % 3;
        const double s = 2. * std::sqrt (1. + r (i, i) - r (j, j) - r (k, k));
        base::Vec3 v;
        v[i] = 0.25 * s;
        v[j] = (r (j, i) + r (i, j)) / s;
        v[k] = (r (k, i) + r (i, k)) / s;
        q = {(r (k, j) - r (j, k)) / s, v};
      }
    if (q.w < 0.)
      q = {-q.w, -q.v};
    const double sine = base::norm (q.v);
    // angle / sin(angle/2) = 2 atan2(s, w) / s, by its series near 0.
    const double factor = sine < 1e-8 ? 2. / q.w : 2. * std::atan2 (sine, q.w) / sine;
    return factor * q.v;
  }
} // namespace spall::bars
