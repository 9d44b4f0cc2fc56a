#include <spall/bars/network_distribution.h>
#include <spall/parallel/exchange.h>

#include <algorithm>

namespace spall::bars
{
  void
  NetworkDistribution::assign (std::vector<unsigned int> owner,
                               const std::vector<std::array<std::uint32_t, 2>> &elements,
                               const std::vector<std::uint32_t> &read_nodes)
  {
    rank = parallel::this_rank ();
    node_owner = std::move (owner);
    owned.clear ();
    for (std::uint32_t i = 0; i < node_owner.size (); ++i)
      if (owns (i))
        owned.push_back (i);
    computed.clear ();
    std::vector<std::uint32_t> needed = read_nodes;
    for (std::uint32_t e = 0; e < elements.size (); ++e)
      if (owns (elements[e][0]) || owns (elements[e][1]))
        {
          computed.push_back (e);
          needed.insert (needed.end (), elements[e].begin (), elements[e].end ());
        }
    std::sort (needed.begin (), needed.end ());
    needed.erase (std::unique (needed.begin (), needed.end ()), needed.end ());
    std::vector<std::vector<std::uint32_t>> held_from (parallel::n_ranks ());
    current = owned;
    for (const std::uint32_t i : needed)
      if (!owns (i))
        {
          held_from[node_owner[i]].push_back (i);
          current.push_back (i);
        }
    exchange.build (held_from);
  }
} // namespace spall::bars
