#include <spall/base/exact_sum.h>
#include <spall/base/exceptions.h>
#include <spall/dem/cell_grid.h>
#include <spall/dem/layered_packing.h>
#include <spall/dem/packing_layers.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/index_exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>

namespace spall::dem
{
  namespace
  {
    /** A DE as it travels between ranks. */
    struct Record
    {
      std::uint32_t id;
      Vec3 x;
      double radius;
    };

    /** A share of a pair's correction for a DE of another rank, and whose it is. */
    struct PendingMove
    {
      std::uint32_t id;
      base::ExactVec3 move;
    };

    /**
     * Pair of local DEs i and j. In one layer, both move when the pair is relaxed; across
     * two layers (@c deferred), i (in the even layer) moves then and j's share is
     * added to its pending move, made at the end of the even layers' turn.
     */
    struct Pair
    {
      std::uint32_t i, j, deferred;
    };

    /** One rank's share of a layered dense packing: its slab of layers and copies of the two next to it. */
    class LayeredPacker
    {
    public:
      LayeredPacker (const PackingDomain &domain, const DensePackingSettings &settings);
      /** This rank's DEs at the end, with their final radii. */
      std::vector<Record> run (DensePackingStats &stats);
      /** The number of DEs, on all ranks. */
      std::size_t n_des () const { return n_global; }

    private:
      /** The blocks' volumes and counts, the slabs, and this rank's DEs. */
      std::vector<Record> share_layers_and_draw ();
      void draw_block (std::size_t block, const Vec3 &lower, const Vec3 &upper, std::uint32_t first_id,
                       std::size_t count, std::vector<Record> &out) const;
      /** DEs to the layers (and ranks) their centres are in, copies of the next layers, coarse pairs. */
      void rebuild_layers (std::vector<Record> own, bool moving_far);
      std::vector<Record> migrate (std::vector<Record> own) const;
      std::vector<Record> neighbours_copies (const std::vector<Record> &own) const;
      void index_local (std::vector<Record> records);
      void build_coarse_pairs ();
      void build_fine_pairs ();
      /** The owned DEs, with their radii as drawn or (@p final_radii) as they end. */
      std::vector<Record> owned_records (bool final_radii) const;
      void sweep (double &worst_overlap, double &worst_protrusion);
      void relax_layer (unsigned int layer, double &worst_overlap, double &worst_protrusion);
      /** Adds the deferred shares to their DEs, across ranks. */
      void make_pending_moves ();
      void refresh_copies ();
      /** Largest squared moves of an owned DE since the fine and the coarse rebuild. */
      std::array<double, 2> largest_moves () const;

      bool owned (const std::size_t i) const { return i >= own_begin && i < own_end; }

      const PackingDomain &domain;
      const DensePackingSettings settings;
      const RadiusRange radii;
      const double skin, coarse_skin;
      /** The skin of the coarse list as built: coarse_skin, or skin while DEs move far at every sweep. */
      double built_skin = 0.;
      const PackingLayers layers;
      const unsigned int me, n_ranks;
      double volume = 0., scale = 0.5, size = 1.;
      std::size_t n_global = 0;
      std::vector<unsigned int> layer_owner;
      /** This rank's layers: [first_layer, end_layer). */
      unsigned int first_layer = 0, end_layer = 0;

      /** Local DEs, owned and copies, sorted by layer, cell, id; the owned ones in [own_begin, own_end). */
      std::vector<std::uint32_t> id;
      std::vector<Vec3> x;
      std::vector<double> radius, r;
      std::vector<unsigned int> layer;
      std::size_t own_begin = 0, own_end = 0;
      /** Local index of each global id held here (others: stale). */
      std::vector<std::uint32_t> local_of;
      /** Local DEs of owned layer first_layer + k: [layer_start[k], layer_start[k + 1]). */
      std::vector<std::size_t> layer_start;
      parallel::IndexExchange copies;
      /** Pairs by owned layer (CSR over layer_start's layers), ordered by i then j's id. */
      std::vector<Pair> coarse, fine;
      std::vector<std::size_t> coarse_start, fine_start;
      std::vector<Vec3> at_coarse_build, at_fine_build;
      std::vector<std::uint8_t> near_surface;
      /** Deferred shares by local DE, and the DEs that have one. */
      std::vector<base::ExactVec3> pending;
      std::vector<std::uint8_t> has_pending;
      std::vector<std::uint32_t> pending_list;
    };

    // A layer is at least as thick as the coarse reach of a pair (2 R_max and the
    // coarse skin), so that every listed pair lies in one layer or two next to each
    // other; and at least 16 mean radii, so that few pairs cross layers.
    LayeredPacker::LayeredPacker (const PackingDomain &d, const DensePackingSettings &s)
      : domain (d)
      , settings (s)
      , radii (s)
      , skin (0.5 * radii.r_min)
      , coarse_skin (3.0 * radii.r_min)
      , layers (d.lower, d.upper, std::max (1.05 * (2. * radii.r_max + coarse_skin), 16. * s.mean_radius))
      , me (parallel::this_rank ())
      , n_ranks (parallel::n_ranks ())
    {}

    std::vector<Record>
    LayeredPacker::share_layers_and_draw ()
    {
      // The volumes, each block's by one rank (layers in equal numbers): an exact sum.
      const PackingBlocks blocks (layers, 16. * settings.mean_radius);
      const std::size_t n_blocks = blocks.count ();
      std::vector<double> block_volumes (n_blocks, 0.), equal (layers.size (), 1.);
      const std::vector<unsigned int> counting_owner = slab_owners (equal, n_ranks);
      for (std::size_t b = 0; b < n_blocks; ++b)
        if (counting_owner[blocks.layer_of (b)] == me)
          {
            Vec3 lower, upper;
            blocks.bounds (b, lower, upper);
            block_volumes[b] = volume_inside (domain, lower, upper, 0.5 * settings.mean_radius);
          }
      if (n_ranks > 1)
        parallel::sum_in_place (block_volumes);
      volume = std::accumulate (block_volumes.begin (), block_volumes.end (), 0.);
      base::check_input (volume > 0., "dense packing: the region is empty (volume 0)");
      const double per_volume = settings.count > 0 ? static_cast<double> (settings.count) / volume
                                                   : settings.target_compactness / (4. / 3. * M_PI * radii.mean_cube);
      // Each block's count by rounding the running total: the counts add up to the total's.
      std::vector<std::size_t> count (n_blocks), first_id (n_blocks + 1, 0);
      std::vector<double> layer_weight (layers.size (), 0.);
      double running = 0.;
      for (std::size_t b = 0; b < n_blocks; ++b)
        {
          const double before = running;
          running += block_volumes[b] * per_volume;
          count[b] = static_cast<std::size_t> (std::llround (running) - std::llround (before));
          first_id[b + 1] = first_id[b] + count[b];
          layer_weight[blocks.layer_of (b)] += static_cast<double> (count[b]);
        }
      n_global = first_id[n_blocks];
      base::check_input (n_global > 0 && n_global < 2000000000,
                         "dense packing: the region of volume " + std::to_string (volume) + " m^3 gives " +
                           std::to_string (n_global) + " DEs of mean radius " +
                           std::to_string (settings.mean_radius) + " m");
      layer_owner = slab_owners (layer_weight, n_ranks);
      first_layer = layers.size ();
      end_layer = 0;
      for (unsigned int l = 0; l < layers.size (); ++l)
        if (layer_owner[l] == me)
          {
            first_layer = std::min (first_layer, l);
            end_layer = l + 1;
          }
      first_layer = std::min (first_layer, end_layer);
      std::vector<Record> own;
      for (std::size_t b = 0; b < n_blocks; ++b)
        if (layer_owner[blocks.layer_of (b)] == me)
          {
            Vec3 lower, upper;
            blocks.bounds (b, lower, upper);
            draw_block (b, lower, upper, static_cast<std::uint32_t> (first_id[b]), count[b], own);
          }
      local_of.assign (n_global, 0);
      return own;
    }

    void
    LayeredPacker::draw_block (const std::size_t b, const Vec3 &lower, const Vec3 &upper, const std::uint32_t first_id,
                               const std::size_t count, std::vector<Record> &out) const
    {
      // A generator per block, seeded by the seed and the block: the draw does not
      // depend on which rank makes it.
      std::seed_seq seeds{static_cast<std::uint32_t> (settings.seed), static_cast<std::uint32_t> (settings.seed >> 32),
                          static_cast<std::uint32_t> (b), static_cast<std::uint32_t> (std::uint64_t (b) >> 32)};
      std::mt19937_64 random (seeds);
      std::uniform_real_distribution<double> unit (0., 1.);
      const std::size_t start = out.size ();
      for (std::size_t k = 0; k < count; ++k)
        out.push_back ({static_cast<std::uint32_t> (first_id + k), {}, radii.draw (unit (random))});
      for (std::size_t k = start; k < out.size (); ++k)
        for (int attempt = 0;; ++attempt)
          {
            base::check_input (attempt < 10000000, "dense packing: no point found inside the region");
            out[k].x = lower + Vec3{unit (random) * (upper.x - lower.x), unit (random) * (upper.y - lower.y),
                                    unit (random) * (upper.z - lower.z)};
            if (domain.signed_distance (out[k].x) < 0.)
              break;
          }
    }

    std::vector<Record>
    LayeredPacker::migrate (std::vector<Record> own) const
    {
      if (n_ranks == 1)
        return own;
      std::vector<parallel::ByteBuffer> outgoing (n_ranks);
      std::vector<Record> kept;
      for (const Record &rec : own)
        {
          const unsigned int owner = layer_owner[layers.layer_of (rec.x)];
          if (owner == me)
            kept.push_back (rec);
          else
            outgoing[owner].put (rec);
        }
      for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
        while (!in.exhausted ())
          kept.push_back (in.get<Record> ());
      return kept;
    }

    std::vector<Record>
    LayeredPacker::neighbours_copies (const std::vector<Record> &own) const
    {
      if (n_ranks == 1)
        return {};
      // The owners of the layers just before and just after this rank's slab hold copies.
      std::vector<parallel::ByteBuffer> outgoing (n_ranks);
      for (const Record &rec : own)
        {
          const unsigned int l = layers.layer_of (rec.x);
          for (const unsigned int next : {l - 1, l + 1})
            if (next < layers.size () && layer_owner[next] != me)
              outgoing[layer_owner[next]].put (rec);
        }
      std::vector<Record> received;
      for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
        while (!in.exhausted ())
          received.push_back (in.get<Record> ());
      return received;
    }

    void
    LayeredPacker::rebuild_layers (std::vector<Record> own, const bool moving_far)
    {
      // While the DEs move farther than the coarse skin allows at every sweep (the
      // growth, and the first relaxation of the random draw: most of the sweeps once
      // the protrusion is over-relaxed), the coarse list would be rebuilt at every
      // sweep: it is then made with the fine skin, among 2.6 times fewer candidates
      // (measured on 118,000 DEs: the rebuilds 10.1 s -> 5.1 s, the packing 14.3 s ->
      // 8.3 s).
      built_skin = moving_far ? skin : coarse_skin;
      own = migrate (std::move (own));
      std::vector<Record> all = neighbours_copies (own);
      all.insert (all.end (), own.begin (), own.end ());
      index_local (std::move (all));
      build_coarse_pairs ();
    }

    void
    LayeredPacker::index_local (std::vector<Record> records)
    {
      // By layer, then by cell of 2 R_max (neighbours close in memory: the sweeps hit
      // the cache), then by id: an order set by the DEs, not by the ranks.
      struct Key
      {
        unsigned int layer;
        std::uint64_t cell;
        std::uint32_t id, record;
        bool operator< (const Key &o) const
        {
          return layer != o.layer ? layer < o.layer : cell != o.cell ? cell < o.cell : id < o.id;
        }
      };
      std::vector<Key> key (records.size ());
      const double h = 2. * radii.r_max;
      for (std::size_t k = 0; k < records.size (); ++k)
        {
          std::uint64_t cell = 0;
          for (int d = 2; d >= 0; --d)
            cell = (cell << 21) |
                   static_cast<std::uint64_t> (std::clamp (std::floor ((records[k].x[d] - domain.lower[d]) / h), 0., 2097151.));
          key[k] = {layers.layer_of (records[k].x), cell, records[k].id, static_cast<std::uint32_t> (k)};
        }
      std::sort (key.begin (), key.end ());
      const std::size_t n = records.size ();
      id.resize (n);
      x.resize (n);
      radius.resize (n);
      r.resize (n);
      layer.resize (n);
      for (std::size_t k = 0; k < n; ++k)
        {
          const Record &rec = records[key[k].record];
          id[k] = rec.id;
          x[k] = rec.x;
          radius[k] = rec.radius;
          layer[k] = key[k].layer;
          local_of[rec.id] = static_cast<std::uint32_t> (k);
        }
      const auto first_in = [&] (unsigned int l) {
        return static_cast<std::size_t> (std::lower_bound (layer.begin (), layer.end (), l) - layer.begin ());
      };
      own_begin = first_in (first_layer);
      own_end = first_in (end_layer);
      layer_start.resize (end_layer - first_layer + 1);
      for (unsigned int l = first_layer; l <= end_layer; ++l)
        layer_start[l - first_layer] = first_in (l);
      if (n_ranks > 1)
        {
          std::vector<std::vector<std::uint32_t>> held_from (n_ranks);
          for (std::size_t k = 0; k < n; ++k)
            if (!owned (k))
              held_from[layer_owner[layer[k]]].push_back (id[k]);
          copies.build (held_from);
        }
      pending.assign (n, {});
      has_pending.assign (n, 0);
      pending_list.clear ();
      at_coarse_build.assign (x.begin () + own_begin, x.begin () + own_end);
    }

    void
    LayeredPacker::build_coarse_pairs ()
    {
      const std::size_t n = x.size ();
      std::vector<double> full (n);
      for (std::size_t i = 0; i < n; ++i)
        full[i] = size * radius[i];
      // Each pair under the DE that moves first: in one layer the lower index, across
      // two the one in the even layer. Only the owner of that DE keeps the pair.
      std::vector<Pair> found;
      CellGrid grid;
      grid.build (x, n, 2. * size * radii.r_max + built_skin);
      grid.for_each_candidate_pair_by_cell ([&] (std::size_t i, std::size_t j) {
        const double reach = full[i] + full[j] + built_skin;
        if (norm_square (x[j] - x[i]) >= reach * reach)
          return;
        const bool across = layer[i] != layer[j];
        if (across ? layer[j] % 2 == 0 : j < i)
          std::swap (i, j);
        if (owned (i))
          found.push_back ({static_cast<std::uint32_t> (i), static_cast<std::uint32_t> (j), across});
      });
      // By first DE (in the local order; a counting sort), then by the partner's id: an
      // order that does not depend on how the ranks index their DEs.
      std::vector<std::size_t> start (n + 1, 0);
      for (const Pair &p : found)
        ++start[p.i + 1];
      std::partial_sum (start.begin (), start.end (), start.begin ());
      coarse.resize (found.size ());
      std::vector<std::size_t> next (start.begin (), start.end () - 1);
      for (const Pair &p : found)
        coarse[next[p.i]++] = p;
      for (std::size_t i = own_begin; i < own_end; ++i)
        std::sort (coarse.begin () + static_cast<std::ptrdiff_t> (start[i]),
                   coarse.begin () + static_cast<std::ptrdiff_t> (start[i + 1]),
                   [&] (const Pair &a, const Pair &b) { return id[a.j] < id[b.j]; });
      coarse_start.resize (layer_start.size ());
      for (std::size_t l = 0; l < layer_start.size (); ++l)
        coarse_start[l] = start[layer_start[l]];
    }

    void
    LayeredPacker::build_fine_pairs ()
    {
      fine.clear ();
      fine_start.assign (layer_start.size (), 0);
      for (std::size_t l = 0; l + 1 < layer_start.size (); ++l)
        {
          fine_start[l] = fine.size ();
          for (std::size_t k = coarse_start[l]; k < coarse_start[l + 1]; ++k)
            {
              const Pair &p = coarse[k];
              const double reach = size * radius[p.i] + size * radius[p.j] + skin;
              if (norm_square (x[p.j] - x[p.i]) < reach * reach)
                fine.push_back (p);
            }
        }
      fine_start.back () = fine.size ();
      near_surface.resize (own_end - own_begin);
      for (std::size_t i = own_begin; i < own_end; ++i)
        near_surface[i - own_begin] = domain.signed_distance (x[i]) + radius[i] + skin > 0.;
      at_fine_build.assign (x.begin () + own_begin, x.begin () + own_end);
    }

    void
    LayeredPacker::relax_layer (const unsigned int l, double &worst_overlap, double &worst_protrusion)
    {
      // As dense_packing(): each overlap removed at once, over-relaxed by 1.8, each DE
      // moved by the share of the other's volume. The protrusion is over-relaxed too:
      // pushed back only to the surface, a DE is pushed out again by its neighbours at
      // the next sweep, and the protrusion, not the overlaps, set the number of sweeps
      // (measured on 118,000 DEs: 841 sweeps -> 133, the same compactness 0.617).
      const double over_relaxation = 1.8;
      for (std::size_t k = fine_start[l]; k < fine_start[l + 1]; ++k)
        {
          const Pair &p = fine[k];
          double overlap;
          Vec3 move_i, move_j;
          if (!overlap_moves (x[p.i], x[p.j], r[p.i], r[p.j], over_relaxation, overlap, move_i, move_j))
            continue;
          worst_overlap = std::max (worst_overlap, overlap);
          x[p.i] -= move_i;
          if (!p.deferred)
            x[p.j] += move_j;
          else
            {
              // Exact, so that the shares a DE gets from several ranks add up alike in any order.
              if (!has_pending[p.j])
                {
                  has_pending[p.j] = 1;
                  pending_list.push_back (p.j);
                }
              pending[p.j].add (move_j);
            }
        }
      for (std::size_t i = layer_start[l]; i < layer_start[l + 1]; ++i)
        {
          if (!near_surface[i - own_begin])
            continue;
          const double protrusion = domain.signed_distance (x[i]) + r[i];
          if (protrusion > 0.)
            {
              worst_protrusion = std::max (worst_protrusion, protrusion);
              x[i] -= (over_relaxation * protrusion) * outward_normal (domain, x[i], 0.1 * radii.r_min);
            }
        }
    }

    void
    LayeredPacker::make_pending_moves ()
    {
      if (n_ranks > 1)
        {
          // The shares for other ranks' DEs to their owners, where they add exactly.
          std::vector<parallel::ByteBuffer> outgoing (n_ranks);
          for (const std::uint32_t k : pending_list)
            if (!owned (k))
              outgoing[layer_owner[layer[k]]].put (PendingMove{id[k], pending[k]});
          for (parallel::ByteBuffer &in : parallel::exchange_all_to_all (outgoing))
            while (!in.exhausted ())
              {
                const auto [from_id, move] = in.get<PendingMove> ();
                const std::uint32_t k = local_of[from_id];
                if (!has_pending[k])
                  {
                    has_pending[k] = 1;
                    pending_list.push_back (k);
                  }
                pending[k] += move;
              }
        }
      for (const std::uint32_t k : pending_list)
        {
          if (owned (k))
            x[k] += pending[k].value ();
          pending[k].clear ();
          has_pending[k] = 0;
        }
      pending_list.clear ();
    }

    void
    LayeredPacker::refresh_copies ()
    {
      if (n_ranks > 1)
        copies.forward<Vec3> ([&] (std::uint32_t i) { return x[local_of[i]]; },
                              [&] (std::uint32_t i, const Vec3 &v) { x[local_of[i]] = v; });
    }

    void
    LayeredPacker::sweep (double &worst_overlap, double &worst_protrusion)
    {
      // The even layers, each reading the odd ones next to it, which stand still until
      // the even layers' shares of the pairs across are made; then the odd layers,
      // each on its own.
      for (const unsigned int parity : {0u, 1u})
        {
          for (unsigned int l = first_layer; l < end_layer; ++l)
            if (l % 2 == parity)
              relax_layer (l - first_layer, worst_overlap, worst_protrusion);
          if (parity == 0)
            make_pending_moves ();
        }
      refresh_copies ();
    }

    std::array<double, 2>
    LayeredPacker::largest_moves () const
    {
      std::array<double, 2> moved{{0., 0.}};
      for (std::size_t i = own_begin; i < own_end; ++i)
        {
          moved[0] = std::max (moved[0], norm_square (x[i] - at_fine_build[i - own_begin]));
          moved[1] = std::max (moved[1], norm_square (x[i] - at_coarse_build[i - own_begin]));
        }
      return moved;
    }

    std::vector<Record>
    LayeredPacker::owned_records (const bool final_radii) const
    {
      std::vector<Record> own;
      own.reserve (own_end - own_begin);
      for (std::size_t i = own_begin; i < own_end; ++i)
        own.push_back ({id[i], x[i], final_radii ? r[i] : radius[i]});
      return own;
    }

    std::vector<Record>
    LayeredPacker::run (DensePackingStats &stats)
    {
      std::vector<Record> drawn = share_layers_and_draw ();
      stats = {};
      stats.volume = volume;
      double window_start_overlap = 1e300;
      const unsigned int window = 30;
      bool rebuild_coarse = true, rebuild_fine = true;
      unsigned int coarse_in_a_row = 0;
      for (unsigned int it = 0; it < settings.max_iterations; ++it)
        {
          scale = std::min (1., scale * 1.03);
          if (rebuild_coarse)
            rebuild_layers (it == 0 ? std::move (drawn) : owned_records (false), coarse_in_a_row >= 2);
          coarse_in_a_row = rebuild_coarse ? coarse_in_a_row + 1 : 0;
          if (rebuild_coarse || rebuild_fine)
            build_fine_pairs ();
          for (std::size_t i = 0; i < x.size (); ++i)
            r[i] = size * scale * radius[i];
          double worst_overlap = 0., worst_protrusion = 0.;
          sweep (worst_overlap, worst_protrusion);
          const std::array<double, 2> moved = largest_moves ();
          std::vector<double> worst{worst_overlap, worst_protrusion, moved[0], moved[1]};
          parallel::max_in_place (worst);
          rebuild_fine = worst[2] > 0.25 * skin * skin;
          const double coarse_reach = built_skin > skin ? 0.5 * (built_skin - skin) : 0.5 * skin;
          rebuild_coarse = worst[3] > coarse_reach * coarse_reach;
          stats.iterations = it + 1;
          stats.max_overlap = worst[0] / radii.r_min;
          stats.max_protrusion = worst[1] / radii.r_min;
          if (scale == 1. && worst[0] <= 0.5 * settings.overlap_tolerance * radii.r_min &&
              worst[1] <= 0.5 * settings.protrusion_tolerance * radii.r_min)
            {
              stats.converged = true;
              break;
            }
          if (scale == 1. && it % window == 0)
            {
              const double worst_now = std::max (worst[0], worst[1]);
              if (worst_now > 0.9 * window_start_overlap)
                size *= 0.999; // the lists, made with larger radii, stay valid
              window_start_overlap = worst_now;
            }
        }
      stats.radius_scale = size;
      return owned_records (true);
    }

    /** The rank's DEs of a packing and how many there are in all; checks that none was lost. */
    std::vector<Record>
    run_packer (const PackingDomain &domain, const DensePackingSettings &settings, DensePackingStats *stats)
    {
      DensePackingStats result;
      LayeredPacker packer (domain, settings);
      std::vector<Record> own = packer.run (result);
      base::check_input (parallel::sum (own.size ()) == packer.n_des (), "dense packing: DEs lost between the layers");
      if (stats)
        *stats = result;
      return own;
    }
  } // namespace

  std::vector<Sphere>
  layered_dense_packing (const PackingDomain &domain, const DensePackingSettings &settings, DensePackingStats *stats)
  {
    const std::vector<Record> own = run_packer (domain, settings, stats);
    const std::vector<Record> all = parallel::n_ranks () > 1 ? parallel::all_gather (own) : own;
    std::vector<Sphere> spheres (all.size ());
    for (const Record &rec : all)
      spheres[rec.id] = {rec.x, rec.radius};
    return spheres;
  }

  std::vector<Sphere>
  layered_dense_packing_piece (const PackingDomain &domain, const DensePackingSettings &settings,
                               std::vector<std::uint64_t> &ids, DensePackingStats *stats)
  {
    const std::vector<Record> own = run_packer (domain, settings, stats);
    std::vector<Sphere> spheres;
    spheres.reserve (own.size ());
    ids.clear ();
    for (const Record &rec : own)
      {
        spheres.push_back ({rec.x, rec.radius});
        ids.push_back (rec.id);
      }
    return spheres;
  }
} // namespace spall::dem
