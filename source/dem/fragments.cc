#include <spall/dem/fragments.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace spall::dem
{
  namespace
  {
    std::uint32_t
    find_root (std::vector<std::uint32_t> &parent, std::uint32_t i)
    {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]]; // path halving
      return i;
    }
  } // namespace

  std::vector<std::uint64_t>
  fragment_labels (const ParticleStore &p, const CohesiveLinks &links, const GhostLayer &ghosts)
  {
    const std::size_t n = p.size ();
    std::vector<std::uint32_t> parent (n);
    std::iota (parent.begin (), parent.end (), 0u);
    for (std::size_t l = 0; l < links.size (); ++l)
      if (bonds (links.state[l]))
        {
          const std::uint32_t a = find_root (parent, links.first[l]), b = find_root (parent, links.second[l]);
          if (a != b)
            parent[std::max (a, b)] = std::min (a, b);
        }
    std::vector<std::uint32_t> root (n);
    for (std::size_t i = 0; i < n; ++i)
      root[i] = find_root (parent, static_cast<std::uint32_t> (i));

    // A link between two ranks is held by both, so the smallest label of a component
    // reaches every rank it spans through the owner-to-ghost updates alone.
    std::vector<std::uint64_t> label (p.global_id.begin (), p.global_id.end ()), smallest (n);
    for (unsigned int round = 0;; ++round)
      {
        std::fill (smallest.begin (), smallest.end (), UINT64_MAX);
        for (std::size_t i = 0; i < n; ++i)
          smallest[root[i]] = std::min (smallest[root[i]], label[i]);
        bool changed = false;
        for (std::size_t i = 0; i < n; ++i)
          {
            changed = changed || label[i] != smallest[root[i]];
            label[i] = smallest[root[i]];
          }
        const std::vector<std::uint64_t> before (label.begin () + static_cast<long> (p.n_owned), label.end ());
        ghosts.update (label);
        changed = changed || !std::equal (before.begin (), before.end (), label.begin () + static_cast<long> (p.n_owned));
        if (parallel::all (!changed) || round > 100000)
          break;
      }
    return label;
  }

  std::vector<Fragment>
  collect_fragments (const ParticleStore &p, const std::vector<std::uint64_t> &labels)
  {
    double heaviest = 0.;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      heaviest = std::max (heaviest, p.mass[i]);
    const double unit = std::ldexp (parallel::max (heaviest), -30);
    std::map<std::uint64_t, Fragment> mine;
    for (std::size_t i = 0; i < p.n_owned; ++i)
      {
        Fragment &f = mine.try_emplace (labels[i], Fragment{labels[i], 0, 0., Vec3{}, 0}).first->second;
        ++f.n_des;
        f.mass += p.mass[i];
        f.momentum += p.mass[i] * p.velocity[i];
        f.mass_units += static_cast<std::uint64_t> (std::llround (p.mass[i] / unit));
      }
    std::vector<Fragment> local;
    for (const auto &entry : mine)
      local.push_back (entry.second);
    std::map<std::uint64_t, Fragment> all;
    for (const Fragment &f : parallel::all_gather (local))
      {
        auto [it, inserted] = all.try_emplace (f.label, f);
        if (!inserted)
          {
            it->second.n_des += f.n_des;
            it->second.mass += f.mass;
            it->second.momentum += f.momentum;
            it->second.mass_units += f.mass_units;
          }
      }
    std::vector<Fragment> fragments;
    for (const auto &entry : all)
      fragments.push_back (entry.second);
    std::sort (fragments.begin (), fragments.end (), [] (const Fragment &a, const Fragment &b) {
      return a.mass_units != b.mass_units ? a.mass_units > b.mass_units : a.label < b.label;
    });
    return fragments;
  }
} // namespace spall::dem
