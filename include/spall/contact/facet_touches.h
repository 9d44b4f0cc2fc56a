#pragma once

#include <spall/contact/facet.h>

#include <cstdint>
#include <vector>

namespace spall::contact
{
  /** A contact of a sphere (a DE, or a shell's node with half its thickness) with a facet. */
  struct Touch
  {
    std::size_t facet;
    FacetPoint at;
    /** The direction the facet pushes the sphere, and the point of the facet's surface the sphere presses (at.x on a solid's face, half the thickness off it on a shell's). */
    Vec3 normal, point;
    double overlap;
  };

  /** cos 10°: two contacts whose normals are closer are one. */
  inline constexpr double same_direction = 0.98480775301220802;

  /**
   * The contacts of the sphere of centre @p y and radius @p radius with @p candidates
   * of @p facets, at most @p slots, the deepest first. At a one-sided facet (a solid's)
   * the signed distance d = (y − x)·n along the outward normal at the nearest point x
   * counts while d > −R (a sphere is pushed back until its centre has crossed the face
   * by a radius); at a two-sided one (a shell's mid-surface, half thickness h) the sphere
   * is pushed to the side its centre is on, d = |(y − x)·n| − h. The contacts at facet
   * interiors count (a sphere in a re-entrant corner touches two faces), those at an
   * edge or a corner (normal from the point to the centre) only where no facet gives an
   * interior one and, one-sided, the centre lies before the facet's plane (the edge of
   * a convex body); of a centre behind several faces, only the nearest (a signed
   * distance's answer); and of two whose normals lie within 10 degrees only the deeper
   * (the same edge seen from its two facets, or a sphere in the shallow valley of two
   * facets a deformation has folded: one surface, not two springs). Ties are ordered by
   * facet: an order that does not depend on the ranks.
   */
  void find_touches (const std::vector<Facet> &facets, const std::vector<std::uint32_t> &candidates, const Vec3 &y,
                     double radius, unsigned int slots, std::vector<Touch> &touches);
} // namespace spall::contact
