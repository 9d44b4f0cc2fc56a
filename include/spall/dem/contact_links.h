#pragma once

#include <spall/dem/frictional_contact.h>
#include <spall/dem/micro_macro.h>
#include <spall/io/archive.h>
#include <spall/dem/pair_key.h>
#include <spall/dem/particle_store.h>
#include <spall/dem/rolling_resistance.h>

#include <cstdint>
#include <functional>
#include <optional>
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
   * than R_I + R_J + skin, with at least one owned DE, oriented and sorted by global
   * ids like the cohesive links. The owner of the assembly rebuilds the list when a DE
   * has moved more than half the skin since the last build; the stored forces of pairs
   * in contact are carried over to the new list by their global-id keys (also from
   * other ranks when DEs migrate). Energies and friction work are counted by the rank
   * owning the first DE of a pair.
   */
  class ContactLinks
  {
  public:
    ContactLinks (const MicroMacro &law, double friction_angle, double skin);

    /** The state of a pair in contact, as it is carried across rebuilds and ranks. */
    struct State
    {
      std::uint64_t key;
      double normal_force;
      Vec3 shear_force, previous_normal, rolling_moment;
    };

    /** Adds the rolling moments of MODEL §2.4, capped by the contact force. */
    void set_rolling_resistance (const RollingResistance &r) { rolling = r; }
    /**
     * Weights each contact's stiffness, and so its forces, by max(@p w, @p floor) at the
     * midpoint of its DEs' positions at t = 0: a DEM–FE coupling band's contacts, like
     * its links (COUPLING §4). Takes effect at the next rebuild of the candidates.
     */
    void
    set_weight (const std::function<double (const Vec3 &)> &w, const double floor)
    {
      weight = w;
      weight_floor = floor;
    }

    /**
     * Rebuilds the candidate list. @p bonded_keys: sorted pair keys of the intact
     * cohesive links (excluded); @p carried: states of pairs in contact, sorted by key;
     * @p extra_reach widens the skin for this list.
     */
    void rebuild (const ParticleStore &particles, const std::vector<std::uint64_t> &bonded_keys,
                  const std::vector<State> &carried, double extra_reach = 0.);

    /**
     * Adds @p pairs, sorted by key (their cohesive link has just broken), as
     * candidates, keeping the list sorted, so that a contact takes over before the next
     * rebuild. Merges in place: no allocation once the arrays have grown.
     */
    void add_candidates (const ParticleStore &particles, const std::vector<KeyedPair> &pairs);
    /** The pairs in contact now, sorted by key. */
    std::vector<State> active_states () const;
    /** For migration: calls visit(i, j, state) for every pair in contact (local indices). */
    template <typename Visitor>
    void for_each_active (Visitor &&visit) const
    {
      for (std::size_t c = 0; c < first.size (); ++c)
        if (active[c])
          visit (first[c], second[c],
                 State{key[c], normal_force[c], shear_force[c], previous_normal[c], rolling_moment[c]});
    }

    /** Checkpoint: the pairs in contact held here and the friction work counted here. */
    void save (io::ArchiveWriter &out) const;
    /** Reads what save() wrote: the friction work, and the states to rebuild() with. */
    std::vector<State> load (io::ArchiveReader &in);

    /** Adds contact forces; see CohesiveLinks::add_forces for @p dt_increment. */
    void add_forces (ParticleStore &particles, double dt_increment);

    double elastic_energy (const ParticleStore &particles) const;
    /** Energy dissipated by friction (and plastic rolling) since the start. */
    double dissipated_energy () const { return friction_work; }
    double critical_time_step (const ParticleStore &particles) const;
    void add_stiffness_action (const ParticleStore &particles, const std::vector<Vec3> &du,
                               const std::vector<Vec3> &dtheta, std::vector<Vec3> &f,
                               std::vector<Vec3> &m) const;

    std::size_t n_candidates () const { return first.size (); }
    /** Adds the bytes of every per-candidate array, as "contacts/<array>". */
    void account_memory (base::MemoryAccount &account) const;
    /** Calls visit(first, second) with the local indices of the candidates. */
    template <typename Visitor>
    void visit_pairs (Visitor &&visit) const
    {
      visit (first, second);
    }
    /** Candidates and pairs in contact counted here (first DE owned). */
    std::size_t n_counted_candidates (const ParticleStore &particles) const;
    std::size_t n_active (const ParticleStore &particles) const;

  private:
    double stiffness (const ParticleStore &p, std::size_t i, std::size_t j) const;
    double rolling_stiffness (const ParticleStore &p, std::size_t c) const;

    MicroMacro law;
    FrictionalContactLaw friction;
    double skin;
    std::vector<std::uint32_t> first, second;
    std::vector<std::uint64_t> key;
    std::vector<double> normal_stiffness, normal_force;
    /** The coupling's weight (set_weight); empty outside a coupled scene. */
    std::function<double (const Vec3 &)> weight;
    double weight_floor = 0.;
    std::vector<Vec3> shear_force, previous_normal, rolling_moment;
    std::vector<std::uint8_t> active;
    std::optional<RollingResistance> rolling;
    /** add_candidates()'s pairs not listed yet (kept to reuse its memory). */
    std::vector<KeyedPair> new_candidates;
    double friction_work = 0.;
  };
} // namespace spall::dem
