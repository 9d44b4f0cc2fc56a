#pragma once

#include <spall/bond/bond_slip_curve.h>

#include <cmath>
#include <limits>

namespace spall::bond
{
  /**
   * The interaction surface S_int = pi R_j^2 of a bond link on a DE of radius
   * @p de_radius (MODEL §4, thesis §3.4.1): both springs scale with it.
   */
  inline double
  interaction_surface (const double de_radius)
  {
    return M_PI * de_radius * de_radius;
  }

  /**
   * Parameters of the normal bond spring (MODEL §4, thesis §3.4.1, Figure 121), SI
   * units. The defaults are the CEA beam's (thesis Table 14).
   */
  struct NormalBondSettings
  {
    /** Concrete modulus E [Pa]: K_N = E S_int / h0. */
    double young_modulus = 30e9;
    /** T_N [Pa]: the spring softens beyond a tensile force T_N S_int. */
    double tensile_strength = 6e6;
    /** zeta (> 0): softening slope K_N / zeta, rupture at (1 + zeta) T_N S_int / K_N. */
    double softening = 10.;
    /**
     * C_N [Pa]: perfectly plastic limit C_N S_int of the compressive force. Infinite,
     * the default, turns it off (the thesis's spring is elastic in compression).
     */
    double compressive_strength = std::numeric_limits<double>::infinity ();
  };

  /**
   * What a normal spring remembers. The opening is delta = h - h0 (positive when C
   * moves away from the bar); the law works on the effective opening delta - p, where
   * the plastic closure p <= 0 is the rest-length change left by compressive plastic
   * flow (0 unless C_N is finite).
   */
  struct NormalBondState
  {
    /** Opening and force F_N of the last update, the start of the next work increment. */
    double opening = 0., force = 0.;
    /** Largest effective opening reached beyond the elastic limit; 0 while undamaged. */
    double max_opening = 0.;
    /** p <= 0, see above. */
    double plastic_closure = 0.;
    /** Ruptured: only the unilateral contact is left. Irreversible. */
    bool broken = false;
    /** Work -∫ F_N d(delta) done on the spring since its creation [J]. */
    double work = 0.;
  };

  /**
   * The normal bond law, F_N as a function of the opening delta = h - h0 and of the
   * state, F_N > 0 pushing C away from the bar. With delta_e = T_N S / K_N and x the
   * effective opening:
   * - x <= 0: -K_N x, the full stiffness (a crack closes), capped at C_N S with
   *   plastic flow: the excess closure moves into p, so unloading from the cap is
   *   elastic towards the shifted origin;
   * - 0 < x, below the largest opening: the secant line to the origin through the
   *   envelope point of the largest opening (K_N while undamaged);
   * - beyond it: -K_N x up to delta_e, then the softening line from -T_N S with slope
   *   K_N / zeta, reaching 0 at (1 + zeta) delta_e, where the spring breaks;
   * - broken: no tension, the compression branch alone (unilateral contact).
   */
  class NormalBondLaw
  {
  public:
    /** Throws std::invalid_argument unless E, T_N, zeta, C_N are positive. */
    explicit NormalBondLaw (const NormalBondSettings &settings = NormalBondSettings ());

    const NormalBondSettings &settings () const { return settings_; }

    /** K_N = E S_int / h0 for a surface @p surface and an initial distance @p h0 > 0. */
    double stiffness (double surface, double h0) const;

    /**
     * F_N at opening @p opening for a spring of stiffness @p k_n and surface
     * @p surface; updates the damage and plastic parts of @p state, not its opening,
     * force or work (see update()).
     */
    double force (double opening, double k_n, double surface, NormalBondState &state) const;

    /**
     * force(), then the work increment by the trapezoid rule, -½ (F_old + F_new)
     * (delta_new - delta_old): exact on a path that is linear between updates, and the
     * storing of opening and force for the next increment. The time loop calls this.
     */
    double update (double opening, double k_n, double surface, NormalBondState &state) const;

    /** Tensile stiffness: K_N undamaged, the secant once damaged, 0 broken. */
    double tension_stiffness (double k_n, double surface, const NormalBondState &state) const;

    /** Damage 1 - tension_stiffness / K_N: 0 undamaged, 1 broken. */
    double damage (double k_n, double surface, const NormalBondState &state) const;

    /**
     * F²/(2K) at the state's last update, K = K_N in compression and the secant in
     * tension (computed as -½ F x there, which is the same and needs no division).
     */
    double elastic_energy (double k_n, const NormalBondState &state) const;

    /** Work minus elastic energy: damage, plastic flow and rupture. */
    double dissipated_energy (double k_n, const NormalBondState &state) const;

  private:
    /** Tensile force of the softening line at effective opening @p x (positive). */
    double envelope (double x, double k_n, double surface) const;

    NormalBondSettings settings_;
  };

  /** What a tangential spring remembers. */
  struct TangentialBondState
  {
    /** Slip u_s and force F_S of the last update. */
    double slip = 0., force = 0.;
    /** ubar, the largest |u_s| reached so far: it sets the bound S tau(ubar). */
    double max_slip = 0.;
    /** Work -∫ F_S du_s done on the spring since its creation [J]. */
    double work = 0.;
  };

  /**
   * The tangential bond law on a multipoint bond–slip curve (MODEL §4, thesis §3.4.2).
   * One rule gives all the cases: an elastic predictor F_trial = F_old - K_S (u - u_old)
   * clamped to [-B, B], B = S tau(ubar) with ubar = max |u_s| so far, now included.
   * - Monotonic loading: the trial force outruns the curve (no segment is steeper than
   *   K_S, BondSlipCurve checks it), so F = -S tau(u): the curve, hardening or
   *   softening, and the elastic line below u_0, where S tau = K_S u.
   * - Unloading moves off the bound at slope K_S, the plastic slip is kept; reloading
   *   retraces that line and meets the envelope at the point it left, since the bound
   *   has not changed while |u| < ubar.
   * - Beyond the last point B = S tau_r: the force is -tau_r S times the sign of the
   *   slip velocity; when the slip reverses it travels from one residual value to the
   *   other along K_S, 2 tau_r S / K_S of slip, never in one step.
   * The damage is isotropic: ubar counts slips of both signs, so a reversal meets the
   * bound of the largest slip, not a fresh curve on the other side.
   */
  class TangentialBondLaw
  {
  public:
    explicit TangentialBondLaw (BondSlipCurve curve);

    const BondSlipCurve &curve () const { return curve_; }

    /** K_S = tau_0 S_int / u_0 for the interaction surface @p surface. */
    double stiffness (double surface) const { return curve_.elastic_slope () * surface; }

    /**
     * F_S at slip @p slip by the rule above; updates @p state (slip, force, largest slip,
     * work by the trapezoid rule -½ (F_old + F_new)(u - u_old)).
     */
    double update (double slip, double surface, TangentialBondState &state) const;

    /** F_S² / (2 K_S). */
    double elastic_energy (double surface, const TangentialBondState &state) const;

    /** Work minus elastic energy: the friction and damage of the interface. */
    double dissipated_energy (double surface, const TangentialBondState &state) const;

  private:
    BondSlipCurve curve_;
  };
} // namespace spall::bond
