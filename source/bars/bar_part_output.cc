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
  void
  BarPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    // Every rank holds the same network: rank 0 writes it, as one piece.
    if (parallel::this_rank () != 0)
      return;
    io::PointsAndLines grid;
    grid.with_vertex_cells = false;
    grid.points = position;
    io::DataArray displacement{"displacement", 3, {}}, speed{"velocity", 3, {}}, rotation{"rotation", 3, {}};
    for (std::size_t i = 0; i < position.size (); ++i)
      {
        const base::Vec3 u = position[i] - initial_position[i];
        const base::Vec3 r = rotation_vector (rotation_matrix (orientation[i]));
        for (unsigned int d = 0; d < 3; ++d)
          {
            displacement.values.push_back (u[d]);
            speed.values.push_back (velocity[i][d]);
            rotation.values.push_back (r[d]);
          }
      }
    grid.point_data = {displacement, speed, rotation};
    io::DataArray axial{"axial force", 1, {}}, stress{"axial stress", 1, {}}, plastic{"plastic strain", 1, {}},
      cut{"cut", 1, {}};
    for (std::size_t e = 0; e < elements.size (); ++e)
      {
        grid.lines.emplace_back (elements[e][0], elements[e][1]);
        const BarKind &kind = kinds[element_kind[e]];
        axial.values.push_back (last_response[e].axial);
        stress.values.push_back (last_response[e].axial / kind.section.area);
        const std::size_t n = n_section_points * kind.section.fibres.size ();
        double largest = 0.;
        for (std::size_t f = 0; f < n; ++f)
          largest = std::max (largest, fibres[fibre_offset[e] + f].accumulated_plastic_strain);
        plastic.values.push_back (largest);
        cut.values.push_back (last_response[e].cut ? 1. : 0.);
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
    for (std::size_t i = 0; i < position.size (); ++i)
      {
        if (!translation_slaved (i))
          {
            momentum += mass[i] * velocity[i];
            angular += mass[i] * base::cross (position[i], velocity[i]);
          }
        if (!rotation_slaved (i))
          angular += inertia[i] * angular_velocity[i];
      }
    for (const base::Vec3 *sum : {&momentum, &angular})
      values.insert (values.end (), {sum->x, sum->y, sum->z});
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        values.push_back (motion.reaction.total ()[d]);
    for (const auto &probe : probes)
      values.push_back (probe_value (probe));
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
    for (const auto &fibre : fibres)
      largest_plastic = std::max (largest_plastic, fibre.accumulated_plastic_strain);
    for (const auto &response : last_response)
      n_cut += response.cut ? 1. : 0.;
    s.set ("steel mass", steel_mass);
    s.set ("largest plastic strain", largest_plastic);
    s.set ("cut elements", n_cut);
    s.set ("element critical time step", element_time_step);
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
    archive.field (self.damped).field (self.internal_work);
    archive.field (self.kinetic_translational).field (self.kinetic_rotational);
    for (auto &motion : self.imposed)
      {
        archive.field (motion.last_reaction);
        time::ReactionRecord::transfer (motion.reaction, archive);
      }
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
