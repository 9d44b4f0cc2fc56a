#pragma once

#include <spall/dem/cohesive_law.h>
#include <spall/io/archive.h>
#include <spall/dem/link_kinematics.h>
#include <spall/dem/micro_macro.h>
#include <spall/dem/pair_key.h>
#include <spall/dem/particle_store.h>
#include <spall/dem/rolling_resistance.h>
#include <spall/dem/strain_rate_effect.h>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace spall::dem
{
  /** State of a cohesive link under the nonlinear law (MODEL §2.3). */
  enum class LinkState : std::uint8_t
  {
    intact = 0,
    /** Opened beyond the elastic limit at some time: softening or on its secant. */
    damaged = 1,
    /** Beyond (1 + zeta) delta_e: carries nothing, for good. */
    broken = 2
  };

  /** Whether a link in @p s still bonds its DEs (and excludes them from contacts). */
  inline bool
  bonds (const LinkState s)
  {
    return s != LinkState::broken;
  }

  /** Links gathered for the SIMD kernel (cohesive_link_batches.cc). */
  struct LinkBatch;

  /**
   * The cohesive links of an assembly, structure of arrays sorted by the global ids of
   * their DEs (first = the smaller id), so that each DE receives its link forces in an
   * order that does not depend on the number of ranks.
   *
   * Under MPI a rank holds every link with at least one owned end; a link across two
   * ranks is held and computed on both, identically, and counted (energy, intact
   * links) by the rank owning its first DE.
   * Created once at t = 0 between DEs with D0 <= lambda (R_I + R_J) (MODEL §2); each
   * keeps its own stiffnesses (from the micro–macro relations), its stored shear force
   * and the normal of the previous step, so the shear force is carried exactly into
   * each new contact plane.
   */
  class CohesiveLinks
  {
  public:
    /**
     * Creates the links with gap criterion D0 <= @p lambda (R_I + R_J) between DEs of
     * @p particles of which at least one is owned, stiffnesses from @p law. Sets
     * n_initial_links and n_intact_links of the owned DEs.
     */
    void create (ParticleStore &particles, double lambda, const MicroMacro &law);
    /**
     * The number of links create() would give each DE of @p particles, counted pair by
     * pair without storing one: the check of the whole zone for DEs without a link,
     * which every rank makes at set-up, then costs 4 bytes a DE instead of a link
     * record (144 bytes) a link.
     */
    static std::vector<std::uint32_t> count_partners (const ParticleStore &particles, double lambda);
    /**
     * Multiplies K_N and K_S of every link by (g_I + g_J) / 2, @p factor indexed like the
     * links' DEs, owned and ghosts (the surface correction, surface_correction.h).
     */
    void scale_stiffnesses (const std::vector<double> &factor);
    /**
     * Weights each link l by @p w[l] (the DEM–FE coupling's w_D at its midpoint, COUPLING
     * §1): K_N, K_S and the surface S that the law's strengths act on are multiplied by
     * it, so that every force, moment, energy and strength of the link is w times the
     * unweighted one while its elastic limit and rupture opening stay. Call once, at
     * set-up.
     */
    void set_weights (const std::vector<double> &w);
    /** The surface S of link l that the strengths act on: MicroMacro::interaction_surface, weighted. */
    double link_surface (const ParticleStore &particles, std::size_t l) const
    {
      const double s = MicroMacro::interaction_surface (particles.radius[first[l]], particles.radius[second[l]]);
      return weight.empty () ? s : weight[l] * s;
    }

    /** The state of one link as it travels with a migrating DE. */
    struct Record
    {
      std::uint64_t key;
      double initial_distance, normal_stiffness, shear_stiffness, normal_force, max_opening;
      double strength_factor, filtered_strain_rate;
      Vec3 shear_force, previous_normal, rolling_moment;
      LinkState state;
      /** The coupling's weight of the link (set_weights), 1 outside a coupling band. */
      double weight = 1.;
    };

    /**
     * Applies the nonlinear law of MODEL §2.3 (cohesive_law.h) from now on; without it
     * the links stay linear elastic and never break.
     */
    void set_strength (const CohesiveStrength &s) { strength = s; }
    bool is_nonlinear () const { return strength.has_value (); }
    /**
     * Scales T and C0 of the nonlinear law by the dynamic increase factor of each
     * link's filtered strain rate (MODEL §2.5). A link's factor follows its rate while
     * it is intact and is frozen when it starts to soften, so that the softening branch
     * it is on, its secant and its dissipated energy stay those of one strength.
     */
    void set_rate_effect (const StrainRateEffect &r) { rate_effect = r; }
    /** Adds the rolling moments of MODEL §2.4 to the bonded links. */
    void set_rolling_resistance (const RollingResistance &r) { rolling = r; }
    Record record (std::size_t l) const;
    /** Adds links (duplicates of held ones are ignored by localize()). */
    void append (const std::vector<Record> &records);
    /**
     * After migration and ghost rebuild: sorts the links by key, drops duplicates and
     * links without an owned end, and points first/second at the DEs' new local
     * indices. A broken link whose DEs are farther apart than @p reach (the ghost
     * layer's, the same on every rank) is dropped too: its DEs have flown apart, and the
     * ghost layer does not follow them (a rank may miss one of them). Every rank and a
     * serial run drop it at the same redistribution; it stays in the count of broken
     * links (count_states). Throws if a DE of a bonding link is missing (ghost layer too
     * thin).
     */
    void localize (const ParticleStore &particles, double reach);

    std::size_t size () const { return first.size (); }
    /** Adds the bytes of every per-link array, as "cohesive links/<array>". */
    void account_memory (base::MemoryAccount &account) const;

    /** Checkpoint: every link held here and the slip work counted here. */
    void save (io::ArchiveWriter &out) const;
    /** Replaces the links by those save() wrote; localize() them once the DEs are in place. */
    void load (io::ArchiveReader &in);

    /**
     * Adds the elastic link forces and moments at the current positions to
     * particles.force/moment. @p dt_increment is the step over which the shear
     * increment -K_S V_t dt is taken (0 evaluates the forces of the stored state
     * without advancing it, as at t = 0).
     */
    void add_forces (ParticleStore &particles, double dt_increment);
    /**
     * The same, one link at a time: what add_forces() does with dt_increment = 0, and
     * otherwise the reference that its batches (add_forces_in_batches) match bit for
     * bit, for tests and benchmarks.
     */
    void add_forces_link_by_link (ParticleStore &particles, double dt_increment);

    /**
     * Elastic energy ½ F_N²/K + ½ |F_S|²/K_S (+ ½ |M_r|²/k_r with rolling resistance)
     * of the links counted here, K the normal stiffness of the branch the link is on
     * (K_N, or the secant of a damaged link in tension).
     */
    double elastic_energy (const ParticleStore &particles) const;
    /**
     * Energy the links counted here spent cracking since t = 0: damage of the normal
     * parts (cohesive_dissipated_energy) and the shear and rolling energy a link held
     * when it broke.
     */
    double fracture_energy (const ParticleStore &particles) const;
    /** Their Mohr–Coulomb slip and plastic rolling work since t = 0. */
    double slip_energy () const { return slip_work; }
    /** Links that still bond, counted here (first DE owned). */
    std::size_t n_counted (const ParticleStore &particles) const;
    /** Links counted here in each state: intact, damaged, broken. */
    std::array<std::size_t, 3> count_states (const ParticleStore &particles) const;
    /**
     * The pairs whose link broke in the last add_forces(), sorted by key (contacts may
     * take over at once); held on every rank that holds the link.
     */
    const std::vector<KeyedPair> &newly_broken () const { return broken_now; }
    /** Largest current distance between the DEs of a link that still bonds. */
    double max_length (const ParticleStore &particles) const;

    /** Smallest critical step over the links (MODEL §1). */
    double critical_time_step (const ParticleStore &particles) const;

    /**
     * Linearised stiffness action around the current state: for DE displacement and
     * rotation increments (du, dtheta), adds -K (du, dtheta) to (f, m). Used by the
     * power iteration estimate of the largest eigenfrequency.
     */
    void add_stiffness_action (const ParticleStore &particles, const std::vector<Vec3> &du,
                               const std::vector<Vec3> &dtheta, std::vector<Vec3> &f,
                               std::vector<Vec3> &m) const;

    /** Largest |F| over the links (for tests and diagnostics). */
    double max_force_norm () const;

    /** Sorted keys (min gid << 32 | max gid) of the intact links, for contact exclusion. */
    std::vector<std::uint64_t> bonded_pair_keys () const;

    /** Pair key of the global ids, and local indices of the two DEs of each link. */
    std::vector<std::uint64_t> key;
    std::vector<std::uint32_t> first, second;
    std::vector<double> initial_distance, normal_stiffness, shear_stiffness;
    std::vector<double> normal_force;
    /** Largest elongation beyond the elastic limit (CohesiveState::max_opening). */
    std::vector<double> max_opening;
    /** Dynamic increase factor on T (1 without rate effect) and the filtered strain rate. */
    std::vector<double> strength_factor, filtered_strain_rate;
    /** Rolling moment on the second DE (zero without rolling resistance). */
    std::vector<Vec3> shear_force, previous_normal, rolling_moment;
    std::vector<LinkState> state;
    /** The coupling's weight of each link; empty (every weight 1) outside a coupled scene. */
    std::vector<double> weight;

  private:
    /** Empties every per-link array but first and second, and frees their memory. */
    void clear_records ();
    /** Calls @p visit on every per-link array but first, second and weight (kept only when coupled). */
    template <typename Visit>
    void for_each_record_array (Visit &&visit);
    /**
     * The stored shear force carried into the current plane (returned in @p carried)
     * plus the increment of the step.
     */
    Vec3 trial_shear (const ParticleStore &particles, std::size_t l, const LinkGeometry &g, double dt,
                      Vec3 &carried) const;
    void add_nonlinear_forces (ParticleStore &particles, double dt);
    /** One link of add_forces(), linear elastic. */
    void update_linear_link (ParticleStore &particles, std::size_t l, double dt);
    /** One link of add_forces() under the nonlinear law (not a broken one). */
    void update_nonlinear_link (ParticleStore &particles, std::size_t l, double dt, double filter_weight);
    /**
     * add_forces() over a step, in batches whose arithmetic runs in SIMD lanes
     * (cohesive_link_batches.cc); the same forces, bit for bit, as
     * add_forces_link_by_link().
     */
    void add_forces_in_batches (ParticleStore &particles, double dt);
    /**
     * Pass 3 of a batch: stores the new states, adds the forces, breaks links, in link
     * order; @p filter_weight is the rate filter's (0 without the rate effect).
     */
    void apply_batch (ParticleStore &particles, const LinkBatch &batch, double dt, double filter_weight);
    /** The law of link l: the scene's, with T and C0 scaled by its strength factor. */
    CohesiveStrength link_strength (std::size_t l) const;
    /** Updates the filtered strain rate and, while intact, the strength factor of link l. */
    void update_strength_factor (const ParticleStore &particles, std::size_t l, const LinkGeometry &g,
                                 double dt, double filter_weight);
    /** ½ |M_r|² / k_r of link l. */
    double rolling_energy (const ParticleStore &particles, std::size_t l) const;
    /**
     * The end of both force paths: the rolling moment, the stored state for the next
     * step (when @p dt != 0) and the force on the DEs.
     */
    void finish_link (ParticleStore &particles, std::size_t l, const LinkGeometry &g, double normal_force,
                      const Vec3 &shear_force, double dt);
    /**
     * Advances the rolling moment of link l over @p dt (before previous_normal moves on)
     * and adds it to the DEs' moments.
     */
    void apply_rolling_moment (ParticleStore &particles, std::size_t l, const LinkGeometry &g,
                               double normal_force, double dt);
    /** Breaks link l: no force from now on; the shear energy it held is dissipated. */
    void break_link (ParticleStore &particles, std::size_t l);

    std::optional<CohesiveStrength> strength;
    std::optional<StrainRateEffect> rate_effect;
    std::optional<RollingResistance> rolling;
    /** Slip and plastic rolling work of the links counted here. */
    double slip_work = 0.;
    /** Shear and rolling energy the links counted here held when they broke. */
    double break_work = 0.;
    /** Broken links dropped by localize() once their DEs flew apart, counted by the owner of the first DE. */
    std::size_t n_separated = 0;
    std::vector<KeyedPair> broken_now;
  };
} // namespace spall::dem
