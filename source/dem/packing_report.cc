#include <spall/dem/cell_grid.h>
#include <spall/dem/packing_report.h>
#include <spall/io/json_writer.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spall::dem
{
  namespace
  {
    /** Largest lambda considered: links longer than 1.5 (R_I + R_J) are not concrete. */
    constexpr double lambda_bound = 1.5;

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
      const double width = std::max (1e-300, report.r_max - report.r_min);
      for (const Sphere &s : spheres)
        ++report.radius_histogram[std::min<std::size_t> (9, static_cast<std::size_t> (10. * (s.radius - report.r_min) / width))];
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
    double deviator = 0.;
    for (unsigned int a = 0; a < 3; ++a)
      for (unsigned int b = 0; b < 3; ++b)
        {
          const double f = fabric[a][b] / static_cast<double> (links) - (a == b ? 1. / 3. : 0.);
          deviator += f * f;
        }
    report.fabric_deviator = std::sqrt (deviator);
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
