#include <spall/dem/particle_store.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  void
  ParticleStore::add (const std::uint64_t id, const Vec3 &x, const double r)
  {
    global_id.push_back (id);
    radius.push_back (r);
    mass.push_back (0.);
    inertia.push_back (0.);
    inv_mass.push_back (0.);
    inv_inertia.push_back (0.);
    position.push_back (x);
    initial_position.push_back (x);
    velocity.emplace_back ();
    angular_velocity.emplace_back ();
    force.emplace_back ();
    moment.emplace_back ();
    motion_group.push_back (-1);
    n_initial_links.push_back (0);
    n_intact_links.push_back (0);
    n_owned = size ();
  }

  void
  ParticleStore::set_material (const double density, const double compactness)
  {
    for (std::size_t i = 0; i < size (); ++i)
      {
        const double r = radius[i];
        mass[i] = 4. * density * M_PI * r * r * r / (3. * compactness);
        inertia[i] = 0.4 * mass[i] * r * r;
        const bool imposed = motion_group[i] >= 0;
        inv_mass[i] = imposed ? 0. : 1. / mass[i];
        inv_inertia[i] = imposed ? 0. : 1. / inertia[i];
      }
  }

  double
  ParticleStore::mean_radius () const
  {
    double sum = 0.;
    for (std::size_t i = 0; i < n_owned; ++i)
      sum += radius[i];
    return n_owned > 0 ? sum / static_cast<double> (n_owned) : 0.;
  }

  double
  ParticleStore::max_radius () const
  {
    return radius.empty () ? 0. : *std::max_element (radius.begin (), radius.end ());
  }
} // namespace spall::dem
