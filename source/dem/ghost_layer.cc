#include <spall/dem/ghost_layer.h>
#include <spall/parallel/exchange.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  namespace
  {
    /** A cube of the binning grid, as one sortable integer (21 bits per direction). */
    std::int64_t
    cube_code (const long cx, const long cy, const long cz)
    {
      constexpr long half = 1L << 20;
      auto clamp = [] (const long c) { return std::clamp (c, -half + 1, half - 2) + half; };
      return (clamp (cz) << 42) | (clamp (cy) << 21) | clamp (cx);
    }

    std::int64_t
    cube_of (const Vec3 &x, const double inv_size)
    {
      return cube_code (static_cast<long> (std::floor (x.x * inv_size)),
                        static_cast<long> (std::floor (x.y * inv_size)),
                        static_cast<long> (std::floor (x.z * inv_size)));
    }

    /** The occupied cubes of every rank (index = rank), each list sorted. */
    std::vector<std::vector<std::int64_t>>
    all_gather_cubes (const std::vector<std::int64_t> &mine)
    {
      std::vector<std::size_t> offsets;
      const auto all = parallel::all_gather (mine, &offsets);
      std::vector<std::vector<std::int64_t>> cubes (parallel::n_ranks ());
      for (std::size_t r = 0; r < cubes.size (); ++r)
        cubes[r].assign (all.begin () + static_cast<long> (offsets[r]),
                         all.begin () + static_cast<long> (offsets[r + 1]));
      return cubes;
    }
  } // namespace

  void
  GhostLayer::build (ParticleStore &p, const double reach)
  {
    p.drop_ghosts ();
    neighbours.clear ();
    const unsigned int n_ranks = parallel::n_ranks (), me = parallel::this_rank ();
    if (n_ranks == 1)
      return;
    const double inv_size = 1. / reach;
    std::vector<std::int64_t> cube (p.n_owned);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      cube[i] = cube_of (p.position[i], inv_size);
    std::vector<std::int64_t> mine = cube;
    std::sort (mine.begin (), mine.end ());
    mine.erase (std::unique (mine.begin (), mine.end ()), mine.end ());
    const auto cubes = all_gather_cubes (mine);

    // A cube of mine is near rank r if one of its 27 neighbours is occupied by r.
    std::vector<parallel::ByteBuffer> outgoing (n_ranks);
    std::vector<std::vector<std::uint32_t>> send (n_ranks);
    std::vector<std::uint8_t> near (mine.size ());
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        if (r == me || cubes[r].empty ())
          continue;
        for (std::size_t k = 0; k < mine.size (); ++k)
          {
            near[k] = 0;
            const long cx = mine[k] & ((1L << 21) - 1), cy = (mine[k] >> 21) & ((1L << 21) - 1),
                       cz = mine[k] >> 42;
            for (long dz = -1; dz <= 1 && !near[k]; ++dz)
              for (long dy = -1; dy <= 1 && !near[k]; ++dy)
                for (long dx = -1; dx <= 1 && !near[k]; ++dx)
                  {
                    const std::int64_t c = ((cz + dz) << 42) | ((cy + dy) << 21) | (cx + dx);
                    near[k] = std::binary_search (cubes[r].begin (), cubes[r].end (), c);
                  }
          }
        for (std::size_t i = 0; i < p.n_owned; ++i)
          if (near[std::lower_bound (mine.begin (), mine.end (), cube[i]) - mine.begin ()])
            {
              send[r].push_back (static_cast<std::uint32_t> (i));
              outgoing[r].put (p.record (i));
            }
      }
    const auto incoming = parallel::exchange_all_to_all (outgoing);
    for (unsigned int r = 0; r < n_ranks; ++r)
      {
        Neighbour nb;
        nb.rank = static_cast<int> (r);
        nb.send = std::move (send[r]);
        nb.receive_begin = p.size ();
        parallel::ByteBuffer in = incoming[r];
        while (!in.exhausted ())
          p.append (in.get<ParticleStore::Record> ());
        nb.receive_count = p.size () - nb.receive_begin;
        if (!nb.send.empty () || nb.receive_count > 0)
          neighbours.push_back (std::move (nb));
      }
  }

  void
  GhostLayer::refresh (ParticleStore &p) const
  {
    struct Motion
    {
      Vec3 position, velocity, angular_velocity;
    };
    exchange<Motion> (
      [&p] (const std::uint32_t i) { return Motion{p.position[i], p.velocity[i], p.angular_velocity[i]}; },
      [&p] (const std::size_t g, const Motion &m) {
        p.position[g] = m.position;
        p.velocity[g] = m.velocity;
        p.angular_velocity[g] = m.angular_velocity;
      });
  }

  void
  GhostLayer::account_memory (base::MemoryAccount &m) const
  {
    // One entry each whatever the number of neighbours: the ranks' lists sum entry by entry.
    double lists = static_cast<double> (neighbours.capacity () * sizeof (Neighbour)), buffers = 0.;
    for (const Neighbour &n : neighbours)
      lists += static_cast<double> (n.send.capacity () * sizeof (std::uint32_t));
    for (const auto *all : {&send_buffers, &receive_buffers})
      for (const std::vector<char> &buffer : *all)
        buffers += static_cast<double> (buffer.capacity ());
    m.add_bytes ("ghost layer/send lists", lists);
    m.add_bytes ("ghost layer/buffers", buffers);
  }

  std::size_t
  GhostLayer::n_sent () const
  {
    std::size_t n = 0;
    for (const auto &nb : neighbours)
      n += nb.send.size ();
    return n;
  }
} // namespace spall::dem
