#pragma once

#include <spall/base/vec3.h>

#include <array>

namespace spall::fem
{
  /** The most points through a shell's thickness (Gauss–Legendre). */
  inline constexpr unsigned int max_thickness_points = 5;

  /**
   * What a shell cell is made of and how it is integrated: its material (elastic, or J2
   * steel), its thickness at the start, the Gauss points through the thickness (2 to 5),
   * the hourglass coefficient r of the stiffness-form control (SHELLS.md A1.7) and the
   * drilling coefficient δ.
   */
  struct ShellSection
  {
    double density = 0., youngs_modulus = 0., poisson_ratio = 0., thickness = 0.;
    unsigned int n_points = 3;
    double hourglass = 0.05;
    /** δ of the drilling springs k = δ G t A between each node's rotation about the normal and the cell's spin. */
    double drilling = 0.05;
    /**
     * J2 plasticity (shell_plasticity.h): the initial yield stress σ_0 (0: elastic), the
     * hardening modulus H, and Cowper–Symonds' D [1/s] (0: no rate effect) and q.
     */
    double yield_stress = 0., hardening_modulus = 0., cowper_symonds_d = 0., cowper_symonds_q = 5.;
    /** The transverse shear correction κ of Reissner–Mindlin plates. */
    static constexpr double shear_factor = 5. / 6.;

    double shear_modulus () const { return youngs_modulus / (2. * (1. + poisson_ratio)); }
  };

  /**
   * The history of one cell: the co-rotated stresses at the points through the thickness
   * (xx, yy, xy, yz, zx in the cell's frame) and their plastic strains, the hourglass
   * resultants (membrane x, y, bending x, y, transverse ξ, η), the drilling moments,
   * the work done on those springs and the current thickness. Plain data, for the
   * checkpoint.
   */
  struct ShellCellState
  {
    std::array<std::array<double, 5>, max_thickness_points> stress{};
    std::array<double, 6> hourglass{};
    /** The drilling moments at the four nodes (their rotation about the normal against the cell's spin). */
    std::array<double, 4> drilling{};
    /** The equivalent plastic strain at the points through the thickness. */
    std::array<double, max_thickness_points> plastic_strain{};
    double thickness = 0.;
    /**
     * The work done since the start on the membrane and bending hourglass and drilling
     * springs, and on the transverse ones: their energy, integrated step by step (the
     * trapezoidal rule, exact for a fixed stiffness) because their stiffness follows
     * the cell's shape and thickness, and ½ Q² / k would change where no force worked
     * (a folding tube's cells: 4 % of the absorbed energy, shell.md).
     */
    double hourglass_work = 0., transverse_work = 0.;
  };

  /** The four nodes of a cell, counter-clockwise about its normal: positions, velocities, angular velocities. */
  struct ShellNodeMotion
  {
    std::array<base::Vec3, 4> position, velocity, angular_velocity;
  };

  /** The internal (resisting) forces and moments of a cell on its four nodes, in global axes. */
  struct ShellNodeForces
  {
    std::array<base::Vec3, 4> force, moment;
    /** The plastic work of the step in the cell [J]. */
    double plastic_work = 0.;
  };

  /**
   * The transverse hourglass of a cell: the jumps s_ξ, s_η of the covariant transverse
   * shear strains across it, at the mid-edges where MITC4 ties its shear (Dvorkin–Bathe),
   * s_ξ = γ_ξz(η = 1) − γ_ξz(η = −1) = ½ Σ h_I w_I + Σ c^ξ_I · β_I with β = (θ_y, −θ_x) the
   * director's rotation, and s_η alike. One-point quadrature sees neither (its shear is the
   * mean); the w-pattern h of the nodes' deflections with no rotation is then free, and on a
   * curved surface the load finds it (the Scordelis–Lo roof 50 % too soft with A1.7's
   * small transverse spring, shell.md). Their stiffness is that of the shear they are, so
   * the pattern keeps its physical energy, while a plate's twist (w = c x y, θ = ∇w) makes
   * s = 0 and stays unlocked. In the spirit of Belytschko & Leviathan's physical
   * stabilisation (1994).
   */
  struct TransverseHourglass
  {
    /** c^ξ_I and c^η_I: the in-plane vectors that β_I is dotted with. */
    std::array<std::array<double, 2>, 4> xi{}, eta{};

    /** The rates ṡ_ξ, ṡ_η from the local velocities @p v and angular velocities @p w. */
    double
    rate_xi (const std::array<base::Vec3, 4> &v, const std::array<base::Vec3, 4> &w) const
    {
      return rate (xi, v, w);
    }
    double
    rate_eta (const std::array<base::Vec3, 4> &v, const std::array<base::Vec3, 4> &w) const
    {
      return rate (eta, v, w);
    }
    /** The local force and moment on node @p i of the resultants @p q_xi, @p q_eta (their virtual power). */
    base::Vec3
    force (const unsigned int i, const double q_xi, const double q_eta) const
    {
      return {0., 0., 0.5 * h (i) * (q_xi + q_eta)};
    }
    base::Vec3
    moment (const unsigned int i, const double q_xi, const double q_eta) const
    {
      // β = (θ_y, −θ_x): ∂s/∂θ_x = −c_y, ∂s/∂θ_y = c_x.
      return {-(q_xi * xi[i][1] + q_eta * eta[i][1]), q_xi * xi[i][0] + q_eta * eta[i][0], 0.};
    }

  private:
    static double h (const unsigned int i) { return i % 2 == 0 ? 1. : -1.; }
    static double
    rate (const std::array<std::array<double, 2>, 4> &c, const std::array<base::Vec3, 4> &v,
          const std::array<base::Vec3, 4> &w)
    {
      double sum = 0.;
      for (unsigned int i = 0; i < 4; ++i)
        sum += 0.5 * h (i) * v[i].z + c[i][0] * w[i].y - c[i][1] * w[i].x;
      return sum;
    }
  };

  /**
   * The co-rotational frame of a cell (SHELLS.md A1.1): e3 along the cross product of
   * the diagonals, e1 along the edge from node 1 to 2 projected on the plane, and the
   * nodes' in-plane coordinates in it, the area and the centroid derivatives B1, B2.
   */
  struct ShellFrame
  {
    base::Vec3 e1, e2, e3;
    std::array<double, 4> x{}, y{}, b1{}, b2{};
    double area = 0.;
    /** |∇ξ|² and |∇η|² at the centre, of the natural coordinates. */
    double grad_xi_square = 0., grad_eta_square = 0.;

    explicit ShellFrame (const std::array<base::Vec3, 4> &position);
    base::Vec3 to_local (const base::Vec3 &a) const { return {dot (e1, a), dot (e2, a), dot (e3, a)}; }
    base::Vec3 to_global (const base::Vec3 &a) const { return a.x * e1 + a.y * e2 + a.z * e3; }
    /** Σ_I (B1_I² + B2_I²). */
    double b_square () const;
    /** The hourglass vector γ_I = h_I − (h·x̂_α) B_αI, h = (1, −1, 1, −1). */
    std::array<double, 4> hourglass_vector () const;
    TransverseHourglass transverse_hourglass () const;
  };

  /**
   * The Belytschko–Lin–Tsay element (SHELLS.md A1): one point in the plane, the section's
   * Gauss points through the thickness, Reissner–Mindlin kinematics in the co-rotated frame,
   * plane stress, elastic or J2-plastic (shell_plasticity.h). Advances @p state over @p dt
   * with the velocity strains of @p motion (the half-step velocities on the current
   * positions), then gives the internal forces and moments of the updated stresses and
   * springs, and the step's plastic work. The thickness follows the normal strain of plane
   * stress (elastic and plastic) after the forces.
   */
  void shell_internal_forces (const ShellSection &section, const ShellNodeMotion &motion, double dt,
                              ShellCellState &state, ShellNodeForces &forces);

  /**
   * The stress resultants of a cell per unit length, in its frame: membrane forces n,
   * moments m = −∫ z σ dz (SHELLS.md A1.5) and transverse shear forces q = κ ∫ σ_αz dz.
   */
  struct ShellResultants
  {
    double n_xx = 0., n_yy = 0., n_xy = 0., m_xx = 0., m_yy = 0., m_xy = 0., q_x = 0., q_y = 0.;
  };
  ShellResultants shell_resultants (const ShellSection &section, const ShellCellState &state);

  /**
   * The energy a cell stores at @p position: elastic (of its stresses, and of the linear
   * part of its transverse shear, TransverseHourglass) and in the springs of its
   * membrane and bending hourglass control and its drilling, which hold no physical energy.
   */
  struct ShellCellEnergy
  {
    double elastic = 0., hourglass = 0.;
  };
  ShellCellEnergy shell_cell_energy (const ShellSection &section, const ShellCellState &state,
                                     const std::array<base::Vec3, 4> &position);

  /**
   * 2 / ω_max of the cell on its own, at @p position with its lumped masses ρ t A / 4 and
   * rotational inertias (A1.10): the eigenvalues of its linearised stiffness, found by
   * the element itself from a zero state, scaled by the masses. An upper bound of the
   * assembly's step (Irons), the rotations kept off it by the scaled inertia.
   */
  double shell_critical_step (const ShellSection &section, const std::array<base::Vec3, 4> &position);

  /** The node's share of a cell's rotational inertia per unit of its mass share: A/9 + t²/12 (OpenRadioss' factor 9 for BT). */
  inline double
  shell_inertia_per_mass (const double area, const double thickness)
  {
    return area / 9. + thickness * thickness / 12.;
  }
} // namespace spall::fem
