#pragma once

#include <vector>

namespace spall::bars
{
  /** One fibre of a section: its position (y, z) in the section axes and its area. */
  struct Fibre
  {
    double y = 0., z = 0., area = 0.;
  };

  /**
   * A full circular section (a bar of diameter d) cut into fibres: rings of equal width,
   * each cut into equal sectors, a fibre at the centroid radius that makes the ring's
   * second moment exact. The sum over the fibres of A y², A z² is then pi d^4 / 64, the
   * exact I, so an elastic bar bends exactly as Euler–Bernoulli says.
   */
  struct CircularSection
  {
    CircularSection () = default;
    CircularSection (double diameter, unsigned int n_rings = 3, unsigned int n_sectors = 8);

    double diameter = 0., area = 0.;
    /** Second moment about a diameter, and the polar one (torsion constant of a circle). */
    double second_moment = 0., polar_moment = 0.;
    std::vector<Fibre> fibres;
  };
} // namespace spall::bars
