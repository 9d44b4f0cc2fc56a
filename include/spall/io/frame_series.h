#pragma once

#include <spall/io/archive.h>
#include <spall/io/vtu_writer.h>

#include <utility>
#include <string>
#include <vector>

namespace spall::io
{
  /**
   * The frames of one output of a part (`particles`, `links`, `bars`, `solid`, `bond`):
   * frame N is STEM_0000N.pvtu with one piece STEM_0000N.R.vtu per rank (or
   * STEM_0000N.vtu when one rank writes it whole), and STEM.pvd lists the frames by
   * time. Rank 0 keeps the collection; a checkpoint saves it and a restart rewrites it
   * up to the checkpoint, so that the frames written after it are written again.
   */
  class FrameSeries
  {
  public:
    explicit FrameSeries (std::string stem);

    /** "STEM_0000N". */
    std::string frame_name (unsigned int index) const;
    /** The pieces of frame @p index, "STEM_0000N.R.vtu", for ranks 0 to @p n_ranks − 1. */
    std::vector<std::string> piece_names (unsigned int index, unsigned int n_ranks) const;
    /** Adds @p file (relative to @p directory) at @p time to DIRECTORY/STEM.pvd, and rewrites it. */
    void record (const std::string &directory, double time, const std::string &file);

    /** Checkpoint: the frames recorded so far (ArchiveWriter) or read back (ArchiveReader). */
    void transfer (ArchiveWriter &out) const;
    void transfer (ArchiveReader &in);
    /** After a restart: rewrites DIRECTORY/STEM.pvd with the frames up to the checkpoint. */
    void rewrite (const std::string &directory) const;

  private:
    std::string stem;
    std::vector<std::pair<double, std::string>> entries;
  };

  /**
   * Frame @p index of a grid split among the ranks: rank @p rank writes its piece
   * @p grid; rank 0 also writes the .pvtu of the @p n_ranks pieces and records it.
   */
  void write_parallel_frame (FrameSeries &series, const std::string &directory, unsigned int index, double time,
                             const PointsAndLines &grid, unsigned int rank, unsigned int n_ranks);

  /** Frame @p index of a grid that one rank writes whole, as STEM_0000N.vtu, and records. */
  void write_whole_frame (FrameSeries &series, const std::string &directory, unsigned int index, double time,
                          const PointsAndLines &grid);
} // namespace spall::io
