#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/io/json_writer.h>
#include <spall/io/svg_plot.h>
#include <spall/io/vtu_writer.h>
#include <spall/scene/output_estimate.h>
#include <spall/study/sweep_report.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

namespace spall::study
{
  namespace
  {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN ();

    double
    relative_error (const double value, const double reference)
    {
      return reference != 0. ? (value - reference) / std::abs (reference) : value - reference;
    }

    std::vector<double>
    errors_against (const std::vector<SweepRun> &runs, const std::size_t r, const double reference)
    {
      std::vector<double> e;
      for (const SweepRun &run : runs)
        e.push_back (run.completed () ? relative_error (run.results[r], reference) : nan);
      return e;
    }

    /**
     * The Richardson estimate over the last three runs of a one-parameter sweep whose
     * values are numbers: the value is the step when the values decrease, its inverse
     * (a count: DEs, cells) when they increase.
     */
    RichardsonEstimate
    richardson_of (const SweepOptions &options, const std::vector<SweepRun> &runs, const std::size_t r)
    {
      RichardsonEstimate none;
      const std::size_t n = runs.size ();
      if (options.parameters.size () != 1 || n < 3)
        {
          none.reason = "needs one swept entry with three values or more";
          return none;
        }
      std::array<double, 3> h{}, f{};
      for (std::size_t k = 0; k < 3; ++k)
        {
          const SweepRun &run = runs[n - 3 + k];
          if (!base::read_number (run.point.values[0], h[k]) || h[k] <= 0. || !run.completed ())
            {
              none.reason = "the three finest runs must complete, at positive numeric values";
              return none;
            }
          f[k] = run.results[r];
        }
      if (h[2] > h[0])
        for (double &step : h)
          step = 1. / step;
      return richardson (h, f);
    }

    std::string
    point_label (const SweepOptions &options, const SweepRun &run)
    {
      std::string label;
      for (std::size_t q = 0; q < run.point.values.size (); ++q)
        label += (q ? ", " : "") + (options.parameters.size () > 1 ? options.parameters[q].name () + " " : "") +
                 run.point.values[q];
      return label;
    }

    /** A CSV field in double quotes (quotes doubled). */
    std::string
    quoted (const std::string &field)
    {
      std::string q = "\"";
      for (const char c : field)
        q += c == '"' ? std::string ("\"\"") : std::string (1, c);
      return q + "\"";
    }

    void
    write_csv (const SweepOptions &options, const std::vector<SweepRun> &runs,
               const std::vector<ResultAnalysis> &analyses)
    {
      std::ostringstream csv;
      csv << "run";
      for (const SweepParameter &p : options.parameters)
        csv << "," << quoted (p.path);
      csv << ",status,wall time [s],peak memory [B]";
      for (const ResultSpec &r : options.results)
        csv << "," << quoted (r.label) << "," << quoted (r.label + " error") << ","
            << quoted (r.label + " error vs Richardson");
      csv << "\n";
      for (std::size_t k = 0; k < runs.size (); ++k)
        {
          csv << runs[k].point.name;
          for (const std::string &v : runs[k].point.values)
            csv << "," << quoted (v);
          csv << "," << runs[k].status << "," << base::exact_text (runs[k].wall_seconds) << ","
              << runs[k].peak_memory;
          for (std::size_t r = 0; r < analyses.size (); ++r)
            csv << "," << base::exact_text (runs[k].results[r]) << "," << base::exact_text (analyses[r].errors[k])
                << "," << base::exact_text (analyses[r].richardson_errors[k]);
          csv << "\n";
        }
      io::write_file_atomically (options.directory + "/study.csv", csv.str ());
    }

    void
    write_json (const SweepOptions &options, const std::vector<SweepRun> &runs,
                const std::vector<ResultAnalysis> &analyses)
    {
      io::JsonObject json;
      json.set ("scene", options.scene);
      json.set ("ranks per run", static_cast<double> (options.ranks));
      io::JsonObject &results = json.child ("results");
      for (std::size_t r = 0; r < analyses.size (); ++r)
        {
          io::JsonObject &entry = results.child (options.results[r].label);
          if (analyses[r].reference)
            {
              entry.set ("reference", *analyses[r].reference);
              entry.set ("reference source", analyses[r].reference_source);
            }
          io::JsonObject &rich = entry.child ("richardson");
          rich.set ("valid", analyses[r].richardson.valid);
          if (analyses[r].richardson.valid)
            {
              rich.set ("extrapolated", analyses[r].richardson.extrapolated);
              rich.set ("observed order", analyses[r].richardson.order);
            }
          else
            rich.set ("reason", analyses[r].richardson.reason);
        }
      io::JsonObject &all = json.child ("runs");
      for (std::size_t k = 0; k < runs.size (); ++k)
        {
          io::JsonObject &run = all.child (runs[k].point.name);
          for (std::size_t q = 0; q < options.parameters.size (); ++q)
            run.set (options.parameters[q].path, runs[k].point.values[q]);
          run.set ("status", runs[k].status);
          run.set ("wall time", runs[k].wall_seconds);
          run.set ("peak memory", runs[k].peak_memory);
          for (std::size_t r = 0; r < analyses.size (); ++r)
            {
              run.set (options.results[r].label, runs[k].results[r]);
              run.set (options.results[r].label + " error", analyses[r].errors[k]);
              if (analyses[r].richardson.valid)
                run.set (options.results[r].label + " error vs Richardson", analyses[r].richardson_errors[k]);
            }
        }
      io::write_file_atomically (options.directory + "/study.json", json.to_string () + "\n");
    }

    /** DIR/result_N.svg: the result against wall time and memory, and its error against wall time. */
    void
    write_plot (const SweepOptions &options, const std::vector<SweepRun> &runs, const ResultAnalysis &analysis,
                const std::size_t r)
    {
      io::PlotPanel by_time, by_memory, error;
      const std::string &label = options.results[r].label;
      by_time.title = label + " against wall time";
      by_memory.title = label + " against peak memory";
      error.title = "|error| against wall time";
      by_time.x_label = error.x_label = "wall time [s]";
      by_memory.x_label = "peak memory [MB]";
      by_time.y_label = by_memory.y_label = label;
      error.y_label = "|relative error| vs " + analysis.reference_source;
      by_time.log_x = by_memory.log_x = error.log_x = error.log_y = true;
      by_time.reference = by_memory.reference = analysis.reference;
      std::ostringstream reference;
      reference << "reference: " << analysis.reference_source;
      if (analysis.reference)
        reference << " " << std::setprecision (6) << *analysis.reference;
      by_time.reference_label = by_memory.reference_label = reference.str ();
      for (std::size_t k = 0; k < runs.size (); ++k)
        {
          const std::string point = point_label (options, runs[k]);
          by_time.x.push_back (runs[k].wall_seconds);
          by_memory.x.push_back (runs[k].peak_memory * 1e-6);
          error.x.push_back (runs[k].wall_seconds);
          by_time.y.push_back (runs[k].results[r]);
          by_memory.y.push_back (runs[k].results[r]);
          error.y.push_back (std::abs (analysis.errors[k]));
          for (io::PlotPanel *panel : {&by_time, &by_memory, &error})
            panel->point_labels.push_back (point);
        }
      std::vector<io::PlotPanel> panels{by_time, by_memory};
      if (analysis.reference)
        panels.push_back (error);
      io::write_file_atomically (options.directory + "/result_" + std::to_string (r + 1) + ".svg",
                                 io::svg_figure (label + " (" + options.scene + ")", panels));
    }

    /** Width of the column of parameter @p p: its name or its longest value, and a gap. */
    int
    column_width (const SweepParameter &p)
    {
      std::size_t widest = std::max<std::size_t> (10, p.name ().size ());
      for (const std::string &v : p.values)
        widest = std::max (widest, v.size ());
      return static_cast<int> (widest) + 2;
    }

    void
    print_table (const SweepOptions &options, const std::vector<SweepRun> &runs,
                 const std::vector<ResultAnalysis> &analyses, std::ostream &log)
    {
      log << "\n" << std::left << std::setw (9) << "run";
      for (const SweepParameter &p : options.parameters)
        log << std::setw (column_width (p)) << p.name ();
      log << std::setw (11) << "status" << std::setw (10) << "wall [s]" << std::setw (11) << "memory";
      for (const ResultSpec &r : options.results)
        log << std::setw (std::max<int> (26, static_cast<int> (r.label.size ()) + 2)) << r.label;
      log << "\n";
      for (std::size_t k = 0; k < runs.size (); ++k)
        {
          log << std::setw (9) << runs[k].point.name;
          for (std::size_t q = 0; q < options.parameters.size (); ++q)
            log << std::setw (column_width (options.parameters[q])) << runs[k].point.values[q];
          std::ostringstream wall;
          wall << std::setprecision (3) << runs[k].wall_seconds;
          log << std::setw (11) << runs[k].status << std::setw (10) << wall.str () << std::setw (11)
              << scene::byte_text (runs[k].peak_memory);
          for (std::size_t r = 0; r < analyses.size (); ++r)
            {
              std::ostringstream cell;
              cell << std::setprecision (5) << runs[k].results[r];
              if (std::isfinite (analyses[r].errors[k]))
                cell << " (" << std::showpos << std::setprecision (3) << 100. * analyses[r].errors[k] << " %)";
              log << std::setw (std::max<int> (26, static_cast<int> (options.results[r].label.size ()) + 2))
                  << cell.str ();
            }
          log << "\n";
        }
      log << std::right;
      for (std::size_t r = 0; r < analyses.size (); ++r)
        {
          log << options.results[r].label << ": errors against the " << analyses[r].reference_source;
          if (analyses[r].reference)
            log << " (" << std::setprecision (6) << *analyses[r].reference << ")";
          const RichardsonEstimate &e = analyses[r].richardson;
          if (e.valid)
            log << "; Richardson: " << std::setprecision (6) << e.extrapolated << ", observed order "
                << std::setprecision (3) << e.order << ", so the finest run is off by about "
                << std::setprecision (2) << 100. * std::abs (analyses[r].richardson_errors.back ()) << " %";
          else
            log << "; no Richardson estimate: " << e.reason;
          log << "\n";
        }
    }
  } // namespace

  std::vector<ResultAnalysis>
  analyse_sweep (const SweepOptions &options, const std::vector<SweepRun> &runs)
  {
    std::vector<ResultAnalysis> analyses (options.results.size ());
    for (std::size_t r = 0; r < analyses.size (); ++r)
      {
        ResultAnalysis &a = analyses[r];
        const auto given = options.references.find (options.results[r].label);
        if (given != options.references.end () && given->second != "finest")
          {
            a.reference = std::strtod (given->second.c_str (), nullptr);
            a.reference_source = "given value";
          }
        else if (!runs.empty () && runs.back ().completed ())
          {
            a.reference = runs.back ().results[r];
            a.reference_source = "finest run (" + runs.back ().point.name + ")";
          }
        else
          a.reference_source = "finest run, which did not complete";
        a.errors = a.reference ? errors_against (runs, r, *a.reference) : std::vector<double> (runs.size (), nan);
        a.richardson = richardson_of (options, runs, r);
        a.richardson_errors = a.richardson.valid ? errors_against (runs, r, a.richardson.extrapolated)
                                                 : std::vector<double> (runs.size (), nan);
      }
    return analyses;
  }

  void
  write_sweep_report (const SweepOptions &options, const std::vector<SweepRun> &runs,
                      const std::vector<ResultAnalysis> &analyses, std::ostream &log)
  {
    write_csv (options, runs, analyses);
    write_json (options, runs, analyses);
    for (std::size_t r = 0; r < analyses.size (); ++r)
      write_plot (options, runs, analyses[r], r);
    print_table (options, runs, analyses, log);
    log << "written: " << options.directory << "/study.csv, study.json and result_1.svg";
    if (analyses.size () > 1)
      log << " to result_" << analyses.size () << ".svg";
    log << "\n";
  }

  void
  sweep_command (const std::vector<std::string> &args, const std::string &executable, std::ostream &log)
  {
    const char *world = std::getenv ("OMPI_COMM_WORLD_SIZE");
    base::check_input (world == nullptr || std::string (world) == "1",
                       "run 'spall study sweep' itself without mpirun: --ranks R runs each of its runs on R ranks");
    const SweepOptions options = SweepOptions::parse (args);
    const std::vector<SweepRun> runs = run_sweep (options, executable, log);
    write_sweep_report (options, runs, analyse_sweep (options, runs), log);
  }
} // namespace spall::study
