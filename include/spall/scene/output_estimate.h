#pragma once

#include <string>

namespace spall::scene
{
  /**
   * What a run will write and hold, told at its start ([robust]): measured on the first
   * frame and history row, which are written at t = 0, and scaled by the number of
   * frames and rows the run will make.
   */
  struct OutputEstimate
  {
    double frame_bytes = 0., n_frames = 0., history_bytes = 0., total_bytes = 0.;
    /** Resident memory of all ranks after set-up, and the heap's bytes in use then. */
    double resident_bytes = 0., heap_bytes = 0.;
  };

  /**
   * The estimate for a run writing into @p directory (its step-0 output already there)
   * a frame every @p frame_interval (0: first and last only) and a history row every
   * @p history_interval (0: every step) up to @p end_time with steps of @p dt. Collective.
   */
  OutputEstimate estimate_output (const std::string &directory, double frame_interval, double history_interval,
                                  double end_time, double dt);

  /** The resident set of this process now, from /proc/self/statm (Linux); 0 if unknown. */
  double resident_memory ();
  /** Bytes of the heap in use now (glibc's mallinfo2: blocks in the arenas and mapped). */
  double heap_in_use ();
  /**
   * Hands the heap's free pages back to the system (malloc_trim): what the set-up's
   * scratch (packing, link records, candidate lists) freed stays resident otherwise.
   */
  void return_freed_memory ();
  /** The peak resident memory of all ranks so far (getrusage's high-water mark, summed). Collective. */
  double peak_resident_bytes ();

  /** Bytes of the regular files under @p directory, checkpoint folders excepted. */
  double directory_bytes (const std::string &directory);

  /** "12.3 MB" and the like. */
  std::string byte_text (double bytes);
} // namespace spall::scene
