// The DEs a DemPart starts with (dem_part.h): the zone's packing, its report, the lambda
// and compactness that 'auto' takes, and its DEs without a cohesive partner dropped.
// A whole packing is checked by every rank alike; a packing in pieces (`dense layered`,
// a packing file) is sent to the owners of its DEs' cells first, then measured and
// checked by the ranks together, each from its own DEs and copies of its neighbours':
// no rank holds the whole packing, and the result is the same for any number of ranks
// ([mpi]).
#include <deal.II/base/parameter_handler.h>

#include <spall/base/exact_sum.h>
#include <spall/base/exceptions.h>
#include <spall/dem/dem_part.h>
#include <spall/dem/surface_correction.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>

namespace spall::dem
{
  namespace
  {
    /** The value of an 'auto' entry: the one given, else the packing's measure. */
    double
    given_or_measured (const std::optional<double> &given, const std::optional<double> &measured,
                       const char *entry, const std::string &where)
    {
      base::check_input (given || measured, where + ", entry '" + entry + "': 'auto' needs a dense "
                                             "packing (Packing/Type = dense or dense layered, or a file written by "
                                             "'spall pack') that measures it; lambda needs interior "
                                             "DEs, farther than 3 R_max from the surface");
      return given ? *given : *measured;
    }

    /** Refuses the surface correction where the zone's surface is not known. */
    void
    check_surface_known (const ZonePacking &packing, const std::string &where)
    {
      base::check_input (static_cast<bool> (packing.signed_distance),
                         where + ", entry 'Surface stiffness correction': it needs the surface of the "
                                 "DEM zone, which a gmsh mesh has only for a 'Zone' of boxes, spheres "
                                 "and cylinders");
    }
  } // namespace

  void
  DemPart::place_packing (dealii::ParameterHandler &prm, const std::string &scene_file,
                          const std::optional<double> &lambda_given, const std::optional<double> &compactness_given)
  {
    const std::string where = scene_file + ", subsection 'DEM'";
    ZonePacking packing = pack_zone (prm, *host, scene_file, PackingHeld::in_pieces);
    if (packing.in_pieces)
      {
        take_pieces (packing);
        if (packing.report_to_make)
          measure_pieces (packing);
      }
    lambda = given_or_measured (lambda_given, packing.lambda, "Interaction coefficient", where);
    compactness = given_or_measured (compactness_given, packing.compactness, "Compactness", where);
    packing_report = packing.report;
    if (packing.in_pieces)
      drop_unlinked_pieces (packing, where);
    else
      take_owned (keep_linked (packing, where));
  }

  std::vector<Sphere>
  DemPart::keep_linked (const ZonePacking &packing, const std::string &where)
  {
    const std::vector<Sphere> &spheres = packing.spheres;
    // A DE without any cohesive link would be a loose grain inside the concrete (and
    // flies off under any motion): such packing defects are dropped. Every rank checks
    // the whole zone, so the global ids do not depend on the ranks.
    ParticleStore trial;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      trial.add (s, spheres[s].centre, spheres[s].radius);
    std::vector<std::uint32_t> partners;
    std::vector<double> factors;
    if (surface_correction.exponent == 0.)
      partners = CohesiveLinks::count_partners (trial, lambda); // no link stored ([mpi])
    else
      {
        // The correction weighs each DE's links: they are made, over the whole zone.
        CohesiveLinks trial_links;
        trial_links.create (trial, lambda, law);
        partners = trial.n_initial_links;
        check_surface_known (packing, where);
        std::vector<double> depth (spheres.size ());
        for (std::size_t s = 0; s < spheres.size (); ++s)
          depth[s] = -packing.signed_distance (spheres[s].centre);
        factors = surface_stiffness_factors (trial, trial_links, compactness, depth, 3. * trial.max_radius (),
                                             surface_correction);
      }
    std::vector<Sphere> kept;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      if (partners[s] > 0 || spheres.size () == 1)
        {
          kept.push_back (spheres[s]);
          if (!factors.empty ())
            surface_factors.push_back (factors[s]);
        }
    n_dropped = spheres.size () - kept.size ();
    return kept;
  }

  void
  DemPart::take_pieces (ZonePacking &packing)
  {
    for (std::size_t s = 0; s < packing.spheres.size (); ++s)
      particles.add (packing.ids[s], packing.spheres[s].centre, packing.spheres[s].radius);
    packing.spheres = {};
    packing.ids = {};
    distribute_pieces ();
  }

  void
  DemPart::measure_pieces (ZonePacking &packing)
  {
    // Every pair the report looks at is within 1.5 (R_I + R_J) <= 3 R_max.
    ghosts.build (particles, 3. * parallel::max (particles.max_radius ()));
    const ZonePacking::ReportToMake &to_make = *packing.report_to_make;
    adopt_dense_report (packing, analyse_packing_pieces (particles, packing.signed_distance, to_make.volume),
                        to_make);
    particles.drop_ghosts ();
  }

  std::vector<std::uint32_t>
  DemPart::partners_of_pieces (const ZonePacking &packing, const std::string &where)
  {
    const double largest = parallel::max (particles.max_radius ());
    const double link_reach = 2. * lambda * largest;
    if (surface_correction.exponent == 0.)
      {
        ghosts.build (particles, link_reach);
        std::vector<std::uint32_t> partners = CohesiveLinks::count_partners (particles, lambda);
        partners.resize (particles.n_owned);
        return partners;
      }
    // The factor of an owned DE weighs the links of the DEs it is linked to: the copies
    // reach two link lengths, and the trial links join all of them.
    check_surface_known (packing, where);
    ghosts.build (particles, 2. * link_reach);
    ParticleStore trial = particles;
    trial.n_owned = trial.size ();
    CohesiveLinks trial_links;
    trial_links.create (trial, lambda, law);
    std::vector<double> depth (trial.size ());
    for (std::size_t i = 0; i < trial.size (); ++i)
      depth[i] = -packing.signed_distance (trial.position[i]);
    surface_factors = surface_stiffness_factors (trial, trial_links, compactness, depth, 3. * largest,
                                                 surface_correction, particles.n_owned);
    surface_factors.resize (particles.n_owned);
    return {trial.n_initial_links.begin (), trial.n_initial_links.begin () + static_cast<long> (particles.n_owned)};
  }

  void
  DemPart::drop_unlinked_pieces (const ZonePacking &packing, const std::string &where)
  {
    const std::size_t n_packed = parallel::sum (particles.n_owned);
    const std::vector<std::uint32_t> partners = partners_of_pieces (packing, where);
    particles.drop_ghosts ();
    // As keep_linked(): the DEs without a partner go, and the ids close up in order.
    std::vector<ParticleStore::Record> kept;
    std::vector<double> kept_factors;
    std::vector<std::uint64_t> dropped;
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      if (partners[i] > 0 || n_packed == 1)
        {
          kept.push_back (particles.record (i));
          if (!surface_factors.empty ())
            kept_factors.push_back (surface_factors[i]);
        }
      else
        dropped.push_back (particles.global_id[i]);
    dropped = parallel::all_gather (dropped);
    std::sort (dropped.begin (), dropped.end ());
    for (ParticleStore::Record &r : kept)
      r.global_id -= static_cast<std::uint64_t> (std::lower_bound (dropped.begin (), dropped.end (), r.global_id) -
                                                 dropped.begin ());
    particles.assign_owned (std::move (kept));
    surface_factors = std::move (kept_factors);
    n_dropped = dropped.size ();
    n_global = n_packed - n_dropped;
    // The radii's mean by an exact sum, in units of the largest: the same for any ranks.
    max_radius = parallel::max (particles.max_radius ());
    std::vector<base::ExactSum> sum (1);
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      sum[0].add (particles.radius[i] / max_radius);
    parallel::sum_in_place (sum);
    mean_radius = max_radius * sum[0].value () / static_cast<double> (n_global);
  }
} // namespace spall::dem
