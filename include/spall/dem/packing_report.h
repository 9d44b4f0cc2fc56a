#pragma once

#include <spall/dem/dense_packing.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace spall::io
{
  class JsonObject;
}

namespace spall::dem
{
  /** The figures by which a packing is judged ([pack], MODEL §2). */
  struct PackingReport
  {
    std::size_t count = 0, n_interior = 0;
    double volume = 0., compactness = 0.;
    double r_min = 0., r_max = 0., r_mean = 0.;
    /** Counts of radii in 10 equal bins between r_min and r_max. */
    std::array<std::size_t, 10> radius_histogram{};
    /**
     * Interaction coefficient giving the target mean coordination of interior DEs;
     * measured only if the packing has interior DEs enough (a zone thicker than about
     * 6 R_max).
     */
    double lambda = 1., interior_coordination = 0.;
    bool lambda_measured = false;
    /** Frobenius norm of the deviator of the fabric tensor <n n> of the links. */
    double fabric_deviator = 0.;
    /** Largest overlap of two DEs and largest protrusion through the surface, in R_min. */
    double max_overlap = 0., max_protrusion = 0.;

    void add_to (io::JsonObject &json) const;
    std::string text () const;
  };

  /**
   * Measures @p spheres in @p domain (of @p volume): compactness, radii, the lambda for
   * which the interior DEs (farther than 3 R_max from the surface, out of reach of
   * boundary effects) have @p target_coordination links on average (MODEL §2), and
   * the fabric of those links.
   */
  PackingReport analyse_packing (const std::vector<Sphere> &spheres, const PackingDomain &domain,
                                 double volume, double target_coordination = 12.);

  struct ParticleStore;
  /**
   * The same figures for a packing held in pieces by the ranks: @p particles holds this
   * rank's DEs (owned) and copies of the others' DEs within 3 R_max of them (ghosts);
   * @p signed_distance is the domain's. Each pair is seen from its owned ends, the sums
   * are exact (base::ExactSum) and lambda is an exact quantile over the ranks
   * (parallel::kth_smallest): the same report for any number of ranks. Lambda, the
   * counts, radii, overlap and protrusion are those analyse_packing() finds on the
   * whole; compactness and fabric may differ from it in the last bits. Collective.
   */
  PackingReport analyse_packing_pieces (const ParticleStore &particles,
                                        const std::function<double (const Vec3 &)> &signed_distance,
                                        double volume, double target_coordination = 12.);
} // namespace spall::dem
