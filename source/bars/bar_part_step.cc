// The explicit step of the bar network, its energies, point view and power iteration
// (BarPart, see bar_part.h).
#include <deal.II/base/exceptions.h>

#include <spall/bars/bar_part.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/time/imposed_reaction.h>

#include <algorithm>
#include <cmath>

namespace spall::bars
{
  BeamNodalForces
  BarPart::element_forces (const std::size_t e, const std::vector<base::Vec3> &x, const std::vector<Quaternion> &q,
                           BeamDeformation &deformation, BeamResponse &response, FibreState *advanced) const
  {
    const auto [a, b] = elements[e];
    const BarKind &kind = kinds[element_kind[e]];
    deformation = beam_deformation (x[a], x[b], q[a], q[b], references[e]);
    response = beam_response (deformation, references[e].length, kind.section, kind.steel,
                              fibres.data () + fibre_offset[e], advanced);
    return beam_nodal_forces (deformation, response.axial, response.moment_a, response.moment_b);
  }

  void
  BarPart::add_element_forces (const bool commit)
  {
    // Every rank with a node of the element computes it, each node's forces summed over
    // its elements in id order: a serial run's sums. Its work is counted once.
    for (const std::uint32_t e : shares.computed_elements ())
      {
        const auto [a, b] = elements[e];
        BeamDeformation deformation;
        BeamResponse response;
        const BeamNodalForces nodal = element_forces (e, position, orientation, deformation, response,
                                                      commit ? fibres.data () + fibre_offset[e] : nullptr);
        force[a] += nodal.force_a;
        force[b] += nodal.force_b;
        moment[a] += nodal.moment_a;
        moment[b] += nodal.moment_b;
        if (commit && shares.counts (elements[e]))
          {
            // Trapezoidal work of the generalised forces over the step: the elastic
            // energy, plus what plasticity and rupture took.
            const BeamResponse &old = last_response[e];
            const BeamDeformation &before = last_deformation[e];
            internal_work += 0.5 * ((old.axial + response.axial) * (deformation.elongation - before.elongation) +
                                    base::dot (old.moment_a + response.moment_a,
                                               deformation.rotation_a - before.rotation_a) +
                                    base::dot (old.moment_b + response.moment_b,
                                               deformation.rotation_b - before.rotation_b));
          }
        last_response[e] = response;
        last_deformation[e] = deformation;
      }
  }

  void
  BarPart::predict_positions (const double dt)
  {
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        position[i] += dt * velocity[i];
        orientation[i] = normalised (quaternion_from_rotation_vector (dt * angular_velocity[i]) * orientation[i]);
      }
  }

  void
  BarPart::zero_forces ()
  {
    for (const std::uint32_t i : shares.current_nodes ())
      {
        force[i] = moment[i] = base::Vec3{};
        if (receiving)
          shared_force[i] = shared_moment[i] = base::ExactVec3{};
      }
  }

  void
  BarPart::add_internal_forces (const time::StepTime &step)
  {
    // Every part has predicted its positions and the interactions have prepared: the
    // held nodes are made current here, before the elements and the bond read them.
    refresh_copies ();
    add_element_forces (step.advancing);
  }

  void
  BarPart::add_external_forces (const time::StepTime &step)
  {
    for (auto &load : point_loads)
      {
        const double g = load.function.value (step.time), share = 1. / static_cast<double> (load.nodes.size ());
        double unit_power = 0.;
        for (const auto node : load.nodes)
          if (shares.owns (node))
            {
              force[node] += g * share * load.force;
              moment[node] += g * share * load.moment;
              unit_power +=
                share * (base::dot (load.force, velocity[node]) + base::dot (load.moment, angular_velocity[node]));
            }
        load.work.add (g, unit_power, step.increment ());
      }
  }

  void
  BarPart::finish_forces ()
  {
    // Each rank added the interactions of its share (the bond's of its DEs) at the nodes
    // it holds: the holders' exact sums go to the owners, which add them up (in any
    // order: exact) and to the elements' and loads'.
    if (!receiving)
      return;
    Assert (shared_force.size () == force.size (), dealii::ExcInternalError ());
    struct Shares
    {
      base::ExactVec3 force, moment;
    };
    shares.copies ().backward<Shares> (
      [this] (const std::uint32_t i) { return Shares{shared_force[i], shared_moment[i]}; },
      [this] (const std::uint32_t i, const Shares &s) {
        shared_force[i] += s.force;
        shared_moment[i] += s.moment;
      });
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        force[i] += shared_force[i].value ();
        moment[i] += shared_moment[i].value ();
      }
  }

  void
  BarPart::update_velocities (const double dt)
  {
    // The damping force -alpha m v uses the half-step velocity, explicitly. A held
    // rotation's spin is 0; a held translation keeps its velocity for its constraint.
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        previous_velocity[i] = velocity[i];
        previous_angular_velocity[i] = angular_velocity[i];
        if (inverse_mass[i] > 0.)
          velocity[i] += dt * inverse_mass[i] * (force[i] - mass_damping * mass[i] * velocity[i]);
        angular_velocity[i] =
          inverse_inertia[i] > 0.
            ? angular_velocity[i] + dt * inverse_inertia[i] * (moment[i] - mass_damping * inertia[i] * angular_velocity[i])
            : base::Vec3{};
      }
  }

  void
  BarPart::constrain_velocities (const time::StepTime &step)
  {
    for (const auto &motion : imposed)
      for (const auto node : motion.nodes)
        if (shares.owns (node))
          velocity[node] = imposed_velocity (motion, step.middle ());
  }

  void
  BarPart::close_step (const time::StepTime &step)
  {
    // ½ m v_old·v_new, the kinetic energy central differences conserve, of what this
    // part carries; the damping's work over the step.
    double twice_translational = 0., twice_rotational = 0., damping_power = 0.;
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        const base::Vec3 &v_old = previous_velocity[i], &w_old = previous_angular_velocity[i];
        if (inverse_mass[i] > 0.)
          damping_power += mass[i] * base::dot (v_old, v_old + velocity[i]);
        if (inverse_inertia[i] > 0.)
          damping_power += inertia[i] * base::dot (w_old, w_old + angular_velocity[i]);
        if (!translation_slaved (i))
          twice_translational += mass[i] * base::dot (v_old, velocity[i]);
        if (!rotation_slaved (i))
          twice_rotational += inertia[i] * base::dot (w_old, angular_velocity[i]);
      }
    damped += 0.5 * step.dt * mass_damping * damping_power;
    kinetic_translational = 0.5 * twice_translational;
    kinetic_rotational = 0.5 * twice_rotational;
    for (auto &motion : imposed)
      {
        motion.reaction.start ();
        for (const auto node : motion.nodes)
          if (shares.owns (node))
            motion.reaction.add (time::imposed_reaction (mass[node], previous_velocity[node], velocity[node],
                                                         force[node], step.increment ()),
                                 last_reaction[node], previous_velocity[node]);
        motion.reaction.finish (step.increment ());
      }
  }

  void
  BarPart::start_half_step (const double dt)
  {
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        velocity[i] -= 0.5 * dt * inverse_mass[i] * force[i];
        angular_velocity[i] -= 0.5 * dt * inverse_inertia[i] * moment[i];
        if (inverse_mass[i] == 0.)
          velocity[i] = base::Vec3{};
        if (inverse_inertia[i] == 0.)
          angular_velocity[i] = base::Vec3{};
      }
    constrain_velocities ({-dt, dt, false});
  }

  void
  BarPart::add_energies (time::EnergyLedger &ledger) const
  {
    // Each rank its own nodes and the elements it counts.
    double elastic = 0.;
    for (const std::uint32_t e : shares.computed_elements ())
      if (shares.counts (elements[e]))
        elastic += last_response[e].elastic_energy;
    ledger.kinetic_translational += kinetic_translational;
    ledger.kinetic_rotational += kinetic_rotational;
    ledger.elastic += elastic;
    ledger.dissipate (time::Dissipation::plasticity, internal_work - elastic);
    ledger.dissipate (time::Dissipation::damping, damped);
    for (const auto &load : point_loads)
      ledger.external_work += load.work.work_done ();
    for (const auto &motion : imposed)
      ledger.external_work += motion.reaction.work_done ();
  }

  bool
  BarPart::state_is_finite () const
  {
    for (const std::uint32_t i : shares.owned_nodes ())
      for (unsigned int d = 0; d < 3; ++d)
        if (!std::isfinite (position[i][d]) || !std::isfinite (velocity[i][d]) ||
            !std::isfinite (angular_velocity[i][d]))
          return false;
    return true;
  }

  std::size_t
  BarPart::n_dofs () const
  {
    return parallel::this_rank () == 0 ? 6 * position.size () : 0;
  }

  void
  BarPart::apply_scaled_stiffness (const std::vector<double> &x, std::vector<double> &y) const
  {
    if (parallel::this_rank () != 0)
      return;
    // K s by central differences of the internal forces about the current state, with
    // s = M^{-1/2} x small against the elements (trial fibres: nothing is committed).
    const std::size_t n = position.size ();
    double largest = 0.;
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        largest = std::max ({largest, std::abs (std::sqrt (inverse_mass[i]) * x[6 * i + d]),
                             std::abs (std::sqrt (inverse_inertia[i]) * x[6 * i + 3 + d]) * references[0].length});
    const double step = largest > 0. ? 1e-7 * references[0].length / largest : 0.;
    auto forces = [&] (const double sign, std::vector<base::Vec3> &f, std::vector<base::Vec3> &m) {
      scratch_x.resize (n);
      scratch_q.resize (n);
      for (std::size_t i = 0; i < n; ++i)
        {
          const base::Vec3 dx{x[6 * i], x[6 * i + 1], x[6 * i + 2]}, dr{x[6 * i + 3], x[6 * i + 4], x[6 * i + 5]};
          scratch_x[i] = position[i] + (sign * step * std::sqrt (inverse_mass[i])) * dx;
          scratch_q[i] = quaternion_from_rotation_vector ((sign * step * std::sqrt (inverse_inertia[i])) * dr) *
                         orientation[i];
        }
      f.assign (n, {});
      m.assign (n, {});
      BeamDeformation deformation;
      BeamResponse response;
      for (std::size_t e = 0; e < elements.size (); ++e)
        {
          const auto [a, b] = elements[e];
          const BeamNodalForces nodal = element_forces (e, scratch_x, scratch_q, deformation, response, nullptr);
          f[a] += nodal.force_a;
          f[b] += nodal.force_b;
          m[a] += nodal.moment_a;
          m[b] += nodal.moment_b;
        }
    };
    if (step == 0.)
      {
        std::fill (y.begin (), y.begin () + 6 * n, 0.);
        return;
      }
    forces (1., scratch_f, scratch_m);
    forces (-1., scratch_f0, scratch_m0);
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        {
          y[6 * i + d] = -std::sqrt (inverse_mass[i]) * (scratch_f[i][d] - scratch_f0[i][d]) / (2. * step);
          y[6 * i + 3 + d] = -std::sqrt (inverse_inertia[i]) * (scratch_m[i][d] - scratch_m0[i][d]) / (2. * step);
        }
  }

  void
  BarPart::power_iteration_start (std::vector<double> &x) const
  {
    for (std::size_t k = 0; k < n_dofs (); ++k)
      x[k] = time::power_iteration_value (0xB5AD4ECEDA1CE2A9ULL, k);
  }

  void
  BarPart::power_displacements (const std::vector<double> &x, std::vector<base::Vec3> &displacement,
                                std::vector<base::Vec3> &rotation) const
  {
    // Rank 0 holds the network's share of the iterate; every rank holds the network.
    const std::size_t n = position.size ();
    std::vector<double> all (6 * n, 0.);
    if (parallel::this_rank () == 0)
      std::copy (x.begin (), x.end (), all.begin ());
    parallel::broadcast_bytes (all.data (), all.size () * sizeof (double), 0);
    displacement.resize (n);
    rotation.resize (n);
    for (std::size_t i = 0; i < n; ++i)
      {
        displacement[i] = std::sqrt (inverse_mass[i]) * base::Vec3{all[6 * i], all[6 * i + 1], all[6 * i + 2]};
        rotation[i] = std::sqrt (inverse_inertia[i]) * base::Vec3{all[6 * i + 3], all[6 * i + 4], all[6 * i + 5]};
      }
  }

  void
  BarPart::add_power_forces (const std::vector<base::Vec3> &f, const std::vector<base::Vec3> &m,
                             std::vector<double> &y) const
  {
    const std::size_t n = position.size ();
    std::vector<double> sums (6 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        {
          sums[6 * i + d] = f[i][d];
          sums[6 * i + 3 + d] = m[i][d];
        }
    parallel::sum_in_place (sums);
    if (parallel::this_rank () != 0)
      return;
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int d = 0; d < 3; ++d)
        {
          y[6 * i + d] -= std::sqrt (inverse_mass[i]) * sums[6 * i + d];
          y[6 * i + 3 + d] -= std::sqrt (inverse_inertia[i]) * sums[6 * i + 3 + d];
        }
  }

  void
  BarPart::receive_point_forces ()
  {
    receiving = true;
    shared_force.assign (position.size (), {});
    shared_moment.assign (position.size (), {});
  }

  time::PointView
  BarPart::points ()
  {
    time::PointView view;
    view.n_owned = view.n_held = position.size ();
    view.whole_arrays = true;
    view.owner = shares.owner_ranks ();
    view.position = position.data ();
    view.initial_position = initial_position.data ();
    view.velocity = velocity.data ();
    view.angular_velocity = angular_velocity.data ();
    view.force = force.data ();
    view.moment = moment.data ();
    view.shared_force = shared_force.empty () ? nullptr : shared_force.data ();
    view.shared_moment = shared_moment.empty () ? nullptr : shared_moment.data ();
    view.mass = mass.data ();
    view.inverse_mass = inverse_mass.data ();
    view.inertia = inertia.data ();
    view.inverse_inertia = inverse_inertia.data ();
    view.slaved = slaved.data ();
    return view;
  }

  time::FastestPoint
  BarPart::fastest_point () const
  {
    time::FastestPoint fastest;
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        if (!std::isfinite (fastest.kinetic_energy))
          break;
        // A node another part carries moves with it: its speed is that part's.
        const double energy = translation_slaved (i) ? 0. : 0.5 * mass[i] * base::norm_square (velocity[i]);
        if (fastest.is_exceeded_by (energy))
          fastest = {energy, base::norm (velocity[i]), position[i], time::FastestPoint::Kind::bar_node, i};
      }
    return fastest;
  }
} // namespace spall::bars
