#pragma once

#include <spall/study/result_spec.h>

#include <map>
#include <string>
#include <vector>

namespace spall::study
{
  /** One swept entry: `--vary PATH=V1,V2,...` (';' separates the values when one holds a comma). */
  struct SweepParameter
  {
    std::string path;
    std::vector<std::string> values;

    static SweepParameter parse (const std::string &text);
    /** The entry's name, the last component of the path. */
    std::string name () const;
  };

  /** What `spall study sweep` was asked to do. */
  struct SweepOptions
  {
    std::string scene, directory;
    std::vector<SweepParameter> parameters;
    std::vector<ResultSpec> results;
    /** Per result label: a number, or "finest" (the last run of the grid, the default). */
    std::map<std::string, std::string> references;
    /** Runs at once; 0: as many as the cores allow (cores / ranks), memory permitting. */
    unsigned int jobs = 0;
    /** Ranks of each run; above 1 each runs under `MPIRUN -np RANKS`. */
    unsigned int ranks = 1;
    std::string mpirun = "mpirun";

    /** From the command line `study sweep SCENE --output DIR ...`; throws base::InputError. */
    static SweepOptions parse (const std::vector<std::string> &args);
  };

  /** One run of the grid: its folder name and the value of each swept entry. */
  struct SweepPoint
  {
    std::string name;
    std::vector<std::string> values;
    /** "PATH=VALUE" for each swept entry (SceneFile settings). */
    std::vector<std::string> settings;
  };

  /** Every combination of the values (the last parameter varies fastest): run_001, run_002, ... */
  std::vector<SweepPoint> sweep_grid (const std::vector<SweepParameter> &parameters);

  extern const char *sweep_usage;
} // namespace spall::study
