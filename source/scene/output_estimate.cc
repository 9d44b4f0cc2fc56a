#include <mpi.h>

#include <spall/parallel/reductions.h>
#include <spall/scene/output_estimate.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

namespace spall::scene
{
  double
  resident_memory ()
  {
    std::ifstream statm ("/proc/self/statm");
    double total_pages = 0., resident_pages = 0.;
    if (!(statm >> total_pages >> resident_pages))
      return 0.;
    return resident_pages * static_cast<double> (sysconf (_SC_PAGESIZE));
  }

  double
  heap_in_use ()
  {
    const struct mallinfo2 heap = mallinfo2 ();
    return static_cast<double> (heap.uordblks + heap.hblkhd);
  }

  void
  return_freed_memory ()
  {
    malloc_trim (0);
  }

  double
  peak_resident_bytes ()
  {
    rusage usage{};
    getrusage (RUSAGE_SELF, &usage);
    return parallel::sum (1024. * static_cast<double> (usage.ru_maxrss)); // ru_maxrss is in kB on Linux
  }

  double
  directory_bytes (const std::string &directory)
  {
    // Another process may rename a temporary file away while this one lists: the
    // non-throwing calls skip what vanished.
    double bytes = 0.;
    std::error_code error;
    for (auto entry = std::filesystem::recursive_directory_iterator (directory, error);
         entry != std::filesystem::recursive_directory_iterator (); entry.increment (error))
      {
        // Checkpoints are not output: their size is told when they are written.
        std::error_code kind;
        if (entry->is_directory (kind) && entry->path ().filename ().string ().rfind ("checkpoint", 0) == 0)
          {
            entry.disable_recursion_pending ();
            continue;
          }
        std::error_code status;
        const auto size = entry->is_regular_file (status) ? entry->file_size (status) : 0;
        if (!status)
          bytes += static_cast<double> (size);
      }
    return bytes;
  }

  OutputEstimate
  estimate_output (const std::string &directory, const double frame_interval, const double history_interval,
                   const double end_time, const double dt)
  {
    OutputEstimate e;
    // Every rank has written its piece of the step-0 frame once all are here.
    MPI_Barrier (MPI_COMM_WORLD);
    const std::string history = directory + "/history.csv";
    const double history_now = std::filesystem::exists (history) ? std::filesystem::file_size (history) : 0.;
    // The step-0 output: one frame (every part's files of index 0) and the history's
    // header and first row. Files of an earlier run in the directory are not counted.
    std::error_code error;
    for (const auto &entry : std::filesystem::directory_iterator (directory, error))
      {
        std::error_code status;
        const bool frame_file = entry.path ().filename ().string ().find ("_00000.") != std::string::npos;
        const auto size = frame_file && entry.is_regular_file (status) ? entry.file_size (status) : 0;
        if (!status)
          e.frame_bytes += static_cast<double> (size);
      }
    if (frame_interval > 0.)
      {
        // Frames at 0, I, 2I, ... and one at the end unless it falls on a multiple of I.
        const double multiples = std::floor (end_time / frame_interval * (1. + 1e-12));
        e.n_frames = multiples + 1. + (end_time - multiples * frame_interval > 1e-12 * end_time ? 1. : 0.);
      }
    else
      e.n_frames = 2.;
    const double rows = (history_interval > 0. ? end_time / history_interval : end_time / dt) + 1.;
    e.history_bytes = history_now * rows; // the header counted as one more row: a bound
    e.total_bytes = e.frame_bytes * e.n_frames + e.history_bytes;
    e.resident_bytes = parallel::sum (resident_memory ());
    e.heap_bytes = parallel::sum (heap_in_use ());
    return e;
  }

  std::string
  byte_text (const double bytes)
  {
    std::ostringstream s;
    s.precision (3);
    if (bytes >= 1e9)
      s << bytes * 1e-9 << " GB";
    else if (bytes >= 1e6)
      s << bytes * 1e-6 << " MB";
    else
      s << bytes * 1e-3 << " kB";
    return s.str ();
  }
} // namespace spall::scene
