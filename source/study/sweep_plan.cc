#include <deal.II/base/utilities.h>

#include <spall/base/exceptions.h>
#include <spall/base/text.h>
#include <spall/study/sweep_plan.h>

#include <iomanip>
#include <sstream>

namespace spall::study
{
  const char *sweep_usage =
    "usage: spall study sweep SCENE.prm --output DIR --vary PATH=V1,V2,... [--vary ...]\n"
    "                         --result [LABEL =] REDUCTION(ARGUMENT) [* FACTOR] [--result ...]\n"
    "                         [--reference LABEL=VALUE|finest] [--jobs N] [--ranks R] [--mpirun CMD]\n"
    "  PATH is an entry of the scene, e.g. 'Simulation/Time step factor'; values are listed\n"
    "  from coarse to fine (';' separates them when a value holds a comma). REDUCTION is\n"
    "  summary (a key path of summary.json) or max, min, absmax, final, integral of a\n"
    "  history.csv column.\n";

  SweepParameter
  SweepParameter::parse (const std::string &text)
  {
    const auto equal = text.find ('=');
    base::check_input (equal != std::string::npos && equal > 0,
                       "--vary '" + text + "': expected PATH=V1,V2,... e.g. 'Simulation/Time step factor=0.4,0.2,0.1'");
    SweepParameter p;
    p.path = base::trim (text.substr (0, equal));
    const std::string list = base::trim (text.substr (equal + 1));
    base::check_input (list.empty () || (list.back () != ',' && list.back () != ';'),
                       "--vary '" + text + "': the list ends with a separator (an empty value)");
    p.values = dealii::Utilities::split_string_list (list, list.find (';') != std::string::npos ? ';' : ',');
    base::check_input (!p.values.empty (), "--vary '" + text + "': no values");
    for (const std::string &v : p.values)
      base::check_input (!v.empty (), "--vary '" + text + "': an empty value");
    return p;
  }

  std::string
  SweepParameter::name () const
  {
    const auto slash = path.rfind ('/');
    return slash == std::string::npos ? path : path.substr (slash + 1);
  }

  namespace
  {
    unsigned int
    read_count (const std::string &option, const std::string &value, const unsigned int largest)
    {
      double n = 0.;
      base::check_input (base::read_number (value, n) && n >= 1. && n <= largest && n == static_cast<int> (n),
                         option + " '" + value + "': allowed is a whole number in [1, " + std::to_string (largest) +
                           "]");
      return static_cast<unsigned int> (n);
    }

    void
    add_reference (SweepOptions &o, const std::string &text)
    {
      const auto equal = text.rfind ('=');
      base::check_input (equal != std::string::npos, "--reference '" + text + "': expected LABEL=VALUE or LABEL=finest");
      const std::string label = base::trim (text.substr (0, equal)), value = base::trim (text.substr (equal + 1));
      double number = 0.;
      base::check_input (value == "finest" || base::read_number (value, number),
                         "--reference '" + text + "': the value must be a number or 'finest'");
      o.references[label] = value;
    }
  } // namespace

  SweepOptions
  SweepOptions::parse (const std::vector<std::string> &args)
  {
    SweepOptions o;
    base::check_input (args.size () >= 3 && args[2].rfind ("--", 0) != 0, std::string ("missing scene file\n") + sweep_usage);
    o.scene = args[2];
    for (std::size_t a = 3; a < args.size (); a += 2)
      {
        const std::string &option = args[a];
        base::check_input (a + 1 < args.size (), "option '" + option + "' needs a value\n" + sweep_usage);
        const std::string &value = args[a + 1];
        if (option == "--output")
          o.directory = value;
        else if (option == "--vary")
          o.parameters.push_back (SweepParameter::parse (value));
        else if (option == "--result")
          o.results.push_back (ResultSpec::parse (value));
        else if (option == "--reference")
          add_reference (o, value);
        else if (option == "--jobs")
          o.jobs = read_count (option, value, 1024);
        else if (option == "--ranks")
          o.ranks = read_count (option, value, 1024);
        else if (option == "--mpirun")
          o.mpirun = value;
        else
          throw base::InputError ("unknown option '" + option + "'\n" + sweep_usage);
      }
    base::check_input (!o.directory.empty (), std::string ("missing --output DIR\n") + sweep_usage);
    base::check_input (!o.parameters.empty (), std::string ("missing --vary: nothing to sweep\n") + sweep_usage);
    base::check_input (!o.results.empty (), std::string ("missing --result: nothing to tabulate\n") + sweep_usage);
    for (std::size_t r = 0; r < o.results.size (); ++r)
      for (std::size_t q = 0; q < r; ++q)
        base::check_input (o.results[q].label != o.results[r].label,
                           "--result: two results have the label '" + o.results[r].label + "'; give them distinct "
                           "labels (LABEL = ...)");
    for (const auto &[label, value] : o.references)
      {
        bool known = false;
        for (const ResultSpec &r : o.results)
          known = known || r.label == label;
        base::check_input (known, "--reference '" + label + "=" + value + "': no --result has the label '" + label + "'");
      }
    return o;
  }

  std::vector<SweepPoint>
  sweep_grid (const std::vector<SweepParameter> &parameters)
  {
    std::size_t n = 1;
    for (const SweepParameter &p : parameters)
      n *= p.values.size ();
    std::vector<SweepPoint> grid (n);
    for (std::size_t k = 0; k < n; ++k)
      {
        std::ostringstream name;
        name << "run_" << std::setw (3) << std::setfill ('0') << k + 1;
        grid[k].name = name.str ();
        std::size_t rest = k;
        for (std::size_t q = parameters.size (); q-- > 0;)
          {
            const std::string &value = parameters[q].values[rest % parameters[q].values.size ()];
            rest /= parameters[q].values.size ();
            grid[k].values.insert (grid[k].values.begin (), value);
            grid[k].settings.insert (grid[k].settings.begin (), parameters[q].path + "=" + value);
          }
      }
    return grid;
  }
} // namespace spall::study
