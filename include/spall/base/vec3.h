#pragma once

#include <cmath>

namespace spall::base
{
  /**
   * A small 3-vector of doubles for particle kinematics. deal.II's Tensor<1,3> would do,
   * but this one is a trivially-copyable aggregate that the link kernels can keep in
   * registers and that does not pull deal.II headers into every kernel.
   */
  struct Vec3
  {
    double x = 0., y = 0., z = 0.;

    Vec3 &operator+= (const Vec3 &b) { x += b.x; y += b.y; z += b.z; return *this; }
    Vec3 &operator-= (const Vec3 &b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    Vec3 &operator*= (const double s) { x *= s; y *= s; z *= s; return *this; }
    double &operator[] (const unsigned int d) { return d == 0 ? x : (d == 1 ? y : z); }
    double operator[] (const unsigned int d) const { return d == 0 ? x : (d == 1 ? y : z); }
  };

  inline Vec3 operator+ (Vec3 a, const Vec3 &b) { return a += b; }
  inline Vec3 operator- (Vec3 a, const Vec3 &b) { return a -= b; }
  inline Vec3 operator- (const Vec3 &a) { return {-a.x, -a.y, -a.z}; }
  inline Vec3 operator* (const double s, Vec3 a) { return a *= s; }
  inline Vec3 operator* (Vec3 a, const double s) { return a *= s; }
  inline double dot (const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  inline Vec3 cross (const Vec3 &a, const Vec3 &b)
  {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  inline double norm_square (const Vec3 &a) { return dot (a, a); }
  inline double norm (const Vec3 &a) { return std::sqrt (dot (a, a)); }
} // namespace spall::base
