#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/homogeneous_motion.h>
#include <spall/base/parameters.h>
#include <spall/fem/cell_shape.h>
#include <spall/fem/global_cell_order.h>
#include <spall/fem/element_stiffness.h>
#include <spall/fem/solid_part.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace spall::fem
{
  void
  SolidPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    prm.enter_subsection ("Solid");
    base::declare_integer (prm, "Degree", 1, 1, 2, "Polynomial degree of the FE_Q elements.");
    base::declare_string (prm, "Region", "all",
                          "The cells of the host mesh the solid fills: those whose centre lies in this region "
                          "(all: every cell). The others are void (no stiffness, no mass; where the DEM zone or "
                          "the air is). The region must follow the cells' faces.");
    base::declare_choice (prm, "Operator", "auto", "auto|matrix-free|assembled|cell matrices",
                          "How K u is computed: matrix-free (deal.II MatrixFree), an assembled "
                          "Trilinos matrix, or element by element with one stored matrix per distinct "
                          "cell shape; auto takes the fastest on this build, measured by bench/fem: "
                          "cell matrices on a mesh of few cell shapes (a box, an extrusion), else "
                          "assembled for degree 1 and matrix-free for degree 2.");
    base::declare_choice (prm, "Material", "concrete", "concrete|own",
                          "concrete: the scene's concrete (subsection 'Concrete'), the DEs' material; own: "
                          "'Density', 'Young's modulus' and 'Poisson's ratio' below (a steel block, say).");
    base::ElasticMaterial::declare_parameters (prm, "the solid, with 'Material = own'");
    base::declare_vec3 (prm, "Initial velocity", {}, -1e5, 1e5, "m/s", "Uniform initial velocity V.");
    base::declare_vec3 (prm, "Initial angular velocity", {}, -1e7, 1e7, "rad/s",
                        "Initial rigid rotation W about 'Rotation centre': v = V + W x (x - c) + D o (x - c).");
    base::declare_vec3 (prm, "Initial strain rate", {}, -1e6, 1e6, "1/s",
                        "Initial principal strain rates D along x, y, z about 'Rotation centre' (a uniform "
                        "stretching; DEM/Initial velocity/Strain rate gives the DEs the same).");
    base::declare_vec3 (prm, "Rotation centre", {}, -1e4, 1e4, "m", "Centre c of the initial rotation and strain rate.");
    base::declare_instances<SolidImposedVelocity> (prm, contents, "Solid", "Imposed velocity");
    base::declare_instances<SolidPointLoad> (prm, contents, "Solid", "Point load");
    base::declare_instances<SolidSurfaceLoad> (prm, contents, "Solid", "Surface load");
    base::declare_vec3 (prm, "Gravity", {}, -1e3, 1e3, "m/s^2",
                        "Acceleration of gravity: a force M g on every free degree of freedom (0: none).");
    base::declare_double (prm, "Rayleigh alpha", 0., 0., 1e9, "1/s", "Mass-proportional damping: C = alpha M + beta K.");
    base::declare_double (prm, "Rayleigh beta", 0., 0., 1., "s", "Stiffness-proportional damping.");
    base::declare_instances<SolidProbe> (prm, contents, "Solid", "Probe");
    prm.leave_subsection ();
  }

  namespace
  {
    /**
     * The solid's material: the scene's concrete, or its own entries. A scene that sets
     * those entries and keeps `Material = concrete` is told, rather than ignored.
     */
    base::ElasticMaterial
    solid_material (const dealii::ParameterHandler &prm, const base::ElasticMaterial &concrete,
                    const std::string &where)
    {
      base::ElasticMaterial own;
      own.parse_parameters (prm);
      if (prm.get ("Material") == "own")
        return own;
      const base::ElasticMaterial defaults;
      base::check_input (own.density == defaults.density && own.youngs_modulus == defaults.youngs_modulus &&
                           own.poisson_ratio == defaults.poisson_ratio,
                         where + ": 'Density', 'Young's modulus' or 'Poisson's ratio' is set, but 'Material = "
                                 "concrete' takes those of subsection 'Concrete'; set 'Material = own' to use "
                                 "the solid's own");
      return concrete;
    }

    ElasticityOperator::Kind
    operator_kind_of (const std::string &kind)
    {
      return kind == "auto"            ? ElasticityOperator::Kind::automatic
             : kind == "matrix-free"   ? ElasticityOperator::Kind::matrix_free
             : kind == "cell matrices" ? ElasticityOperator::Kind::cell_matrices
                                       : ElasticityOperator::Kind::assembled;
    }
  } // namespace

  SolidPart::SolidPart (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                        const mesh::HostMesh &mesh, const std::string &scene_file,
                        const base::ElasticMaterial &concrete)
    : host (&mesh), dof_handler (mesh.triangulation ())
  {
    prm.enter_subsection ("Solid");
    degree = static_cast<unsigned int> (prm.get_integer ("Degree"));
    material = solid_material (prm, concrete, scene_file + ", subsection 'Solid'");
    operator_kind = operator_kind_of (prm.get ("Operator"));
    if (prm.get ("Region") != "all")
      region = std::make_shared<mesh::Region> (
        mesh::Region::parse (prm.get ("Region"), scene_file + ", subsection 'Solid', entry 'Region'", mesh));
    const base::HomogeneousMotion initial_motion{base::get_vec3 (prm, "Initial velocity"),
                                                 base::get_vec3 (prm, "Initial angular velocity"),
                                                 base::get_vec3 (prm, "Initial strain rate"),
                                                 base::get_vec3 (prm, "Rotation centre")};
    gravity = base::get_vec3 (prm, "Gravity");
    rayleigh_alpha = prm.get_double ("Rayleigh alpha");
    rayleigh_beta = prm.get_double ("Rayleigh beta");
    read_loads_and_probes (prm, contents, scene_file);
    prm.leave_subsection ();

    fe = std::make_unique<dealii::FESystem<3>> (dealii::FE_Q<3> (degree), 3);
    check_region_follows_cells (scene_file);
    build_on_partition ();
    set_initial_velocity (initial_motion);
    element_time_step = parallel::min (compute_element_time_step ());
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
  SolidPart::check_region_follows_cells (const std::string &scene_file) const
  {
    if (!region)
      return;
    const std::string where = scene_file + ", subsection 'Solid', entry 'Region': region '" + region->description () + "'";
    const dealii::QGauss<3> gauss (degree + 1);
    const PointWeight inside = [this] (const base::Vec3 &x) { return region->contains (x) ? 1. : 0.; };
    std::size_t filled = 0;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned ())
        {
          const bool full = fills_cell (cell);
          filled += full ? 1 : 0;
          const dealii::Point<3> c = cell->center ();
          base::check_input (all_equal (quadrature_weights (cell, gauss, inside), full ? 1. : 0.),
                             where + " cuts the cell of centre (" + base::to_string (base::Vec3{c[0], c[1], c[2]}) +
                               "): the solid fills whole cells (those whose centre lies in it); make the region "
                               "follow the cells' faces");
        }
    base::check_input (parallel::sum (filled) > 0, where + " holds the centre of no cell of the host mesh");
  }

  bool
  SolidPart::fills (const base::Vec3 &centre) const
  {
    return !region || region->contains (centre);
  }

  double
  SolidPart::share_at (const base::Vec3 &x) const
  {
    if (region && !region->contains (x))
      return 0.;
    return fe_weight ? fe_weight (x) : 1.;
  }

  PointWeight
  SolidPart::energy_weight () const
  {
    if (!region)
      return fe_weight;
    return [region = region, w = fe_weight] (const base::Vec3 &x) { return !region->contains (x) ? 0. : w ? w (x) : 1.; };
  }

  void
  SolidPart::update_motion_ghosts ()
  {
    u.update_ghost_values ();
    v.update_ghost_values ();
  }

  void
  SolidPart::drop_motion_ghosts ()
  {
    u.zero_out_ghost_values ();
    v.zero_out_ghost_values ();
  }

  void
  SolidPart::read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                    const std::string &scene_file)
  {
    base::for_each_instance (prm, contents, "Solid", "Imposed velocity", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               SolidImposedVelocity &motion = imposed.emplace_back ();
                               motion.name = name;
                               motion.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Solid", "Point load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               SolidPointLoad &load = point_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Solid", "Surface load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               SolidSurfaceLoad &load = surface_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                             });
    base::for_each_instance (prm, contents, "Solid", "Probe", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               SolidProbe &probe = probes.emplace_back ();
                               probe.parse_parameters (prm, name);
                               probe.where = where;
                             });
  }

  void
  SolidPart::build_on_partition ()
  {
    dof_handler.distribute_dofs (*fe);
    const PointWeight weight = energy_weight ();
    elasticity.reinit (dof_handler, degree, material, operator_kind, weight ? &weight : nullptr);
    for (Vector *w : {&u, &v, &previous_v, &force, &internal, &mass, &inverse_mass, &last_reaction})
      elasticity.initialize_vector (*w);
    if (rayleigh_alpha > 0. || rayleigh_beta > 0.)
      elasticity.initialize_vector (damping_force);
    compute_lumped_mass ();
    select_dofs ();
  }

  void
  SolidPart::weight_for_coupling (const PointWeight &weight, const double floor)
  {
    fe_weight = weight;
    mass_floor = floor;
    // Made anew on the same partition, with the velocities it had.
    const Vector initial_velocity = v;
    build_on_partition ();
    v = initial_velocity;
  }

  void
  SolidPart::select_dofs ()
  {
    for (auto &motion : imposed)
      {
        motion.group = DofGroup::select (dof_handler, motion.region, *host, motion.where);
        motion.group.keep_components (motion.components);
        for (const auto dof : motion.group.dofs)
          {
            // A node of the void (no mass) is still anyway.
            base::check_input (inverse_mass[dof] != 0. || mass[dof] == 0.,
                               motion.where + ": a node is already driven by another imposed velocity; their regions "
                                              "must not overlap");
            inverse_mass[dof] = 0.;
          }
      }
    for (auto &load : point_loads)
      {
        load.group = DofGroup::select (dof_handler, load.region, *host, load.where);
        std::vector<double> counts (3, 0.);
        for (const unsigned int c : load.group.components)
          counts[c] += 1.;
        parallel::sum_in_place (counts);
        std::copy (counts.begin (), counts.end (), load.count);
      }
    for (auto &load : surface_loads)
      integrate_surface_load (load);
    for (auto &probe : probes)
      probe.select (dof_handler, *host, probe.where);
  }

  namespace
  {
    /** Calls @p visit (cell, k, local index) for each dof k of each owned cell that this rank owns. */
    template <typename Visit>
    void
    for_each_owned_dof (const dealii::DoFHandler<3> &dof_handler, const Visit &visit)
    {
      const auto &owned = dof_handler.locally_owned_dofs ();
      std::vector<dealii::types::global_dof_index> cell_dofs (dof_handler.get_fe ().n_dofs_per_cell ());
      for (const auto &cell : dof_handler.active_cell_iterators ())
        if (cell->is_locally_owned ())
          {
            cell->get_dof_indices (cell_dofs);
            for (unsigned int k = 0; k < cell_dofs.size (); ++k)
              if (owned.is_element (cell_dofs[k]))
                visit (cell, k, owned.index_within_set (cell_dofs[k]));
          }
    }
  } // namespace

  std::vector<unsigned int>
  SolidPart::owned_components () const
  {
    std::vector<unsigned int> component (dof_handler.locally_owned_dofs ().n_elements (), 0);
    for_each_owned_dof (dof_handler, [&] (const auto &, const unsigned int k, const auto local) {
      component[local] = fe->system_to_component_index (k).first;
    });
    return component;
  }

  std::vector<base::Vec3>
  SolidPart::owned_dof_nodes () const
  {
    std::vector<base::Vec3> node (dof_handler.locally_owned_dofs ().n_elements ());
    const dealii::MappingQ1<3> mapping;
    for_each_owned_dof (dof_handler, [&] (const auto &cell, const unsigned int k, const auto local) {
      const dealii::Point<3> x = mapping.transform_unit_to_real_cell (cell, fe->unit_support_point (k));
      node[local] = {x[0], x[1], x[2]};
    });
    return node;
  }

  const std::vector<unsigned int> &
  SolidPart::dof_components () const
  {
    if (component_cache_layout != layout ())
      {
        component_cache = owned_components ();
        component_cache_layout = layout ();
      }
    return component_cache;
  }

  void
  SolidPart::set_initial_velocity (const base::HomogeneousMotion &motion)
  {
    // Imposed nodes take theirs in start_half_step.
    const std::vector<base::Vec3> node = owned_dof_nodes ();
    const std::vector<unsigned int> component = owned_components ();
    for (unsigned int i = 0; i < component.size (); ++i)
      v.local_element (i) = mass.local_element (i) > 0. ? motion.at (node[i])[component[i]] : 0.;
  }

  base::Vec3
  SolidPart::angular_momentum (const base::Vec3 &about) const
  {
    // Σ (x − c) × M v, the nodes at their displaced positions (lumped masses: no spin).
    const std::vector<base::Vec3> node = owned_dof_nodes ();
    const std::vector<unsigned int> component = owned_components ();
    std::map<std::array<double, 3>, std::pair<base::Vec3, base::Vec3>> at_node;
    for (unsigned int i = 0; i < component.size (); ++i)
      {
        auto &[position, momentum] = at_node[{node[i].x, node[i].y, node[i].z}];
        position[component[i]] = node[i][component[i]] + u.local_element (i);
        momentum[component[i]] = mass.local_element (i) * v.local_element (i);
      }
    base::Vec3 sum;
    for (const auto &[key, value] : at_node)
      sum += base::cross (value.first - about, value.second);
    return sum;
  }

  void
  SolidPart::compute_lumped_mass ()
  {
    // Gauss-Lobatto points are the nodes of FE_Q(1) and FE_Q(2): the mass matrix
    // integrated with them is diagonal, and its diagonal is the row sum.
    const dealii::QGaussLobatto<3> nodes (degree + 1);
    const dealii::QGauss<3> gauss (degree + 1);
    const dealii::MappingQ1<3> mapping;
    dealii::FEValues<3> values (mapping, *fe, nodes, dealii::update_values | dealii::update_JxW_values);
    dealii::FEValues<3> weighted_values (mapping, *fe, gauss, dealii::update_values | dealii::update_JxW_values);
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    // Summed over the owned and ghost cells in their global order: the same masses for
    // any partition (global_cell_order.h). With a coupling, the weighted sums beside.
    // Void cells add nothing: a node only they hold keeps no mass.
    Vector sums, weighted;
    initialize_relevant_vector (dof_handler, sums);
    if (fe_weight)
      initialize_relevant_vector (dof_handler, weighted);
    std::vector<double> cell_mass (fe->n_dofs_per_cell ());
    std::unique_ptr<dealii::FEValues<3>> fresh;
    for (const auto &cell : cells_in_global_order (dof_handler))
      {
        if (!fills_cell (cell))
          continue;
        // A coupled solid's masses are summed to the bit on every rank (the band's
        // system takes them as they are): each cell then has an FEValues of its own, as
        // one reused takes the Jacobians of the cell it saw last for a translate of it.
        if (fe_weight)
          fresh = std::make_unique<dealii::FEValues<3>> (mapping, *fe, nodes,
                                                        dealii::update_values | dealii::update_JxW_values);
        dealii::FEValues<3> &cell_values = fe_weight ? *fresh : values;
        cell_values.reinit (cell);
        cell->get_dof_indices (cell_dofs);
        for (unsigned int i = 0; i < cell_dofs.size (); ++i)
          {
            double m = 0.;
            for (unsigned int q = 0; q < nodes.size (); ++q)
              m += material.density * cell_values.shape_value (i, q) * cell_values.JxW (q);
            sums[cell_dofs[i]] += m;
            cell_mass[i] = m;
          }
        if (fe_weight)
          add_weighted_masses (weighted_values, cell, cell_dofs, cell_mass, weighted);
      }
    copy_owned (sums, mass);
    // The owned dofs come first in either layout (copy_owned).
    if (fe_weight)
      for (unsigned int i = 0; i < mass.locally_owned_size (); ++i)
        mass.local_element (i) = std::max (weighted.local_element (i), mass_floor * mass.local_element (i));
    // A node of the void only (no mass) stays where it is.
    for (unsigned int i = 0; i < mass.locally_owned_size (); ++i)
      inverse_mass.local_element (i) = mass.local_element (i) > 0. ? 1. / mass.local_element (i) : 0.;
  }


  void
  SolidPart::add_weighted_masses (const dealii::FEValues<3> &values, const dealii::DoFHandler<3>::active_cell_iterator &cell,
                                  const std::vector<dealii::types::global_dof_index> &cell_dofs,
                                  const std::vector<double> &cell_mass, Vector &weighted) const
  {
    // The row sums of the weighted consistent mass, at the Gauss points of the weighted
    // stiffness: a node's mass then falls with its stiffness across the band (at the
    // nodes alone, the band's inner nodes would keep the floor against stiffness from
    // the Gauss points, and their modes that no DE holds would be unstable). A cell of
    // weight 1 throughout gives the unweighted lumped masses. A band cell has an FEValues
    // of its own: one reused takes the Jacobians of the cell it saw last for a translate
    // of it, an ulp from those another rank, having seen another cell, would take.
    const std::vector<double> w = quadrature_weights (cell, values.get_quadrature (), fe_weight);
    const bool whole = all_equal (w, 1.);
    dealii::FEValues<3> own (values.get_mapping (), values.get_fe (), values.get_quadrature (),
                             dealii::update_values | dealii::update_JxW_values);
    if (!whole)
      own.reinit (cell);
    for (unsigned int i = 0; i < cell_dofs.size (); ++i)
      {
        double m = 0.;
        if (whole)
          m = cell_mass[i];
        else
          for (unsigned int q = 0; q < w.size (); ++q)
            m += w[q] * material.density * own.shape_value (i, q) * own.JxW (q);
        weighted[cell_dofs[i]] += m;
      }
  }

  void
  SolidPart::integrate_surface_load (SolidSurfaceLoad &load) const
  {
    const mesh::Region region = mesh::Region::parse (load.region, load.where + ", entry 'Region'", *host);
    const dealii::QGauss<2> gauss (degree + 1);
    const dealii::MappingQ1<3> mapping;
    dealii::FEFaceValues<3> values (mapping, *fe, gauss,
                                    dealii::update_values | dealii::update_normal_vectors | dealii::update_JxW_values);
    // Over the owned and ghost cells in their global order (global_cell_order.h).
    Vector nodal;
    initialize_relevant_vector (dof_handler, nodal);
    std::vector<dealii::types::global_dof_index> cell_dofs (fe->n_dofs_per_cell ());
    std::size_t n_faces = 0;
    for (const auto &cell : cells_in_global_order (dof_handler))
      for (const unsigned int f : cell->face_indices ())
        if (on_surface (cell, f))
          {
            const auto centre = cell->face (f)->center ();
            const base::Vec3 x{centre[0], centre[1], centre[2]};
            if (!region.contains (x))
              continue;
            base::check_input (!fe_weight || fe_weight (x) > 0.,
                               load.where + ": region '" + load.region + "' holds a boundary face at " +
                                 base::to_string (x) + " in the DEM core, where the solid has no stiffness (the DEs "
                                 "carry it): load the DEs there instead ('DEM/Point load', 'DEM/Imposed velocity')");
            n_faces += cell->is_locally_owned () ? 1 : 0;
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
    base::check_input (parallel::sum (n_faces) > 0,
                       load.where + ": region '" + load.region + "' holds the centre of no boundary face of the solid");
    load.dofs.clear ();
    load.nodal_force.clear ();
    for (const auto dof : dof_handler.locally_owned_dofs ())
      if (nodal[dof] != 0.)
        {
          load.dofs.push_back (dof);
          load.nodal_force.push_back (nodal[dof]);
        }
  }

  namespace
  {
    /**
     * 2 / omega_max of an element of shape @p key with its lumped mass, on the key's own
     * geometry (within 1e-9 of the cell's diameter of each cell of the shape): the same
     * on every rank, whichever of the shape's cells it meets first.
     */
    double
    element_critical_step (const CellShapeKey &key, const dealii::FiniteElement<3> &fe, const unsigned int degree,
                           const base::ElasticMaterial &material)
    {
      dealii::Triangulation<3> shape;
      shape_cell (key_offsets (key), shape);
      const dealii::QGauss<3> gauss (degree + 1);
      const dealii::QGaussLobatto<3> nodes (degree + 1);
      const dealii::MappingQ1<3> mapping;
      dealii::FEValues<3> stiffness_values (mapping, fe, gauss, dealii::update_gradients | dealii::update_JxW_values);
      dealii::FEValues<3> mass_values (mapping, fe, nodes, dealii::update_values | dealii::update_JxW_values);
      stiffness_values.reinit (shape.begin_active ());
      mass_values.reinit (shape.begin_active ());
      const unsigned int n = fe.n_dofs_per_cell ();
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
      return 2. / std::sqrt (omega_square);
    }
  } // namespace

  double
  SolidPart::compute_element_time_step () const
  {
    // The smallest over the elements, cached by the shape of the element (a generated
    // mesh has few): the assembly's omega_max is below the largest element's (Irons'
    // theorem).
    std::map<CellShapeKey, double> by_shape;
    double dt = 1e300;
    for (const auto &cell : dof_handler.active_cell_iterators ())
      if (cell->is_locally_owned () && fills_cell (cell))
        {
          const CellShapeKey key = cell_shape_key (cell);
          auto found = by_shape.find (key);
          if (found == by_shape.end ())
            found = by_shape.emplace (key, element_critical_step (key, *fe, degree, material)).first;
          dt = std::min (dt, found->second);
        }
    return dt;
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
