// The output, history, summary and checkpoint of the shell (ShellPart, see shell_part.h).
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include <spall/base/exceptions.h>
#include <spall/fem/data_out_frame.h>
#include <spall/fem/shell_part.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace spall::fem
{
  namespace
  {
    /** The names of the cells' output fields, in the order cell_fields fills them. */
    const std::vector<std::string> cell_field_names = {
      "thickness", "membrane force xx", "membrane force yy", "membrane force xy", "bending moment xx",
      "bending moment yy", "bending moment xy", "shear force xz", "shear force yz", "hourglass energy",
      "plastic strain", "piece"};
  } // namespace

  void
  ShellPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    u.update_ghost_values ();
    v.update_ghost_values ();
    std::vector<dealii::Vector<double>> fields (cell_field_names.size (),
                                                dealii::Vector<double> (surface->n_active_cells ()));
    for (std::size_t k = 0; k < cells.size (); ++k)
      if (cells[k].owned)
        {
          const ShellSection &s = pieces[cells[k].piece].section;
          const ShellResultants r = shell_resultants (s, states[k]);
          const double values[] = {states[k].thickness, r.n_xx, r.n_yy, r.n_xy, r.m_xx, r.m_yy, r.m_xy, r.q_x, r.q_y,
                                   shell_cell_energy (s, states[k], positions (cells[k])).hourglass,
                                   *std::max_element (states[k].plastic_strain.begin (), states[k].plastic_strain.end ()),
                                   static_cast<double> (cells[k].piece)};
          for (std::size_t f = 0; f < fields.size (); ++f)
            fields[f][cells[k].active_index] = values[f];
        }
    dealii::DataOut<2, 3> out;
    out.attach_dof_handler (*dof_handler);
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> vectors (
      6, dealii::DataComponentInterpretation::component_is_part_of_vector);
    std::vector<std::string> motion (3, "displacement"), rate (3, "velocity");
    motion.insert (motion.end (), 3, "rotation");
    rate.insert (rate.end (), 3, "angular_velocity");
    out.add_data_vector (u, motion, dealii::DataOut<2, 3>::type_dof_data, vectors);
    out.add_data_vector (v, rate, dealii::DataOut<2, 3>::type_dof_data, vectors);
    for (std::size_t f = 0; f < fields.size (); ++f)
      out.add_data_vector (fields[f], cell_field_names[f], dealii::DataOut<2, 3>::type_cell_data);
    out.build_patches ();
    write_data_out_frame (out, frames, directory, index, time);
  }

  std::vector<std::string>
  ShellPart::history_columns () const
  {
    std::vector<std::string> columns = {"momentum x", "momentum y", "momentum z", "hourglass energy",
                                        "critical step now"};
    for (const auto &motion : imposed)
      for (const std::string &c : time::reaction_columns (motion.name))
        columns.push_back (c);
    for (const auto &probe : probes)
      columns.push_back (probe.name);
    return columns;
  }

  void
  ShellPart::add_history_values (std::vector<double> &values) const
  {
    const base::Vec3 p = momentum ();
    const ShellCellEnergy stored = stored_energy ();
    std::vector<double> sums = {p.x, p.y, p.z, stored.hourglass, stored.elastic, plastic_work};
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (motion.reaction.total ()[d]);
    for (const auto &probe : probes)
      {
        double sum = 0.;
        for (const unsigned int i : probe.dofs.local)
          sum += (probe.of_velocity ? v : u).local_element (i);
        sums.push_back (sum);
        sums.push_back (static_cast<double> (probe.dofs.local.size ()));
      }
    parallel::sum_in_place (sums);
    values.insert (values.end (), sums.begin (), sums.begin () + 4);
    values.push_back (parallel::min (current_critical_time_step ()));
    values.insert (values.end (), sums.begin () + 6, sums.begin () + 6 + 3 * static_cast<long> (imposed.size ()));
    const std::size_t probes_at = 6 + 3 * imposed.size ();
    for (std::size_t k = 0; k < probes.size (); ++k)
      values.push_back (sums[probes_at + 2 * k] / sums[probes_at + 2 * k + 1]);
    // The hourglass and drilling springs hold energy the element does not have: past 10 %
    // of the shell's internal energy (stored and plastic work), their modes are no longer
    // small ripples (SHELLS.md A1.7).
    const double share = sums[3] > 0. ? sums[3] / (sums[3] + sums[4] + sums[5]) : 0.;
    largest_hourglass_share = std::max (largest_hourglass_share, share);
    if (share > 0.1 && !hourglass_warned)
      {
        hourglass_warned = true;
        if (parallel::this_rank () == 0)
          std::cerr << "shell: warning: the hourglass and drilling springs hold " << share
                    << " of the shell's internal energy, above 0.1: refine the mesh where it folds, or raise 'Hourglass "
                       "coefficient'\n";
      }
  }

  void
  ShellPart::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("shell");
    s.set ("cells", static_cast<double> (n_global_cells));
    s.set ("dofs", static_cast<double> (dof_handler->n_dofs ()));
    s.set ("pieces", static_cast<double> (pieces.size ()));
    s.set ("element critical time step", element_time_step);
    s.set ("largest hourglass share", largest_hourglass_share);
  }

  template <typename Self, typename Archive>
  void
  ShellPart::transfer_state (Self &self, Archive &archive)
  {
    archive.field (self.kinetic_translational).field (self.kinetic_rotational).field (self.damped).field (self.plastic_work);
    archive.field (self.largest_hourglass_share).field (self.hourglass_warned);
    for (auto &motion : self.imposed)
      time::ReactionRecord::transfer (motion.reaction, archive);
    for (auto &load : self.point_loads)
      time::LoadWork::transfer (load.work, archive);
    for (auto &load : self.surface_loads)
      time::LoadWork::transfer (load.work, archive);
    time::LoadWork::transfer (self.gravity_work, archive);
    self.frames.transfer (archive);
  }

  void
  ShellPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("shell");
    out.put (static_cast<std::uint64_t> (dof_handler->n_dofs ()));
    for (const Vector *w : {&u, &v, &last_reaction})
      out.put (std::vector<double> (w->begin (), w->begin () + w->locally_owned_size ()));
    out.put (states);
    transfer_state (*this, out);
  }

  void
  ShellPart::load_state (io::ArchiveReader &in, const std::string &output_directory)
  {
    in.section ("shell");
    std::uint64_t n_dofs = 0;
    in.get (n_dofs);
    base::check_input (n_dofs == dof_handler->n_dofs (), "checkpoint file '" + in.source () + "' holds " +
                                                           std::to_string (n_dofs) + " shell dofs, the scene " +
                                                           std::to_string (dof_handler->n_dofs ()));
    const std::string other_ranks = "checkpoint file '" + in.source () + "': this rank holds other shell dofs or "
                                    "cells than the rank that wrote it (restart with the same number of ranks)";
    for (Vector *w : {&u, &v, &last_reaction})
      {
        std::vector<double> owned;
        in.get (owned);
        base::check_input (owned.size () == w->locally_owned_size (), other_ranks);
        std::copy (owned.begin (), owned.end (), w->begin ());
      }
    std::vector<ShellCellState> saved;
    in.get (saved);
    base::check_input (saved.size () == states.size (), other_ranks);
    states = saved;
    // The ghost nodes' positions, for energies asked before the next step's forces.
    u.update_ghost_values ();
    transfer_state (*this, in);
    frames.rewrite (output_directory);
  }
} // namespace spall::fem
