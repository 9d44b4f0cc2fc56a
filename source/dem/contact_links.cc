#include <spall/dem/cell_grid.h>
#include <spall/dem/contact_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/pair_key.h>
#include <spall/dem/shear_rotation.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  ContactLinks::ContactLinks (const MicroMacro &law, const double friction_angle,
                              const double skin)
    : law (law), friction{law.stiffness_ratio (), std::tan (friction_angle)}, skin (skin)
  {}

  double
  ContactLinks::stiffness (const ParticleStore &p, const std::size_t i, const std::size_t j) const
  {
    const double k = law.normal_stiffness (p.radius[i], p.radius[j], p.radius[i] + p.radius[j]);
    return weight ? std::max (weight (0.5 * (p.initial_position[i] + p.initial_position[j])), weight_floor) * k : k;
  }

  double
  ContactLinks::rolling_stiffness (const ParticleStore &p, const std::size_t c) const
  {
    return rolling ? rolling->stiffness (law.stiffness_ratio () * normal_stiffness[c], p.radius[first[c]],
                                         p.radius[second[c]])
                   : 0.;
  }

  void
  ContactLinks::rebuild (const ParticleStore &p, const std::vector<std::uint64_t> &bonded_keys,
                         const std::vector<State> &carried, const double extra_reach)
  {
    const double list_skin = skin + extra_reach;
    struct Candidate
    {
      std::uint64_t key;
      std::uint32_t i, j;
    };
    std::vector<Candidate> found;
    CellGrid grid;
    if (p.size () > 0) // a rank whose cells hold no DE has no candidate
      grid.build (p.position, p.size (), 2. * p.max_radius () + list_skin);
    grid.for_each_candidate_pair ([&] (std::size_t i, std::size_t j) {
      if (i >= p.n_owned && j >= p.n_owned)
        return;
      const double reach = p.radius[i] + p.radius[j] + list_skin;
      if (norm_square (p.position[j] - p.position[i]) > reach * reach)
        return;
      const std::uint64_t k = pair_key (p.global_id[i], p.global_id[j]);
      if (std::binary_search (bonded_keys.begin (), bonded_keys.end (), k))
        return;
      if (p.global_id[j] < p.global_id[i])
        std::swap (i, j);
      found.push_back ({k, static_cast<std::uint32_t> (i), static_cast<std::uint32_t> (j)});
    });
    std::sort (found.begin (), found.end (),
               [] (const Candidate &a, const Candidate &b) { return a.key < b.key; });

    // Carry the states of pairs in contact over to the new list (both sorted by key).
    std::vector<double> new_normal (found.size (), 0.);
    std::vector<Vec3> new_shear (found.size ()), new_previous (found.size ()), new_rolling (found.size ());
    std::vector<std::uint8_t> new_active (found.size (), 0);
    std::size_t old = 0;
    for (std::size_t c = 0; c < found.size (); ++c)
      {
        while (old < carried.size () && carried[old].key < found[c].key)
          ++old;
        if (old < carried.size () && carried[old].key == found[c].key)
          {
            new_normal[c] = carried[old].normal_force;
            new_shear[c] = carried[old].shear_force;
            new_previous[c] = carried[old].previous_normal;
            new_rolling[c] = carried[old].rolling_moment;
            new_active[c] = 1;
          }
      }
    key.resize (found.size ());
    first.resize (found.size ());
    second.resize (found.size ());
    normal_stiffness.resize (found.size ());
    for (std::size_t c = 0; c < found.size (); ++c)
      {
        key[c] = found[c].key;
        first[c] = found[c].i;
        second[c] = found[c].j;
        normal_stiffness[c] = stiffness (p, found[c].i, found[c].j);
      }
    normal_force.swap (new_normal);
    shear_force.swap (new_shear);
    previous_normal.swap (new_previous);
    rolling_moment.swap (new_rolling);
    active.swap (new_active);
  }

  void
  ContactLinks::add_candidates (const ParticleStore &p, const std::vector<KeyedPair> &pairs)
  {
    new_candidates.clear ();
    for (const KeyedPair &q : pairs)
      if (!std::binary_search (key.begin (), key.end (), q.key))
        new_candidates.push_back (q);
    if (new_candidates.empty ())
      return;
    // Both lists are sorted by key: merge from the back, in place.
    const std::size_t n = key.size (), m = new_candidates.size ();
    key.resize (n + m), first.resize (n + m), second.resize (n + m);
    normal_stiffness.resize (n + m), normal_force.resize (n + m);
    shear_force.resize (n + m), previous_normal.resize (n + m), rolling_moment.resize (n + m);
    active.resize (n + m);
    std::size_t old = n, added = m, to = n + m;
    while (added > 0)
      {
        --to;
        if (old > 0 && key[old - 1] > new_candidates[added - 1].key)
          {
            --old;
            key[to] = key[old], first[to] = first[old], second[to] = second[old];
            normal_stiffness[to] = normal_stiffness[old], normal_force[to] = normal_force[old];
            shear_force[to] = shear_force[old], previous_normal[to] = previous_normal[old];
            rolling_moment[to] = rolling_moment[old], active[to] = active[old];
          }
        else
          {
            const KeyedPair &q = new_candidates[--added];
            key[to] = q.key, first[to] = q.first, second[to] = q.second;
            normal_stiffness[to] = stiffness (p, q.first, q.second), normal_force[to] = 0.;
            shear_force[to] = Vec3{}, previous_normal[to] = Vec3{}, rolling_moment[to] = Vec3{};
            active[to] = 0;
          }
      }
  }

  void
  ContactLinks::save (io::ArchiveWriter &out) const
  {
    out.put (active_states ());
    out.put (friction_work);
  }

  std::vector<ContactLinks::State>
  ContactLinks::load (io::ArchiveReader &in)
  {
    std::vector<State> states;
    in.get (states);
    in.get (friction_work);
    return states;
  }

  std::vector<ContactLinks::State>
  ContactLinks::active_states () const
  {
    std::vector<State> states;
    for_each_active ([&states] (std::size_t, std::size_t, const State &s) { states.push_back (s); });
    return states;
  }

  void
  ContactLinks::add_forces (ParticleStore &p, const double dt)
  {
    for (std::size_t c = 0; c < first.size (); ++c)
      {
        const std::size_t i = first[c], j = second[c];
        const LinkGeometry g = link_geometry (p, i, j);
        const double overlap = p.radius[i] + p.radius[j] - g.distance;
        if (overlap <= 0.)
          {
            active[c] = 0;
            normal_force[c] = 0.;
            shear_force[c] = Vec3{};
            rolling_moment[c] = Vec3{};
            continue;
          }
        const double k_n = normal_stiffness[c];
        const double f_n = k_n * overlap;
        Vec3 f_s = active[c] ? shear_force[c] : Vec3{};
        if (dt != 0.)
          {
            const double twist = 0.5 * dot (p.angular_velocity[i] + p.angular_velocity[j], g.normal) * dt;
            if (active[c])
              f_s = rotate_shear_force (f_s, previous_normal[c], g.normal, twist);
            const Vec3 carried = f_s;
            if (rolling)
              {
                if (!active[c])
                  rolling_moment[c] = Vec3{};
                const double work = advance_rolling_moment (
                  rolling_moment[c], active[c] ? previous_normal[c] : g.normal, g.normal, twist,
                  rolling_increment (p.angular_velocity[i], p.angular_velocity[j], g.normal, dt),
                  rolling_stiffness (p, c), rolling->limit (f_n, p.radius[i], p.radius[j]));
                if (i < p.n_owned)
                  friction_work += work;
              }
            const double slip = friction.update_shear (f_s, carried, tangential_velocity (p, i, j, g, dt), dt, k_n, f_n);
            if (i < p.n_owned)
              friction_work += slip;
            shear_force[c] = f_s;
            previous_normal[c] = g.normal;
            active[c] = 1;
          }
        normal_force[c] = f_n;
        apply_link_force (p, i, j, g, f_n * g.normal + f_s);
        if (rolling && active[c])
          {
            p.moment[j] += rolling_moment[c];
            p.moment[i] -= rolling_moment[c];
          }
      }
  }

  double
  ContactLinks::elastic_energy (const ParticleStore &p) const
  {
    const double r = law.stiffness_ratio ();
    double energy = 0.;
    for (std::size_t c = 0; c < first.size (); ++c)
      if (active[c] && first[c] < p.n_owned)
        {
          energy += 0.5 * (normal_force[c] * normal_force[c] +
                           (r > 0. ? norm_square (shear_force[c]) / r : 0.)) / normal_stiffness[c];
          const double k_r = rolling_stiffness (p, c);
          if (k_r > 0.)
            energy += 0.5 * norm_square (rolling_moment[c]) / k_r;
        }
    return energy;
  }

  void
  ContactLinks::account_memory (base::MemoryAccount &m) const
  {
    m.add ("contacts/first", first);
    m.add ("contacts/second", second);
    m.add ("contacts/key", key);
    m.add ("contacts/normal stiffness", normal_stiffness);
    m.add ("contacts/normal force", normal_force);
    m.add ("contacts/shear force", shear_force);
    m.add ("contacts/previous normal", previous_normal);
    m.add ("contacts/rolling moment", rolling_moment);
    m.add ("contacts/active", active);
    m.add ("contacts/new candidates", new_candidates);
  }

  std::size_t
  ContactLinks::n_active (const ParticleStore &p) const
  {
    std::size_t n = 0;
    for (std::size_t c = 0; c < first.size (); ++c)
      n += active[c] && first[c] < p.n_owned;
    return n;
  }

  std::size_t
  ContactLinks::n_counted_candidates (const ParticleStore &p) const
  {
    std::size_t n = 0;
    for (std::size_t c = 0; c < first.size (); ++c)
      n += first[c] < p.n_owned;
    return n;
  }

  double
  ContactLinks::critical_time_step (const ParticleStore &p) const
  {
    // Candidates, not only active contacts: a pair may close within the next steps,
    // and the step must already be stable for it.
    double dt = 1e300;
    const double r = law.stiffness_ratio ();
    for (std::size_t c = 0; c < first.size (); ++c)
      dt = std::min (dt, link_critical_time_step (p, first[c], second[c],
                                                  link_geometry (p, first[c], second[c]),
                                                  normal_stiffness[c], r * normal_stiffness[c],
                                                  rolling_stiffness (p, c)));
    return dt;
  }

  void
  ContactLinks::add_stiffness_action (const ParticleStore &p, const std::vector<Vec3> &du,
                                      const std::vector<Vec3> &dtheta, std::vector<Vec3> &f,
                                      std::vector<Vec3> &m) const
  {
    const double r = law.stiffness_ratio ();
    for (std::size_t c = 0; c < first.size (); ++c)
      {
        if (!active[c])
          continue;
        const std::size_t i = first[c], j = second[c];
        const LinkGeometry g = link_geometry (p, i, j);
        const Vec3 rel = (du[j] + cross (dtheta[j], g.arm_j)) - (du[i] + cross (dtheta[i], g.arm_i));
        const double rel_n = dot (rel, g.normal);
        const Vec3 df = (-normal_stiffness[c]) * (rel_n * g.normal + r * (rel - rel_n * g.normal));
        f[j] += df;
        f[i] -= df;
        m[i] -= cross (g.arm_i, df);
        m[j] += cross (g.arm_j, df);
        if (rolling)
          {
            const Vec3 dm = (-rolling_stiffness (p, c)) * rolling_increment (dtheta[i], dtheta[j], g.normal, 1.);
            m[j] += dm;
            m[i] -= dm;
          }
      }
  }
} // namespace spall::dem
