#include <spall/io/frame_series.h>

#include <cstdio>

namespace spall::io
{
  FrameSeries::FrameSeries (std::string stem)
    : stem (std::move (stem))
  {}

  std::string
  FrameSeries::frame_name (const unsigned int index) const
  {
    char number[16];
    std::snprintf (number, sizeof number, "_%05u", index);
    return stem + number;
  }

  std::vector<std::string>
  FrameSeries::piece_names (const unsigned int index, const unsigned int n_ranks) const
  {
    std::vector<std::string> pieces;
    for (unsigned int r = 0; r < n_ranks; ++r)
      pieces.push_back (frame_name (index) + "." + std::to_string (r) + ".vtu");
    return pieces;
  }

  void
  FrameSeries::record (const std::string &directory, const double time, const std::string &file)
  {
    entries.emplace_back (time, file);
    rewrite (directory);
  }

  void
  FrameSeries::rewrite (const std::string &directory) const
  {
    if (!entries.empty ())
      write_pvd (directory + "/" + stem + ".pvd", entries);
  }

  void
  FrameSeries::transfer (ArchiveWriter &out) const
  {
    out.put (static_cast<std::uint64_t> (entries.size ()));
    for (const auto &[time, file] : entries)
      out.field (time).field (file);
  }

  void
  FrameSeries::transfer (ArchiveReader &in)
  {
    std::uint64_t n = 0;
    in.get (n);
    entries.resize (n);
    for (auto &[time, file] : entries)
      in.field (time).field (file);
  }

  void
  write_parallel_frame (FrameSeries &series, const std::string &directory, const unsigned int index,
                        const double time, const PointsAndLines &grid, const unsigned int rank,
                        const unsigned int n_ranks)
  {
    const std::vector<std::string> pieces = series.piece_names (index, n_ranks);
    write_vtu (directory + "/" + pieces[rank], grid);
    if (rank != 0)
      return;
    const std::string record = series.frame_name (index) + ".pvtu";
    write_pvtu (directory + "/" + record, pieces, grid);
    series.record (directory, time, record);
  }

  void
  write_whole_frame (FrameSeries &series, const std::string &directory, const unsigned int index, const double time,
                     const PointsAndLines &grid)
  {
    const std::string file = series.frame_name (index) + ".vtu";
    write_vtu (directory + "/" + file, grid);
    series.record (directory, time, file);
  }
} // namespace spall::io
