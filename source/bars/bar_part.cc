#include <deal.II/base/parameter_handler.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <spall/bars/bar_cage.h>
#include <spall/bars/bar_grid.h>
#include <spall/bars/bar_mesh_file.h>
#include <spall/bars/bar_part.h>
#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/vtu_writer.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace spall::bars
{
  void
  BarPart::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    prm.enter_subsection ("Bars");
    base::declare_double (prm, "Mass damping", 0., 0., 1e9, "1/s",
                          "Mass-proportional damping alpha of the bar nodes (force -alpha m v), for quasi-static "
                          "loading; 0 (none) by default.");
    base::declare_double (prm, "Tie tolerance", 1e-6, 1e-12, 1., "m",
                          "Nodes of different bars closer than this are one node: the bars are tied there.");
    base::declare_vec3 (prm, "Initial velocity", {}, -1e5, 1e5, "m/s", "Uniform initial velocity V of the bars.");
    base::declare_vec3 (prm, "Initial angular velocity", {}, -1e6, 1e6, "rad/s",
                        "Initial rigid rotation W about 'Rotation centre': v = V + W x (x - c), omega = W.");
    base::declare_vec3 (prm, "Initial strain rate", {}, -1e6, 1e6, "1/s",
                        "Initial principal strain rates D along x, y, z about 'Rotation centre': v += D o (x - c).");
    base::declare_vec3 (prm, "Rotation centre", {}, -1e4, 1e4, "m", "Centre c of the initial rotation and strain rate.");
    base::declare_instances<Steel> (prm, contents, "Bars", "Steel");
    base::declare_instances<StraightBar> (prm, contents, "Bars", "Bar");
    base::declare_instances<BarGrid> (prm, contents, "Bars", "Grid");
    base::declare_instances<BarCage> (prm, contents, "Bars", "Cage");
    base::declare_instances<BarMeshFile> (prm, contents, "Bars", "Mesh file");
    base::declare_instances<BarImposedVelocity> (prm, contents, "Bars", "Imposed velocity");
    base::declare_instances<BarPointLoad> (prm, contents, "Bars", "Point load");
    base::declare_instances<BarProbe> (prm, contents, "Bars", "Probe");
    prm.leave_subsection ();
  }

  BarPart::BarPart (dealii::ParameterHandler &prm, const base::SceneContents &contents, const mesh::HostMesh &mesh,
                    const std::string &scene_file)
    : host (mesh)
  {
    prm.enter_subsection ("Bars");
    mass_damping = prm.get_double ("Mass damping");
    read_layout (prm, contents, scene_file);
    compute_masses ();
    read_loads_and_probes (prm, contents, mesh, scene_file);
    set_initial_velocity ({base::get_vec3 (prm, "Initial velocity"), base::get_vec3 (prm, "Initial angular velocity"),
                           base::get_vec3 (prm, "Initial strain rate"), base::get_vec3 (prm, "Rotation centre")});
    prm.leave_subsection ();
    element_time_step = compute_element_time_step ();
    distribute ();
  }

  BarPart::~BarPart () = default;

  void
  BarPart::read_layout (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                        const std::string &scene_file)
  {
    std::map<std::string, Steel> steels;
    base::for_each_instance (prm, contents, "Bars", "Steel", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               steels[name].name = name;
                               steels[name].parse_parameters (prm, where);
                             });
    std::vector<BarPolyline> layout;
    auto read = [&] (const std::string &prefix, auto parse) {
      base::for_each_instance (prm, contents, "Bars", prefix, scene_file,
                               [&] (const std::string &name, const std::string &where) {
                                 for (auto &bar : parse (prm, name, where))
                                   layout.push_back (bar);
                               });
    };
    read ("Bar", [] (const auto &p, const std::string &name, const std::string &where) {
      return std::vector<BarPolyline>{StraightBar::parse_parameters (p, name, where)};
    });
    read ("Grid", BarGrid::parse_parameters);
    read ("Cage", BarCage::parse_parameters);
    read ("Mesh file", [&scene_file] (const auto &p, const std::string &name, const std::string &where) {
      return BarMeshFile::parse_parameters (p, name, where, scene_file);
    });

    BarNetwork network (prm.get_double ("Tie tolerance"));
    std::map<std::pair<double, std::string>, std::uint32_t> kind_of;
    std::vector<std::uint32_t> bar_kind;
    for (const BarPolyline &bar : layout)
      {
        const auto steel = steels.find (bar.steel);
        base::check_input (steel != steels.end (), scene_file + ", the steel of '" + bar.name +
                                                     "': there is no subsection 'Bars/" + bar.steel +
                                                     "'; add one with the steel's data");
        const auto [kind, made] = kind_of.emplace (std::make_pair (bar.diameter, bar.steel), kinds.size ());
        if (made)
          kinds.push_back ({CircularSection (bar.diameter), steel->second});
        bar_kind.push_back (kind->second);
        bar_names.push_back (bar.name);
        network.add (bar, static_cast<unsigned int> (bar_kind.size () - 1));
      }
    base::check_input (!network.elements.empty (), scene_file + ", subsection 'Bars': no bar; add a subsection "
                                                                "'Bar' with its ends, a 'Grid', a 'Cage' or a 'Mesh file'");
    elements = network.elements;
    element_bar = network.element_bar;
    for (const auto bar : element_bar)
      element_kind.push_back (bar_kind[bar]);
    // A bar's elements are consecutive (BarNetwork::add), each starting where the last ended.
    neighbours.assign (elements.size (), {{no_element, no_element}});
    std::size_t first_of_bar = 0;
    for (std::size_t e = 1; e <= elements.size (); ++e)
      if (e == elements.size () || element_bar[e] != element_bar[e - 1])
        {
          // A closed bar (a stirrup) continues from its last element to its first.
          if (e - first_of_bar > 2 && elements[e - 1][1] == elements[first_of_bar][0])
            {
              neighbours[e - 1][1] = static_cast<std::uint32_t> (first_of_bar);
              neighbours[first_of_bar][0] = static_cast<std::uint32_t> (e - 1);
            }
          first_of_bar = e;
        }
      else if (elements[e][0] == elements[e - 1][1])
        {
          neighbours[e][0] = static_cast<std::uint32_t> (e - 1);
          neighbours[e - 1][1] = static_cast<std::uint32_t> (e);
        }
    initial_position = position = network.nodes;
    const std::size_t n = position.size ();
    for (auto *w : {&velocity, &angular_velocity, &previous_velocity, &previous_angular_velocity, &force, &moment,
                    &last_reaction})
      w->assign (n, {});
    orientation.assign (n, Quaternion{});
    for (std::size_t e = 0; e < elements.size (); ++e)
      {
        references.push_back (beam_reference (position[elements[e][0]], position[elements[e][1]]));
        fibre_offset.push_back (fibres.size ());
        fibres.resize (fibres.size () + n_section_points * kinds[element_kind[e]].section.fibres.size ());
      }
    last_response.assign (elements.size (), {});
    last_deformation.assign (elements.size (), {});
    inverse_mass.assign (n, 1.);
    inverse_inertia.assign (n, 1.);
    slaved.assign (n, 0);
    for (std::size_t i = 0; i < n; ++i)
      {
        if (network.supports[i] != Support::free)
          inverse_mass[i] = 0.;
        if (network.supports[i] == Support::clamped)
          inverse_inertia[i] = 0.;
      }
  }

  void
  BarPart::set_initial_velocity (const base::HomogeneousMotion &motion)
  {
    // Held nodes take theirs (0 or imposed) in start_half_step.
    for (std::size_t i = 0; i < position.size (); ++i)
      {
        if (inverse_mass[i] > 0.)
          velocity[i] = motion.at (position[i]);
        if (inverse_inertia[i] > 0.)
          angular_velocity[i] = motion.angular_velocity;
      }
  }

  void
  BarPart::compute_masses ()
  {
    mass.assign (position.size (), 0.);
    inertia.assign (position.size (), 0.);
    for (std::size_t e = 0; e < elements.size (); ++e)
      {
        const BarKind &kind = kinds[element_kind[e]];
        const double half = 0.5 * kind.steel.density * references[e].length;
        for (const auto node : elements[e])
          {
            mass[node] += half * kind.section.area;
            inertia[node] += half * kind.section.polar_moment;
          }
      }
    // Held dofs keep an inverse of 0 (read_layout and the imposed velocities set them).
    for (std::size_t i = 0; i < mass.size (); ++i)
      {
        inverse_mass[i] = inverse_mass[i] > 0. ? 1. / mass[i] : 0.;
        inverse_inertia[i] = inverse_inertia[i] > 0. ? 1. / inertia[i] : 0.;
      }
  }

  void
  BarPart::read_loads_and_probes (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                                  const mesh::HostMesh &mesh, const std::string &scene_file)
  {
    auto select_nodes = [&] (const std::string &region_text, const std::string &where) {
      const mesh::Region region = mesh::Region::parse (region_text, where + ", entry 'Region'", mesh);
      std::vector<std::uint32_t> nodes;
      for (std::size_t i = 0; i < initial_position.size (); ++i)
        if (region.contains (initial_position[i]))
          nodes.push_back (static_cast<std::uint32_t> (i));
      base::check_input (!nodes.empty (), where + ": region '" + region_text + "' holds no bar node");
      return nodes;
    };
    base::for_each_instance (prm, contents, "Bars", "Imposed velocity", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               BarImposedVelocity &motion = imposed.emplace_back ();
                               motion.name = name;
                               motion.parse_parameters (prm, where);
                               motion.nodes = select_nodes (motion.region, where);
                               for (const auto node : motion.nodes)
                                 {
                                   base::check_input (inverse_mass[node] > 0.,
                                                      where + ": a node is already held by a support or another "
                                                              "imposed velocity; their regions must not overlap");
                                   inverse_mass[node] = 0.;
                                   if (motion.hold_rotations)
                                     inverse_inertia[node] = 0.;
                                 }
                             });
    base::for_each_instance (prm, contents, "Bars", "Point load", scene_file,
                             [&] (const std::string &name, const std::string &where) {
                               BarPointLoad &load = point_loads.emplace_back ();
                               load.name = name;
                               load.parse_parameters (prm, where);
                               load.nodes = select_nodes (load.region, where);
                             });
    base::for_each_instance (prm, contents, "Bars", "Probe", scene_file,
                             [&] (const std::string &name, const std::string &) {
                               BarProbe &probe = probes.emplace_back ();
                               probe.parse_parameters (prm, name);
                               double closest = std::numeric_limits<double>::max ();
                               const std::size_t n = probe.at_node () ? position.size () : elements.size ();
                               for (std::size_t i = 0; i < n; ++i)
                                 {
                                   const base::Vec3 x = probe.at_node () ? initial_position[i]
                                                                         : 0.5 * (initial_position[elements[i][0]] +
                                                                                  initial_position[elements[i][1]]);
                                   if (base::norm (x - probe.point) < closest)
                                     {
                                       closest = base::norm (x - probe.point);
                                       probe.index = static_cast<std::uint32_t> (i);
                                     }
                                 }
                             });
  }

  double
  BarPart::compute_element_time_step () const
  {
    // Per element with half its mass and inertia at each end: axial and torsional
    // modes are 2 c / l, the bending one the largest eigenvalue of the 4 × 4
    // (v_a, theta_a, v_b, theta_b) block. The network's frequency is below the largest
    // element's (Irons' theorem).
    double dt = std::numeric_limits<double>::max ();
    for (std::size_t e = 0; e < elements.size (); ++e)
      {
        const BarKind &kind = kinds[element_kind[e]];
        const double l = references[e].length, rho = kind.steel.density;
        const double E = kind.steel.youngs_modulus, G = kind.steel.shear_modulus ();
        const double m = 0.5 * rho * kind.section.area * l, j = 0.5 * rho * kind.section.polar_moment * l;
        const double ei = E * kind.section.second_moment;
        const double k[4][4] = {{12. * ei / (l * l * l), 6. * ei / (l * l), -12. * ei / (l * l * l), 6. * ei / (l * l)},
                                {6. * ei / (l * l), 4. * ei / l, -6. * ei / (l * l), 2. * ei / l},
                                {-12. * ei / (l * l * l), -6. * ei / (l * l), 12. * ei / (l * l * l), -6. * ei / (l * l)},
                                {6. * ei / (l * l), 2. * ei / l, -6. * ei / (l * l), 4. * ei / l}};
        const double lumped[4] = {m, j, m, j};
        dealii::LAPACKFullMatrix<double> scaled (4, 4);
        for (unsigned int a = 0; a < 4; ++a)
          for (unsigned int b = 0; b < 4; ++b)
            scaled (a, b) = k[a][b] / std::sqrt (lumped[a] * lumped[b]);
        scaled.compute_eigenvalues ();
        double omega_square = std::max (4. * E / (rho * l * l), 4. * G / (rho * l * l));
        for (unsigned int a = 0; a < 4; ++a)
          omega_square = std::max (omega_square, scaled.eigenvalue (a).real ());
        dt = std::min (dt, 2. / std::sqrt (omega_square));
      }
    return dt;
  }
} // namespace spall::bars
