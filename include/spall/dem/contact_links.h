#pragma once

#include <spall/dem/micro_macro.h>
#include <spall/dem/particle_store.h>

#include <cstdint>
#include <vector>

namespace spall::dem
{
  /**
   * Frictional contacts between DEs that are not bonded and overlap (D <= R_I + R_J),
   * MODEL §2: elastic normal repulsion (no tension, contact opens), Coulomb friction
   * |F_S| <= F_N tan(phi_c). Stiffnesses from the micro–macro relations with
   * D0 = R_I + R_J.
   *
   * Candidates come from a cell grid with a Verlet skin: every non-bonded pair closer
   * than R_I + R_J + skin. The list is rebuilt only when a DE has moved more than half
   * the skin since the last build, and the stored shear forces of pairs in contact are
   * carried over to the new list by their global-id keys.
   */
  class ContactLinks
  {
  public:
    ContactLinks (const MicroMacro &law, double friction_angle, double skin);

    /**
     * Rebuilds the candidate list if needed. @p bonded_keys: sorted pair keys of the
     * intact cohesive links (excluded).
     */
    void update_candidates (const ParticleStore &particles,
                            const std::vector<std::uint64_t> &bonded_keys);

    /** Adds contact forces; see CohesiveLinks::add_forces for @p dt_increment. */
    void add_forces (ParticleStore &particles, double dt_increment);

    double elastic_energy () const;
    /** Energy dissipated by friction since the start. */
    double dissipated_energy () const { return friction_work; }
    double critical_time_step (const ParticleStore &particles) const;
    void add_stiffness_action (const ParticleStore &particles, const std::vector<Vec3> &du,
                               const std::vector<Vec3> &dtheta, std::vector<Vec3> &f,
                               std::vector<Vec3> &m) const;

    std::size_t n_candidates () const { return first.size (); }
    std::size_t n_active () const;
    std::size_t n_rebuilds () const { return rebuilds; }

  private:
    void rebuild (const ParticleStore &particles, const std::vector<std::uint64_t> &bonded_keys);
    double stiffness (const ParticleStore &p, std::size_t i, std::size_t j) const;

    MicroMacro law;
    double tan_friction, skin;
    std::vector<Vec3> positions_at_build;
    std::vector<std::uint32_t> first, second;
    std::vector<std::uint64_t> key;
    std::vector<double> normal_stiffness, normal_force;
    std::vector<Vec3> shear_force, previous_normal;
    std::vector<std::uint8_t> active;
    double friction_work = 0.;
    std::size_t rebuilds = 0;
  };
} // namespace spall::dem
