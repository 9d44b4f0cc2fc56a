// The distribution of the DE assembly among MPI ranks: who owns which DE, when DEs
// migrate, and their share of the load when the scene repartitions the host mesh
// (DemPart, see dem_part.h).
#include <deal.II/base/exceptions.h>

#include <spall/dem/de_migration.h>
#include <spall/dem/dem_part.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  namespace
  {
    /**
     * Where the DEs count for the partition: for each point, the point itself, or, when
     * it lies outside the coarse mesh's trilinear cells (near a curved boundary that
     * the cells cut, or flown off), the point moved towards the middle of the mesh
     * until a cell holds it; with the rank owning that cell, or HostMesh::outside if
     * none did. The same answer on every rank.
     */
    std::vector<unsigned int>
    place_in_cells (const mesh::HostMesh &mesh, std::vector<Vec3> &points)
    {
      const Vec3 middle = 0.5 * (mesh.lower_corner () + mesh.upper_corner ());
      std::vector<unsigned int> owner = mesh.owner_ranks (points);
      for (int attempt = 0; attempt < 30; ++attempt)
        {
          std::vector<std::size_t> lost;
          for (std::size_t s = 0; s < owner.size (); ++s)
            if (owner[s] == mesh::HostMesh::outside)
              lost.push_back (s);
          if (parallel::max (lost.size ()) == 0)
            break;
          std::vector<Vec3> moved;
          for (const std::size_t s : lost)
            moved.push_back (middle + 0.9 * (points[s] - middle));
          const std::vector<unsigned int> found = mesh.owner_ranks (moved);
          for (std::size_t k = 0; k < lost.size (); ++k)
            {
              points[lost[k]] = moved[k];
              owner[lost[k]] = found[k];
            }
        }
      return owner;
    }
  } // namespace

  void
  DemPart::take_owned (const std::vector<Sphere> &spheres)
  {
    std::vector<Vec3> centres (spheres.size ());
    double sum = 0.;
    for (std::size_t s = 0; s < spheres.size (); ++s)
      {
        centres[s] = spheres[s].centre;
        sum += spheres[s].radius;
        max_radius = std::max (max_radius, spheres[s].radius);
      }
    mean_radius = sum / static_cast<double> (spheres.size ());
    n_global = spheres.size ();
    const std::vector<unsigned int> owner = place_in_cells (*host, centres);
    const unsigned int me = parallel::this_rank ();
    std::vector<double> by_id;
    by_id.swap (surface_factors); // indexed by id: kept for the owned DEs only
    for (std::size_t s = 0; s < spheres.size (); ++s)
      if (owner[s] == me || (owner[s] == mesh::HostMesh::outside && me == 0))
        {
          particles.add (s, spheres[s].centre, spheres[s].radius);
          if (!by_id.empty ())
            surface_factors.push_back (by_id[s]);
        }
  }

  void
  DemPart::distribute_pieces ()
  {
    std::vector<Vec3> placed = particles.owned_positions ();
    const std::vector<unsigned int> destination = place_in_cells (*host, placed);
    CohesiveLinks none;
    std::vector<ContactLinks::State> no_contacts;
    migrate (particles, destination, none, nullptr, no_contacts);
  }

  double
  DemPart::ghost_reach () const
  {
    // Every link and every contact candidate of an owned DE must find its other DE
    // here until the next redistribution, while the ownership stays as it is.
    const double longest_link = parallel::max (cohesive.max_length (particles));
    return std::max (2. * lambda * max_radius, longest_link) + skin;
  }

  void
  DemPart::update_distribution ()
  {
    {
      base::ScopedPhase phase (distribution_time, "ghost refresh");
      ghosts.refresh (particles);
    }
    if (!contacts && parallel::n_ranks () == 1)
      return; // nothing depends on the positions at the last build
    double moved = 0.;
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      moved = std::max (moved, norm_square (particles.position[i] - positions_at_build[i]));
    if (parallel::max (moved) > 0.25 * skin * skin)
      {
        ++skin_rebuilds;
        base::ScopedPhase phase (distribution_time, "redistribution");
        redistribute ();
      }
  }

  void
  DemPart::after_repartition ()
  {
    redistribute ();
  }

  void
  DemPart::redistribute ()
  {
    std::vector<Vec3> placed = particles.owned_positions ();
    const std::vector<unsigned int> destination = place_in_cells (*host, placed);
    const double reach = ghost_reach ();
    std::vector<ContactLinks::State> contact_states;
    migrations += migrate (particles, destination, cohesive, contacts.get (), contact_states);
    rebuild_local_lists (reach, contact_states);
    // An event the interactions that index the DEs see through layout().
    ++redistributions;
  }

  void
  DemPart::rebuild_local_lists (const double reach, const std::vector<ContactLinks::State> &contact_states,
                                const double extra_reach)
  {
    built_reach = reach;
    locate_host_cells ();
    ghosts.build (particles, reach + extra_reach);
    cohesive.localize (particles, reach);
    bonded_keys = cohesive.bonded_pair_keys ();
    localize_groups ();
    if (contacts)
      contacts->rebuild (particles, bonded_keys, contact_states, extra_reach);
    for (auto &wall : walls)
      wall.redistribute (particles);
    positions_at_build = particles.owned_positions ();
  }

  // Work per step, in DE updates: one per DE, and a link or contact evaluation, 4 DE
  // updates, for each held link and contact candidate.
  double
  DemPart::local_load () const
  {
    return static_cast<double> (particles.n_owned) +
           4. * static_cast<double> (cohesive.size () + (contacts ? contacts->n_candidates () : 0));
  }

  // The same work shared among the owned DEs: half of each pair to each owned end.
  std::vector<unsigned int>
  DemPart::de_costs () const
  {
    std::vector<unsigned int> cost (particles.n_owned, 1);
    auto share = [&] (const std::vector<std::uint32_t> &first, const std::vector<std::uint32_t> &second) {
      for (std::size_t l = 0; l < first.size (); ++l)
        for (const std::uint32_t i : {first[l], second[l]})
          if (i < particles.n_owned)
            cost[i] += 2;
    };
    share (cohesive.first, cohesive.second);
    if (contacts)
      contacts->visit_pairs (share);
    return cost;
  }

  void
  DemPart::add_cell_weights (std::vector<unsigned int> &weights) const
  {
    const std::vector<unsigned int> cost = de_costs ();
    for (std::size_t i = 0; i < particles.n_owned; ++i)
      if (particles.host_cell[i] >= 0)
        {
          AssertIndexRange (static_cast<std::size_t> (particles.host_cell[i]), weights.size ());
          weights[particles.host_cell[i]] += cost[i];
        }
  }

  void
  DemPart::locate_host_cells ()
  {
    // A DE outside the mesh's cells (near a curved boundary the cells cut, or flown
    // off) counts where place_in_cells put it: at its point moved towards the middle.
    std::vector<Vec3> placed = particles.owned_positions ();
    std::vector<int> cells = host->owned_cells_of (placed);
    const Vec3 middle = 0.5 * (host->lower_corner () + host->upper_corner ());
    for (int attempt = 0; attempt < 30; ++attempt)
      {
        std::vector<std::size_t> lost;
        for (std::size_t i = 0; i < cells.size (); ++i)
          if (cells[i] < 0)
            lost.push_back (i);
        if (lost.empty ())
          break;
        std::vector<Vec3> moved;
        for (const std::size_t i : lost)
          moved.push_back (placed[i] = middle + 0.9 * (placed[i] - middle));
        const std::vector<int> found = host->owned_cells_of (moved);
        for (std::size_t k = 0; k < lost.size (); ++k)
          cells[lost[k]] = found[k];
      }
    std::fill (particles.host_cell.begin (), particles.host_cell.end (), -1);
    std::copy (cells.begin (), cells.end (), particles.host_cell.begin ());
  }

  void
  DemPart::localize_groups ()
  {
    for (auto &motion : imposed)
      motion.group.localize (particles);
    for (auto &load : point_loads)
      load.group.localize (particles);
    for (auto &probe : probes)
      probe.localize (particles);
  }
} // namespace spall::dem
