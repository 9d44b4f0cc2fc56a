#pragma once

#include <spall/base/vec3.h>

#include <cmath>

namespace spall::base
{
  /**
   * A sum of doubles that does not depend on the order of its terms, nor on how they are
   * split among ranks: each term is truncated to a multiple of 2^-60 (8.7e-19) and the
   * multiples are added exactly in a 128-bit integer (range ±1.5e20). Where a state
   * depends on a sum whose terms come from several ranks (the forces an interaction puts
   * on points every rank holds, a tied node's velocity from the dofs of several ranks, a
   * platen's force), this makes the result the same for any number of ranks, bit for
   * bit, at the price of a truncation of at most 8.7e-19 absolute per term and of
   * integer adds (5 ns a term).
   * Summed over the ranks by parallel::sum_in_place.
   */
  class ExactSum
  {
  public:
    /** Adds @p term, truncated towards 0 to a multiple of 2^-60 (a product by a power of 2: exact). */
    void add (const double term) { units += static_cast<__int128> (term * scale); }
    ExactSum &operator+= (const ExactSum &other)
    {
      units += other.units;
      return *this;
    }
    double value () const { return std::ldexp (static_cast<double> (units), -bits); }
    void clear () { units = 0; }

  private:
    static constexpr int bits = 60;
    static constexpr double scale = 0x1p60;
    __int128 units = 0;
  };

  /** Three exact sums: an order-independent force or velocity. */
  struct ExactVec3
  {
    ExactSum x, y, z;

    void
    add (const Vec3 &term)
    {
      x.add (term.x);
      y.add (term.y);
      z.add (term.z);
    }
    ExactVec3 &operator+= (const ExactVec3 &other)
    {
      x += other.x;
      y += other.y;
      z += other.z;
      return *this;
    }
    Vec3 value () const { return {x.value (), y.value (), z.value ()}; }
    void clear () { *this = ExactVec3{}; }
  };
} // namespace spall::base
