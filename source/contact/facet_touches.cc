#include <spall/contact/facet_touches.h>

#include <algorithm>
#include <cmath>

namespace spall::contact
{
  namespace
  {
    /** The contact with one facet, if any: false where the sphere does not touch it (or, one-sided, the facet leaves it to the next). */
    bool
    touch_of (const Facet &facet, const std::size_t f, const Vec3 &y, const double radius, Touch &t)
    {
      t.at = closest_point (facet, y);
      const Vec3 r = y - t.at.x;
      const double h = facet.half_thickness, along = dot (r, t.at.normal);
      double d;
      if (t.at.interior)
        {
          t.normal = h > 0. && along < 0. ? -1. * t.at.normal : t.at.normal;
          d = h > 0. ? std::abs (along) - h : along;
        }
      else
        {
          // At an edge or a corner, the normal runs from the point to the centre. A
          // centre behind a solid's facet's plane there may lie outside the body
          // (beyond the facet's edge, over the next face): the next facet tells.
          const double distance = norm (r);
          if ((h == 0. && along <= 0.) || distance == 0.)
            return false;
          t.normal = (1. / distance) * r;
          d = distance - h;
        }
      t.facet = f;
      t.point = t.at.x + h * t.normal;
      t.overlap = radius - d;
      return d < radius && d > -radius;
    }
  } // namespace

  void
  find_touches (const std::vector<Facet> &facets, const std::vector<std::uint32_t> &candidates, const Vec3 &y,
                const double radius, const unsigned int slots, std::vector<Touch> &touches)
  {
    touches.clear ();
    Touch t;
    for (const std::uint32_t f : candidates)
      if (touch_of (facets[f], f, y, radius, t))
        touches.push_back (t);
    // The deepest first (then by facet: an order that does not depend on the ranks).
    std::sort (touches.begin (), touches.end (), [] (const Touch &a, const Touch &b) {
      return a.overlap != b.overlap ? a.overlap > b.overlap : a.facet < b.facet;
    });
    const bool any_interior =
      std::any_of (touches.begin (), touches.end (), [] (const Touch &c) { return c.at.interior; });
    // A centre behind several faces (inside the body, past a convex edge) goes out
    // through the nearest alone, as a signed distance says: the least deep of those.
    double nearest_behind = -1.;
    for (const Touch &c : touches)
      if (c.at.interior && c.overlap > radius)
        nearest_behind = nearest_behind < 0. ? c.overlap : std::min (nearest_behind, c.overlap);
    std::size_t kept = 0;
    for (std::size_t c = 0; c < touches.size () && kept < slots; ++c)
      {
        if ((any_interior && !touches[c].at.interior) ||
            (touches[c].overlap > radius && touches[c].overlap != nearest_behind))
          continue;
        bool repeated = false;
        for (std::size_t s = 0; s < kept; ++s)
          repeated = repeated || dot (touches[s].normal, touches[c].normal) > same_direction;
        if (!repeated)
          touches[kept++] = touches[c];
      }
    touches.resize (kept);
  }
} // namespace spall::contact
