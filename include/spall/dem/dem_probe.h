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
   * static equilibrium; V the body's volume, entry `Volume`).
   */
  struct DemProbe
  {
    static void declare_parameters (dealii::ParameterHandler &prm);
    void parse_parameters (dealii::ParameterHandler &prm, const std::string &where,
                           const std::string &default_name);
    void select (const ParticleStore &particles, const mesh::HostMesh &mesh);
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
      reaction_stress
    };

    std::string name, region_spec, where;
    Quantity quantity = Quantity::displacement;
    /** 0, 1, 2 for x, y, z; 3 for the norm; for stress 0 to 5: xx, yy, zz, xy, yz, xz. */
    unsigned int component = 0;
    /** Volume of the group for the stress; 0: from its DEs (group_stress.h). */
    double volume = 0.;
    DeGroup group;

  private:
    bool is_tensor () const { return quantity == Quantity::stress || quantity == Quantity::reaction_stress; }
    /** Mean of a DE vector over the group, or its sum for forces. */
    Vec3 vector_value (const ParticleStore &particles) const;
    /** sym(sum R_i (x) x_i) / volume over the group (Quantity::reaction_stress). */
    SymmetricTensor reaction_stress (const ParticleStore &particles) const;
  };
} // namespace spall::dem
