#pragma once

#include <spall/dem/de_group.h>
#include <spall/dem/particle_store.h>

#include <array>

namespace spall::dem
{
  class CohesiveLinks;
  class ContactLinks;

  /** Symmetric tensor components xx, yy, zz, xy, yz, xz. */
  using SymmetricTensor = std::array<double, 6>;

  /**
   * Mean Cauchy stress of a DE group (Love–Weber), tension positive:
   *
   *     sigma = sym( sum_{I in group} sum_{links of I} f_I (x) (x_C - x_I) ) / V
   *
   * with f_I the force of the link (cohesive or contact) on I at the contact point C and
   * V the volume of the group: @p volume if positive, else sum_{I in group} 4/3 pi R_I^3 / c,
   * the volume the group's DEs stand for at the compactness c of the mass correction
   * (MODEL §2). For a group well inside the body it estimates the continuum stress
   * without any boundary reaction, e.g. the shear stress of a virtual shear test; there
   * the volume of the region that selected it is the safer V, since the bulk of a
   * packing is denser than its mean compactness (the layer along a free surface is
   * looser). Collective.
   */
  SymmetricTensor group_stress (const ParticleStore &particles, const DeGroup &group,
                                const CohesiveLinks &cohesive, const ContactLinks *contacts,
                                double compactness, double volume);
} // namespace spall::dem
