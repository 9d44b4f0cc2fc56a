#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/numerics/data_out.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/fem/element_stiffness.h>
#include <spall/fem/solid_part.h>
#include <spall/fem/stress_postprocessor.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

namespace spall::fem
{
  void
  SolidPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    prm.enter_subsection ("Solid");
    base::declare_integer (prm, "Degree", 1, 1, 2, "Polynomial degree of the FE_Q elements.");
    base::declare_choice (prm, "Operator", "auto", "auto|matrix-free|assembled|cell matrices",
                          "How K u is computed: matrix-free (deal.II MatrixFree), an assembled "
                          "Trilinos matrix, or element by element with one stored matrix per distinct "
                          "cell shape; auto takes the fastest on this build, measured by bench/fem: "
                          "cell matrices on a mesh of few cell shapes (a box, an extrusion), else "
                          "assembled for degree 1 and matrix-free for degree 2.");
    base::declare_double (prm, "Density", 2400., 1., 1e5, "kg/m^3", "Density rho.");
    base::declare_double (prm, "Young's modulus", 30e9, 1e3, 1e13, "Pa", "E.");
    base::declare_double (prm, "Poisson's ratio", 0.2, 0., 0.499, "-", "nu.");
    base::declare_vec3 (prm, "Initial velocity", {}, -1e5, 1e5, "m/s", "Uniform initial velocity.");
    base::declare_instances<SolidImposedVelocity> (prm, contents, "Solid", "Imposed velocity");
    base::declare_instances<SolidPointLoad> (prm, contents, "Solid", "Point load");
    base::declare_instances<SolidSurfaceLoad> (prm, contents, "Solid", "Surface load");
    base::declare_double (prm, "Rayleigh alpha", 0., 0., 1e9, "1/s", "Mass-proportional damping: C = alpha M + beta K.");
    base::declare_double (prm, "Rayleigh beta", 0., 0., 1., "s", "Stiffness-proportional damping.");
    base::declare_instances<SolidProbe> (prm, contents, "Solid", "Probe");
    prm.leave_subsection ();
  }

  SolidPart::SolidPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                        const mesh::HostMesh &mesh, const std::string &scene_file)
    : host (&mesh), dof_handler (mesh.triangulation ())
  {
    prm.enter_subsection ("Solid");
    degree = static_cast<unsigned int> (prm.get_integer ("Degree"));
    material.density = prm.get_double ("Density");
    material.youngs_modulus = prm.get_double ("Young's modulus");
    material.poisson_ratio = prm.get_double ("Poisson's ratio");
    const base::Vec3 initial_velocity = base::get_vec3 (prm, "Initial velocity");
    rayleigh_alpha = prm.get_double ("Rayleigh alpha");
    rayleigh_beta = prm.get_double ("Rayleigh beta");
    fe = std::make_unique<dealii::FESystem<3>> (dealii::FE_Q<3> (degree), 3);
    dof_handler.distribute_dofs (*fe);
    const std::string kind = prm.get ("Operator");
    elasticity.reinit (dof_handler, degree, material,
                       kind == "auto"            ? ElasticityOperator::Kind::automatic
                       : kind == "matrix-free"   ? ElasticityOperator::Kind::matrix_free
                       : kind == "cell matrices" ? ElasticityOperator::Kind::cell_matrices
                                                 : ElasticityOperator::Kind::assembled);
    for (Vector *w : {&u, &v, &force, &internal, &mass, &inverse_mass})
      elasticity.initialize_vector (*w);
    compute_lumped_mass ();
    if (rayleigh_alpha > 0. || rayleigh_beta > 0.)
      elasticity.initialize_vector (damping_force);

    read_loads_and_probes (prm, contents, scene_file);
    prm.leave_subsection ();

    set_initial_velocity (initial_velocity);
    element_time_step = compute_element_time_step ();
    if (rayleigh_beta > 0.)
      {
        // Stiffness-proportional damping shortens the stable step: with xi = beta omega / 2,
        // dt <= 2 / omega (sqrt(1 + xi^2) - xi).
        const double omega = 2. / element_time_step, xi = 0.5 * rayleigh_beta * omega;
        element_time_step *= std::sqrt (1. + xi * xi) - xi;
      }
  }

  SolidPart::~SolidPart () = default;

  void
  SolidPart::add_tied_mass (const dealii::types::global_dof_index dof, const double m)
  {
    mass[dof] += m;
    // Imposed dofs keep their inverse of 0.
    if (inverse_mass[dof] != 0.)
      inverse_mass[dof] = 1. / mass[dof];
  }

  void
  SolidPart::set_initial_velocity (const base::Vec3 &initial_velocity)
  {
    // Imposed nodes take theirs in start_half_step.
    const auto owned = dof_handler.locally_owned_dofs ();
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          cell->get_dof_indices (cell_dofs);
          for (unsigned int k = 0; k < cell_dofs.size (); ++k)
            if (owned.is_element (cell_dofs[k]))
              v[cell_dofs[k]] = initial_velocity[fe->system_to_component_index (k).first];
        }
  }

  void
  SolidPart::read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                    const std::string &scene_file)
  {
    const mesh::HostMesh &mesh = *host;
    for (const auto &name : contents.instances ("Solid", "Imposed velocity"))
      {
        const std::string where = scene_file + ", subsection 'Solid/" + name + "'";
        prm.enter_subsection (name);
        imposed.emplace_back ();
        imposed.back ().name = name;
        imposed.back ().parse_parameters (prm, where);
        imposed.back ().group = DofGroup::select (dof_handler, imposed.back ().region, mesh, where);
        imposed.back ().last_reaction.assign (imposed.back ().group.dofs.size (), 0.);
        prm.leave_subsection ();
        for (const auto dof : imposed.back ().group.dofs)
          {
            base::check_input (inverse_mass[dof] != 0., where + ": a node is already driven by another imposed "
                                                                "velocity; their regions must not overlap");
            inverse_mass[dof] = 0.;
          }
      }
    for (const auto &name : contents.instances ("Solid", "Point load"))
      {
        const std::string where = scene_file + ", subsection 'Solid/" + name + "'";
        prm.enter_subsection (name);
        SolidPointLoad load;
        load.name = name;
        load.parse_parameters (prm, where);
        load.group = DofGroup::select (dof_handler, load.region, mesh, where);
        prm.leave_subsection ();
        std::vector<double> counts (3, 0.);
        for (const unsigned int c : load.group.components)
          counts[c] += 1.;
        parallel::sum_in_place (counts);
        std::copy (counts.begin (), counts.end (), load.count);
        point_loads.push_back (load);
      }
    for (const auto &name : contents.instances ("Solid", "Surface load"))
      {
        const std::string where = scene_file + ", subsection 'Solid/" + name + "'";
        prm.enter_subsection (name);
        SolidSurfaceLoad load;
        load.name = name;
        load.parse_parameters (prm, where);
        prm.leave_subsection ();
        integrate_surface_load (load, where);
        surface_loads.push_back (load);
      }
    for (const auto &name : contents.instances ("Solid", "Probe"))
      {
        prm.enter_subsection (name);
        probes.emplace_back ();
        probes.back ().parse_parameters (prm, name);
        probes.back ().select (dof_handler, mesh, scene_file + ", subsection 'Solid/" + name + "'");
        prm.leave_subsection ();
      }
  }

  void
  SolidPart::compute_lumped_mass ()
  {
    // Gauss-Lobatto points are the nodes of FE_Q(1) and FE_Q(2): the mass matrix
    // integrated with them is diagonal, and its diagonal is the row sum.
    const dealii::QGaussLobatto<3> nodes (degree + 1);
    const dealii::MappingQ1<3> mapping;
    dealii::FEValues<3> values (mapping, *fe, nodes, dealii::update_values | dealii::update_JxW_values);
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    mass = 0.;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          values.reinit (cell);
          cell->get_dof_indices (cell_dofs);
          for (unsigned int i = 0; i < cell_dofs.size (); ++i)
            {
              double m = 0.;
              for (unsigned int q = 0; q < nodes.size (); ++q)
                m += material.density * values.shape_value (i, q) * values.JxW (q);
              mass[cell_dofs[i]] += m;
            }
        }
    mass.compress (dealii::VectorOperation::add);
    for (unsigned int i = 0; i < mass.locally_owned_size (); ++i)
      inverse_mass.local_element (i) = 1. / mass.local_element (i);
  }

  void
  SolidPart::integrate_surface_load (SolidSurfaceLoad &load, const std::string &where) const
  {
    const mesh::Region region = mesh::Region::parse (load.region, where + ", entry 'Region'", *host);
    const dealii::QGauss<2> gauss (degree + 1);
    const dealii::MappingQ1<3> mapping;
    dealii::FEFaceValues<3> values (mapping, *fe, gauss,
                                    dealii::update_values | dealii::update_normal_vectors | dealii::update_JxW_values);
    Vector nodal;
    elasticity.initialize_vector (nodal);
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    std::size_t n_faces = 0;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        for (const unsigned int f : cell->face_indices ())
          if (cell->face (f)->at_boundary ())
            {
              const auto centre = cell->face (f)->center ();
              if (!region.contains (base::Vec3{centre[0], centre[1], centre[2]}))
                continue;
              ++n_faces;
              values.reinit (cell, f);
              cell->get_dof_indices (cell_dofs);
              for (unsigned int i = 0; i < cell_dofs.size (); ++i)
                {
                  const unsigned int c = fe->system_to_component_index (i).first;
                  double sum = 0.;
                  for (unsigned int q = 0; q < gauss.size (); ++q)
                    sum += (load.traction[c] - load.pressure * values.normal_vector (q)[c]) *
                           values.shape_value (i, q) * values.JxW (q);
                  nodal[cell_dofs[i]] += sum;
                }
            }
    nodal.compress (dealii::VectorOperation::add);
    base::check_input (parallel::sum (n_faces) > 0,
                       where + ": region '" + load.region + "' holds the centre of no boundary face of the solid");
    for (const auto dof : dof_handler.locally_owned_dofs ())
      if (nodal[dof] != 0.)
        {
          load.dofs.push_back (dof);
          load.nodal_force.push_back (nodal[dof]);
        }
  }

  double
  SolidPart::compute_element_time_step () const
  {
    // 2 / omega_max of each element with its lumped mass, cached by the shape of the
    // element (a generated mesh has few): the assembly's omega_max is below the
    // largest element's (Irons' theorem).
    const dealii::QGauss<3> gauss (degree + 1);
    const dealii::QGaussLobatto<3> nodes (degree + 1);
    const dealii::MappingQ1<3> mapping;
    dealii::FEValues<3> stiffness_values (mapping, *fe, gauss,
                                          dealii::update_gradients | dealii::update_JxW_values);
    dealii::FEValues<3> mass_values (mapping, *fe, nodes,
                                     dealii::update_values | dealii::update_JxW_values);
    const unsigned int n = fe->n_dofs_per_cell ();
    std::map<std::vector<long long>, double> by_shape;
    double dt = 1e300;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          std::vector<long long> shape;
          const double unit = cell->diameter () * 1e-9;
          for (unsigned int k = 1; k < cell->n_vertices (); ++k)
            for (unsigned int d = 0; d < 3; ++d)
              shape.push_back (std::llround ((cell->vertex (k)[d] - cell->vertex (0)[d]) / unit));
          auto found = by_shape.find (shape);
          if (found == by_shape.end ())
            {
              stiffness_values.reinit (cell);
              mass_values.reinit (cell);
              std::vector<double> m (n, 0.);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int q = 0; q < nodes.size (); ++q)
                  m[i] += material.density * mass_values.shape_value (i, q) * mass_values.JxW (q);
              dealii::FullMatrix<double> k;
              element_stiffness_matrix (stiffness_values, material, k);
              dealii::LAPACKFullMatrix<double> scaled (n, n);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  scaled (i, j) = k (i, j) / std::sqrt (m[i] * m[j]);
              scaled.compute_eigenvalues ();
              double omega_square = 0.;
              for (unsigned int i = 0; i < n; ++i)
                omega_square = std::max (omega_square, scaled.eigenvalue (i).real ());
              found = by_shape.emplace (shape, 2. / std::sqrt (omega_square)).first;
            }
          dt = std::min (dt, found->second);
        }
    return dt;
  }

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
  SolidPart::add_internal_forces (double, double)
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
  SolidPart::add_external_forces (const double time, const double dt)
  {
    // Work by the trapezoidal rule ½ (F^n + F^{n+1})·(x^{n+1} - x^n), as the DEM's loads.
    for (auto &load : surface_loads)
      {
        const double factor = load.function.value (time);
        double power = 0.;
        for (std::size_t k = 0; k < load.dofs.size (); ++k)
          {
            force[load.dofs[k]] += factor * load.nodal_force[k];
            power += load.nodal_force[k] * v[load.dofs[k]];
          }
        load.work += 0.5 * dt * (factor + load.last_factor) * power;
        load.last_factor = factor;
      }
    for (auto &load : point_loads)
      {
        const base::Vec3 total = load.function.value (time) * load.force;
        double power = 0.;
        for (std::size_t k = 0; k < load.group.dofs.size (); ++k)
          {
            const unsigned int c = load.group.components[k];
            const double f = total[c] / load.count[c];
            force[load.group.dofs[k]] += f;
            power += (f + load.last[c]) * v[load.group.dofs[k]];
          }
        for (unsigned int c = 0; c < 3; ++c)
          load.last[c] = total[c] / std::max (load.count[c], 1.);
        load.work += 0.5 * dt * power;
      }
    for (std::size_t g = 0; g < imposed.size (); ++g)
      {
        SolidImposedVelocity &motion = imposed[g];
        motion.reaction = base::Vec3{};
        double power = 0.;
        for (std::size_t k = 0; k < motion.group.dofs.size (); ++k)
          {
            const auto dof = motion.group.dofs[k];
            // What must be added to the force to give the imposed acceleration.
            const double r = dt > 0. ? mass[dof] / dt * (imposed_velocity (g, k, time + 0.5 * dt) - v[dof]) - force[dof]
                                     : -force[dof];
            power += (r + motion.last_reaction[k]) * v[dof];
            motion.last_reaction[k] = r;
            motion.reaction[motion.group.components[k]] += r;
          }
        motion.work += 0.5 * dt * power;
      }
  }

  void
  SolidPart::update_velocities (const double time_mid, const double dt)
  {
    // ½ m v_old·v_new, the kinetic energy that central differences conserve. Imposed
    // dofs have no inverse mass: the loop leaves them, the next one sets them.
    double twice_kinetic = 0.;
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      {
        const double v_new = v.local_element (i) + dt * inverse_mass.local_element (i) * force.local_element (i);
        twice_kinetic += mass.local_element (i) * v.local_element (i) * v_new;
        if (damping_force.size () > 0 && inverse_mass.local_element (i) > 0.)
          damped -= 0.5 * dt * damping_force.local_element (i) * (v.local_element (i) + v_new);
        v.local_element (i) = v_new;
      }
    for (std::size_t g = 0; g < imposed.size (); ++g)
      for (std::size_t k = 0; k < imposed[g].group.dofs.size (); ++k)
        {
          const auto dof = imposed[g].group.dofs[k];
          const double v_new = imposed_velocity (g, k, time_mid);
          twice_kinetic += mass[dof] * v[dof] * (v_new - v[dof]);
          v[dof] = v_new;
        }
    kinetic = 0.5 * twice_kinetic;
  }

  void
  SolidPart::start_half_step (const double dt)
  {
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      v.local_element (i) -= 0.5 * dt * inverse_mass.local_element (i) * force.local_element (i);
    for (std::size_t g = 0; g < imposed.size (); ++g)
      for (std::size_t k = 0; k < imposed[g].group.dofs.size (); ++k)
        v[imposed[g].group.dofs[k]] = imposed_velocity (g, k, -0.5 * dt);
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
      ledger.external_work += motion.work;
    for (const auto &load : point_loads)
      ledger.external_work += load.work;
    for (const auto &load : surface_loads)
      ledger.external_work += load.work;
    ledger.dissipated += damped;
  }

  bool
  SolidPart::state_is_finite () const
  {
    for (unsigned int i = 0; i < u.locally_owned_size (); ++i)
      if (!std::isfinite (u.local_element (i)) || !std::isfinite (v.local_element (i)))
        return false;
    return true;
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
      {
        std::mt19937_64 random (0x9E3779B97F4A7C15ULL + owned.nth_index_in_set (i));
        x[i] = std::uniform_real_distribution<double> (-1., 1.) (random);
      }
  }

  void
  SolidPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    const StressPostprocessor stress (material);
    dealii::DataOut<3> out;
    out.attach_dof_handler (dof_handler);
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> vector (
      3, dealii::DataComponentInterpretation::component_is_part_of_vector);
    u.update_ghost_values ();
    v.update_ghost_values ();
    out.add_data_vector (u, std::vector<std::string> (3, "displacement"), dealii::DataOut<3>::type_dof_data, vector);
    out.add_data_vector (v, std::vector<std::string> (3, "velocity"), dealii::DataOut<3>::type_dof_data, vector);
    out.add_data_vector (u, stress);
    out.build_patches (degree);
    // Uncompressed, as the DE output: frames of one size, which the start-up estimate
    // of the output and plain readers rely on.
    dealii::DataOutBase::VtkFlags flags (time, index, true, dealii::DataOutBase::VtkFlags::no_compression);
    // Without the date: a restarted run writes the same bytes as an uninterrupted one.
    flags.print_date_and_time = false;
    out.set_flags (flags);
    // Each file under a temporary name, then renamed: a crash never leaves a half frame.
    const std::string frame = "solid_" + dealii::Utilities::int_to_string (index, 5);
    auto piece = [&frame] (const unsigned int rank) { return frame + "." + std::to_string (rank) + ".vtu"; };
    std::ostringstream text;
    out.write_vtu (text);
    io::write_file_atomically (directory + "/" + piece (parallel::this_rank ()), text.str ());
    u.zero_out_ghost_values ();
    v.zero_out_ghost_values ();
    if (parallel::this_rank () != 0)
      return;
    std::vector<std::string> pieces;
    for (unsigned int r = 0; r < parallel::n_ranks (); ++r)
      pieces.push_back (piece (r));
    std::ostringstream record;
    out.write_pvtu_record (record, pieces);
    io::write_file_atomically (directory + "/" + frame + ".pvtu", record.str ());
    if (!pvd)
      pvd = std::make_unique<io::PvdRecord> (directory + "/solid.pvd");
    pvd->add (time, frame + ".pvtu");
  }

  time::FastestPoint
  SolidPart::fastest_point () const
  {
    // Per degree of freedom: ½ m_i v_i² of one component bounds the node's share.
    time::FastestPoint fastest;
    unsigned int at = v.locally_owned_size ();
    for (unsigned int i = 0; i < v.locally_owned_size (); ++i)
      {
        const double energy = 0.5 * mass.local_element (i) * v.local_element (i) * v.local_element (i);
        if (energy > fastest.kinetic_energy || !std::isfinite (energy))
          {
            fastest.kinetic_energy = energy;
            at = i;
            if (!std::isfinite (energy))
              break;
          }
      }
    if (at < v.locally_owned_size ())
      {
        fastest.speed = std::abs (v.local_element (at));
        fastest.kind = time::FastestPoint::Kind::fe_dof;
        fastest.id = dof_handler.locally_owned_dofs ().nth_index_in_set (at);
      }
    return fastest;
  }

  void
  SolidPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("solid");
    out.put (static_cast<std::uint64_t> (dof_handler.n_dofs ()));
    for (const Vector *w : {&u, &v, &internal})
      {
        std::vector<double> owned (w->begin (), w->begin () + w->locally_owned_size ());
        out.put (owned);
      }
    for (const double value : {kinetic, damped})
      out.put (value);
    for (const auto &motion : imposed)
      {
        out.put (motion.reaction);
        out.put (motion.last_reaction);
        out.put (motion.work);
      }
    for (const auto &load : point_loads)
      {
        out.put (load.last);
        out.put (load.work);
      }
    for (const auto &load : surface_loads)
      {
        out.put (load.last_factor);
        out.put (load.work);
      }
    io::save_pvd (out, pvd);
  }

  void
  SolidPart::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("solid");
    std::uint64_t n_dofs = 0;
    in.get (n_dofs);
    base::check_input (n_dofs == dof_handler.n_dofs (), "checkpoint file '" + in.source () + "' holds " +
                                                          std::to_string (n_dofs) + " FE dofs, the scene " +
                                                          std::to_string (dof_handler.n_dofs ()));
    for (Vector *w : {&u, &v, &internal})
      {
        std::vector<double> owned;
        in.get (owned);
        base::check_input (owned.size () == w->locally_owned_size (),
                           "checkpoint file '" + in.source () + "': this rank owns other FE dofs than the rank "
                           "that wrote it (restart with the same number of ranks)");
        std::copy (owned.begin (), owned.end (), w->begin ());
      }
    for (double *value : {&kinetic, &damped})
      in.get (*value);
    for (auto &motion : imposed)
      {
        in.get (motion.reaction);
        in.get (motion.last_reaction);
        in.get (motion.work);
      }
    for (auto &load : point_loads)
      {
        in.get (load.last);
        in.get (load.work);
      }
    for (auto &load : surface_loads)
      {
        in.get (load.last_factor);
        in.get (load.work);
      }
    io::load_pvd (in, pvd, output_directory);
  }

  std::vector<std::string>
  SolidPart::history_columns () const
  {
    std::vector<std::string> columns;
    for (const auto &motion : imposed)
      for (const char *c : {" reaction x", " reaction y", " reaction z"})
        columns.push_back (motion.name + c);
    for (const auto &probe : probes)
      columns.push_back (probe.name);
    return columns;
  }

  void
  SolidPart::add_history_values (std::vector<double> &values) const
  {
    std::vector<double> sums;
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (motion.reaction[d]);
    for (const auto &probe : probes)
      {
        const auto [sum, count] = probe.local_sum (u, v);
        sums.push_back (sum);
        sums.push_back (count);
      }
    parallel::sum_in_place (sums);
    const std::size_t n_reactions = 3 * imposed.size ();
    values.insert (values.end (), sums.begin (), sums.begin () + n_reactions);
    for (std::size_t p = 0; p < probes.size (); ++p)
      values.push_back (sums[n_reactions + 2 * p] / sums[n_reactions + 2 * p + 1]);
  }

  void
  SolidPart::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("solid");
    s.set ("degree", static_cast<double> (degree));
    s.set ("cells", static_cast<double> (host->triangulation ().n_global_active_cells ()));
    s.set ("dofs", static_cast<double> (dof_handler.n_dofs ()));
    s.set ("element critical time step", parallel::min (element_time_step));
  }

  void
  SolidPart::describe (std::ostream &out) const
  {
    // Collective; rank 0 writes.
    const double dt = parallel::min (element_time_step);
    if (parallel::this_rank () != 0)
      return;
    out << "solid: " << host->triangulation ().n_global_active_cells () << " cells of FE_Q(" << degree << "), "
        << (elasticity.kind () == ElasticityOperator::Kind::assembled       ? "assembled"
            : elasticity.kind () == ElasticityOperator::Kind::cell_matrices ? "cell-matrix"
                                                                             : "matrix-free")
        << " K, "
        << dof_handler.n_dofs () << " dofs, E = " << material.youngs_modulus << " Pa, nu = " << material.poisson_ratio
        << ", rho = " << material.density << " kg/m^3; element critical step " << dt << " s\n";
  }
} // namespace spall::fem
