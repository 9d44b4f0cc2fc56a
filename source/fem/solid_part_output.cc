// The output and checkpoint of the FE solid (SolidPart, see solid_part.h).
#include <deal.II/numerics/data_out.h>

#include <spall/base/exceptions.h>
#include <spall/fem/data_out_frame.h>
#include <spall/fem/solid_part.h>
#include <spall/fem/stress_postprocessor.h>
#include <spall/io/archive.h>
#include <spall/io/json_writer.h>
#include <spall/io/vtu_writer.h>
#include <spall/mesh/host_mesh.h>
#include <spall/parallel/exchange.h>
#include <spall/parallel/reductions.h>

#include <sstream>

namespace spall::fem
{
  void
  SolidPart::write_output (const std::string &directory, const unsigned int index, const double time)
  {
    const StressPostprocessor stress (material);
    dealii::DataOut<3> out;
    out.attach_dof_handler (dof_handler);
    // The cells the solid fills: the void ones hold nothing to see.
    if (region)
      out.set_cell_selection ([this] (const dealii::Triangulation<3>::cell_iterator &cell) {
        return cell->is_active () && cell->is_locally_owned () && fills_cell (cell);
      });
    const std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> vector (
      3, dealii::DataComponentInterpretation::component_is_part_of_vector);
    u.update_ghost_values ();
    v.update_ghost_values ();
    out.add_data_vector (u, std::vector<std::string> (3, "displacement"), dealii::DataOut<3>::type_dof_data, vector);
    out.add_data_vector (v, std::vector<std::string> (3, "velocity"), dealii::DataOut<3>::type_dof_data, vector);
    out.add_data_vector (u, stress);
    out.build_patches (degree);
    write_data_out_frame (out, frames, directory, index, time);
    u.zero_out_ghost_values ();
    v.zero_out_ghost_values ();
  }

  std::vector<std::string>
  SolidPart::history_columns () const
  {
    std::vector<std::string> columns = {"momentum x", "momentum y", "momentum z"};
    for (const auto &motion : imposed)
      for (const std::string &c : time::reaction_columns (motion.name))
        columns.push_back (c);
    for (const auto &probe : probes)
      columns.push_back (probe.name);
    return columns;
  }

  void
  SolidPart::add_history_values (std::vector<double> &values) const
  {
    const base::Vec3 p = momentum ();
    std::vector<double> sums = {p.x, p.y, p.z};
    for (const auto &motion : imposed)
      for (unsigned int d = 0; d < 3; ++d)
        sums.push_back (motion.reaction.total ()[d]);
    for (const auto &probe : probes)
      {
        const auto [sum, count] = probe.local_sum (u, v);
        sums.push_back (sum);
        sums.push_back (count);
      }
    parallel::sum_in_place (sums);
    const std::size_t n_sums = 3 + 3 * imposed.size ();
    values.insert (values.end (), sums.begin (), sums.begin () + n_sums);
    for (std::size_t k = 0; k < probes.size (); ++k)
      values.push_back (sums[n_sums + 2 * k] / sums[n_sums + 2 * k + 1]);
  }

  void
  SolidPart::add_summary (io::JsonObject &summary) const
  {
    io::JsonObject &s = summary.child ("solid");
    s.set ("degree", static_cast<double> (degree));
    s.set ("cells", static_cast<double> (host->triangulation ().n_global_active_cells ()));
    s.set ("dofs", static_cast<double> (dof_handler.n_dofs ()));
    s.set ("element critical time step", element_time_step);
    s.set ("repartitions followed", static_cast<double> (repartitions));
  }

  template <typename Self, typename Archive>
  void
  SolidPart::transfer_state (Self &self, Archive &archive)
  {
    archive.field (self.kinetic).field (self.damped);
    for (auto &motion : self.imposed)
      time::ReactionRecord::transfer (motion.reaction, archive);
    for (auto &load : self.point_loads)
      time::LoadWork::transfer (load.work, archive);
    for (auto &load : self.surface_loads)
      time::LoadWork::transfer (load.work, archive);
    time::LoadWork::transfer (self.gravity_work, archive);
    self.frames.transfer (archive);
  }

  namespace
  {
    /** The dof vectors a checkpoint holds, this rank's owned values. */
    std::vector<double>
    owned_values (const Vector &w)
    {
      return {w.begin (), w.begin () + w.locally_owned_size ()};
    }
  } // namespace

  void
  SolidPart::save_state (io::ArchiveWriter &out) const
  {
    out.section ("solid");
    out.put (static_cast<std::uint64_t> (dof_handler.n_dofs ()));
    for (const Vector *w : {&u, &v, &internal, &last_reaction})
      out.put (owned_values (*w));
    transfer_state (*this, out);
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
    for (Vector *w : {&u, &v, &internal, &last_reaction})
      {
        std::vector<double> owned;
        in.get (owned);
        base::check_input (owned.size () == w->locally_owned_size (),
                           "checkpoint file '" + in.source () + "': this rank owns other FE dofs than the rank "
                           "that wrote it (restart with the same number of ranks)");
        std::copy (owned.begin (), owned.end (), w->begin ());
      }
    transfer_state (*this, in);
    frames.rewrite (output_directory);
  }
} // namespace spall::fem
