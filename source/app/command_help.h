#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace spall::app
{
  /**
   * What `spall` says of one of its commands: the line that calls it, what it does, and
   * an example to copy. `spall --help` lists them all; `spall COMMAND --help` (or -h)
   * prints one, on standard output, with exit status 0.
   */
  struct CommandHelp
  {
    /** "run", "calibrate elastic": the words after `spall`. */
    std::string name;
    /** The call with its options, as after "usage: ". */
    std::string synopsis;
    std::string description;
    std::string example;
  };

  /** Every command, in the order of `spall --help`. */
  const std::vector<CommandHelp> &commands ();

  /** The usage of every command (`spall --help`, and after an unknown command). */
  std::string general_usage ();

  /**
   * The command that @p args name (its first word, and its second where the first has
   * sub-commands: "calibrate elastic"), or null. A first word with sub-commands alone
   * gives the first of them.
   */
  const CommandHelp *find_command (const std::vector<std::string> &args);

  /** Whether @p args ask for help: `--help` or `-h` anywhere. */
  bool asks_for_help (const std::vector<std::string> &args);

  /** Prints the usage of the command(s) @p args name: "usage:", the description, examples. */
  void print_command_help (const std::vector<std::string> &args, std::ostream &out);
} // namespace spall::app
