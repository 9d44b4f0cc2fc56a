#pragma once

#include <spall/dem/cohesive_links.h>
#include <spall/dem/particle_store.h>

#include <optional>
#include <vector>

namespace spall::dem
{
  /**
   * Surface correction of the link stiffnesses (`DEM/Surface stiffness correction`,
   * doc/packing.md). A DE near a free surface has links only on its inner side, so the
   * layer next to a surface is softer than the bulk: a bonded beam is too soft in
   * bending, and the E of a prism grows with the resolution as that layer thins.
   *
   * The measure is affine: s_I = sum over I's links of K_N D0^2, per tributary volume
   * V_I = 4 pi R_I^3 / (3 c), summed over I and the DEs it is linked to (which smooths
   * the scatter of the packing), against its mean over the interior DEs. The factor of
   * a DE is g_I = (bulk / local)^p, between 1 and largest_factor; a link's stiffnesses
   * K_N, K_S are multiplied by (g_I + g_J) / 2, its strengths are not. p is identified
   * so that the E of a prism does not depend on the resolution (0.7 for spall's dense
   * packings, with its own micro-macro constants).
   */
  struct SurfaceCorrection
  {
    /** p; 0: no correction. */
    double exponent = 0.;
    double largest_factor = 3.;
  };

  /**
   * The factor g_I of every DE of @p all, whose links @p links are: the whole packing
   * (every rank computes the same), or, given @p owned_of_pieces, this rank's piece: its
   * first @p owned_of_pieces DEs, which alone make its share of the bulk, then copies
   * of its neighbours' DEs as far as two link lengths, with the links among all of
   * them (the factor is then right for the owned DEs only). @p depth: each DE's distance
   * inside the zone's surface; the DEs deeper than @p interior_depth make the bulk (if
   * fewer than 10, the deeper half of the deepest), a mean by an exact sum. Indexed like
   * @p all. Collective given @p owned_of_pieces.
   */
  std::vector<double> surface_stiffness_factors (const ParticleStore &all, const CohesiveLinks &links,
                                                 double compactness, const std::vector<double> &depth,
                                                 double interior_depth, const SurfaceCorrection &correction,
                                                 std::optional<std::size_t> owned_of_pieces = std::nullopt);
} // namespace spall::dem
