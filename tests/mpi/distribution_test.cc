// The distribution layer on two ranks (run under mpirun -np 2, label mpi): message
// exchange, ghost layer, migration of DEs with their links, parallel fragments. Every
// check is an EXPECT so that a failing rank still takes part in the collective calls.
#include <spall/dem/cohesive_links.h>
#include <spall/dem/de_migration.h>
#include <spall/dem/fragments.h>
#include <spall/dem/ghost_layer.h>
#include <spall/bars/network_distribution.h>
#include <spall/base/exact_sum.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/index_exchange.h>
#include <spall/parallel/order_statistic.h>
#include <spall/parallel/reductions.h>
#include <spall/parallel/traffic.h>

#include <gtest/gtest.h>

#include <limits>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace
{
  using namespace spall;
  using base::Vec3;

  /**
   * A chain of @p n DEs of radius 0.5 at x = 0, 1, 2, ... along x; rank r owns the DEs
   * of the r-th contiguous block.
   */
  dem::ParticleStore
  owned_chain (const std::size_t n)
  {
    const unsigned int ranks = parallel::n_ranks (), me = parallel::this_rank ();
    dem::ParticleStore p;
    for (std::size_t k = 0; k < n; ++k)
      if (k * ranks / n == me)
        p.add (k, Vec3{double (k), 0.1 * std::sin (double (k)), 0.}, 0.5);
    p.set_material (1000., 1.);
    return p;
  }

  /** The chain of 40 DEs with its ghost layer and its 39 links (neighbours bonded). */
  struct LinkedChain
  {
    dem::ParticleStore particles = owned_chain (40);
    dem::GhostLayer ghosts;
    dem::CohesiveLinks links;

    LinkedChain ()
    {
      ghosts.build (particles, 2.5);
      links.create (particles, 1.05, dem::MicroMacro ());
    }
  };

  TEST (Exchange, EveryRankReceivesWhatEachRankSentIt)
  {
    const unsigned int ranks = parallel::n_ranks (), me = parallel::this_rank ();
    std::vector<parallel::ByteBuffer> out (ranks);
    for (unsigned int r = 0; r < ranks; ++r)
      for (unsigned int k = 0; k <= r + me; ++k)
        out[r].put (1000. * me + 10. * r + k);
    auto in = parallel::exchange_all_to_all (out);
    for (unsigned int r = 0; r < ranks; ++r)
      {
        unsigned int k = 0;
        for (; !in[r].exhausted (); ++k)
          EXPECT_EQ (in[r].get<double> (), 1000. * r + 10. * me + k);
        EXPECT_EQ (k, r + me + 1);
      }
  }

  TEST (Traffic, CountsEachReductionWithTheBytesThisRankPutsIn)
  {
    std::vector<double> values (10, 1.);
    const parallel::Traffic before = parallel::traffic ();
    parallel::sum_in_place (values);
    const parallel::Traffic after = parallel::traffic () - before;
    EXPECT_EQ (after.collectives, 1u);
    EXPECT_EQ (after.collective_bytes, 10u * sizeof (double));
    EXPECT_EQ (after.messages, 0u);
    EXPECT_EQ (values[3], static_cast<double> (parallel::n_ranks ()));
  }

  TEST (IndexExchange, CopiesOwnersValuesAndReturnsHoldersSharesExactly)
  {
    // 12 entries dealt round the ranks; each rank holds every entry next to one of its own.
    const unsigned int n = 12, ranks = parallel::n_ranks (), me = parallel::this_rank ();
    auto owner = [ranks] (const std::uint32_t i) { return i % ranks; };
    std::vector<std::vector<std::uint32_t>> held_from (ranks);
    std::set<std::uint32_t> held;
    for (std::uint32_t i = 0; i < n; ++i)
      if (owner (i) == me)
        for (const std::uint32_t j : {(i + n - 1) % n, (i + 1) % n})
          if (owner (j) != me && held.insert (j).second)
            held_from[owner (j)].push_back (j);
    for (auto &from : held_from)
      std::sort (from.begin (), from.end ());
    parallel::IndexExchange exchange;
    exchange.build (held_from);
    EXPECT_EQ (exchange.n_held (), held.size ());

    std::vector<double> value (n, -1.);
    for (std::uint32_t i = 0; i < n; ++i)
      if (owner (i) == me)
        value[i] = 10. * i + 0.1;
    exchange.forward<double> ([&] (const std::uint32_t i) { return value[i]; },
                              [&] (const std::uint32_t i, const double v) { value[i] = v; });
    for (const std::uint32_t i : held)
      EXPECT_EQ (value[i], 10. * i + 0.1) << "held entry " << i;

    // Each holder adds 1/3 of a unit at the entries it holds: the owner gets them all.
    std::vector<base::ExactSum> share (n);
    for (const std::uint32_t i : held)
      share[i].add (1. / 3.);
    exchange.backward<base::ExactSum> ([&] (const std::uint32_t i) { return share[i]; },
                                       [&] (const std::uint32_t i, const base::ExactSum &s) { share[i] += s; });
    for (std::uint32_t i = 0; i < n; ++i)
      if (owner (i) == me && ranks > 1)
        {
          base::ExactSum expected;
          // Entry i is held by the owners of its two neighbours, where they are not its own.
          const unsigned int holders = (owner ((i + n - 1) % n) != me) + (owner ((i + 1) % n) != me &&
                                                                         owner ((i + 1) % n) != owner ((i + n - 1) % n));
          for (unsigned int h = 0; h < holders; ++h)
            expected.add (1. / 3.);
          EXPECT_EQ (share[i].value (), expected.value ()) << "owned entry " << i;
        }
  }

  TEST (NetworkDistribution, ComputesEachElementWhereItHasANodeAndHoldsItsOtherNode)
  {
    // A chain of 9 nodes, nodes dealt in blocks of 3 round the ranks.
    const unsigned int ranks = parallel::n_ranks (), me = parallel::this_rank ();
    std::vector<unsigned int> owner (9);
    for (unsigned int i = 0; i < 9; ++i)
      owner[i] = (i / 3) % ranks;
    std::vector<std::array<std::uint32_t, 2>> elements;
    for (std::uint32_t i = 0; i + 1 < 9; ++i)
      elements.push_back ({i, i + 1});
    bars::NetworkDistribution shares;
    // Rank 0's interactions also read node 8.
    shares.assign (owner, elements, me == 0 ? std::vector<std::uint32_t>{8} : std::vector<std::uint32_t>{});
    std::size_t counted = 0;
    for (std::uint32_t e = 0; e < elements.size (); ++e)
      {
        const bool computed = std::count (shares.computed_elements ().begin (), shares.computed_elements ().end (), e);
        EXPECT_EQ (computed, owner[e] == me || owner[e + 1] == me) << "element " << e;
        counted += shares.counts (elements[e]) ? 1 : 0;
      }
    const std::vector<std::uint32_t> &current = shares.current_nodes ();
    for (std::uint32_t i = 0; i < 9; ++i)
      {
        const bool next_to_mine = (i > 0 && owner[i - 1] == me) || (i + 1 < 9 && owner[i + 1] == me);
        const bool wanted = owner[i] == me || next_to_mine || (me == 0 && i == 8);
        EXPECT_EQ (std::count (current.begin (), current.end (), i), wanted ? 1 : 0) << "node " << i;
      }
    // Each element counted by one rank.
    EXPECT_EQ (parallel::sum (static_cast<double> (counted)), 8.);
  }

  TEST (GhostLayer, HoldsEveryForeignDeWithinReachAndRefreshesIt)
  {
    dem::ParticleStore p = owned_chain (40);
    const double reach = 2.5;
    dem::GhostLayer ghosts;
    ghosts.build (p, reach);
    // Brute force: every DE of every rank, and which of them are within reach of mine.
    std::vector<Vec3> mine (p.position.begin (), p.position.begin () + p.n_owned);
    const auto all = parallel::all_gather (mine);
    std::set<std::size_t> needed;
    for (std::size_t k = 0; k < all.size (); ++k)
      {
        bool owned = false, near = false;
        for (const Vec3 &x : mine)
          {
            owned = owned || norm (x - all[k]) == 0.;
            near = near || norm (x - all[k]) <= reach;
          }
        if (near && !owned)
          needed.insert (static_cast<std::size_t> (std::lround (all[k].x)));
      }
    std::set<std::size_t> held (p.global_id.begin () + p.n_owned, p.global_id.end ());
    for (const std::size_t id : needed)
      EXPECT_TRUE (held.count (id)) << "ghost " << id << " missing";
    // Two ranks: DEs 20, 21 are within 2.5 of DE 19 on rank 0, and 18, 19 of DE 20.
    EXPECT_EQ (parallel::sum (needed.size ()), parallel::n_ranks () == 2 ? 4u : 0u);
    // Move the owned DEs; the ghosts follow after refresh(), bit for bit.
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        p.position[i].y += 1e-3 * double (p.global_id[i]);
        p.velocity[i] = Vec3{1., 2., double (p.global_id[i])};
      }
    const parallel::Traffic before = parallel::traffic ();
    ghosts.refresh (p);
    // The refresh is one message to each neighbour, of 9 doubles (position, velocity,
    // spin) per DE it holds as a ghost there (parallel::Traffic, [mpi]).
    const parallel::Traffic refresh = parallel::traffic () - before;
    EXPECT_EQ (refresh.messages, ghosts.n_neighbours ());
    EXPECT_EQ (parallel::sum (static_cast<std::size_t> (refresh.message_bytes)),
               parallel::sum (p.size () - p.n_owned) * 9 * sizeof (double));
    EXPECT_EQ (refresh.collectives, 0u);
    for (std::size_t g = p.n_owned; g < p.size (); ++g)
      {
        const double k = double (p.global_id[g]);
        EXPECT_EQ (p.position[g].y, 0.1 * std::sin (k) + 1e-3 * k);
        EXPECT_EQ (p.velocity[g].z, k);
      }
  }

  TEST (Migration, CarriesLinksAcrossRanksWithoutLossOrDuplicate)
  {
    LinkedChain chain;
    auto &[p, ghosts, links] = chain;
    // Give each link a state that names it, so that migration can be checked.
    for (std::size_t l = 0; l < links.size (); ++l)
      links.normal_force[l] = double (links.key[l] >> 32);
    const std::size_t n_links = parallel::sum (links.n_counted (p));
    EXPECT_EQ (n_links, 39u);
    // Every DE goes to the next rank.
    const unsigned int ranks = parallel::n_ranks (), me = parallel::this_rank ();
    std::vector<unsigned int> destination (p.n_owned, (me + 1) % ranks);
    std::vector<dem::ContactLinks::State> states;
    dem::migrate (p, destination, links, nullptr, states);
    ghosts.build (p, 2.5);
    links.localize (p, std::numeric_limits<double>::max ());
    EXPECT_EQ (parallel::sum (p.n_owned), 40u);
    EXPECT_EQ (parallel::sum (links.n_counted (p)), n_links);
    for (std::size_t l = 0; l < links.size (); ++l)
      {
        EXPECT_EQ (links.normal_force[l], double (links.key[l] >> 32));
        EXPECT_EQ (p.global_id[links.second[l]], p.global_id[links.first[l]] + 1);
      }
    for (std::size_t i = 0; i < p.n_owned; ++i)
      EXPECT_EQ (p.global_id[i] * ranks / 40, (me + ranks - 1) % ranks);
  }

  TEST (Fragments, ConnectedComponentsSpanningRanksHaveOneLabel)
  {
    LinkedChain chain;
    auto &[p, ghosts, links] = chain;
    // Cut the chain after DEs 9 and 24: fragments 0-9, 10-24 and 25-39, the middle one
    // across the two ranks.
    std::vector<dem::CohesiveLinks::Record> kept;
    for (std::size_t l = 0; l < links.size (); ++l)
      if ((links.key[l] >> 32) != 9 && (links.key[l] >> 32) != 24)
        kept.push_back (links.record (l));
    dem::CohesiveLinks cut;
    cut.append (kept);
    cut.localize (p, std::numeric_limits<double>::max ());
    const auto labels = dem::fragment_labels (p, cut, ghosts);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        const std::uint64_t id = p.global_id[i];
        EXPECT_EQ (labels[i], id < 10 ? 0u : (id < 25 ? 10u : 25u)) << "DE " << id;
      }
    const auto fragments = dem::collect_fragments (p, labels);
    ASSERT_EQ (fragments.size (), 3u);
    EXPECT_EQ (fragments[0].n_des, 15u);
    EXPECT_EQ (fragments[0].label, 10u);
    EXPECT_NEAR (fragments[0].mass, 15 * 4. / 3. * M_PI * 0.125 * 1000., 1e-9);
    EXPECT_EQ (fragments[1].n_des + fragments[2].n_des, 25u);
  }

  TEST (OrderStatistic, IsTheSameForValuesSplitUnevenlyAmongRanks)
  {
    std::mt19937_64 random (3);
    std::uniform_real_distribution<double> ratio (1., 1.5);
    std::vector<double> all (5001);
    for (double &v : all)
      v = ratio (random);
    // Rank 0 holds the first fifth, the last rank the rest.
    const unsigned int me = parallel::this_rank (), ranks = parallel::n_ranks ();
    const std::size_t cut = ranks > 1 ? all.size () / 5 : all.size ();
    const std::vector<double> mine = me == 0 ? std::vector<double> (all.begin (), all.begin () + cut)
                                   : me == ranks - 1 ? std::vector<double> (all.begin () + cut, all.end ())
                                                     : std::vector<double>{};
    for (const std::size_t k : {std::size_t{1}, std::size_t{1000}, std::size_t{2500}, all.size ()})
      {
        std::vector<double> sorted = all;
        std::nth_element (sorted.begin (), sorted.begin () + static_cast<long> (k - 1), sorted.end ());
        EXPECT_EQ (parallel::kth_smallest (mine, k), sorted[k - 1]) << "k = " << k;
      }
  }
} // namespace
