#pragma once

#include <spall/base/vec3.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace spall::coupling
{
  /**
   * The Cholesky factor L Lᵀ of a sparse symmetric positive definite matrix, or of its
   * rows and columns on a chosen set, in envelope (profile) storage: the rows taken in
   * reverse Cuthill–McKee order, each row's entries from its first nonzero to the
   * diagonal. Made once, it solves with two triangular sweeps. Plain loops in a fixed
   * order, no BLAS: every rank that factors the same matrix holds the same bits, and
   * solves the same way (the coupling band's system, BandSystem).
   */
  class EnvelopeCholesky
  {
  public:
    /**
     * Factors the entries @p keep of the matrix in compressed rows (@p row_start,
     * @p column, @p value; each row's columns in increasing order, the pattern
     * symmetric). Throws std::runtime_error if it is not positive definite there.
     */
    void factorize (const std::vector<std::uint32_t> &row_start, const std::vector<std::uint32_t> &column,
                    const std::vector<double> &value, const std::vector<bool> &keep);

    /** x_k = (A_kk^{-1} b_k) on the kept rows k; the others of @p x are left as they are. */
    void solve (const std::vector<double> &b, std::vector<double> &x) const;
    /** The same for three right-hand sides at once (the band's velocity components): L read once. */
    void solve (const std::vector<base::Vec3> &b, std::vector<base::Vec3> &x) const;

    /** The number of stored entries of L (its memory in doubles). */
    std::size_t envelope_size () const { return factor.size (); }

  private:
    /** The kept rows in reverse Cuthill–McKee order, each with its neighbours on the kept set. */
    void order_rows (const std::vector<std::uint32_t> &row_start, const std::vector<std::uint32_t> &column,
                     const std::vector<bool> &keep);

    /** The matrix row of each factor row. */
    std::vector<std::uint32_t> row_of;
    /** The first column (in factor numbering) of each factor row, and where the row starts in factor. */
    std::vector<std::uint32_t> first;
    std::vector<std::size_t> start;
    /** Row i of L: columns first[i] to i, its diagonal last. */
    std::vector<double> factor;
    mutable std::vector<double> y;
    mutable std::vector<base::Vec3> y3;
    /** The two sweeps, for values of type Value (double or base::Vec3). */
    template <typename Value>
    void sweep (const std::vector<Value> &b, std::vector<Value> &x, std::vector<Value> &work) const;
  };
} // namespace spall::coupling
