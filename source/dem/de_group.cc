#include <spall/dem/de_group.h>
#include <spall/parallel/exchange.h>

#include <algorithm>

namespace spall::dem
{
  DeGroup
  DeGroup::select (const ParticleStore &p, const mesh::Region &region)
  {
    DeGroup group;
    group.region = region.description ();
    std::vector<std::uint64_t> mine;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (region.contains (p.position[i]))
        mine.push_back (p.global_id[i]);
    group.ids = parallel::all_gather (mine);
    std::sort (group.ids.begin (), group.ids.end ());
    group.localize (p);
    return group;
  }

  void
  DeGroup::localize (const ParticleStore &p)
  {
    members.clear ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (std::binary_search (ids.begin (), ids.end (), p.global_id[i]))
        members.push_back (static_cast<std::uint32_t> (i));
  }
} // namespace spall::dem
