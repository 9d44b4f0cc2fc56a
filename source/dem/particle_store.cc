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
    reaction.emplace_back ();
    reaction_moment.emplace_back ();
    host_cell.push_back (-1);
    n_owned = size ();
  }

  ParticleStore::Record
  ParticleStore::record (const std::size_t i) const
  {
    return {global_id[i],        radius[i],          mass[i],
            inertia[i],          inv_mass[i],        inv_inertia[i],
            position[i],         initial_position[i], velocity[i],
            angular_velocity[i], reaction[i],        reaction_moment[i],
            motion_group[i],     n_initial_links[i], n_intact_links[i]};
  }

  void
  ParticleStore::append (const Record &r)
  {
    const std::size_t i = size ();
    resize_all (i + 1);
    global_id[i] = r.global_id;
    radius[i] = r.radius;
    mass[i] = r.mass;
    inertia[i] = r.inertia;
    inv_mass[i] = r.inv_mass;
    inv_inertia[i] = r.inv_inertia;
    position[i] = r.position;
    initial_position[i] = r.initial_position;
    velocity[i] = r.velocity;
    angular_velocity[i] = r.angular_velocity;
    reaction[i] = r.reaction;
    reaction_moment[i] = r.reaction_moment;
    motion_group[i] = r.motion_group;
    n_initial_links[i] = r.n_initial_links;
    n_intact_links[i] = r.n_intact_links;
    host_cell[i] = -1;
  }

  void
  ParticleStore::drop_ghosts ()
  {
    resize_all (n_owned);
  }

  void
  ParticleStore::assign_owned (std::vector<Record> records)
  {
    std::sort (records.begin (), records.end (),
               [] (const Record &a, const Record &b) { return a.global_id < b.global_id; });
    resize_all (0);
    for (const Record &r : records)
      append (r);
    n_owned = size ();
  }

  void
  ParticleStore::account_memory (base::MemoryAccount &m) const
  {
    m.add ("DEs/global id", global_id);
    m.add ("DEs/radius", radius);
    m.add ("DEs/mass", mass);
    m.add ("DEs/inertia", inertia);
    m.add ("DEs/inverse mass", inv_mass);
    m.add ("DEs/inverse inertia", inv_inertia);
    m.add ("DEs/position", position);
    m.add ("DEs/initial position", initial_position);
    m.add ("DEs/velocity", velocity);
    m.add ("DEs/angular velocity", angular_velocity);
    m.add ("DEs/force", force);
    m.add ("DEs/moment", moment);
    m.add ("DEs/motion group", motion_group);
    m.add ("DEs/initial links", n_initial_links);
    m.add ("DEs/intact links", n_intact_links);
    m.add ("DEs/reaction", reaction);
    m.add ("DEs/reaction moment", reaction_moment);
    m.add ("DEs/host cell", host_cell);
  }

  template <typename Visit>
  void
  ParticleStore::for_each_array (Visit &&visit)
  {
    visit (global_id);
    visit (radius);
    visit (mass);
    visit (inertia);
    visit (inv_mass);
    visit (inv_inertia);
    visit (position);
    visit (initial_position);
    visit (velocity);
    visit (angular_velocity);
    visit (force);
    visit (moment);
    visit (motion_group);
    visit (n_initial_links);
    visit (n_intact_links);
    visit (reaction);
    visit (reaction_moment);
    visit (host_cell);
  }

  void
  ParticleStore::release_spare_capacity ()
  {
    for_each_array ([] (auto &array) { array.shrink_to_fit (); });
  }

  void
  ParticleStore::resize_all (const std::size_t n)
  {
    for_each_array ([n] (auto &array) { array.resize (n); });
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
