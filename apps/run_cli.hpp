#pragma once
// The whole command line: every command registered on one CLI11 app, parsed and run. main() is
// run_cli(argc, argv); the Python module runs the scenario commands in-process through
// run_command, so that a keyword argument means exactly what the flag does.
#include <string>
#include <vector>

#include "console.hpp"

namespace erythro::cli {

// Parses and runs argv like the erythro executable: prints errors on stderr, returns the exit
// code (commands.hpp).
int run_cli(int argc, char** argv);

// Runs one command in-process: args without the program name (e.g. {"rest", "--n", "482"}), the
// output routed to `console`. Returns the command's exit code; a refused argument (CLI11's
// parser) throws InputError naming the arguments, and every erythro::Error of the command
// propagates (InputError, MeshError: the field, the value and what is allowed).
int run_command(const std::vector<std::string>& args, const Console& console);

// One option of a command, for a host that maps its own arguments onto the flags.
struct CommandOption {
  std::string name;         // the long flag without dashes, e.g. "depth-max"
  std::string description;  // the help text
  bool takes_value = true;  // false: a flag (--quiet)
  bool repeatable = false;  // takes several values (--set A --set B, --stretches 0um 7um)
};
// The options of a command (its subcommand name, e.g. "indent"), and its help text; InputError
// naming "command" when there is none of that name.
std::vector<CommandOption> command_options(const std::string& command);
std::string command_help(const std::string& command);

}  // namespace erythro::cli
