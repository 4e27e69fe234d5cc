// Command-line and config-file options of the perpgyro tool: the option table, parsing,
// and the translation of library validation errors into messages that name CLI options.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/variables_map.hpp>
#include <optional>
#include <perpgyro/solve/sweep.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace perpgyro::cli {

/// Process exit codes, documented in the README.
enum ExitCode : int {
  exit_ok = 0,
  exit_io_error = 1,    ///< writing the output failed after the sweep started
  exit_usage = 2,       ///< bad input; nothing was written
  exit_incomplete = 3,  ///< the sweep ran, but some Ω points have no usable values
};

/// Bad input: reported as "error: <message>" on one line, exit code 2. Control characters
/// (from the user's own text, quoted back) are shown as \xNN, so the message stays one line.
class UsageError : public std::runtime_error {
 public:
  explicit UsageError(const std::string& message) : std::runtime_error(printable(message)) {}

 private:
  static std::string printable(const std::string& s) {
    std::string out;
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7f) {
        out += c;
        continue;
      }
      constexpr const char* hex = "0123456789abcdef";
      out += {'\\', 'x', hex[u >> 4], hex[u & 15]};
    }
    return out;
  }
};

enum class Command { sweep, compare, params, critical, asymptotes, map, modes, plate, plot };
enum class Format { wide, long_ };

/// The unit of every Ω and ω a command writes (--units): rad/s, the default, Hz or rpm, as
/// rotordynamics reads Campbell diagrams. The inputs (--omin, --omax, --step, --Omega) stay in
/// rad/s.
enum class Units { rad_s, hz, rpm };
/// A frequency or speed given in rad/s, in `u`.
double in_units(double rad_per_s, Units u);
/// The suffix of a column holding values in `u`: "", "_hz" or "_rpm".
const char* units_suffix(Units u);
/// The unit's name on a plot's axis: "rad/s", "Hz" or "rpm".
const char* units_label(Units u);

/// One physical parameter: its option (and INI key) and the Parameters member behind it.
/// A physical parameter's row of the library's table (option, member, unit, range, ...).
using ParamOption = ParameterSpec<double>;

/// Sets the parameter of option name `option` (a row of the table, or "side": both sides) to
/// the number `text`. Throws UsageError naming the option when either is not one. The values
/// are checked later, with the rest of the set.
void assign_parameter(Parameters<double>& p, const std::string& option, const std::string& text);

/// The physical parameters in help and INI order: the library's table.
inline const auto& param_options() { return parameter_table<double>; }

/// Everything a command needs, after parsing and validation.
/// How a Campbell plot is drawn (--omega-range, --show-branches, --legend; sweep and compare)
/// and the title of every plot (--title).
struct PlotStyle {
  std::optional<std::pair<double, double>> omega_range;  ///< the ω axis; empty: fitted
  std::vector<int> branches;  ///< 1-based, ascending, no repeats; empty: every branch
  std::optional<std::string> title;  ///< replaces the command's title
  bool legend = true;                ///< --legend none: false
  std::vector<std::string> labels;   ///< --legend A,B,...: the legend's entries, in order
  /// --inset OMIN:OMAX:WMIN:WMAX: a zoomed window of the plot [rad/s], drawn inside it
  struct Inset {
    double omin, omax, wmin, wmax;
  };
  std::optional<Inset> inset;
};

struct Settings {
  std::optional<Model> model = Model::perpendicular;  ///< empty for compare: two models
  Parameters<double> params;
  Grid<double> grid;
  // sweep output (command line only)
  std::string output;  ///< empty or "-": stdout
  Format format = Format::wide;
  std::string plot;  ///< empty: no plot
  PlotStyle style;
  int threads = 0;   ///< 0: all cores
  bool quiet = false;
  Units units = Units::rad_s;  ///< what the outputs' Ω and ω are written in
  std::string meta;  ///< --meta FILE: the run's provenance as JSON; empty: none
  std::vector<std::string> command_line;  ///< "perpgyro", the command and its arguments
  std::vector<std::string> inputs;  ///< plot: the CSV files to draw
  /// Everything parsed, for the command's own options (the `extra` of `parse`).
  boost::program_options::variables_map values;
};

/// Parses the arguments after the command word, then the --config file. Returns nullopt when
/// --help was given (the help text has been printed to stdout). Throws UsageError on any bad
/// input, including values the library rejects, so a returned Settings is safe to run.
/// `extra`: the command's own options (command line only), listed in its --help and read back
/// from Settings::values; the command checks their values.
std::optional<Settings> parse(Command command, const std::vector<std::string>& args,
                              const boost::program_options::options_description* extra = nullptr);

/// The tool's check of a parameter set: Parameters::validate, and the plate's values on every
/// base (a typo never passes silently). Throws the library's ParameterError; the Python
/// package checks with it too.
void check_parameters(const Parameters<double>& p);

/// The library's message of `e`, every parameter named by its option ("--side-z", not "side_z").
std::string option_message(const ParameterError& e);

/// Validates the parameters and the grid of `s` as parse() does (throws UsageError naming the
/// option), for commands that change parameters after parsing (`map`).
void validate_settings(const Settings& s);

/// The model, grid and physical parameters as an INI file that --config reads back.
std::string to_ini(const Settings& s);

/// The plate's outline where the base name does not give it: " (side A m)" for a square plate,
/// " (A m x B m)" for a rectangular one, else "". Plot titles and legends append it to the
/// base's name, so that runs with different sides are told apart.
std::string plate_outline(const Parameters<double>& p);

/// The width of the help texts: $COLUMNS, else the width of the terminal on stdout (or on
/// stderr, when stdout is a pipe), at most 100 and at least 60; 100 without a terminal.
unsigned help_width();

/// An empty group of options, its help set to help_width() (a description column at least two
/// fifths of it wide).
boost::program_options::options_description option_group(const std::string& caption = "");

/// `text` filled with whole words to `width` columns: each paragraph (paragraphs are separated
/// by a blank line; a single line break is a space) starts a line, and its later lines are
/// indented by `hang` spaces. Every line ends with '\n'.
std::string fill(const std::string& text, unsigned width, unsigned hang = 0);

/// `left` in a column of `column` characters (the text on a line of its own when it is wider)
/// and `right` filled beside it to `width`: one entry of a two-column help list.
std::string two_columns(const std::string& left, std::size_t column, const std::string& right,
                        unsigned width);

/// The usage line and the description of `perpgyro <command> --help`, unfilled (lines of at
/// most 90 characters).
std::string help_intro(Command command);
/// Its "Exit status: ..." paragraph, unfilled; empty for params.
std::string exit_status_text(Command command);
/// Every option of the command, its own (`extra`) among them, in help order.
boost::program_options::options_description command_options(
    Command command, const boost::program_options::options_description* extra = nullptr);

/// The option reference printed by `perpgyro <command> --help`.
std::string help_text(Command command,
                      const boost::program_options::options_description* extra = nullptr);

/// "a,b,,c" as {"a", "b", "", "c"}: split at every separator (a comma, or ':' for --inset),
/// empty items kept (the caller rejects them with its own message).
std::vector<std::string> split_list(const std::string& text, char separator = ',');

/// An integer option's value: the whole text, in [lo, hi]; else UsageError "--OPTION (WHAT)
/// must be an integer in [lo, hi], got 'TEXT'" ("(WHAT) " left out when `what` is null).
long parse_integer(const std::string& option, const std::string& text, long lo, long hi,
                   const char* what = nullptr);

/// --n-branches N (sweep, map), checked to be in 1..200; 0 when not given.
int branch_request(const Settings& s);

/// --n-branches with a massless model of `all` branches: refused above `all` (more need beams
/// with mass), naming the model.
void check_massless_branches(int shown, int all, const char* model);

/// UsageError unless beams with mass are solved for the model of `s` (docs/equations.md
/// §26.11): the perpendicular one and the parallel one (its --rho-z 0), not the Ex-CTBC.
void check_massive_model(const Settings& s);
/// The title of the model of `s` ("Perpendicular gyroscope", ...).
std::string model_title(const Settings& s);

/// The names --model and --base take (the Python package's model and base too), and those
/// of --format and --units.
const std::vector<std::string>& model_names();
const std::vector<std::string>& base_names();
const std::vector<std::string>& format_names();
const std::vector<std::string>& units_names();

/// The whole of a text file; UsageError "<who>: cannot read 'PATH': <reason>" when it cannot be
/// read (missing, a directory, no permission).
std::string read_text_file(const std::string& path, const std::string& who);

/// The candidate nearest to `word` by edit distance, or "" when none is plausibly meant.
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

/// ", did you mean 'x'?" for the nearest candidate, or "" when there is none.
std::string suggestion(std::string_view word, const std::vector<std::string>& candidates,
                       std::string_view prefix = "");

/// Calls `f(solver)` with the solver of the settings' model for its parameters: the tool's one
/// dispatch from a model to its code.
template <class F>
decltype(auto) with_solver(const Settings& s, F&& f) {
  return visit_model(s.model.value_or(Model::perpendicular), [&](auto m) -> decltype(auto) {
    return f(ModelSolver<double, decltype(m)::value>(s.params));
  });
}

}  // namespace perpgyro::cli
