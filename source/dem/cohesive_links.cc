#include <spall/dem/cell_grid.h>
#include <spall/dem/cohesive_links.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/shear_rotation.h>

#include <algorithm>
#include <cmath>

namespace spall::dem
{
  void
  CohesiveLinks::create (ParticleStore &p, const double lambda, const MicroMacro &law)
  {
    const double r_ratio = law.stiffness_ratio ();
    CellGrid grid;
    grid.build (p.position, p.n_owned, 2. * lambda * p.max_radius ());
    grid.for_each_candidate_pair ([&] (const std::size_t i, const std::size_t j) {
      const double d0 = norm (p.position[j] - p.position[i]);
      if (d0 > lambda * (p.radius[i] + p.radius[j]))
        return;
      const double k_n = law.normal_stiffness (p.radius[i], p.radius[j], d0);
      first.push_back (static_cast<std::uint32_t> (i));
      second.push_back (static_cast<std::uint32_t> (j));
      initial_distance.push_back (d0);
      normal_stiffness.push_back (k_n);
      shear_stiffness.push_back (r_ratio * k_n);
    });
    // The grid visits pairs by first DE already; sort by (first, second) so the order
    // is a property of the packing alone.
    std::vector<std::size_t> order (size ());
    for (std::size_t l = 0; l < order.size (); ++l)
      order[l] = l;
    std::sort (order.begin (), order.end (), [&] (std::size_t a, std::size_t b) {
      return first[a] != first[b] ? first[a] < first[b] : second[a] < second[b];
    });
    auto permute = [&order] (auto &v) {
      auto copy = v;
      for (std::size_t l = 0; l < order.size (); ++l)
        v[l] = copy[order[l]];
    };
    permute (first);
    permute (second);
    permute (initial_distance);
    permute (normal_stiffness);
    permute (shear_stiffness);
    normal_force.assign (size (), 0.);
    shear_force.assign (size (), Vec3{});
    state.assign (size (), LinkState::intact);
    previous_normal.resize (size ());
    for (std::size_t l = 0; l < size (); ++l)
      {
        previous_normal[l] = link_geometry (p, first[l], second[l]).normal;
        ++p.n_initial_links[first[l]];
        ++p.n_initial_links[second[l]];
      }
    p.n_intact_links = p.n_initial_links;
  }

  void
  CohesiveLinks::add_forces (ParticleStore &p, const double dt)
  {
    const std::size_t n = size ();
    for (std::size_t l = 0; l < n; ++l)
      {
        const std::size_t i = first[l], j = second[l];
        const LinkGeometry g = link_geometry (p, i, j);
        const double f_n = -normal_stiffness[l] * (g.distance - initial_distance[l]);
        Vec3 f_s = shear_force[l];
        if (dt != 0.)
          {
            const double twist =
              0.5 * dot (p.angular_velocity[i] + p.angular_velocity[j], g.normal) * dt;
            f_s = rotate_shear_force (f_s, previous_normal[l], g.normal, twist) -
                  (shear_stiffness[l] * dt) * tangential_velocity (p, i, j, g, dt);
            shear_force[l] = f_s;
            previous_normal[l] = g.normal;
          }
        normal_force[l] = f_n;
        apply_link_force (p, i, j, g, f_n * g.normal + f_s);
      }
  }

  double
  CohesiveLinks::elastic_energy () const
  {
    double energy = 0.;
    for (std::size_t l = 0; l < size (); ++l)
      energy += 0.5 * normal_force[l] * normal_force[l] / normal_stiffness[l] +
                0.5 * norm_square (shear_force[l]) / shear_stiffness[l];
    return energy;
  }

  double
  CohesiveLinks::critical_time_step (const ParticleStore &p) const
  {
    double dt = 1e300;
    for (std::size_t l = 0; l < size (); ++l)
      dt = std::min (dt, link_critical_time_step (p, first[l], second[l],
                                                  link_geometry (p, first[l], second[l]),
                                                  normal_stiffness[l], shear_stiffness[l]));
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
  CohesiveLinks::bonded_pair_keys (const ParticleStore &p) const
  {
    std::vector<std::uint64_t> keys;
    keys.reserve (size ());
    for (std::size_t l = 0; l < size (); ++l)
      if (state[l] == LinkState::intact)
        keys.push_back (pair_key (p.global_id[first[l]], p.global_id[second[l]]));
    std::sort (keys.begin (), keys.end ());
    return keys;
  }
} // namespace spall::dem
