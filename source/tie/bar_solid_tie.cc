#include <deal.II/base/parameter_handler.h>

#include <spall/base/declare_instances.h>
#include <spall/base/exceptions.h>
#include <spall/base/parameters.h>
#include <spall/io/json_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/mesh/region.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>
#include <spall/tie/bar_solid_tie.h>

#include <ostream>
#include <sstream>

namespace spall::tie
{
  namespace
  {
    struct TieSettings
    {
      static void
      declare_parameters (dealii::ParameterHandler &prm)
      {
        base::declare_string (prm, "Bar nodes", "none",
                              "The bar nodes welded to the solid: those in this region (" + mesh::Region::syntax () +
                                "). Each must lie inside the solid.");
        base::declare_choice (prm, "Rotations", "tied", "tied|free",
                              "tied: the nodes turn with the solid (a weld, a clamped end); free: they only "
                              "follow its motion (a pin).");
      }
    };
  } // namespace

  void
  BarSolidTie::declare_parameters (dealii::ParameterHandler &prm, const base::SceneContents &contents)
  {
    base::declare_instances<TieSettings> (prm, contents, "", "Tie");
  }

  namespace
  {
    /**
     * Refuses a node tied where the solid holds less than the whole body (@p share < 1):
     * in a coupling's band or DEM core the DEs carry the bar through the bond, and a weld
     * there would hang the bar on a solid that holds none or a part of the concrete.
     */
    void
    check_full_share (const double share, const base::Vec3 &x, const std::string &where)
    {
      if (share == 0.)
        throw base::InputError (where + ", entry 'Bar nodes': the bar node at " + base::to_string (x) +
                                " lies where the solid has no stiffness (a void cell outside 'Solid/Region', or "
                                "a coupling's DEM core): tie only the nodes inside the solid and outside the core");
      if (share < 1.)
        {
          std::ostringstream message;
          message << where << ", entry 'Bar nodes': the bar node at " << base::to_string (x)
                  << " lies in the DEM zone of the coupling, where the solid holds " << share
                  << " of the body; tie only the nodes outside the zone (inside it, the band included, "
                  << "the bond carries the bar: doc/coupling.md)";
          throw base::InputError (message.str ());
        }
    }
  } // namespace

  BarSolidTie::BarSolidTie (dealii::ParameterHandler &prm, const base::SceneContents &contents,
                            const mesh::HostMesh &mesh, time::FieldPart &solid, time::PointPart &nodes,
                            const std::string &scene_file)
    : solid (solid), nodes (nodes)
  {
    const time::PointView points = nodes.points ();
    base::check_input (points.slaved != nullptr, scene_file + ": subsection 'Tie': the part '" + nodes.name () +
                                                   "' cannot hand its points to another part");
    // Every rank selects the same nodes and locates them together: a part whose arrays
    // every rank holds whole (the bar network), each node's force at its owner.
    Assert (points.whole_arrays && points.owner, dealii::ExcMessage ("the tie needs a part with whole arrays"));
    base::for_each_instance (
      prm, contents, "", "Tie", scene_file, [&] (const std::string &, const std::string &where) {
        const std::string region_text = prm.get ("Bar nodes");
        const bool tie_rotations = prm.get ("Rotations") == "tied";
        const mesh::Region region = mesh::Region::parse (region_text, where + ", entry 'Bar nodes'", mesh);
        std::size_t found = 0;
        for (std::uint32_t i = 0; i < points.n_owned; ++i)
          if (region.contains (points.initial_position[i]))
            {
              base::check_input (points.inverse_mass[i] > 0. && (!tie_rotations || points.inverse_inertia[i] > 0.),
                                 where + ": the bar node at " + base::to_string (points.initial_position[i]) +
                                   " is already held by a support, an imposed velocity or another tie");
              check_full_share (solid.share_at (points.initial_position[i]), points.initial_position[i], where);
              // From now on its mass and motion are the solid's (its spin too, if tied).
              points.inverse_mass[i] = 0.;
              points.slaved[i] |= time::PointView::translation;
              if (tie_rotations)
                {
                  points.inverse_inertia[i] = 0.;
                  points.slaved[i] |= time::PointView::rotation;
                }
              tied.push_back (i);
              rotations.push_back (tie_rotations ? 1 : 0);
              asked_in.push_back (where);
              ++found;
            }
        base::check_input (found > 0, where + ": region '" + region_text + "' (entry 'Bar nodes') holds no bar node");
        ++n_ties;
      });
    locate ();
  }

  void
  BarSolidTie::locate ()
  {
    // In the reference configuration, as the solid's small-strain elements are: the
    // same shape functions whenever the solid is repartitioned.
    const time::PointView points = nodes.points ();
    std::vector<base::Vec3> at (tied.size ());
    for (std::size_t t = 0; t < tied.size (); ++t)
      at[t] = points.initial_position[tied[t]];
    std::vector<unsigned int> n_cells;
    shapes = solid.locate (at, n_cells);
    for (std::size_t t = 0; t < tied.size (); ++t)
      base::check_input (n_cells[t] > 0, asked_in[t] + ": the bar node at " + base::to_string (at[t]) +
                                           " lies outside the solid; a tied node must be inside it (entry 'Bar nodes')");
    // Each owned dof of the node's cells takes its share N_k m of the node's mass.
    const time::DofView dofs = solid.dofs ();
    for (const time::PointShape &s : shapes)
      {
        dofs.mass[s.dof] += s.value * points.mass[tied[s.point]];
        // Imposed dofs keep their inverse of 0.
        if (dofs.inverse_mass[s.dof] != 0.)
          dofs.inverse_mass[s.dof] = 1. / dofs.mass[s.dof];
      }
    located_layout = solid.layout ();
    velocity.assign (tied.size (), {});
    spin.assign (tied.size (), {});
  }

  void
  BarSolidTie::prepare (const time::StepTime &)
  {
    // A repartitioned solid made its dofs and lumped mass anew.
    if (solid.layout () != located_layout)
      locate ();
  }

  void
  BarSolidTie::gather_node_forces ()
  {
    // Each tied node's total force is complete at its owner: the owners hand theirs to
    // every rank, one record per tied node (the same bits everywhere).
    const time::PointView points = nodes.points ();
    const unsigned int me = parallel::this_rank ();
    std::vector<TiedForce> mine;
    for (std::uint32_t t = 0; t < tied.size (); ++t)
      if (points.owner[tied[t]] == me)
        mine.push_back ({t, points.force[tied[t]], points.moment ? points.moment[tied[t]] : base::Vec3{}});
    node_force.resize (tied.size ());
    for (const TiedForce &f : parallel::n_ranks () > 1 ? parallel::all_gather (mine) : mine)
      node_force[f.tied] = f;
  }

  void
  BarSolidTie::carry_forces (const time::StepTime &)
  {
    // The nodes' total forces go to the solid's owned dofs before its velocity update:
    // the solid moves, and its imposed dofs react, as if the nodes were its own.
    gather_node_forces ();
    const time::DofView dofs = solid.dofs ();
    total_force = base::Vec3{};
    for (const TiedForce &f : node_force)
      total_force += f.force;
    for (const time::PointShape &s : shapes)
      {
        AssertIndexRange (s.dof, dofs.n_owned);
        const TiedForce &f = node_force[s.point];
        dofs.force[s.dof] += time::distributed_force (s, f.force, rotations[s.point] ? &f.moment : nullptr);
      }
  }

  void
  BarSolidTie::constrain_velocities (const time::StepTime &)
  {
    // The nodes follow the solid: v = sum N_k v_k, w = ½ curl v, summed over the ranks.
    const time::PointView points = nodes.points ();
    const time::DofView dofs = solid.dofs ();
    std::fill (velocity.begin (), velocity.end (), base::ExactVec3{});
    std::fill (spin.begin (), spin.end (), base::ExactVec3{});
    time::add_interpolated (shapes, dofs.velocity, velocity, &spin);
    motion = velocity;
    motion.insert (motion.end (), spin.begin (), spin.end ());
    parallel::sum_in_place (motion);
    for (std::size_t t = 0; t < tied.size (); ++t)
      {
        points.velocity[tied[t]] = motion[t].value ();
        if (rotations[t])
          points.angular_velocity[tied[t]] = motion[tied.size () + t].value ();
      }
  }

  std::vector<std::string>
  BarSolidTie::history_columns () const
  {
    return {"force on the solid x", "force on the solid y", "force on the solid z"};
  }

  void
  BarSolidTie::add_history_values (std::vector<double> &values) const
  {
    values.insert (values.end (), {total_force.x, total_force.y, total_force.z});
  }

  void
  BarSolidTie::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("tie");
    s.set ("bar nodes", static_cast<double> (tied.size ()));
    for (unsigned int d = 0; d < 3; ++d)
      s.set (std::string ("force on the solid ") + "xyz"[d], total_force[d]);
  }

  void
  BarSolidTie::describe (std::ostream &out) const
  {
    if (parallel::this_rank () != 0)
      return;
    std::size_t turning = 0;
    for (const auto r : rotations)
      turning += r;
    out << "tie: " << tied.size () << " bar node(s) welded to the solid in " << n_ties << " subsection(s), "
        << turning << " with their rotations\n";
  }
} // namespace spall::tie
