// The explicit step of the shell and its energies (ShellPart, see shell_part.h).
#include <spall/fem/shell_part.h>
#include <spall/time/imposed_reaction.h>

#include <algorithm>
#include <cmath>

namespace spall::fem
{
  void
  ShellPart::predict_positions (const double dt)
  {
    for (unsigned int i = 0; i < u.locally_owned_size (); ++i)
      u.local_element (i) += dt * v.local_element (i);
  }

  void
  ShellPart::zero_forces ()
  {
    // The ghost entries too: the cells add to them (and their sums are dropped).
    const unsigned int n = force.locally_owned_size () + force.get_partitioner ()->n_ghost_indices ();
    for (unsigned int i = 0; i < n; ++i)
      force.local_element (i) = 0.;
  }

  std::array<base::Vec3, 4>
  ShellPart::positions (const Cell &c) const
  {
    std::array<base::Vec3, 4> x = c.reference;
    for (unsigned int n = 0; n < 4; ++n)
      for (unsigned int d = 0; d < 3; ++d)
        x[n][d] += u.local_element (c.dof[6 * n + d]);
    return x;
  }

  void
  ShellPart::add_internal_forces (const time::StepTime &step)
  {
    // The ghost nodes' motion, then every cell this rank computes, in the global order.
    u.update_ghost_values ();
    v.update_ghost_values ();
    ShellNodeMotion motion;
    ShellNodeForces f;
    for (std::size_t k = 0; k < cells.size (); ++k)
      {
        const Cell &c = cells[k];
        motion.position = positions (c);
        for (unsigned int n = 0; n < 4; ++n)
          for (unsigned int d = 0; d < 3; ++d)
            {
              motion.velocity[n][d] = v.local_element (c.dof[6 * n + d]);
              motion.angular_velocity[n][d] = v.local_element (c.dof[6 * n + 3 + d]);
            }
        shell_internal_forces (pieces[c.piece].section, motion, step.increment (), states[k], f);
        if (c.owned)
          plastic_work += f.plastic_work;
        for (unsigned int n = 0; n < 4; ++n)
          for (unsigned int d = 0; d < 3; ++d)
            {
              force.local_element (c.dof[6 * n + d]) -= f.force[n][d];
              force.local_element (c.dof[6 * n + 3 + d]) -= f.moment[n][d];
            }
      }
    if (rayleigh_alpha > 0.)
      for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
        {
          // -alpha M v with the half-step velocity (explicit, as the central-difference scheme).
          damping_force.local_element (i) = -rayleigh_alpha * mass.local_element (i) * v.local_element (i);
          force.local_element (i) += damping_force.local_element (i);
        }
  }

  void
  ShellPart::add_surface_loads (const time::StepTime &step)
  {
    for (auto &load : surface_loads)
      {
        const double factor = load.function.value (step.time);
        double unit_power = 0.;
        for (const unsigned int k : load.cells)
          {
            const Cell &c = cells[k];
            const ShellFrame frame (positions (c));
            // A quarter of the cell's force on each node (one-point quadrature, as the element).
            const base::Vec3 quarter = (0.25 * frame.area) * (load.traction - load.pressure * frame.e3);
            for (unsigned int n = 0; n < 4; ++n)
              for (unsigned int d = 0; d < 3; ++d)
                {
                  const unsigned int i = c.dof[6 * n + d];
                  force.local_element (i) += factor * quarter[d];
                  if (i < v.locally_owned_size ())
                    unit_power += quarter[d] * v.local_element (i);
                }
          }
        load.work.add (factor, unit_power, step.increment ());
      }
  }

  void
  ShellPart::add_external_forces (const time::StepTime &step)
  {
    add_surface_loads (step);
    for (auto &load : point_loads)
      {
        const double factor = load.function.value (step.time);
        double unit_power = 0.;
        for (std::size_t k = 0; k < load.dofs.local.size (); ++k)
          {
            const unsigned int c = load.dofs.component[k], i = load.dofs.local[k];
            const double unit_share = (c < 3 ? load.force[c] : load.moment[c - 3]) / load.count[c];
            force.local_element (i) += factor * unit_share;
            unit_power += unit_share * v.local_element (i);
          }
        load.work.add (factor, unit_power, step.increment ());
      }
    if (norm_square (gravity) > 0.)
      {
        double power = 0.;
        for (unsigned int i = 0; i < component_of.size (); ++i)
          if (component_of[i] < 3 && inverse_mass.local_element (i) > 0.)
            {
              const double f = mass.local_element (i) * gravity[component_of[i]];
              force.local_element (i) += f;
              power += f * v.local_element (i);
            }
        gravity_work.add (1., power, step.increment ());
      }
  }

  void
  ShellPart::update_velocities (const double dt)
  {
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      {
        previous_v.local_element (i) = v.local_element (i);
        v.local_element (i) += dt * inverse_mass.local_element (i) * force.local_element (i);
      }
  }

  void
  ShellPart::constrain_velocities (const time::StepTime &step)
  {
    for (const auto &motion : imposed)
      for (std::size_t k = 0; k < motion.dofs.local.size (); ++k)
        v.local_element (motion.dofs.local[k]) = motion.value (motion.dofs.component[k], step.middle ());
  }

  void
  ShellPart::close_step (const time::StepTime &step)
  {
    // ½ m v_old·v_new, the kinetic energy that central differences conserve.
    double twice[2] = {0., 0.};
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      {
        const double v_old = previous_v.local_element (i), v_new = v.local_element (i);
        twice[component_of[i] < 3 ? 0 : 1] += mass.local_element (i) * v_old * v_new;
        if (rayleigh_alpha > 0. && inverse_mass.local_element (i) > 0.)
          damped -= 0.5 * step.dt * damping_force.local_element (i) * (v_old + v_new);
      }
    kinetic_translational = 0.5 * twice[0];
    kinetic_rotational = 0.5 * twice[1];
    for (auto &motion : imposed)
      {
        motion.reaction.start ();
        for (std::size_t k = 0; k < motion.dofs.local.size (); ++k)
          {
            const unsigned int i = motion.dofs.local[k], c = motion.dofs.component[k];
            const double r = time::imposed_reaction (mass.local_element (i), previous_v.local_element (i),
                                                     v.local_element (i), force.local_element (i), step.increment ());
            if (c < 3)
              motion.reaction.add (c, r, last_reaction.local_element (i), previous_v.local_element (i));
            else
              motion.reaction.add_moment (r, last_reaction.local_element (i), previous_v.local_element (i));
          }
        motion.reaction.finish (step.increment ());
      }
  }

  void
  ShellPart::start_half_step (const double dt)
  {
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      v.local_element (i) -= 0.5 * dt * inverse_mass.local_element (i) * force.local_element (i);
    constrain_velocities ({-dt, dt, false});
  }

  ShellCellEnergy
  ShellPart::stored_energy () const
  {
    ShellCellEnergy sum;
    for (std::size_t k = 0; k < cells.size (); ++k)
      if (cells[k].owned)
        {
          const ShellCellEnergy e = shell_cell_energy (pieces[cells[k].piece].section, states[k], positions (cells[k]));
          sum.elastic += e.elastic;
          sum.hourglass += e.hourglass;
        }
    return sum;
  }

  void
  ShellPart::add_energies (time::EnergyLedger &ledger) const
  {
    ledger.kinetic_translational += kinetic_translational;
    ledger.kinetic_rotational += kinetic_rotational;
    const ShellCellEnergy stored = stored_energy ();
    ledger.elastic += stored.elastic + stored.hourglass;
    for (const auto &motion : imposed)
      ledger.external_work += motion.reaction.work_done ();
    for (const auto &load : point_loads)
      ledger.external_work += load.work.work_done ();
    for (const auto &load : surface_loads)
      ledger.external_work += load.work.work_done ();
    ledger.external_work += gravity_work.work_done ();
    ledger.dissipate (time::Dissipation::damping, damped);
    ledger.dissipate (time::Dissipation::plasticity, plastic_work);
  }

  namespace
  {
    /** A / L_max of a quadrilateral (its diagonals' cross product over two, its longest edge). */
    double
    cell_length (const std::array<base::Vec3, 4> &x)
    {
      double longest = 0.;
      for (unsigned int n = 0; n < 4; ++n)
        longest = std::max (longest, norm (x[(n + 1) % 4] - x[n]));
      return 0.5 * norm (cross (x[2] - x[0], x[3] - x[1])) / longest;
    }
  } // namespace

  double
  ShellPart::current_critical_time_step () const
  {
    double shrunk = 1.;
    for (const Cell &c : cells)
      if (c.owned)
        shrunk = std::min (shrunk, cell_length (positions (c)) / cell_length (c.reference));
    return shrunk * element_time_step;
  }

  bool
  ShellPart::state_is_finite () const
  {
    for (unsigned int i = 0; i < u.locally_owned_size (); ++i)
      if (!std::isfinite (u.local_element (i)) || !std::isfinite (v.local_element (i)))
        return false;
    return true;
  }

  time::FastestPoint
  ShellPart::fastest_point () const
  {
    time::FastestPoint fastest;
    unsigned int at = v.locally_owned_size ();
    for (unsigned int i = 0; i < v.locally_owned_size () && std::isfinite (fastest.kinetic_energy); ++i)
      if (component_of[i] < 3)
        {
          const double energy = 0.5 * mass.local_element (i) * v.local_element (i) * v.local_element (i);
          if (fastest.is_exceeded_by (energy))
            {
              fastest.kinetic_energy = energy;
              at = i;
            }
        }
    if (at < v.locally_owned_size ())
      {
        fastest.speed = std::abs (v.local_element (at));
        fastest.position = node_of[at];
        fastest.kind = time::FastestPoint::Kind::fe_dof;
        fastest.id = dof_handler->locally_owned_dofs ().nth_index_in_set (at);
      }
    return fastest;
  }

  base::Vec3
  ShellPart::momentum () const
  {
    base::Vec3 sum;
    for (unsigned int i = 0; i < component_of.size (); ++i)
      if (component_of[i] < 3)
        sum[component_of[i]] += mass.local_element (i) * v.local_element (i);
    return sum;
  }

} // namespace spall::fem
