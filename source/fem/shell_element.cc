// The Belytschko–Lin–Tsay shell element (SHELLS.md A1), written per cell (shell_element.h).
#include <deal.II/lac/lapack_full_matrix.h>

#include <spall/fem/shell_element.h>
#include <spall/fem/shell_plasticity.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spall::fem
{
  namespace
  {
    /** Gauss–Legendre points ζ and weights on [−1, 1], for 2 to 5 points. */
    struct ThicknessRule
    {
      std::array<double, max_thickness_points> point{}, weight{};
    };

    const ThicknessRule &
    thickness_rule (const unsigned int n)
    {
      static const std::array<ThicknessRule, max_thickness_points + 1> rules = [] {
        std::array<ThicknessRule, max_thickness_points + 1> r{};
        const double a3 = std::sqrt (0.6), a4 = std::sqrt (3. / 7. - 2. / 7. * std::sqrt (1.2)),
                     b4 = std::sqrt (3. / 7. + 2. / 7. * std::sqrt (1.2)), w4a = (18. + std::sqrt (30.)) / 36.,
                     w4b = (18. - std::sqrt (30.)) / 36., a5 = std::sqrt (5. - 2. * std::sqrt (10. / 7.)) / 3.,
                     b5 = std::sqrt (5. + 2. * std::sqrt (10. / 7.)) / 3., w5a = (322. + 13. * std::sqrt (70.)) / 900.,
                     w5b = (322. - 13. * std::sqrt (70.)) / 900.;
        r[2] = {{-1. / std::sqrt (3.), 1. / std::sqrt (3.)}, {1., 1.}};
        r[3] = {{-a3, 0., a3}, {5. / 9., 8. / 9., 5. / 9.}};
        r[4] = {{-b4, -a4, a4, b4}, {w4b, w4a, w4a, w4b}};
        r[5] = {{-b5, -a5, 0., a5, b5}, {w5b, w5a, 128. / 225., w5a, w5b}};
        return r;
      }();
      if (n < 2 || n > max_thickness_points)
        throw std::logic_error ("shell_element: 2 to 5 points through the thickness");
      return rules[n];
    }

    /**
     * The stiffnesses of the hourglass springs: membrane and bending in the stiffness form
     * of A1.7 (coefficient r), and the transverse ones from the shear they stand for
     * (ShellFrame::transverse_hourglass).
     */
    struct HourglassStiffness
    {
      double membrane = 0., bending = 0., transverse_xi = 0., transverse_eta = 0.;
    };

    HourglassStiffness
    hourglass_stiffness (const ShellSection &s, const ShellFrame &frame, const double t)
    {
      const double bb = frame.b_square (), a = frame.area, e = s.youngs_modulus, r = s.hourglass;
      // ½ κ G t ∫ (s η / 2)² |∇ξ|² dA = κ G t A |∇ξ|² s² / 24, the linear part of the shear.
      const double shear = ShellSection::shear_factor * s.shear_modulus () * t * a / 12.;
      return {r * e * t * a * bb / 8., r * e * t * t * t * a * bb / 192., shear * frame.grad_xi_square,
              shear * frame.grad_eta_square};
    }
  } // namespace

  ShellFrame::ShellFrame (const std::array<base::Vec3, 4> &p)
  {
    const base::Vec3 s3 = cross (p[2] - p[0], p[3] - p[1]);
    e3 = (1. / norm (s3)) * s3;
    const base::Vec3 r21 = p[1] - p[0], s1 = r21 - dot (r21, e3) * e3;
    e1 = (1. / norm (s1)) * s1;
    e2 = cross (e3, e1);
    const base::Vec3 centre = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    for (unsigned int i = 0; i < 4; ++i)
      {
        x[i] = dot (e1, p[i] - centre);
        y[i] = dot (e2, p[i] - centre);
      }
    area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[1] - x[3]) * (y[0] - y[2]));
    const double f = 0.5 / area;
    b1 = {f * (y[1] - y[3]), f * (y[2] - y[0]), f * (y[3] - y[1]), f * (y[0] - y[2])};
    b2 = {f * (x[3] - x[1]), f * (x[0] - x[2]), f * (x[1] - x[3]), f * (x[2] - x[0])};
    // The centre's Jacobian of (ξ, η) ↦ (x, y), nodes at (−1, −1), (1, −1), (1, 1), (−1, 1).
    const double x_xi = 0.25 * (-x[0] + x[1] + x[2] - x[3]), y_xi = 0.25 * (-y[0] + y[1] + y[2] - y[3]),
                 x_eta = 0.25 * (-x[0] - x[1] + x[2] + x[3]), y_eta = 0.25 * (-y[0] - y[1] + y[2] + y[3]);
    const double det = x_xi * y_eta - y_xi * x_eta;
    grad_xi_square = (y_eta * y_eta + x_eta * x_eta) / (det * det);
    grad_eta_square = (y_xi * y_xi + x_xi * x_xi) / (det * det);
  }

  double
  ShellFrame::b_square () const
  {
    double sum = 0.;
    for (unsigned int i = 0; i < 4; ++i)
      sum += b1[i] * b1[i] + b2[i] * b2[i];
    return sum;
  }

  std::array<double, 4>
  ShellFrame::hourglass_vector () const
  {
    const std::array<double, 4> h{{1., -1., 1., -1.}};
    double hx = 0., hy = 0.;
    for (unsigned int i = 0; i < 4; ++i)
      {
        hx += h[i] * x[i];
        hy += h[i] * y[i];
      }
    std::array<double, 4> gamma{};
    for (unsigned int i = 0; i < 4; ++i)
      gamma[i] = h[i] - hx * b1[i] - hy * b2[i];
    return gamma;
  }

  TransverseHourglass
  ShellFrame::transverse_hourglass () const
  {
    TransverseHourglass t;
    for (unsigned int i = 0; i < 4; ++i)
      {
        // The edges of the jump in γ_ξz (η = −1: nodes 0 to 1, η = 1: 3 to 2) and in γ_ηz
        // (ξ = −1: 0 to 3, ξ = 1: 1 to 2) that node i lies on, and the jump's sign there.
        const unsigned int from_xi = i < 2 ? 0 : 3, to_xi = i < 2 ? 1 : 2, from_eta = i == 0 || i == 3 ? 0 : 1,
                           to_eta = i == 0 || i == 3 ? 3 : 2;
        const double sign_xi = i < 2 ? -1. : 1., sign_eta = i == 0 || i == 3 ? -1. : 1.;
        t.xi[i] = {0.25 * sign_xi * (x[to_xi] - x[from_xi]), 0.25 * sign_xi * (y[to_xi] - y[from_xi])};
        t.eta[i] = {0.25 * sign_eta * (x[to_eta] - x[from_eta]), 0.25 * sign_eta * (y[to_eta] - y[from_eta])};
      }
    return t;
  }

  void
  shell_internal_forces (const ShellSection &s, const ShellNodeMotion &motion, const double dt, ShellCellState &state,
                         ShellNodeForces &forces)
  {
    const ShellFrame frame (motion.position);
    std::array<base::Vec3, 4> v, w;
    for (unsigned int i = 0; i < 4; ++i)
      {
        v[i] = frame.to_local (motion.velocity[i]);
        w[i] = frame.to_local (motion.angular_velocity[i]);
      }
    // Velocity strains at the centre (A1.3): membrane, curvature rates, transverse shear.
    double m_xx = 0., m_yy = 0., m_xy = 0., k_xx = 0., k_yy = 0., k_xy = 0., g_xz = 0., g_yz = 0.;
    for (unsigned int i = 0; i < 4; ++i)
      {
        m_xx += frame.b1[i] * v[i].x;
        m_yy += frame.b2[i] * v[i].y;
        m_xy += frame.b2[i] * v[i].x + frame.b1[i] * v[i].y;
        k_xx += frame.b1[i] * w[i].y;
        k_yy -= frame.b2[i] * w[i].x;
        k_xy += frame.b2[i] * w[i].y - frame.b1[i] * w[i].x;
        g_xz += frame.b1[i] * v[i].z + 0.25 * w[i].y;
        g_yz += frame.b2[i] * v[i].z - 0.25 * w[i].x;
      }
    // Plane stress through the thickness (A1.4), then the resultants (A1.5).
    const double t = state.thickness, e = s.youngs_modulus, nu = s.poisson_ratio, g = s.shear_modulus ();
    const double c11 = e / (1. - nu * nu), c12 = nu * c11;
    const ThicknessRule &rule = thickness_rule (s.n_points);
    // The normal strain through the thickness, elastic (−ν/E (Δσ_xx + Δσ_yy)) and plastic,
    // averaged over the points.
    double thickness_strain = 0.;
    forces.plastic_work = 0.;
    for (unsigned int p = 0; p < s.n_points; ++p)
      {
        const double z = 0.5 * t * rule.point[p];
        std::array<double, 5> &sigma = state.stress[p];
        const double in_plane = sigma[0] + sigma[1];
        const double d_xx = m_xx + z * k_xx, d_yy = m_yy + z * k_yy, d_xy = m_xy + z * k_xy;
        sigma[0] += dt * (c11 * d_xx + c12 * d_yy);
        sigma[1] += dt * (c12 * d_xx + c11 * d_yy);
        sigma[2] += dt * g * d_xy;
        sigma[3] += dt * g * g_yz;
        sigma[4] += dt * g * g_xz;
        if (s.yield_stress > 0. && dt > 0.)
          {
            // The equivalent strain rate sqrt(2/3 d:d) of the point (shears as tensor components).
            const double rate = std::sqrt (2. / 3. * (d_xx * d_xx + d_yy * d_yy +
                                                     0.5 * (d_xy * d_xy + g_yz * g_yz + g_xz * g_xz)));
            const ShellReturn step = plane_stress_return (s, rate, state.plastic_strain[p], sigma);
            forces.plastic_work += step.work * 0.5 * t * rule.weight[p] * frame.area;
            thickness_strain += 0.5 * rule.weight[p] * step.thickness_strain;
          }
        thickness_strain -= 0.5 * rule.weight[p] * nu / e * (sigma[0] + sigma[1] - in_plane);
      }
    const ShellResultants r = shell_resultants (s, state);
    // Hourglass resultants in stiffness form: membrane and bending (A1.7), transverse.
    const std::array<double, 4> gamma = frame.hourglass_vector ();
    const HourglassStiffness k = hourglass_stiffness (s, frame, t);
    std::array<double, 4> rate{};
    for (unsigned int i = 0; i < 4; ++i)
      {
        rate[0] += gamma[i] * v[i].x;
        rate[1] += gamma[i] * v[i].y;
        rate[2] += gamma[i] * w[i].x;
        rate[3] += gamma[i] * w[i].y;
      }
    const TransverseHourglass shear = frame.transverse_hourglass ();
    std::array<double, 6> &hg = state.hourglass;
    const std::array<double, 6> hg_before = hg;
    const double rate_xi = shear.rate_xi (v, w), rate_eta = shear.rate_eta (v, w);
    hg[0] += dt * k.membrane * rate[0];
    hg[1] += dt * k.membrane * rate[1];
    hg[2] += dt * k.bending * rate[2];
    hg[3] += dt * k.bending * rate[3];
    hg[4] += dt * k.transverse_xi * rate_xi;
    hg[5] += dt * k.transverse_eta * rate_eta;
    for (unsigned int j = 0; j < 4; ++j)
      state.hourglass_work += 0.5 * (hg_before[j] + hg[j]) * dt * rate[j];
    state.transverse_work +=
      0.5 * dt * ((hg_before[4] + hg[4]) * rate_xi + (hg_before[5] + hg[5]) * rate_eta);
    // Drilling: each node's rotation about the normal follows the cell's in-plane spin.
    // Without it a node's rotation about its normal is free, and on a curved surface of
    // flat cells, where that axis is tilted in the neighbours, it frees their rotations
    // from each other.
    double spin = 0.;
    for (unsigned int i = 0; i < 4; ++i)
      spin += 0.5 * (frame.b1[i] * v[i].y - frame.b2[i] * v[i].x);
    const double k_drill = s.drilling * g * t * frame.area;
    double drill_sum = 0.;
    for (unsigned int i = 0; i < 4; ++i)
      {
        const double before = state.drilling[i];
        state.drilling[i] += dt * k_drill * (w[i].z - spin);
        state.hourglass_work += 0.5 * (before + state.drilling[i]) * dt * (w[i].z - spin);
        drill_sum += state.drilling[i];
      }
    // The nodal forces and moments (A1.6) with the springs', back in global axes.
    const double a = frame.area;
    for (unsigned int i = 0; i < 4; ++i)
      {
        const double b1 = frame.b1[i], b2 = frame.b2[i];
        const base::Vec3 f{a * (b1 * r.n_xx + b2 * r.n_xy) + gamma[i] * hg[0] + 0.5 * b2 * drill_sum,
                           a * (b2 * r.n_yy + b1 * r.n_xy) + gamma[i] * hg[1] - 0.5 * b1 * drill_sum,
                           a * (b1 * r.q_x + b2 * r.q_y)};
        const base::Vec3 m{a * (b2 * r.m_yy + b1 * r.m_xy - 0.25 * r.q_y) + gamma[i] * hg[2],
                           -a * (b1 * r.m_xx + b2 * r.m_xy - 0.25 * r.q_x) + gamma[i] * hg[3], state.drilling[i]};
        forces.force[i] = frame.to_global (f + shear.force (i, hg[4], hg[5]));
        forces.moment[i] = frame.to_global (m + shear.moment (i, hg[4], hg[5]));
      }
    state.thickness += t * thickness_strain;
  }

  ShellResultants
  shell_resultants (const ShellSection &s, const ShellCellState &state)
  {
    const ThicknessRule &rule = thickness_rule (s.n_points);
    ShellResultants r;
    for (unsigned int p = 0; p < s.n_points; ++p)
      {
        const double z = 0.5 * state.thickness * rule.point[p], dz = 0.5 * state.thickness * rule.weight[p];
        const std::array<double, 5> &sigma = state.stress[p];
        r.n_xx += sigma[0] * dz;
        r.n_yy += sigma[1] * dz;
        r.n_xy += sigma[2] * dz;
        r.m_xx -= z * sigma[0] * dz;
        r.m_yy -= z * sigma[1] * dz;
        r.m_xy -= z * sigma[2] * dz;
        r.q_x += ShellSection::shear_factor * sigma[4] * dz;
        r.q_y += ShellSection::shear_factor * sigma[3] * dz;
      }
    return r;
  }

  ShellCellEnergy
  shell_cell_energy (const ShellSection &s, const ShellCellState &state, const std::array<base::Vec3, 4> &position)
  {
    const ShellFrame frame (position);
    const double t = state.thickness, e = s.youngs_modulus, nu = s.poisson_ratio, g = s.shear_modulus ();
    const ThicknessRule &rule = thickness_rule (s.n_points);
    ShellCellEnergy energy;
    for (unsigned int p = 0; p < s.n_points; ++p)
      {
        const std::array<double, 5> &sigma = state.stress[p];
        const double density = (sigma[0] * sigma[0] + sigma[1] * sigma[1] - 2. * nu * sigma[0] * sigma[1]) / (2. * e) +
                               (sigma[2] * sigma[2] + ShellSection::shear_factor * (sigma[3] * sigma[3] + sigma[4] * sigma[4])) /
                                 (2. * g);
        energy.elastic += density * 0.5 * t * rule.weight[p] * frame.area;
      }
    // The springs' work (ShellCellState); the transverse ones are the shear's linear
    // part: elastic energy, not a control's.
    energy.hourglass = state.hourglass_work;
    energy.elastic += state.transverse_work;
    return energy;
  }

  double
  shell_critical_step (const ShellSection &section, const std::array<base::Vec3, 4> &position)
  {
    // The element is linear in the velocities from a zero state on a fixed geometry:
    // one increment of dt = 1 with a unit velocity of dof j gives column j of K.
    const ShellFrame frame (position);
    // Elastic: the probe's unit increments are no strains a steel may yield at.
    ShellSection s = section;
    s.yield_stress = 0.;
    const double mass = s.density * s.thickness * frame.area / 4.,
                 inertia = mass * shell_inertia_per_mass (frame.area, s.thickness);
    dealii::LAPACKFullMatrix<double> scaled (24, 24);
    for (unsigned int j = 0; j < 24; ++j)
      {
        ShellNodeMotion motion;
        motion.position = position;
        (j % 6 < 3 ? motion.velocity : motion.angular_velocity)[j / 6][j % 3] = 1.;
        ShellCellState state;
        state.thickness = s.thickness;
        ShellNodeForces f;
        shell_internal_forces (s, motion, 1., state, f);
        for (unsigned int i = 0; i < 24; ++i)
          {
            const double k = (i % 6 < 3 ? f.force : f.moment)[i / 6][i % 3];
            scaled (i, j) = k / std::sqrt ((i % 6 < 3 ? mass : inertia) * (j % 6 < 3 ? mass : inertia));
          }
      }
    // K is symmetric up to round-off; its symmetric part has the same eigenvalues.
    dealii::LAPACKFullMatrix<double> symmetric (24, 24);
    for (unsigned int i = 0; i < 24; ++i)
      for (unsigned int j = 0; j < 24; ++j)
        symmetric (i, j) = 0.5 * (scaled (i, j) + scaled (j, i));
    symmetric.compute_eigenvalues ();
    double omega_square = 0.;
    for (unsigned int i = 0; i < 24; ++i)
      omega_square = std::max (omega_square, symmetric.eigenvalue (i).real ());
    return 2. / std::sqrt (omega_square);
  }
} // namespace spall::fem
