#include <spall/parallel/reductions.h>
#include <spall/time/eigenfrequency_estimate.h>

#include <cmath>
#include <stdexcept>

namespace spall::time
{
  std::size_t
  PowerIterate::index_of (const Part &part) const
  {
    for (std::size_t p = 0; p < parts.size (); ++p)
      if (parts[p].get () == &part)
        return p;
    throw std::logic_error ("power iteration: the interaction's part is not one of the scene's");
  }

  EigenfrequencyEstimate
  estimate_largest_eigenfrequency (const std::vector<std::unique_ptr<Part>> &parts,
                                   const std::vector<std::unique_ptr<Interaction>> &interactions,
                                   const unsigned int max_iterations, const double tolerance)
  {
    EigenfrequencyEstimate result;
    std::vector<std::vector<double>> x (parts.size ()), y (parts.size ());
    for (std::size_t p = 0; p < parts.size (); ++p)
      {
        x[p].resize (parts[p]->n_dofs ());
        y[p].resize (parts[p]->n_dofs ());
        parts[p]->power_iteration_start (x[p]);
      }
    auto dot_all = [&] (const auto &a, const auto &b) {
      double s = 0.;
      for (std::size_t p = 0; p < a.size (); ++p)
        for (std::size_t k = 0; k < a[p].size (); ++k)
          s += a[p][k] * b[p][k];
      return parallel::sum (s);
    };
    // The start vector within the constraints: projected as each iterate will be.
    PowerIterate start (parts, y, x);
    for (const auto &interaction : interactions)
      interaction->project_scaled (start);
    PowerIterate iterate (parts, x, y);
    double lambda = 0.;
    for (unsigned int it = 0; it < max_iterations; ++it)
      {
        const double x_norm = std::sqrt (dot_all (x, x));
        if (x_norm == 0.)
          break;
        for (auto &v : x)
          for (double &c : v)
            c /= x_norm;
        for (std::size_t p = 0; p < parts.size (); ++p)
          parts[p]->apply_scaled_stiffness (x[p], y[p]);
        for (const auto &interaction : interactions)
          interaction->add_scaled_stiffness (iterate);
        for (const auto &interaction : interactions)
          interaction->project_scaled (iterate);
        const double rayleigh = dot_all (x, y);
        result.last_change = lambda > 0. ? std::abs (rayleigh - lambda) / lambda : 1.;
        lambda = rayleigh;
        result.iterations = it + 1;
        x.swap (y);
        if (it > 5 && result.last_change < tolerance)
          break;
      }
    result.omega_max = lambda > 0. ? std::sqrt (lambda) : 0.;
    return result;
  }
} // namespace spall::time
