#include <deal.II/base/utilities.h>

#include <spall/bars/bar_part.h>
#include <spall/base/exceptions.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <ostream>

namespace spall::bars
{
  namespace
  {
    /** What the output shows of a node, sent by its owner. */
    struct NodeOutput
    {
      std::uint32_t id;
      base::Vec3 position, velocity, rotation;
    };
    /** What the output shows of an element, sent by the rank counting it. */
    struct ElementOutput
    {
      std::uint32_t id;
      double axial, largest_plastic_strain;
      bool cut;
    };
  } // namespace

  void
  BarPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    // The ranks' nodes and elements go to rank 0, which writes the network as one
    // piece: a gather per frame, not per step.
    std::vector<NodeOutput> nodes;
    for (const std::uint32_t i : shares.owned_nodes ())
      nodes.push_back ({i, position[i], velocity[i], rotation_vector (rotation_matrix (orientation[i]))});
    std::vector<ElementOutput> counted;
    for (const std::uint32_t e : shares.computed_elements ())
      if (shares.counts (elements[e]))
        {
          double largest = 0.;
          for (std::size_t f = 0; f < n_fibres (e); ++f)
            largest = std::max (largest, fibres[fibre_offset[e] + f].accumulated_plastic_strain);
          counted.push_back ({e, last_response[e].axial, largest, last_response[e].cut});
        }
    if (parallel::n_ranks () > 1)
      {
        nodes = parallel::all_gather (nodes);
        counted = parallel::all_gather (counted);
      }
    if (parallel::this_rank () != 0)
      return;
    io::PointsAndLines grid;
    grid.with_vertex_cells = false;
    grid.points.resize (position.size ());
    io::DataArray displacement{"displacement", 3, std::vector<double> (3 * position.size ())},
      speed{"velocity", 3, std::vector<double> (3 * position.size ())},
      rotation{"rotation", 3, std::vector<double> (3 * position.size ())};
    for (const NodeOutput &node : nodes)
      {
        grid.points[node.id] = node.position;
        const base::Vec3 u = node.position - initial_position[node.id];
        for (unsigned int d = 0; d < 3; ++d)
          {
            displacement.values[3 * node.id + d] = u[d];
            speed.values[3 * node.id + d] = node.velocity[d];
            rotation.values[3 * node.id + d] = node.rotation[d];
          }
      }
    grid.point_data = {displacement, speed, rotation};
    const std::size_t n = elements.size ();
    io::DataArray axial{"axial force", 1, std::vector<double> (n)}, stress{"axial stress", 1, std::vector<double> (n)},
      plastic{"plastic strain", 1, std::vector<double> (n)}, cut{"cut", 1, std::vector<double> (n)};
    for (const auto &element : elements)
      grid.lines.emplace_back (element[0], element[1]);
    for (const ElementOutput &element : counted)
      {
        axial.values[element.id] = element.axial;
        stress.values[element.id] = element.axial / kinds[element_kind[element.id]].section.area;
        plastic.values[element.id] = element.largest_plastic_strain;
        cut.values[element.id] = element.cut ? 1. : 0.;
      }
    grid.cell_data = {axial, stress, plastic, cut};
    io::write_whole_frame (frames, directory, index, time, grid);
  }

  std::vector<std::string>
  BarPart::history_columns () const
  {
    std::vector<std::string> columns = {"momentum x",         "momentum y",         "momentum z",
                                        "angular momentum x", "angular momentum y", "angular momentum z"};
    for (const auto &motion : imposed)
      for (const std::string &c : time::reaction_columns (motion.name))
        columns.push_back (c);
    for (const auto &probe : probes)
      columns.push_back (probe.name);
    return columns;
  }

  double
  BarPart::probe_value (const BarProbe &probe) const
  {
    // Read where it is current: at the node's owner, or the rank counting the element.
    if (probe.at_node () ? !shares.owns (probe.index) : !shares.counts (elements[probe.index]))
      return 0.;
    switch (probe.quantity)
      {
        case BarProbe::Quantity::displacement:
          return (position[probe.index] - initial_position[probe.index])[probe.component];
        case BarProbe::Quantity::rotation:
          return rotation_vector (rotation_matrix (orientation[probe.index]))[probe.component];
        case BarProbe::Quantity::axial_force:
          return last_response[probe.index].axial;
        case BarProbe::Quantity::axial_strain:
          return last_deformation[probe.index].elongation / references[probe.index].length;
      }
    return 0.;
  }

  void
  BarPart::add_history_values (std::vector<double> &values) const
  {
    // As the DEs': at the half step, about the origin, orbital plus spin; a tied node's
    // mass is the solid's, and so is its spin when its rotation is tied.
    base::Vec3 momentum, angular;
    for (const std::uint32_t i : shares.owned_nodes ())
      {
        if (!translation_slaved (i))
          {
            momentum += mass[i] * velocity[i];
            angular += mass[i] * base::cross (position[i], velocity[i]);
          }
        if (!rotation_slaved (i))
          angular += inertia[i] * angular_velocity[i];
      }
    // Each rank's sums, and each probe from one rank (0 elsewhere), summed over the ranks.
    std::vector<double> sums;
    for (const base::Vec3 *sum : {&momentum, &angular})
      sums.insert (sums.end (), {sum->x, sum->y, sum->z});
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (motion.reaction.total ()[d]);
    for (const auto &probe : probes)
      sums.push_back (probe_value (probe));
    if (parallel::n_ranks () > 1)
      parallel::sum_in_place (sums);
    values.insert (values.end (), sums.begin (), sums.end ());
  }

  void
  BarPart::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("bars");
    s.set ("nodes", static_cast<double> (position.size ()));
    s.set ("elements", static_cast<double> (elements.size ()));
    double steel_mass = 0., largest_plastic = 0., n_cut = 0.;
    for (const double m : mass)
      steel_mass += m;
    for (const std::uint32_t e : shares.computed_elements ())
      if (shares.counts (elements[e]))
        {
          for (std::size_t f = 0; f < n_fibres (e); ++f)
            largest_plastic = std::max (largest_plastic, fibres[fibre_offset[e] + f].accumulated_plastic_strain);
          n_cut += last_response[e].cut ? 1. : 0.;
        }
    s.set ("steel mass", steel_mass);
    s.set ("largest plastic strain", parallel::max (largest_plastic));
    s.set ("cut elements", parallel::sum (n_cut));
    s.set ("element critical time step", element_time_step);
    // How the network is shared out: what the busiest rank integrates, computes and holds.
    const auto owned = static_cast<double> (shares.owned_nodes ().size ());
    io::JsonObject &p = s.child ("parallel");
    p.set ("owned nodes, smallest", parallel::min (owned));
    p.set ("owned nodes, largest", parallel::max (owned));
    p.set ("computed elements, largest", parallel::max (static_cast<double> (shares.computed_elements ().size ())));
    p.set ("held copies, largest", parallel::max (static_cast<double> (shares.copies ().n_held ())));
    p.set ("neighbour ranks, largest", parallel::max (static_cast<double> (shares.copies ().n_neighbours ())));
  }

  void
  BarPart::describe (std::ostream &out) const
  {
    if (parallel::this_rank () != 0)
      return;
    double length = 0.;
    for (const auto &reference : references)
      length += reference.length;
    out << "bars: " << elements.size () << " beam elements, " << position.size () << " nodes, " << length
        << " m of bar in " << kinds.size () << " kind(s) of section and steel; element critical step "
        << element_time_step << " s\n";
  }

  template <typename Self, typename Archive>
  void
  BarPart::transfer_state (Self &self, Archive &archive)
  {
    archive.field (self.position).field (self.velocity).field (self.angular_velocity).field (self.orientation);
    archive.field (self.fibres).field (self.last_response).field (self.last_deformation);
    archive.field (self.last_reaction).field (self.damped).field (self.internal_work);
    archive.field (self.kinetic_translational).field (self.kinetic_rotational);
    for (auto &motion : self.imposed)
      time::ReactionRecord::transfer (motion.reaction, archive);
    for (auto &load : self.point_loads)
      time::LoadWork::transfer (load.work, archive);
    self.frames.transfer (archive);
  }

  void
  BarPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("bars");
    out.put (static_cast<std::uint64_t> (position.size ()));
    out.put (static_cast<std::uint64_t> (elements.size ()));
    transfer_state (*this, out);
  }

  void
  BarPart::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("bars");
    std::uint64_t n_nodes = 0, n_elements = 0;
    in.get (n_nodes);
    in.get (n_elements);
    base::check_input (n_nodes == position.size () && n_elements == elements.size (),
                       "checkpoint file '" + in.source () + "' holds " + std::to_string (n_elements) +
                         " bar elements, the scene " + std::to_string (elements.size ()));
    transfer_state (*this, in);
    frames.rewrite (output_directory);
  }
} // namespace spall::bars
