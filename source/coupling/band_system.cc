#include <spall/base/exceptions.h>
#include <spall/coupling/band_system.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace spall::coupling
{
  void
  BandSystem::build (std::vector<double> de_masses, std::vector<std::uint32_t> de_start,
                     std::vector<Shape> de_shapes, std::vector<double> node_masses)
  {
    factors.clear ();
    de_mass = std::move (de_masses);
    start = std::move (de_start);
    shapes = std::move (de_shapes);
    node_mass = std::move (node_masses);
    // A = M̃_F + Σ_k m̃_k N_kᵀ N_k, summed DE by DE in their order (the same on every rank).
    std::vector<std::map<std::uint32_t, double>> rows (n_nodes ());
    for (std::uint32_t J = 0; J < n_nodes (); ++J)
      rows[J][J] = node_mass[J];
    for (std::size_t k = 0; k < n_des (); ++k)
      for (std::uint32_t a = start[k]; a < start[k + 1]; ++a)
        for (std::uint32_t b = start[k]; b < start[k + 1]; ++b)
          rows[shapes[a].node][shapes[b].node] += de_mass[k] * shapes[a].value * shapes[b].value;
    row_start.assign (1, 0);
    column.clear ();
    value.clear ();
    diagonal.assign (n_nodes (), 0.);
    row_sum.assign (n_nodes (), 0.);
    for (std::uint32_t J = 0; J < n_nodes (); ++J)
      {
        for (const auto &[K, a] : rows[J])
          {
            column.push_back (K);
            value.push_back (a);
            row_sum[J] += a;
          }
        diagonal[J] = rows[J][J];
        row_start.push_back (static_cast<std::uint32_t> (column.size ()));
      }
  }

  void
  BandSystem::set_node_masses (std::vector<double> node_masses)
  {
    build (de_mass, start, shapes, std::move (node_masses));
  }

  void
  BandSystem::multiply (const std::vector<double> &x, std::vector<double> &y) const
  {
    for (std::size_t J = 0; J < n_nodes (); ++J)
      {
        double sum = 0.;
        for (std::uint32_t e = row_start[J]; e < row_start[J + 1]; ++e)
          sum += value[e] * x[column[e]];
        y[J] = sum;
      }
  }

  unsigned int
  BandSystem::conjugate_gradients (const double tolerance) const
  {
    const std::size_t n = n_nodes ();
    for (std::vector<double> *v : {&r, &z, &p, &q})
      v->resize (n);
    multiply (x, q);
    double b_norm = 0., rz = 0.;
    for (std::size_t J = 0; J < n; ++J)
      {
        r[J] = free[J] ? b[J] - q[J] : 0.;
        z[J] = r[J] / diagonal[J];
        p[J] = z[J];
        b_norm += free[J] ? b[J] * b[J] : 0.;
        rz += r[J] * z[J];
      }
    const double target = tolerance * tolerance * b_norm;
    const unsigned int max_iterations = 10 * static_cast<unsigned int> (n) + 100;
    for (unsigned int iteration = 0; iteration < max_iterations; ++iteration)
      {
        double r_norm = 0.;
        for (const double e : r)
          r_norm += e * e;
        if (r_norm <= target)
          return iteration;
        multiply (p, q);
        double pq = 0.;
        for (std::size_t J = 0; J < n; ++J)
          pq += free[J] ? p[J] * q[J] : 0.;
        const double alpha = rz / pq;
        double rz_new = 0.;
        for (std::size_t J = 0; J < n; ++J)
          if (free[J])
            {
              x[J] += alpha * p[J];
              r[J] -= alpha * q[J];
              z[J] = r[J] / diagonal[J];
              rz_new += r[J] * z[J];
            }
        const double beta = rz_new / rz;
        rz = rz_new;
        for (std::size_t J = 0; J < n; ++J)
          p[J] = free[J] ? z[J] + beta * p[J] : 0.;
      }
    throw base::UnstableRun ("coupling: the band's conjugate gradients did not reach a relative residual of " +
                             std::to_string (tolerance) + " in " + std::to_string (max_iterations) +
                             " iterations; raise 'Coupling/Solver tolerance' or take 'Multipliers = lumped'");
  }

  const EnvelopeCholesky &
  BandSystem::factor_on (const std::vector<bool> &entries) const
  {
    const auto found =
      std::find_if (factors.begin (), factors.end (), [&entries] (const Factor &f) { return f.free == entries; });
    if (found != factors.end ())
      return found->cholesky;
    factors.push_back ({entries, {}});
    factors.back ().cholesky.factorize (row_start, column, value, entries);
    return factors.back ().cholesky;
  }

  void
  BandSystem::assemble_right_hand_side (const std::vector<base::Vec3> &de_trial,
                                        const std::vector<base::Vec3> &velocity) const
  {
    b3.resize (n_nodes ());
    for (std::size_t J = 0; J < n_nodes (); ++J)
      b3[J] = node_mass[J] * velocity[J];
    for (std::size_t k = 0; k < n_des (); ++k)
      for (std::uint32_t a = start[k]; a < start[k + 1]; ++a)
        b3[shapes[a].node] += (shapes[a].value * de_mass[k]) * de_trial[k];
  }

  void
  BandSystem::factored_solve () const
  {
    const EnvelopeCholesky &factor = factor_on (free);
    // A_ff x_f = b_f − A_fc x_c: the fixed values moved to the right-hand side.
    const std::size_t n = n_nodes ();
    r.resize (n);
    q.resize (n);
    for (std::size_t J = 0; J < n; ++J)
      if (free[J])
        x[J] = 0.;
    multiply (x, q);
    for (std::size_t J = 0; J < n; ++J)
      r[J] = b[J] - q[J];
    factor.solve (r, x);
  }

  std::size_t
  BandSystem::factor_size () const
  {
    std::size_t size = 0;
    for (const Factor &f : factors)
      size += f.cholesky.envelope_size ();
    return size;
  }

  unsigned int
  BandSystem::solve (const std::vector<base::Vec3> &de_trial, std::vector<base::Vec3> &velocity,
                     const std::vector<std::uint8_t> &fixed, const MultiplierSolve method, const BandSolver solver,
                     const double tolerance, const std::vector<base::Vec3> *guess) const
  {
    assemble_right_hand_side (de_trial, velocity);
    if (method == MultiplierSolve::exact && solver == BandSolver::factorization &&
        std::all_of (fixed.begin (), fixed.end (), [] (const std::uint8_t f) { return f == 0; }))
      {
        // No entry imposed: the three components in one pair of sweeps.
        free.assign (n_nodes (), true);
        factor_on (free).solve (b3, velocity);
        return 0;
      }
    unsigned int iterations = 0;
    b.resize (n_nodes ());
    x.resize (n_nodes ());
    free.resize (n_nodes ());
    for (unsigned int c = 0; c < 3; ++c)
      {
        for (std::size_t J = 0; J < n_nodes (); ++J)
          {
            b[J] = b3[J][c];
            free[J] = fixed[3 * J + c] == 0;
            x[J] = velocity[J][c] + (guess != nullptr && free[J] ? (*guess)[J][c] : 0.);
          }
        if (method == MultiplierSolve::exact && solver == BandSolver::factorization)
          factored_solve ();
        else if (method == MultiplierSolve::exact)
          iterations = std::max (iterations, conjugate_gradients (tolerance));
        else
          for (std::size_t J = 0; J < n_nodes (); ++J)
            if (free[J])
              x[J] = b[J] / row_sum[J];
        for (std::size_t J = 0; J < n_nodes (); ++J)
          velocity[J][c] = x[J];
      }
    return iterations;
  }

  base::Vec3
  BandSystem::interpolate (const std::size_t k, const std::vector<base::Vec3> &velocity) const
  {
    base::Vec3 v;
    for (std::uint32_t a = start[k]; a < start[k + 1]; ++a)
      v += shapes[a].value * velocity[shapes[a].node];
    return v;
  }
} // namespace spall::coupling
