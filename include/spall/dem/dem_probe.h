#pragma once

#include <spall/dem/de_group.h>
#include <spall/dem/group_stress.h>
#include <spall/dem/particle_store.h>

#include <string>

namespace dealii
{
  class ParameterHandler;
}

namespace spall::mesh
{
  class HostMesh;
}

namespace spall::dem
{
  /**
   * Subsection `Probe` (repeatable: `Probe 2`, ...): a scalar of a DE group written to
   * history.csv: mean displacement, mean position (the gauge point of a strain
   * measurement), mean velocity (at the half step), the resultant of the forces acting
   * on the group (for a fixed group: minus the support reaction), one component or the
   * norm; or a component of the group's mean stress (group_stress.h); or, for a group
   * of imposed DEs that holds the whole boundary of a body, the body's mean stress
   * from their reactions (the mean stress theorem: sym(sum R_i (x) x_i) / V, exact in
   * static equilibrium; V the body's volume, entry `Volume`); or a strain gauge: the
   * engineering strain (L - L0) / L0 of the distance L between the mean positions of
   * the group and of a second one (entry `Second region`), L0 at t = 0.
   */
  struct DemProbe
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where,
                           const std::string &default_name);
    /** Selects the group (and a strain gauge's second group, with its length L0). Collective. */
    void select (const ParticleStore &particles, const mesh::HostMesh &mesh);
    /** Rebuilds the groups' members after the DEs moved between ranks. */
    void localize (const ParticleStore &particles);
    /**
     * The probed value; the links are needed by Quantity::stress, @p compactness by its
     * volume from the DEs. Collective.
     */
    double value (const ParticleStore &particles, const CohesiveLinks &cohesive,
                  const ContactLinks *contacts, double compactness) const;

    enum class Quantity
    {
      displacement,
      position,
      velocity,
      force,
      stress,
      reaction_stress,
      strain
    };

    std::string name, region_spec, second_region_spec, where;
    Quantity quantity = Quantity::displacement;
    /** 0, 1, 2 for x, y, z; 3 for the norm; for stress 0 to 5: xx, yy, zz, xy, yz, xz. */
    unsigned int component = 0;
    /** Volume of the group for the stress; 0: from its DEs (group_stress.h). */
    double volume = 0.;
    DeGroup group;
    /** A strain gauge's other end, and the distance of the two ends at t = 0. */
    DeGroup second;
    double gauge_length = 0.;

  private:
    bool is_tensor () const { return quantity == Quantity::stress || quantity == Quantity::reaction_stress; }
    /** Mean of a DE vector over the group, or its sum for forces. */
    Vec3 vector_value (const ParticleStore &particles) const;
    /** Mean position of the DEs of @p g, now or (@p initial) at t = 0. Collective. */
    static Vec3 mean_position (const ParticleStore &particles, const DeGroup &g, bool initial);
    /** sym(sum R_i (x) x_i) / volume over the group (Quantity::reaction_stress). */
    SymmetricTensor reaction_stress (const ParticleStore &particles) const;
  };
} // namespace spall::dem
