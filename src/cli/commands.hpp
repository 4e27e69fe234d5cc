// The subcommands of the perpgyro tool, in one table: main's dispatch, the top-level help, the
// unknown-command error and each command's help all come from commands().
#pragma once

#include <boost/program_options/options_description.hpp>
#include <string>
#include <vector>

#include "options.hpp"

namespace perpgyro::cli {

/// One command. Its run function gets the parsed and validated settings (its own options in
/// Settings::values) and returns the process exit code; bad input throws UsageError before
/// anything is written.
struct CommandSpec {
  const char* name;
  Command id;           ///< the option set and help text parse() uses
  const char* summary;  ///< for the top-level help; '\n' continues it on the next line
  int name_width;       ///< the name's column in the top-level help (the summaries align)
  /// The command's own options (command line only), listed in its help; nullptr: none.
  boost::program_options::options_description (*options)();
  int (*run)(const Settings& s);
};

/// What a command's SVG says of its origin (its <desc>): the version, the command and the
/// parameters as an INI file.
std::string provenance(const Settings& s, const std::string& command);

/// The --meta file of a command run that ended with `exit_code`: the version and the command
/// line, the date, the model, base, units and grid, every parameter's effective value, the base
/// springs with their error estimates, and the outputs, as JSON (meta.cpp).
std::string meta_json(const Settings& s, Command command, int exit_code);

/// The man page perpgyro(1) in roff, and a bash completion script (commands, options, and the
/// values of --base, --model, --format and --units): `perpgyro --man`, `--bash-completion`
/// (manual.cpp), from the same tables as the help.
std::string man_page();
std::string bash_completion();

/// Every command, in the top-level help's order.
const std::vector<CommandSpec>& commands();

/// The whole command line after the program name: `perpgyro --help`, `help [COMMAND]`,
/// `--version` or a command with its arguments. Returns the exit code; throws UsageError.
int run_command_line(const std::vector<std::string>& argv);

// The commands' own options and run functions, in the files named after them.
boost::program_options::options_description sweep_options();
boost::program_options::options_description compare_options();
boost::program_options::options_description map_options();
boost::program_options::options_description critical_options();
boost::program_options::options_description asymptotes_options();
boost::program_options::options_description modes_options();
boost::program_options::options_description plate_options();
boost::program_options::options_description plot_options();
int run_sweep(const Settings& s);
int run_compare(const Settings& s);
int run_params(const Settings& s);
int run_critical(const Settings& s);
int run_asymptotes(const Settings& s);
int run_map(const Settings& s);
int run_modes(const Settings& s);
int run_plate(const Settings& s);
int run_plot(const Settings& s);

}  // namespace perpgyro::cli
