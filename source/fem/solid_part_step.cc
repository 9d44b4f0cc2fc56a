// The explicit step of the FE solid, its energies and its power iteration (SolidPart,
// see solid_part.h).
#include <deal.II/fe/mapping_q1.h>

#include <spall/fem/solid_part.h>
#include <spall/time/imposed_reaction.h>

#include <cmath>

namespace spall::fem
{
  void
  SolidPart::predict_positions (const double dt)
  {
    u.add (dt, v);
  }

  void
  SolidPart::zero_forces ()
  {
    force = 0.;
  }

  void
  SolidPart::add_internal_forces (const time::StepTime &)
  {
    elasticity.vmult (internal, u);
    force.add (-1., internal);
    if (damping_force.size () > 0)
      {
        // -C v with the half-step velocity (explicit, as the central-difference scheme).
        elasticity.vmult (damping_force, v);
        damping_force *= -rayleigh_beta;
        for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
          damping_force.local_element (i) -= rayleigh_alpha * mass.local_element (i) * v.local_element (i);
        force += damping_force;
      }
  }

  double
  SolidPart::imposed_velocity (const std::size_t g, const std::size_t k, const double time) const
  {
    return imposed[g].velocity_at (imposed[g].group.components[k], time);
  }

  void
  SolidPart::add_external_forces (const time::StepTime &step)
  {
    // Work by the trapezoidal rule ½ (F^n + F^{n+1})·(x^{n+1} - x^n), as the DEM's loads.
    for (auto &load : surface_loads)
      {
        const double factor = load.function.value (step.time);
        double unit_power = 0.;
        for (std::size_t k = 0; k < load.dofs.size (); ++k)
          {
            force[load.dofs[k]] += factor * load.nodal_force[k];
            unit_power += load.nodal_force[k] * v[load.dofs[k]];
          }
        load.work.add (factor, unit_power, step.increment ());
      }
    for (auto &load : point_loads)
      {
        const double factor = load.function.value (step.time);
        double unit_power = 0.;
        for (std::size_t k = 0; k < load.group.dofs.size (); ++k)
          {
            const unsigned int c = load.group.components[k];
            const double unit_share = load.force[c] / load.count[c];
            force[load.group.dofs[k]] += factor * unit_share;
            unit_power += unit_share * v[load.group.dofs[k]];
          }
        load.work.add (factor, unit_power, step.increment ());
      }
    if (norm_square (gravity) > 0.)
      {
        const std::vector<unsigned int> &component = dof_components ();
        double power = 0.;
        for (unsigned int i = 0; i < component.size (); ++i)
          if (inverse_mass.local_element (i) > 0.)
            {
              const double f = mass.local_element (i) * gravity[component[i]];
              force.local_element (i) += f;
              power += f * v.local_element (i);
            }
        gravity_work.add (1., power, step.increment ());
      }
  }

  void
  SolidPart::update_velocities (const double dt)
  {
    // Imposed dofs have no inverse mass: the loop leaves them, their constraint sets them.
    previous_v = v;
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      v.local_element (i) += dt * inverse_mass.local_element (i) * force.local_element (i);
  }

  void
  SolidPart::constrain_velocities (const time::StepTime &step)
  {
    for (std::size_t g = 0; g < imposed.size (); ++g)
      for (std::size_t k = 0; k < imposed[g].group.dofs.size (); ++k)
        v[imposed[g].group.dofs[k]] = imposed_velocity (g, k, step.middle ());
  }

  void
  SolidPart::close_step (const time::StepTime &step)
  {
    // ½ m v_old·v_new, the kinetic energy that central differences conserve.
    double twice_kinetic = 0.;
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      {
        const double v_old = previous_v.local_element (i), v_new = v.local_element (i);
        twice_kinetic += mass.local_element (i) * v_old * v_new;
        if (damping_force.size () > 0 && inverse_mass.local_element (i) > 0.)
          damped -= 0.5 * step.dt * damping_force.local_element (i) * (v_old + v_new);
      }
    kinetic = 0.5 * twice_kinetic;
    for (auto &motion : imposed)
      {
        motion.reaction.start ();
        for (std::size_t k = 0; k < motion.group.dofs.size (); ++k)
          {
            const auto dof = motion.group.dofs[k];
            const double r = time::imposed_reaction (mass[dof], previous_v[dof], v[dof], force[dof], step.increment ());
            motion.reaction.add (motion.group.components[k], r, last_reaction[dof], previous_v[dof]);
          }
        motion.reaction.finish (step.increment ());
      }
  }

  void
  SolidPart::start_half_step (const double dt)
  {
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      v.local_element (i) -= 0.5 * dt * inverse_mass.local_element (i) * force.local_element (i);
    constrain_velocities ({-dt, dt, false});
  }

  void
  SolidPart::add_energies (time::EnergyLedger &ledger) const
  {
    ledger.kinetic_translational += kinetic;
    double twice_elastic = 0.;
    for (unsigned int i = 0; i < u.locally_owned_size (); ++i)
      twice_elastic += u.local_element (i) * internal.local_element (i);
    ledger.elastic += 0.5 * twice_elastic;
    for (const auto &motion : imposed)
      ledger.external_work += motion.reaction.work_done ();
    for (const auto &load : point_loads)
      ledger.external_work += load.work.work_done ();
    for (const auto &load : surface_loads)
      ledger.external_work += load.work.work_done ();
    ledger.external_work += gravity_work.work_done ();
    ledger.dissipate (time::Dissipation::damping, damped);
  }

  bool
  SolidPart::state_is_finite () const
  {
    for (unsigned int i = 0; i < u.locally_owned_size (); ++i)
      if (!std::isfinite (u.local_element (i)) || !std::isfinite (v.local_element (i)))
        return false;
    return true;
  }

  time::FastestPoint
  SolidPart::fastest_point () const
  {
    // Per degree of freedom: ½ m_i v_i² of one component bounds the node's share.
    time::FastestPoint fastest;
    unsigned int at = v.locally_owned_size ();
    for (unsigned int i = 0; i < v.locally_owned_size () && std::isfinite (fastest.kinetic_energy); ++i)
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
        fastest.position = dof_position (at);
        fastest.kind = time::FastestPoint::Kind::fe_dof;
        fastest.id = dof_handler.locally_owned_dofs ().nth_index_in_set (at);
      }
    return fastest;
  }

  base::Vec3
  SolidPart::dof_position (const unsigned int local) const
  {
    // The support point of the dof's node, found in a cell that holds it, plus its
    // displacement: a search over the cells, made only for the one dof the watchdog names.
    const dealii::types::global_dof_index dof = dof_handler.locally_owned_dofs ().nth_index_in_set (local);
    const dealii::MappingQ1<3> mapping;
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          cell->get_dof_indices (cell_dofs);
          for (unsigned int k = 0; k < cell_dofs.size (); ++k)
            if (cell_dofs[k] == dof)
              {
                const dealii::Point<3> x = mapping.transform_unit_to_real_cell (cell, fe->unit_support_point (k));
                base::Vec3 position{x[0], x[1], x[2]};
                // The node's displacement: its three dofs, owned here with this one.
                for (unsigned int j = 0; j < cell_dofs.size (); ++j)
                  if (fe->system_to_component_index (j).second == fe->system_to_component_index (k).second &&
                      dof_handler.locally_owned_dofs ().is_element (cell_dofs[j]))
                    position[fe->system_to_component_index (j).first] += u[cell_dofs[j]];
                return position;
              }
        }
    return {};
  }

  base::Vec3
  SolidPart::momentum () const
  {
    base::Vec3 sum;
    const std::vector<unsigned int> component = owned_components ();
    for (unsigned int i = 0; i < component.size (); ++i)
      sum[component[i]] += mass.local_element (i) * v.local_element (i);
    return sum;
  }

  std::size_t
  SolidPart::n_dofs () const
  {
    return u.locally_owned_size ();
  }

  void
  SolidPart::apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const
  {
    Vector in, out;
    elasticity.initialize_vector (in);
    elasticity.initialize_vector (out);
    for (unsigned int i = 0; i < in.locally_owned_size (); ++i)
      in.local_element (i) = std::sqrt (inverse_mass.local_element (i)) * x[i];
    elasticity.vmult (out, in);
    for (unsigned int i = 0; i < out.locally_owned_size (); ++i)
      y[i] = std::sqrt (inverse_mass.local_element (i)) * out.local_element (i);
  }

  void
  SolidPart::power_iteration_start (std::vector<double> &x) const
  {
    const auto owned = dof_handler.locally_owned_dofs ();
    for (unsigned int i = 0; i < owned.n_elements (); ++i)
      x[i] = time::power_iteration_value (0x9E3779B97F4A7C15ULL, owned.nth_index_in_set (i));
  }

  time::DofView
  SolidPart::dofs ()
  {
    return {v.locally_owned_size (), u.begin (), v.begin (), force.begin (), mass.begin (), inverse_mass.begin ()};
  }
} // namespace spall::fem
