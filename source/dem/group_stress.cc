#include <spall/dem/cohesive_links.h>
#include <spall/dem/contact_links.h>
#include <spall/dem/group_stress.h>
#include <spall/dem/link_kinematics.h>
#include <spall/parallel/reductions.h>

#include <cmath>
#include <vector>

namespace spall::dem
{
  namespace
  {
    void
    add_moment (SymmetricTensor &s, const Vec3 &f, const Vec3 &arm)
    {
      s[0] += f.x * arm.x, s[1] += f.y * arm.y, s[2] += f.z * arm.z;
      s[3] += 0.5 * (f.x * arm.y + f.y * arm.x);
      s[4] += 0.5 * (f.y * arm.z + f.z * arm.y);
      s[5] += 0.5 * (f.x * arm.z + f.z * arm.x);
    }

    /** Adds the moments of the force F on J (and -F on I) of a link to the ends in the group. */
    void
    add_link (SymmetricTensor &s, const ParticleStore &p, const std::vector<char> &in_group,
              const std::uint32_t i, const std::uint32_t j, const double normal_force, const Vec3 &shear_force)
    {
      if (!in_group[i] && !in_group[j])
        return;
      const LinkGeometry g = link_geometry (p, i, j);
      const Vec3 f = normal_force * g.normal + shear_force;
      if (in_group[i])
        add_moment (s, -f, g.arm_i);
      if (in_group[j])
        add_moment (s, f, g.arm_j);
    }
  } // namespace

  SymmetricTensor
  group_stress (const ParticleStore &p, const DeGroup &group, const CohesiveLinks &cohesive,
                const ContactLinks *contacts, const double compactness, const double volume)
  {
    // Owned members only: a link across two ranks is held on both, and each end adds
    // its own moment on its owner.
    std::vector<char> in_group (p.size (), 0);
    double volume_of_des = 0.;
    for (const std::uint32_t i : group.members)
      {
        in_group[i] = 1;
        volume_of_des += 4. / 3. * M_PI * std::pow (p.radius[i], 3) / compactness;
      }
    SymmetricTensor s{};
    for (std::size_t l = 0; l < cohesive.size (); ++l)
      if (bonds (cohesive.state[l]))
        add_link (s, p, in_group, cohesive.first[l], cohesive.second[l], cohesive.normal_force[l],
                  cohesive.shear_force[l]);
    if (contacts)
      contacts->for_each_active ([&] (const std::uint32_t i, const std::uint32_t j, const ContactLinks::State &c) {
        add_link (s, p, in_group, i, j, c.normal_force, c.shear_force);
      });
    std::vector<double> sums (s.begin (), s.end ());
    sums.push_back (volume_of_des);
    parallel::sum_in_place (sums);
    const double v = volume > 0. ? volume : sums[6];
    for (unsigned int k = 0; k < 6; ++k)
      s[k] = sums[k] / v;
    return s;
  }
} // namespace spall::dem
