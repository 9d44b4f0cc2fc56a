#pragma once

#include <spall/contact/facet.h>
#include <spall/contact/contact_surface.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace spall::contact
{
  /**
   * A bucket search of facets: cubic bins of the size of the largest facet (or of the
   * reach, if larger), each facet listed in every bin its box grown by the reach (and
   * a shell's half thickness) overlaps, so that a point's bin lists every facet within the reach of it. Its cost
   * goes with the number of facets; a point costs one binary search.
   */
  class FacetGrid
  {
  public:
    FacetGrid (const std::vector<Facet> &facets, const double reach) : boxes (facets.size ())
    {
      double largest = reach;
      for (std::size_t f = 0; f < facets.size (); ++f)
        {
          for (unsigned int k = 0; k < facets[f].n_nodes (); ++k)
            boxes[f].extend (facets[f].x[k]);
          boxes[f].inflate (reach + facets[f].half_thickness);
          for (unsigned int d = 0; d < 3; ++d)
            largest = std::max (largest, boxes[f].upper[d] - boxes[f].lower[d]);
          origin.extend (boxes[f].lower);
        }
      bin = largest;
      for (std::size_t f = 0; f < facets.size (); ++f)
        {
          const auto low = bin_of (boxes[f].lower), high = bin_of (boxes[f].upper);
          if (std::max ({high[0], high[1], high[2]}) >= span)
            continue; // a million bins from the others: out of any DE's reach
          for (std::int64_t i = low[0]; i <= high[0]; ++i)
            for (std::int64_t j = low[1]; j <= high[1]; ++j)
              for (std::int64_t k = low[2]; k <= high[2]; ++k)
                entries.emplace_back (key ({i, j, k}), static_cast<std::uint32_t> (f));
        }
      std::sort (entries.begin (), entries.end ());
    }

    /** The facets (indices, increasing) whose box grown by the reach holds @p x. */
    void
    near (const Vec3 &x, std::vector<std::uint32_t> &found) const
    {
      found.clear ();
      if (entries.empty ())
        return;
      const auto b = bin_of (x);
      for (unsigned int d = 0; d < 3; ++d)
        if (b[d] < 0 || b[d] >= span)
          return;
      const std::uint64_t k = key (b);
      auto at = std::lower_bound (entries.begin (), entries.end (), std::make_pair (k, std::uint32_t{0}));
      for (; at != entries.end () && at->first == k; ++at)
        {
          const Box &box = boxes[at->second];
          if (box.lower.x <= x.x && x.x <= box.upper.x && box.lower.y <= x.y && x.y <= box.upper.y &&
              box.lower.z <= x.z && x.z <= box.upper.z)
            found.push_back (at->second);
        }
    }

  private:
    static constexpr std::int64_t span = 1 << 20;
    std::array<std::int64_t, 3>
    bin_of (const Vec3 &x) const
    {
      std::array<std::int64_t, 3> b;
      for (unsigned int d = 0; d < 3; ++d)
        b[d] = static_cast<std::int64_t> (std::floor ((x[d] - origin.lower[d]) / bin));
      return b;
    }
    static std::uint64_t
    key (const std::array<std::int64_t, 3> &b)
    {
      return (static_cast<std::uint64_t> (b[0]) << 40) | (static_cast<std::uint64_t> (b[1]) << 20) |
             static_cast<std::uint64_t> (b[2]);
    }

    /** Each facet's box, grown by the reach. */
    std::vector<Box> boxes;
    Box origin;
    double bin = 1.;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> entries;
  };
} // namespace spall::contact
