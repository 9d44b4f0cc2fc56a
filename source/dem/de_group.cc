#include <spall/dem/de_group.h>

namespace spall::dem
{
  DeGroup
  DeGroup::select (const ParticleStore &p, const mesh::Region &region)
  {
    DeGroup group;
    group.region = region.description ();
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (region.contains (p.position[i]))
        group.members.push_back (static_cast<std::uint32_t> (i));
    return group;
  }
} // namespace spall::dem
