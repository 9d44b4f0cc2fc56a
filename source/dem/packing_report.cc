#include <spall/base/exact_sum.h>
#include <spall/dem/cell_grid.h>
#include <spall/dem/packing_report.h>
#include <spall/dem/particle_store.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/order_statistic.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::dem
{
  namespace
  {
    /** Largest lambda considered: links longer than 1.5 (R_I + R_J) are not concrete. */
    constexpr double lambda_bound = 1.5;

    /** The bin of the radius histogram (10 from r_min to r_max) of @p radius. */
    std::size_t
    radius_bin (const double radius, const PackingReport &report)
    {
      const double width = std::max (1e-300, report.r_max - report.r_min);
      return std::min<std::size_t> (9, static_cast<std::size_t> (10. * (radius - report.r_min) / width));
    }

    void
    measure_radii (const std::vector<Sphere> &spheres, PackingReport &report)
    {
      report.r_min = 1e300;
      double volume = 0., sum = 0.;
      for (const Sphere &s : spheres)
        {
          report.r_min = std::min (report.r_min, s.radius);
          report.r_max = std::max (report.r_max, s.radius);
          volume += 4. / 3. * M_PI * s.radius * s.radius * s.radius;
          sum += s.radius;
        }
      report.r_mean = sum / static_cast<double> (spheres.size ());
      report.compactness = volume / report.volume;
      for (const Sphere &s : spheres)
        ++report.radius_histogram[radius_bin (s.radius, report)];
    }

    /** Frobenius norm of the deviator of the fabric <n n> summed over @p links links. */
    double
    deviator_norm (const double (&fabric)[3][3], const std::size_t links)
    {
      double deviator = 0.;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          {
            const double f = fabric[a][b] / static_cast<double> (links) - (a == b ? 1. / 3. : 0.);
            deviator += f * f;
          }
      return std::sqrt (deviator);
    }
  } // namespace

  PackingReport
  analyse_packing (const std::vector<Sphere> &spheres, const PackingDomain &domain, const double volume,
                   const double target_coordination)
  {
    PackingReport report;
    report.count = spheres.size ();
    report.volume = volume;
    if (spheres.empty ())
      return report;
    measure_radii (spheres, report);
    std::vector<Vec3> x (spheres.size ());
    std::vector<std::uint8_t> interior (spheres.size ());
    for (std::size_t i = 0; i < spheres.size (); ++i)
      {
        x[i] = spheres[i].centre;
        const double depth = -domain.signed_distance (x[i]);
        report.max_protrusion = std::max (report.max_protrusion, (spheres[i].radius - depth) / report.r_min);
        interior[i] = depth > 3. * report.r_max;
        report.n_interior += interior[i];
      }
    // Every pair within lambda_bound (R_I + R_J): its ratio D / (R_I + R_J), once per
    // interior end; the target coordination fixes lambda as a quantile of the ratios.
    struct Near
    {
      double ratio;
      Vec3 direction;
    };
    std::vector<Near> near;
    CellGrid grid;
    grid.build (x, x.size (), 2. * lambda_bound * report.r_max);
    grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
      const double sum = spheres[i].radius + spheres[j].radius, d = norm (x[j] - x[i]);
      report.max_overlap = std::max (report.max_overlap, (sum - d) / report.r_min);
      if (d > lambda_bound * sum || !(interior[i] || interior[j]))
        return;
      for (int end = 0; end < int (interior[i]) + int (interior[j]); ++end)
        near.push_back ({d / sum, (1. / d) * (x[j] - x[i])});
    });
    report.max_overlap = std::max (0., report.max_overlap);
    const std::size_t wanted = static_cast<std::size_t> (std::llround (target_coordination * report.n_interior));
    if (report.n_interior == 0 || near.size () < wanted || wanted == 0)
      return report; // too small a packing to have an interior, or too loose
    std::nth_element (near.begin (), near.begin () + static_cast<long> (wanted - 1), near.end (),
                      [] (const Near &a, const Near &b) { return a.ratio < b.ratio; });
    report.lambda = std::max (1., near[wanted - 1].ratio);
    report.lambda_measured = true;
    double fabric[3][3] = {};
    std::size_t links = 0;
    for (const Near &n : near)
      if (n.ratio <= report.lambda)
        {
          ++links;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              fabric[a][b] += n.direction[a] * n.direction[b];
        }
    report.interior_coordination = static_cast<double> (links) / static_cast<double> (report.n_interior);
    report.fabric_deviator = deviator_norm (fabric, links);
    return report;
  }

  namespace
  {
    /** Counts, radii and compactness of the owned DEs of every rank; exact sums in units of R_max. */
    void
    measure_radii_of_pieces (const ParticleStore &p, PackingReport &report)
    {
      double r_min = 1e300, r_max = 0.;
      for (std::size_t i = 0; i < p.n_owned; ++i)
        {
          r_min = std::min (r_min, p.radius[i]);
          r_max = std::max (r_max, p.radius[i]);
        }
      report.count = parallel::sum (p.n_owned);
      report.r_min = parallel::min (r_min);
      report.r_max = parallel::max (r_max);
      std::vector<base::ExactSum> sums (2); // of (R / R_max)^3 and R / R_max: terms near 1, nothing lost
      std::vector<double> histogram (report.radius_histogram.size (), 0.);
      for (std::size_t i = 0; i < p.n_owned; ++i)
        {
          const double q = p.radius[i] / report.r_max;
          sums[0].add (q * q * q);
          sums[1].add (q);
          ++histogram[radius_bin (p.radius[i], report)];
        }
      parallel::sum_in_place (sums);
      parallel::sum_in_place (histogram);
      const double r3 = report.r_max * report.r_max * report.r_max;
      report.compactness = 4. / 3. * M_PI * r3 * sums[0].value () / report.volume;
      report.r_mean = report.r_max * sums[1].value () / static_cast<double> (report.count);
      for (std::size_t b = 0; b < histogram.size (); ++b)
        report.radius_histogram[b] = static_cast<std::size_t> (histogram[b]);
    }
  } // namespace

  PackingReport
  analyse_packing_pieces (const ParticleStore &p, const std::function<double (const Vec3 &)> &signed_distance,
                          const double volume, const double target_coordination)
  {
    PackingReport report;
    report.volume = volume;
    measure_radii_of_pieces (p, report);
    if (report.count == 0)
      return report;
    std::vector<std::uint8_t> interior (p.size ());
    std::size_t n_interior = 0;
    for (std::size_t i = 0; i < p.size (); ++i)
      {
        const double depth = -signed_distance (p.position[i]);
        interior[i] = depth > 3. * report.r_max;
        if (i < p.n_owned)
          {
            report.max_protrusion = std::max (report.max_protrusion, (p.radius[i] - depth) / report.r_min);
            n_interior += interior[i];
          }
      }
    report.n_interior = parallel::sum (n_interior);
    // As analyse_packing(), each interior end counted by its owner.
    std::vector<double> ratio;
    std::vector<Vec3> direction;
    CellGrid grid;
    grid.build (p.position, p.size (), 2. * lambda_bound * report.r_max); // none on a rank: no pair
    grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
      if (i >= p.n_owned && j >= p.n_owned)
        return;
      const double sum = p.radius[i] + p.radius[j], d = norm (p.position[j] - p.position[i]);
      report.max_overlap = std::max (report.max_overlap, (sum - d) / report.r_min);
      if (d > lambda_bound * sum)
        return;
      for (const std::size_t end : {i, j})
        if (end < p.n_owned && interior[end])
          {
            ratio.push_back (d / sum);
            direction.push_back ((1. / d) * (p.position[j] - p.position[i]));
          }
    });
    std::vector<double> worst{report.max_overlap, report.max_protrusion};
    parallel::max_in_place (worst);
    report.max_overlap = std::max (0., worst[0]);
    report.max_protrusion = worst[1];
    const std::size_t wanted = static_cast<std::size_t> (std::llround (target_coordination * report.n_interior));
    if (report.n_interior == 0 || parallel::sum (ratio.size ()) < wanted || wanted == 0)
      return report;
    report.lambda = std::max (1., parallel::kth_smallest (ratio, wanted));
    report.lambda_measured = true;
    std::vector<base::ExactSum> fabric_sums (9);
    std::size_t links = 0;
    for (std::size_t k = 0; k < ratio.size (); ++k)
      if (ratio[k] <= report.lambda)
        {
          ++links;
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              fabric_sums[3 * a + b].add (direction[k][a] * direction[k][b]);
        }
    parallel::sum_in_place (fabric_sums);
    links = parallel::sum (links);
    double fabric[3][3];
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        fabric[a][b] = fabric_sums[3 * a + b].value ();
    report.interior_coordination = static_cast<double> (links) / static_cast<double> (report.n_interior);
    report.fabric_deviator = deviator_norm (fabric, links);
    return report;
  }

  void
  PackingReport::add_to (io::JsonObject &json) const
  {
    json.set ("DEs", static_cast<double> (count));
    json.set ("interior DEs", static_cast<double> (n_interior));
    json.set ("volume", volume);
    json.set ("compactness", compactness);
    json.set ("R min", r_min);
    json.set ("R max", r_max);
    json.set ("R mean", r_mean);
    io::JsonObject &histogram = json.child ("radius histogram (10 bins from R min to R max)");
    for (std::size_t b = 0; b < radius_histogram.size (); ++b)
      histogram.set ("bin " + std::to_string (b + 1), static_cast<double> (radius_histogram[b]));
    json.set ("lambda", lambda);
    json.set ("interior coordination", interior_coordination);
    json.set ("fabric deviator norm", fabric_deviator);
    json.set ("max overlap / R min", max_overlap);
    json.set ("max protrusion / R min", max_protrusion);
  }

  std::string
  PackingReport::text () const
  {
    std::ostringstream out;
    out << count << " DEs, compactness " << compactness << ", R " << r_min << " .. " << r_max << " (mean "
        << r_mean << "), lambda " << lambda << " for interior coordination " << interior_coordination
        << " (" << n_interior << " interior DEs), fabric deviator " << fabric_deviator << ", max overlap "
        << max_overlap << " R_min, max protrusion " << max_protrusion << " R_min; radii per bin:";
    for (const std::size_t c : radius_histogram)
      out << " " << c;
    return out.str ();
  }
} // namespace spall::dem
