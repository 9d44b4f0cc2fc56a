#include <spall/dem/cell_grid.h>
#include <spall/dem/cohesive_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/radial_return.h>
#include <spall/dem/shear_rotation.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>

namespace spall::dem
{
  namespace
  {
    /**
     * Calls @p visit (i, j, D0) for every pair of DEs of @p p, one of them owned, that
     * the gap criterion D0 <= @p lambda (R_I + R_J) links at creation.
     */
    template <typename Visitor>
    void
    for_each_pair_to_link (const ParticleStore &p, const double lambda, Visitor &&visit)
    {
      if (p.size () == 0)
        return; // a rank whose cells hold no DE
      CellGrid grid;
      grid.build (p.position, p.size (), 2. * lambda * p.max_radius ());
      grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
        if (i >= p.n_owned && j >= p.n_owned)
          return;
        const double d0 = norm (p.position[j] - p.position[i]);
        if (d0 <= lambda * (p.radius[i] + p.radius[j]))
          visit (i, j, d0);
      });
    }
  } // namespace

  std::vector<std::uint32_t>
  CohesiveLinks::count_partners (const ParticleStore &p, const double lambda)
  {
    std::vector<std::uint32_t> partners (p.size (), 0);
    for_each_pair_to_link (p, lambda, [&] (const std::size_t i, const std::size_t j, double) {
      ++partners[i];
      ++partners[j];
    });
    return partners;
  }

  void
  CohesiveLinks::create (ParticleStore &p, const double lambda, const MicroMacro &law)
  {
    const double r_ratio = law.stiffness_ratio ();
    std::vector<Record> found;
    if (p.size () == 0)
      return; // a rank whose cells hold no DE
    for_each_pair_to_link (p, lambda, [&] (const std::size_t i, const std::size_t j, const double d0) {
      const double k_n = law.normal_stiffness (p.radius[i], p.radius[j], d0);
      found.push_back ({pair_key (p.global_id[i], p.global_id[j]), d0, k_n, r_ratio * k_n, 0., 0., 1., 0.,
                        Vec3{}, Vec3{}, Vec3{}, LinkState::intact});
    });
    append (found);
    localize (p, std::numeric_limits<double>::max ());
    for (std::size_t l = 0; l < size (); ++l)
      {
        previous_normal[l] = link_geometry (p, first[l], second[l]).normal;
        for (const std::uint32_t i : {first[l], second[l]})
          if (i < p.n_owned)
            ++p.n_initial_links[i];
      }
    p.n_intact_links = p.n_initial_links;
  }

  void
  CohesiveLinks::scale_stiffnesses (const std::vector<double> &factor)
  {
    for (std::size_t l = 0; l < size (); ++l)
      {
        const double f = 0.5 * (factor[first[l]] + factor[second[l]]);
        normal_stiffness[l] *= f;
        shear_stiffness[l] *= f;
      }
  }

  void
  CohesiveLinks::set_weights (const std::vector<double> &w)
  {
    weight = w;
    for (std::size_t l = 0; l < size (); ++l)
      {
        normal_stiffness[l] *= w[l];
        shear_stiffness[l] *= w[l];
      }
  }

  void
  CohesiveLinks::account_memory (base::MemoryAccount &m) const
  {
    m.add ("cohesive links/key", key);
    m.add ("cohesive links/first", first);
    m.add ("cohesive links/second", second);
    m.add ("cohesive links/initial distance", initial_distance);
    m.add ("cohesive links/normal stiffness", normal_stiffness);
    m.add ("cohesive links/shear stiffness", shear_stiffness);
    m.add ("cohesive links/normal force", normal_force);
    m.add ("cohesive links/max opening", max_opening);
    m.add ("cohesive links/strength factor", strength_factor);
    m.add ("cohesive links/filtered strain rate", filtered_strain_rate);
    m.add ("cohesive links/shear force", shear_force);
    m.add ("cohesive links/previous normal", previous_normal);
    m.add ("cohesive links/rolling moment", rolling_moment);
    m.add ("cohesive links/state", state);
    m.add ("cohesive links/weight", weight);
    m.add ("cohesive links/broken now", broken_now);
  }

  CohesiveLinks::Record
  CohesiveLinks::record (const std::size_t l) const
  {
    return {key[l],
            initial_distance[l],
            normal_stiffness[l],
            shear_stiffness[l],
            normal_force[l],
            max_opening[l],
            strength_factor[l],
            filtered_strain_rate[l],
            shear_force[l],
            previous_normal[l],
            rolling_moment[l],
            state[l],
            weight.empty () ? 1. : weight[l]};
  }

  template <typename Visit>
  void
  CohesiveLinks::for_each_record_array (Visit &&visit)
  {
    visit (key);
    visit (initial_distance);
    visit (normal_stiffness);
    visit (shear_stiffness);
    visit (normal_force);
    visit (max_opening);
    visit (strength_factor);
    visit (filtered_strain_rate);
    visit (shear_force);
    visit (previous_normal);
    visit (rolling_moment);
    visit (state);
  }

  void
  CohesiveLinks::append (const std::vector<Record> &records)
  {
    // Exactly what the links need: growth by push_back would leave up to twice that.
    const std::size_t n = key.size () + records.size ();
    for_each_record_array ([n] (auto &array) { array.reserve (n); });
    if (!weight.empty ())
      weight.reserve (n);
    for (const Record &r : records)
      {
        key.push_back (r.key);
        initial_distance.push_back (r.initial_distance);
        normal_stiffness.push_back (r.normal_stiffness);
        shear_stiffness.push_back (r.shear_stiffness);
        normal_force.push_back (r.normal_force);
        max_opening.push_back (r.max_opening);
        strength_factor.push_back (r.strength_factor);
        filtered_strain_rate.push_back (r.filtered_strain_rate);
        shear_force.push_back (r.shear_force);
        previous_normal.push_back (r.previous_normal);
        rolling_moment.push_back (r.rolling_moment);
        state.push_back (r.state);
        // Weights are kept only once one differs from 1 (a coupled scene).
        if (weight.empty () && r.weight != 1.)
          {
            weight.reserve (n);
            weight.assign (key.size () - 1, 1.);
          }
        if (!weight.empty ())
          weight.push_back (r.weight);
      }
  }

  void
  CohesiveLinks::localize (const ParticleStore &p, const double reach)
  {
    std::unordered_map<std::uint64_t, std::uint32_t> local;
    local.reserve (2 * p.size ());
    for (std::size_t i = 0; i < p.size (); ++i)
      local.emplace (p.global_id[i], static_cast<std::uint32_t> (i));
    std::vector<Record> all (key.size ());
    for (std::size_t l = 0; l < key.size (); ++l)
      all[l] = record (l);
    std::stable_sort (all.begin (), all.end (),
                      [] (const Record &a, const Record &b) { return a.key < b.key; });
    all.erase (std::unique (all.begin (), all.end (),
                            [] (const Record &a, const Record &b) { return a.key == b.key; }),
               all.end ());
    std::vector<Record> kept;
    std::vector<std::uint32_t> new_first, new_second;
    new_first.reserve (all.size ());
    new_second.reserve (all.size ());
    for (const Record &r : all)
      {
        const auto a = local.find (r.key >> 32), b = local.find (r.key & 0xffffffffULL);
        const bool a_owned = a != local.end () && a->second < p.n_owned;
        const bool b_owned = b != local.end () && b->second < p.n_owned;
        if (!a_owned && !b_owned)
          continue;
        if (!bonds (r.state) && (a == local.end () || b == local.end () ||
                                 norm (p.position[b->second] - p.position[a->second]) > reach))
          {
            // Within reach of an owned DE every DE is here, so a missing end is beyond it.
            n_separated += a_owned ? 1 : 0;
            continue;
          }
        if (a == local.end () || b == local.end ())
          throw std::runtime_error ("cohesive link between DEs " + std::to_string (r.key >> 32) + " and " +
                                    std::to_string (r.key & 0xffffffffULL) +
                                    " lost an end: the ghost layer is thinner than the link");
        kept.push_back (r);
        new_first.push_back (a->second);
        new_second.push_back (b->second);
      }
    clear_records ();
    append (kept);
    first.swap (new_first);
    second.swap (new_second);
  }

  void
  CohesiveLinks::clear_records ()
  {
    // Their memory too, so that append() can size them to the links it is given.
    for_each_record_array ([] (auto &array) { array = std::decay_t<decltype (array)> (); });
    weight = std::vector<double> (); // "= {}" would assign an empty list and keep the capacity
  }

  void
  CohesiveLinks::save (io::ArchiveWriter &out) const
  {
    std::vector<Record> all (size ());
    for (std::size_t l = 0; l < size (); ++l)
      all[l] = record (l);
    out.put (all);
    out.put (slip_work);
    out.put (break_work);
    out.put (n_separated);
  }

  void
  CohesiveLinks::load (io::ArchiveReader &in)
  {
    std::vector<Record> all;
    in.get (all);
    in.get (slip_work);
    in.get (break_work);
    in.get (n_separated);
    clear_records ();
    first.clear ();
    second.clear ();
    append (all);
  }

  Vec3
  CohesiveLinks::trial_shear (const ParticleStore &p, const std::size_t l, const LinkGeometry &g,
                              const double dt, Vec3 &carried) const
  {
    const std::size_t i = first[l], j = second[l];
    const double twist = 0.5 * dot (p.angular_velocity[i] + p.angular_velocity[j], g.normal) * dt;
    carried = rotate_shear_force (shear_force[l], previous_normal[l], g.normal, twist);
    return carried - (shear_stiffness[l] * dt) * tangential_velocity (p, i, j, g, dt);
  }

  void
  CohesiveLinks::add_forces (ParticleStore &p, const double dt)
  {
    if (dt != 0.)
      add_forces_in_batches (p, dt);
    else
      add_forces_link_by_link (p, dt);
  }

  void
  CohesiveLinks::add_forces_link_by_link (ParticleStore &p, const double dt)
  {
    if (strength)
      {
        add_nonlinear_forces (p, dt);
        return;
      }
    for (std::size_t l = 0; l < size (); ++l)
      update_linear_link (p, l, dt);
  }

  void
  CohesiveLinks::update_linear_link (ParticleStore &p, const std::size_t l, const double dt)
  {
    const LinkGeometry g = link_geometry (p, first[l], second[l]);
    const double f_n = -normal_stiffness[l] * (g.distance - initial_distance[l]);
    Vec3 f_s = shear_force[l], carried;
    if (dt != 0.)
      f_s = trial_shear (p, l, g, dt, carried);
    finish_link (p, l, g, f_n, f_s, dt);
  }

  void
  CohesiveLinks::finish_link (ParticleStore &p, const std::size_t l, const LinkGeometry &g, const double f_n,
                              const Vec3 &f_s, const double dt)
  {
    if (rolling)
      apply_rolling_moment (p, l, g, f_n, dt);
    if (dt != 0.)
      {
        shear_force[l] = f_s;
        previous_normal[l] = g.normal;
      }
    normal_force[l] = f_n;
    apply_link_force (p, first[l], second[l], g, f_n * g.normal + f_s);
  }

  void
  CohesiveLinks::apply_rolling_moment (ParticleStore &p, const std::size_t l, const LinkGeometry &g,
                                       const double f_n, const double dt)
  {
    const std::size_t i = first[l], j = second[l];
    if (dt != 0.)
      {
        const double k_r = rolling->stiffness (shear_stiffness[l], p.radius[i], p.radius[j]);
        const double twist = 0.5 * dot (p.angular_velocity[i] + p.angular_velocity[j], g.normal) * dt;
        const double work = advance_rolling_moment (
          rolling_moment[l], previous_normal[l], g.normal, twist,
          rolling_increment (p.angular_velocity[i], p.angular_velocity[j], g.normal, dt), k_r,
          rolling->limit (f_n, p.radius[i], p.radius[j]));
        if (i < p.n_owned)
          slip_work += work;
      }
    p.moment[j] += rolling_moment[l];
    p.moment[i] -= rolling_moment[l];
  }

  CohesiveStrength
  CohesiveLinks::link_strength (const std::size_t l) const
  {
    CohesiveStrength s = *strength;
    if (rate_effect)
      {
        s.tensile_strength *= strength_factor[l];
        s.cohesion *= rate_effect->shear_factor (strength_factor[l]);
      }
    return s;
  }

  void
  CohesiveLinks::update_strength_factor (const ParticleStore &p, const std::size_t l, const LinkGeometry &g,
                                         const double dt, const double filter_weight)
  {
    // The velocities are those of the half step that led here: the length one step
    // ago is |d - dt (v_J - v_I)|, and the rate is MODEL §2.5's (l^{n+1} - l^n)/(l^0 dt).
    const Vec3 dv = p.velocity[second[l]] - p.velocity[first[l]];
    const double previous_length = norm (g.distance * g.normal - dt * dv);
    const double rate = (g.distance - previous_length) / (initial_distance[l] * dt);
    filtered_strain_rate[l] += filter_weight * (rate - filtered_strain_rate[l]);
    if (state[l] == LinkState::intact)
      strength_factor[l] = rate_effect->tensile_factor (filtered_strain_rate[l]);
  }

  void
  CohesiveLinks::break_link (ParticleStore &p, const std::size_t l)
  {
    if (first[l] < p.n_owned && shear_stiffness[l] > 0.)
      break_work += 0.5 * norm_square (shear_force[l]) / shear_stiffness[l];
    if (first[l] < p.n_owned && rolling)
      break_work += rolling_energy (p, l);
    for (const std::uint32_t i : {first[l], second[l]})
      if (i < p.n_owned)
        --p.n_intact_links[i];
    state[l] = LinkState::broken;
    normal_force[l] = 0.;
    shear_force[l] = Vec3{};
    rolling_moment[l] = Vec3{};
    broken_now.push_back ({key[l], first[l], second[l]});
  }

  double
  CohesiveLinks::rolling_energy (const ParticleStore &p, const std::size_t l) const
  {
    const double k_r = rolling->stiffness (shear_stiffness[l], p.radius[first[l]], p.radius[second[l]]);
    return k_r > 0. ? 0.5 * norm_square (rolling_moment[l]) / k_r : 0.;
  }

  void
  CohesiveLinks::add_nonlinear_forces (ParticleStore &p, const double dt)
  {
    broken_now.clear (); // links are in key order, and so is this list
    const double filter_weight = rate_effect && dt != 0. ? rate_effect->filter_weight (dt) : 0.;
    for (std::size_t l = 0; l < size (); ++l)
      if (state[l] != LinkState::broken)
        update_nonlinear_link (p, l, dt, filter_weight);
  }

  void
  CohesiveLinks::update_nonlinear_link (ParticleStore &p, const std::size_t l, const double dt,
                                        const double filter_weight)
  {
    const std::size_t i = first[l], j = second[l];
    const LinkGeometry g = link_geometry (p, i, j);
    if (filter_weight > 0.)
      update_strength_factor (p, l, g, dt, filter_weight);
    const CohesiveStrength law = rate_effect ? link_strength (l) : *strength;
    const double surface = link_surface (p, l);
    CohesiveState s{max_opening[l], false};
    const double f_n = cohesive_normal_force (g.distance - initial_distance[l], normal_stiffness[l], surface, law, s);
    if (s.broken)
      {
        break_link (p, l);
        return;
      }
    max_opening[l] = s.max_opening;
    if (s.max_opening > 0.)
      state[l] = LinkState::damaged;
    Vec3 f_s = shear_force[l];
    if (dt != 0.)
      {
        Vec3 carried;
        f_s = trial_shear (p, l, g, dt, carried);
        const double damage = law.cohesion_follows_damage ? cohesive_damage (normal_stiffness[l], surface, law, s) : 0.;
        const double slip = radial_return (f_s, carried, cohesive_shear_capacity (f_n, surface, law, damage),
                                           shear_stiffness[l]);
        if (first[l] < p.n_owned)
          slip_work += slip;
      }
    finish_link (p, l, g, f_n, f_s, dt);
  }

  double
  CohesiveLinks::elastic_energy (const ParticleStore &p) const
  {
    double energy = 0.;
    for (std::size_t l = 0; l < size (); ++l)
      if (first[l] < p.n_owned && state[l] != LinkState::broken)
        {
          // A damaged link in tension sits on its secant, F_N = -K_sec delta.
          double k = normal_stiffness[l];
          if (state[l] == LinkState::damaged && normal_force[l] < 0.)
            k = cohesive_tension_stiffness (k, link_surface (p, l),
                                            link_strength (l), {max_opening[l], false});
          if (rolling)
            energy += rolling_energy (p, l);
          // K_S = 0 (r = 0, nu = 1/alpha) holds no shear force and no shear energy.
          energy += (k > 0. ? 0.5 * normal_force[l] * normal_force[l] / k : 0.) +
                    (shear_stiffness[l] > 0. ? 0.5 * norm_square (shear_force[l]) / shear_stiffness[l] : 0.);
        }
    return energy;
  }

  double
  CohesiveLinks::fracture_energy (const ParticleStore &p) const
  {
    double energy = break_work;
    if (!strength)
      return energy; // elastic-brittle links: what a broken link held
    for (std::size_t l = 0; l < size (); ++l)
      if (first[l] < p.n_owned && state[l] != LinkState::intact)
        {
          const double surface = link_surface (p, l);
          energy += cohesive_dissipated_energy (normal_stiffness[l], surface, link_strength (l),
                                                {max_opening[l], state[l] == LinkState::broken});
        }
    return energy;
  }

  std::array<std::size_t, 3>
  CohesiveLinks::count_states (const ParticleStore &p) const
  {
    std::array<std::size_t, 3> n{};
    for (std::size_t l = 0; l < size (); ++l)
      if (first[l] < p.n_owned)
        ++n[static_cast<std::size_t> (state[l])];
    n[static_cast<std::size_t> (LinkState::broken)] += n_separated;
    return n;
  }

  std::size_t
  CohesiveLinks::n_counted (const ParticleStore &p) const
  {
    std::size_t n = 0;
    for (std::size_t l = 0; l < size (); ++l)
      n += first[l] < p.n_owned && bonds (state[l]);
    return n;
  }

  double
  CohesiveLinks::max_length (const ParticleStore &p) const
  {
    double length = 0.;
    // Broken links are left out: their DEs may fly apart, and the ghost layer (whose
    // reach this sets) need not follow them.
    for (std::size_t l = 0; l < size (); ++l)
      if (bonds (state[l]))
        length = std::max (length, norm (p.position[second[l]] - p.position[first[l]]));
    return length;
  }

  double
  CohesiveLinks::critical_time_step (const ParticleStore &p) const
  {
    double dt = 1e300;
    for (std::size_t l = 0; l < size (); ++l)
      {
        const std::size_t i = first[l], j = second[l];
        const double k_r = rolling ? rolling->stiffness (shear_stiffness[l], p.radius[i], p.radius[j]) : 0.;
        dt = std::min (dt, link_critical_time_step (p, i, j, link_geometry (p, i, j), normal_stiffness[l],
                                                    shear_stiffness[l], k_r));
      }
    return dt;
  }

  void
  CohesiveLinks::add_stiffness_action (const ParticleStore &p, const std::vector<Vec3> &du,
                                       const std::vector<Vec3> &dtheta, std::vector<Vec3> &f,
                                       std::vector<Vec3> &m) const
  {
    for (std::size_t l = 0; l < size (); ++l)
      {
        const std::size_t i = first[l], j = second[l];
        const LinkGeometry g = link_geometry (p, i, j);
        const Vec3 rel = (du[j] + cross (dtheta[j], g.arm_j)) - (du[i] + cross (dtheta[i], g.arm_i));
        const double rel_n = dot (rel, g.normal);
        const Vec3 rel_t = rel - rel_n * g.normal;
        const Vec3 df = (-normal_stiffness[l] * rel_n) * g.normal - shear_stiffness[l] * rel_t;
        f[j] += df;
        f[i] -= df;
        m[i] -= cross (g.arm_i, df);
        m[j] += cross (g.arm_j, df);
        if (rolling)
          {
            const Vec3 dm = (-rolling->stiffness (shear_stiffness[l], p.radius[i], p.radius[j])) *
                            rolling_increment (dtheta[i], dtheta[j], g.normal, 1.);
            m[j] += dm;
            m[i] -= dm;
          }
      }
  }

  double
  CohesiveLinks::max_force_norm () const
  {
    double f_max = 0.;
    for (std::size_t l = 0; l < size (); ++l)
      f_max = std::max (f_max, std::sqrt (normal_force[l] * normal_force[l] +
                                          norm_square (shear_force[l])));
    return f_max;
  }

  std::vector<std::uint64_t>
  CohesiveLinks::bonded_pair_keys () const
  {
    std::vector<std::uint64_t> keys;
    keys.reserve (size ());
    for (std::size_t l = 0; l < size (); ++l)
      if (bonds (state[l]))
        keys.push_back (key[l]);
    return keys; // sorted, as the links are
  }
} // namespace spall::dem
