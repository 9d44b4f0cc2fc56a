#pragma once

#include <deal.II/numerics/data_out.h>

#include <spall/io/frame_series.h>
#include <spall/io/vtu_writer.h>
#include <spall/parallel/exchange.h>

#include <sstream>
#include <string>

namespace spall::fem
{
  /**
   * Writes the patches built in @p out (a deal.II DataOut of a volume or a surface) as
   * frame @p index of @p frames at @p time: this rank's VTU piece, and on rank 0 the
   * PVTU record and its line in the PVD. Uncompressed and without the date, so that the
   * frames have one size (the start-up estimate of the output relies on it) and a
   * restarted run writes the same bytes as an uninterrupted one; each file under a
   * temporary name, then renamed, so that a crash never leaves half a frame. Collective.
   */
  template <typename DataOut>
  void
  write_data_out_frame (DataOut &out, io::FrameSeries &frames, const std::string &directory, const unsigned int index,
                        const double time)
  {
    dealii::DataOutBase::VtkFlags flags (time, index, true, dealii::DataOutBase::VtkFlags::no_compression);
    flags.print_date_and_time = false;
    out.set_flags (flags);
    const std::vector<std::string> pieces = frames.piece_names (index, parallel::n_ranks ());
    std::ostringstream text;
    out.write_vtu (text);
    io::write_file_atomically (directory + "/" + pieces[parallel::this_rank ()], text.str ());
    if (parallel::this_rank () != 0)
      return;
    std::ostringstream record;
    out.write_pvtu_record (record, pieces);
    const std::string file = frames.frame_name (index) + ".pvtu";
    io::write_file_atomically (directory + "/" + file, record.str ());
    frames.record (directory, time, file);
  }
} // namespace spall::fem
