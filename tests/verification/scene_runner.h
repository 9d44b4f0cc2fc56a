#pragma once

#include <spall/io/history_writer.h>
#include <spall/scene/scene.h>
#include <spall/time/energy_ledger.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace spall::testing
{
  /** Reads a verification scene shipped beside the tests. */
  inline std::string
  read_scene (const std::string &name)
  {
    std::ifstream in (std::string (SPALL_TEST_DIR) + "/" + name);
    std::ostringstream text;
    text << in.rdbuf ();
    return text.str ();
  }

  /** Replaces the value of the first line `set ENTRY = ...` of a scene text. */
  inline std::string
  with_entry (std::string text, const std::string &entry, const std::string &value)
  {
    const auto at = text.find ("set " + entry);
    if (at == std::string::npos)
      throw std::logic_error ("no entry " + entry);
    const auto eq = text.find ('=', at), eol = text.find ('\n', at);
    return text.replace (eq + 1, eol - eq - 1, " " + value);
  }

  /** Inserts @p block (whole lines) right after the first line `subsection PARENT`. */
  inline std::string
  with_block (std::string text, const std::string &parent, const std::string &block)
  {
    const std::string line = "subsection " + parent + "\n";
    const auto at = text.find (line);
    if (at == std::string::npos)
      throw std::logic_error ("no subsection " + parent);
    return text.insert (at + line.size (), block);
  }

  /** A scene written to a file, built and run; its history read back. */
  struct SceneRun
  {
    std::unique_ptr<scene::SceneFile> file;
    std::unique_ptr<scene::Scene> scene;
    io::History history;
    std::ostringstream log;

    /** Builds the scene @p text under the test output directory as @p name. */
    SceneRun (const std::string &name, const std::string &text)
    {
      const std::string dir = std::string (SPALL_TEST_OUTPUT) + "/" + name;
      std::filesystem::create_directories (dir);
      const std::string path = dir + "/" + name + ".prm";
      std::ofstream (path) << text;
      file = std::make_unique<scene::SceneFile> (path);
      scene = std::make_unique<scene::Scene> (*file, dir, log);
    }

    void run ()
    {
      scene->run ();
      history = io::read_history (scene->output_directory () + "/history.csv");
      check_dissipation_split ();
    }

    /** In every run, the split of the dissipated energy adds up to it, row by row (to round-off). */
    void check_dissipation_split () const
    {
      const std::vector<double> total = column ("dissipated");
      std::vector<std::vector<double>> split;
      for (const char *name : time::dissipation_columns)
        split.push_back (column (name));
      double scale = 0.;
      for (const double d : total)
        scale = std::max (scale, std::abs (d));
      for (std::size_t k = 0; k < total.size (); ++k)
        {
          double sum = 0.;
          for (const auto &part : split)
            sum += part[k];
          if (std::abs (sum - total[k]) > 1e-12 * scale)
            throw std::logic_error ("history row " + std::to_string (k) + ": the dissipated energy's split sums to " +
                                    std::to_string (sum) + ", not to its total " + std::to_string (total[k]));
        }
    }

    std::vector<double> column (const std::string &name) const { return history.column (name); }
  };

  /** A free vibration read from a history: its mean period and how much its energy varied. */
  struct FreeVibration
  {
    /** Whole periods between the first and last upward zero crossing. */
    std::size_t periods = 0;
    double period = 0.;
    /** (max − min) / max of kinetic + elastic energy. */
    double energy_drift = 0.;
  };

  /** The vibration of history column @p probe after time @p from (the end of the pulse). */
  inline FreeVibration
  free_vibration (const SceneRun &run, const std::string &probe, const double from)
  {
    const auto t = run.column ("time"), z = run.column (probe);
    const auto kt = run.column ("kinetic translational"), kr = run.column ("kinetic rotational"),
               el = run.column ("elastic");
    std::vector<double> crossings;
    double e_min = 1e300, e_max = 0.;
    for (std::size_t k = 1; k < t.size (); ++k)
      if (t[k] > from)
        {
          if (z[k - 1] < 0. && z[k] >= 0.)
            crossings.push_back (t[k - 1] - z[k - 1] * (t[k] - t[k - 1]) / (z[k] - z[k - 1]));
          e_min = std::min (e_min, kt[k] + kr[k] + el[k]);
          e_max = std::max (e_max, kt[k] + kr[k] + el[k]);
        }
    FreeVibration vibration;
    if (crossings.size () < 2)
      return vibration;
    vibration.periods = crossings.size () - 1;
    vibration.period = (crossings.back () - crossings.front ()) / static_cast<double> (vibration.periods);
    vibration.energy_drift = (e_max - e_min) / e_max;
    return vibration;
  }

  /**
   * The largest |Σ_p momentum of part p along @p axis − @p expected| over the history's
   * rows, @p parts the parts' history prefixes ("dem", "solid"): how far two parts that
   * only push each other lose the momentum they share.
   */
  inline double
  worst_momentum_offset (const SceneRun &run, const std::vector<std::string> &parts, const char axis, const double expected)
  {
    std::vector<std::vector<double>> columns;
    for (const std::string &p : parts)
      columns.push_back (run.column (p + ": momentum " + std::string (1, axis)));
    double worst = 0.;
    for (std::size_t row = 0; row < columns.front ().size (); ++row)
      {
        double sum = 0.;
        for (const auto &c : columns)
          sum += c[row];
        worst = std::max (worst, std::abs (sum - expected));
      }
    return worst;
  }

  /** The largest |value| of history column @p name. */
  inline double
  largest_magnitude (const SceneRun &run, const std::string &name)
  {
    double worst = 0.;
    for (const double e : run.column (name))
      worst = std::max (worst, std::abs (e));
    return worst;
  }
} // namespace spall::testing
