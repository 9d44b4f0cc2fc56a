#include "command_help.h"

#include <algorithm>
#include <sstream>

namespace spall::app
{
  const std::vector<CommandHelp> &
  commands ()
  {
    static const std::vector<CommandHelp> all = {
      {"run", "spall run SCENE.prm [--output DIR] [--force] [--set PATH=VALUE]...",
       "run a scene (also under mpirun -np N); --output names the results' folder (default\n"
       "output/SCENE), --force overwrites the results of an earlier run, --set changes an\n"
       "entry without editing the file",
       "spall run prm/quickstart.prm --output quickstart --set 'Simulation/Time step factor=0.5'"},
      {"run --restart", "spall run --restart DIR [--end-time T]",
       "resume the run whose output is DIR from its last checkpoint (same scene, same number\n"
       "of ranks), up to its end time or to T",
       "spall run --restart quickstart --end-time 0.02"},
      {"check", "spall check SCENE.prm [--set PATH=VALUE]...",
       "parse and build a scene (mesh, packing, links, loads) without running it; print its parts, time step, "
       "steps, memory and the loop's estimated wall time",
       "spall check prm/quickstart.prm"},
      {"report", "spall report RUN_DIR",
       "a picture of a run: PNG plots of its history (the energy ledger, each part's columns)\n"
       "and of its DEs' damage at the last frame, and RUN_DIR/report.html with the summary's\n"
       "key figures",
       "spall report output/quickstart"},
      {"pack", "spall pack SCENE.prm --output FILE [--set PATH=VALUE]...",
       "pack the scene's DEM zone into a packing file (read back with DEM/Packing/Type = file)",
       "spall pack bench/packing/cube_300k.prm --output cube.pack"},
      {"calibrate elastic", "spall calibrate elastic FILE.prm --output DIR",
       "identify the micro-macro constants alpha, beta, gamma of the dense packings\n"
       "(writes DIR/calibration.prm)",
       "spall calibrate elastic prm/calibration/elastic.prm --output calibration"},
      {"calibrate fracture", "spall calibrate fracture FILE.prm --output DIR",
       "identify T, C0 (and zeta) of the cohesive law from f_t, f_c (and G_F) (writes\n"
       "DIR/fracture.prm)",
       "spall calibrate fracture prm/calibration/fracture.prm --output fracture"},
      {"study stability", "spall study stability SCENE.prm --output DIR [--tolerance T] [--largest-factor C]",
       "the largest stable time step factor of the scene (bisection over runs), against the\n"
       "power iteration",
       "spall study stability examples/brazilian/brazilian.prm --output stability"},
      {"study sweep",
       "spall study sweep SCENE.prm --output DIR --vary PATH=V1,V2,... [--vary ...]\n"
       "                  --result [LABEL =] REDUCTION(ARGUMENT) [* FACTOR] [--result ...]\n"
       "                  [--reference LABEL=VALUE|finest] [--jobs N] [--ranks R] [--mpirun CMD]",
       "run the scene over a grid of values (several runs at once) and tabulate and plot\n"
       "results against wall time and memory, with errors against the reference and a\n"
       "Richardson estimate",
       "spall study sweep examples/brazilian/brazilian.prm --output sweep \\\n"
       "    --vary 'Simulation/Time step factor=0.8,0.4,0.2' \\\n"
       "    --result 'peak stress [MPa] = absmax(dem: Wall 2 force z) * 3.5367765e-4' \\\n"
       "    --result 'balance = summary(energy/worst relative balance error)'"},
      {"info", "spall info --parameters", "every scene parameter: documentation, type, range and default",
       "spall info --parameters | less"},
    };
    return all;
  }

  std::string
  general_usage ()
  {
    std::ostringstream out;
    out << "usage:\n";
    for (const CommandHelp &command : commands ())
      {
        out << "  " << command.synopsis << "\n";
        std::istringstream lines (command.description);
        for (std::string line; std::getline (lines, line);)
          out << "      " << line << "\n";
      }
    out << "  spall --help | --version\n"
           "  spall COMMAND --help     one command's usage and an example\n"
           "exit status: 0 done, 1 internal error, 2 bad input, 3 unstable run,\n"
           "             4 interrupted (SIGTERM, SIGINT) after writing a checkpoint\n";
    return out.str ();
  }

  const CommandHelp *
  find_command (const std::vector<std::string> &args)
  {
    if (args.empty ())
      return nullptr;
    const bool restart = args[0] == "run" && std::find (args.begin (), args.end (), "--restart") != args.end ();
    const std::string two = args.size () > 1 ? args[0] + " " + args[1] : "";
    const CommandHelp *first_of_family = nullptr;
    for (const CommandHelp &command : commands ())
      {
        if (command.name == (restart ? "run --restart" : args[0]) || command.name == two)
          return &command;
        if (!first_of_family && command.name.rfind (args[0] + " ", 0) == 0)
          first_of_family = &command;
      }
    return first_of_family;
  }

  bool
  asks_for_help (const std::vector<std::string> &args)
  {
    return std::any_of (args.begin (), args.end (), [] (const std::string &a) { return a == "--help" || a == "-h"; });
  }

  void
  print_command_help (const std::vector<std::string> &args, std::ostream &out)
  {
    // A family named alone ("spall calibrate --help") shows all its members.
    const bool family_only = args.size () < 2 || args[1].rfind ("-", 0) == 0;
    bool printed = false;
    for (const CommandHelp &command : commands ())
      {
        const bool member = command.name.rfind (args[0] + " ", 0) == 0;
        if (&command != find_command (args) && !(family_only && member))
          continue;
        out << (printed ? "\n" : "") << "usage: " << command.synopsis << "\n"
            << command.description << "\n"
            << "example:\n  " << command.example << "\n";
        printed = true;
      }
    if (!printed)
      out << general_usage ();
  }
} // namespace spall::app
