#pragma once

#include <spall/base/vec3.h>

#include <cmath>
#include <cstdint>

namespace spall::base
{
  /**
   * A sum of doubles that does not depend on the order of its terms, nor on how they are
   * split among ranks: each term is truncated to a multiple of 2^-60 (8.7e-19) and the
   * multiples are added exactly in a 128-bit integer (range ±1.5e20). Where a state
   * depends on a sum whose terms come from several ranks (the forces an interaction puts
   * on points every rank holds, a tied node's velocity from the dofs of several ranks, a
   * platen's force), this makes the result the same for any number of ranks, bit for
   * bit, at the price of a truncation of at most 8.7e-19 absolute per term and of a
   * conversion and integer adds (9 ns per ExactVec3::add for forces of 1e3 N, measured;
   * 50 ns through libgcc's conversion, before units_of).
   * Summed over the ranks by parallel::sum_in_place.
   */
  class ExactSum
  {
  public:
    /** Adds @p term, truncated towards 0 to a multiple of 2^-60 (a product by a power of 2: exact). */
    void add (const double term) { units += units_of (term * scale); }
    ExactSum &operator+= (const ExactSum &other)
    {
      units += other.units;
      return *this;
    }
    double value () const { return std::ldexp (static_cast<double> (units), -bits); }
    void clear () { units = 0; }

    /**
     * @p v truncated towards 0, as static_cast<__int128> gives it (|v| < 2^127), without
     * libgcc's conversion (17 ns a call for |v| >= 2^63, a term of 8 or more: measured
     * 52 ns per ExactVec3::add for forces of 1e3 N). Below 2^63 the 64-bit conversion;
     * above, v is an integer, a multiple of 2^11, split exactly into its high 64 bits
     * and the rest (both differences are exact: they fit in 53 bits).
     */
    static __int128
    units_of (const double v)
    {
      if (std::abs (v) < 0x1p63)
        return static_cast<std::int64_t> (v);
      const double high = std::trunc (v * 0x1p-64), low = v - high * 0x1p64;
      return static_cast<__int128> (static_cast<std::int64_t> (high)) * (static_cast<__int128> (1) << 64) +
             static_cast<__int128> (static_cast<std::int64_t> (low * 0x1p-11)) * 2048;
    }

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
