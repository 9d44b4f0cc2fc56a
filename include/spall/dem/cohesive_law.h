#pragma once

#include <spall/base/vec3.h>

namespace spall::dem
{
  /**
   * The nonlinear cohesive law of MODEL §2.3 for one link, as pure functions of the
   * link's elongation, trial shear force and state: Mohr–Coulomb with a tension
   * cut-off, linear softening, irreversible damage with secant unloading, crack
   * closure in compression and rupture. CohesiveLinks applies it when the scene has
   * a subsection `DEM/Cohesive law`.
   */
  struct CohesiveStrength
  {
    /** T [Pa], C0 [Pa], tan(phi_i), softening coefficient zeta (> 0). */
    double tensile_strength = 3e6, cohesion = 6e6, tan_friction = 0.2679491924311227, softening = 10.;
    /**
     * The thesis does not say whether C0 drops while the normal part softens (MODEL
     * §2.3): by default it stays until rupture; true scales it by (1 - damage).
     */
    bool cohesion_follows_damage = false;
  };

  /**
   * The softening coefficient that keeps the fracture energy G_F = (1 + zeta) T^2 R /
   * (2 C(E, nu)) (Rousseau, thesis eq. 2.11) when the mean radius goes from
   * @p reference_radius, where @p zeta holds, to @p radius: 1 + zeta_2 = (1 + zeta_1) R_1 / R_2.
   * This is thesis eq. 2.12, zeta_2 = (zeta_1 + 1 - a) / a, with a = R_2 / R_1 (the
   * thesis's example: zeta 5 on the fine mesh gives 2 on a mesh of twice its radius;
   * MODEL §2.3 writes a = R_1 / R_2, which would not keep G_F).
   */
  inline double
  rescaled_softening (const double zeta, const double reference_radius, const double radius)
  {
    return (1. + zeta) * reference_radius / radius - 1.;
  }

  /** What a link remembers of its past: the largest opening reached while softening. */
  struct CohesiveState
  {
    /** Largest elongation D - D0 reached beyond the elastic limit; 0 while undamaged. */
    double max_opening = 0.;
    bool broken = false;
  };

  /** Tensile force S T - (K_N / zeta) (delta - delta_e) of the softening line at @p delta. */
  inline double
  cohesive_envelope_force (const double delta, const double k_n, const double surface,
                           const CohesiveStrength &strength)
  {
    const double peak = surface * strength.tensile_strength;
    return peak - (k_n / strength.softening) * (delta - peak / k_n);
  }

  /**
   * Stiffness of a link in tension below its largest opening: K_N while undamaged, the
   * secant to the softening point of the largest opening once damaged, 0 when broken.
   */
  inline double
  cohesive_tension_stiffness (const double k_n, const double surface, const CohesiveStrength &strength,
                              const CohesiveState &state)
  {
    if (state.broken)
      return 0.;
    if (state.max_opening <= 0.)
      return k_n;
    return cohesive_envelope_force (state.max_opening, k_n, surface, strength) / state.max_opening;
  }

  /**
   * Normal force (compression positive) at elongation @p delta = D - D0 for a link of
   * normal stiffness @p k_n and surface @p surface; updates @p state. With
   * delta_e = S T / K_N:
   * - delta <= 0: -K_N delta, the full stiffness (a crack closes in compression);
   * - below the largest opening reached: elastic if undamaged, else the secant line
   *   to the origin through the softening point of that opening (damage is
   *   irreversible);
   * - beyond it: -K_N delta up to delta_e, then the softening line from -S T with
   *   slope K_N / zeta, which reaches 0 at (1 + zeta) delta_e: the link breaks for good
   *   there and carries nothing after.
   */
  inline double
  cohesive_normal_force (const double delta, const double k_n, const double surface,
                         const CohesiveStrength &strength, CohesiveState &state)
  {
    const double elastic_limit = surface * strength.tensile_strength / k_n;
    if (state.broken || delta >= (1. + strength.softening) * elastic_limit)
      {
        state.broken = true;
        return 0.;
      }
    if (delta <= 0.)
      return -k_n * delta;
    if (delta > elastic_limit && delta >= state.max_opening)
      {
        state.max_opening = delta;
        return -cohesive_envelope_force (delta, k_n, surface, strength);
      }
    return -cohesive_tension_stiffness (k_n, surface, strength, state) * delta;
  }

  /** Damage 1 - K_secant / K_N of a link state: 0 undamaged, 1 broken. */
  inline double
  cohesive_damage (const double k_n, const double surface, const CohesiveStrength &strength,
                   const CohesiveState &state)
  {
    return 1. - cohesive_tension_stiffness (k_n, surface, strength, state) / k_n;
  }

  /**
   * Energy dissipated by the damage of the normal part: the area between the loading
   * envelope up to the largest opening delta_m and the secant back to the origin,
   * ½ (S T delta_m - F_m delta_e), with F_m the envelope force at delta_m; at rupture
   * the whole triangle ½ S T (1 + zeta) delta_e.
   */
  inline double
  cohesive_dissipated_energy (const double k_n, const double surface, const CohesiveStrength &strength,
                              const CohesiveState &state)
  {
    const double peak = surface * strength.tensile_strength, elastic_limit = peak / k_n;
    if (state.broken)
      return 0.5 * peak * (1. + strength.softening) * elastic_limit;
    if (state.max_opening <= 0.)
      return 0.;
    const double f_m = cohesive_envelope_force (state.max_opening, k_n, surface, strength);
    return 0.5 * (peak * state.max_opening - f_m * elastic_limit);
  }

  /**
   * The Mohr–Coulomb shear capacity F_N tan(phi_i) + S C0 (C0 times 1 - @p damage if the
   * cohesion follows the damage). The shear force is the trial force if |F_S| is within
   * it, else returned radially to it (direction kept); zero when the capacity is not
   * positive (strong tension).
   */
  inline double
  cohesive_shear_capacity (const double normal_force, const double surface, const CohesiveStrength &strength,
                           const double damage = 0.)
  {
    const double cohesion = strength.cohesion_follows_damage ? (1. - damage) * strength.cohesion : strength.cohesion;
    return normal_force * strength.tan_friction + surface * cohesion;
  }

  /** The trial shear force capped at cohesive_shear_capacity. */
  inline base::Vec3
  cohesive_shear_force (const base::Vec3 &trial, const double normal_force, const double surface,
                        const CohesiveStrength &strength, const double damage = 0.)
  {
    const double capacity = cohesive_shear_capacity (normal_force, surface, strength, damage);
    if (capacity <= 0.)
      return {};
    const double magnitude = norm (trial);
    return magnitude > capacity ? (capacity / magnitude) * trial : trial;
  }
} // namespace spall::dem
