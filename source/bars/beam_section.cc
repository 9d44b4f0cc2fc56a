#include <spall/bars/beam_section.h>

#include <cmath>

namespace spall::bars
{
  CircularSection::CircularSection (const double d, const unsigned int n_rings, const unsigned int n_sectors)
    : diameter (d)
  {
    const double radius = 0.5 * d;
    area = M_PI * radius * radius;
    second_moment = 0.25 * M_PI * std::pow (radius, 4);
    polar_moment = 2. * second_moment;
    for (unsigned int ring = 0; ring < n_rings; ++ring)
      {
        const double inner = radius * ring / n_rings, outer = radius * (ring + 1) / n_rings;
        // Sum of A_f r_f² cos² over n_sectors ≥ 3 equal angles is A_ring r_f² / 2; equal
        // to the ring's I = pi (outer^4 - inner^4) / 4 when r_f² = (outer² + inner²) / 2.
        const double r = std::sqrt (0.5 * (outer * outer + inner * inner));
        const double fibre_area = M_PI * (outer * outer - inner * inner) / n_sectors;
        for (unsigned int k = 0; k < n_sectors; ++k)
          {
            // Offset by half a sector between rings, to spread the fibres.
            const double angle = 2. * M_PI * (k + 0.5 * (ring % 2)) / n_sectors;
            fibres.push_back ({r * std::cos (angle), r * std::sin (angle), fibre_area});
          }
      }
  }
} // namespace spall::bars
