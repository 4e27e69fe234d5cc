#include "options.hpp"

#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <boost/program_options.hpp>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <iostream>
#include <memory>
#include <sstream>
#include <string_view>

#include "csv.hpp"

namespace perpgyro::cli {

namespace po = boost::program_options;
using P = Parameters<double>;

std::string plate_outline(const Parameters<double>& p) {
  if (p.base == BaseKind::square_plate) return " (side " + six_digits(p.plate_side_y()) + " m)";
  if (p.base == BaseKind::rectangular_plate)
    return " (" + six_digits(p.plate_side_y()) + " m \u00d7 " + six_digits(p.plate_side_z()) +
           " m)";
  return "";
}

unsigned help_width() {
  constexpr unsigned widest = 100, narrowest = 60;  // narrower, Boost splits words
  unsigned columns = 0;
  if (const char* env = std::getenv("COLUMNS")) {
    unsigned n = 0;
    const char* end = env + std::strlen(env);
    const auto [ptr, ec] = std::from_chars(env, end, n);
    if (ec == std::errc() && ptr == end && n > 0) columns = n;
  }
  for (const int fd : {STDOUT_FILENO, STDERR_FILENO}) {
    winsize w{};
    if (columns == 0 && isatty(fd) && ioctl(fd, TIOCGWINSZ, &w) == 0 && w.ws_col > 0)
      columns = w.ws_col;
  }
  if (columns == 0) return widest;
  return std::clamp(columns, narrowest, widest);
}

po::options_description option_group(const std::string& caption) {
  const unsigned width = help_width();
  return po::options_description(caption, width, width * 2 / 5);
}

std::string fill(const std::string& text, unsigned width, unsigned hang) {
  std::string out;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t end = text.find("\n\n", at);
    if (end == std::string::npos) end = text.size();
    std::istringstream words(text.substr(at, end - at));
    std::string line, word;
    while (words >> word) {
      if (!line.empty() && line.size() + 1 + word.size() > width) {
        out += line + '\n';
        line = std::string(hang, ' ');
      } else if (!line.empty() && line.find_first_not_of(' ') != std::string::npos) {
        line += ' ';
      }
      line += word;
    }
    out += line + '\n';
    if (end == text.size()) break;
    out += '\n';
    at = end + 2;
  }
  return out;
}

std::string two_columns(const std::string& left, std::size_t column, const std::string& right,
                        unsigned width) {
  if (width < column + 30) column = 6;  // narrow: the entry under its name, indented
  const std::string pad(column, ' ');
  std::string body = fill(right, width - static_cast<unsigned>(column));
  for (std::size_t at = body.find('\n'); at + 1 < body.size(); at = body.find('\n', at + 1))
    body.insert(at + 1, pad);
  if (left.size() + 1 > column) return left + '\n' + pad + body;
  return left + std::string(column - left.size(), ' ') + body;
}

namespace {

template <class E, std::size_t N>
std::vector<std::string> names_of(const std::array<E, N>& all) {
  std::vector<std::string> names;
  names.reserve(N);
  for (E e : all) names.emplace_back(to_string(e));
  return names;
}

}  // namespace

const std::vector<std::string>& model_names() {
  static const std::vector<std::string> names = names_of(all_models);
  return names;
}

const std::vector<std::string>& base_names() {
  static const std::vector<std::string> names = names_of(all_bases);
  return names;
}

const std::vector<std::string>& format_names() {
  static const std::vector<std::string> names = {"wide", "long"};
  return names;
}

// in the order of Units
const std::vector<std::string>& units_names() {
  static const std::vector<std::string> names = {"rad/s", "hz", "rpm"};
  return names;
}

namespace {

const std::vector<std::string>& models = model_names();
const std::vector<std::string>& bases = base_names();
const std::vector<std::string>& formats = format_names();

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

// Optimal-string-alignment distance, case-insensitive, so transpositions ("wdie") count once.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto eq = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (eq(a[i - 1], b[j - 1]) ? 0 : 1)});
      if (i > 1 && j > 1 && eq(a[i - 1], b[j - 2]) && eq(a[i - 2], b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// Strict decimal number: the whole text must parse and the value must be finite.
double parse_number(const std::string& option, const std::string& text, const char* what) {
  double x = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, x);
  if (ec == std::errc() && ptr == end && std::isfinite(x)) return x;
  throw UsageError("--" + option + " (" + what + ") must be a finite number, got " + quoted(text));
}

}  // namespace

long parse_integer(const std::string& option, const std::string& text, long lo, long hi,
                   const char* what) {
  long n = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec == std::errc() && ptr == text.data() + text.size() && n >= lo && n <= hi) return n;
  throw UsageError("--" + option + (what ? std::string(" (") + what + ")" : std::string()) +
                   " must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                   "], got '" + text + "'");
}

void assign_parameter(Parameters<double>& p, const std::string& option, const std::string& text) {
  if (option == "side") {  // the CLI's shorthand for both sides
    p.side_y = p.side_z = parse_number("side", text, "plate side [m]");
    return;
  }
  for (const ParamOption& o : param_options())
    if (option == o.option) {
      o.set(p, parse_number(o.option, text, o.described().c_str()));
      return;
    }
  throw UsageError("there is no parameter '" + option + "' (perpgyro params lists them)");
}

namespace {

int parse_threads(const std::string& text) {
  int n = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, n);
  if (ec == std::errc() && ptr == end && n >= 0 && n <= 4096) return n;
  throw UsageError("--threads must be an integer in [0, 4096] (0: all cores), got " + quoted(text));
}

// One of a fixed set of names, with a suggestion when the value is near one of them.
const std::string& parse_name(const std::string& option, const std::string& text,
                              const std::vector<std::string>& valid) {
  const auto it = std::find(valid.begin(), valid.end(), text);
  if (it != valid.end()) return *it;
  std::string list;
  for (const std::string& v : valid) list += (list.empty() ? "" : "|") + v;
  throw UsageError("--" + option + " must be " + list + ", got " + quoted(text) +
                   suggestion(text, valid));
}

// "1-3,6": ascending and without repeats once parsed; each branch >= 1 (the command checks the
// upper end, which depends on the model).
std::vector<int> parse_branch_list(const std::string& text) {
  auto bad = [&](const std::string& why) -> UsageError {
    return UsageError("--show-branches must be a list of branches and ranges such as 1-3,6 "
                      "(branches >= 1, ranges ascending): " + why + " in " + quoted(text));
  };
  auto branch = [&](std::string_view item) {
    int n = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
    if (ec != std::errc() || ptr != item.data() + item.size() || n < 1 || n > 10000)
      throw bad("bad branch " + quoted(std::string(item)));
    return n;
  };
  std::vector<int> out;
  for (const std::string& item : split_list(text)) {
    const std::size_t dash = item.find('-');
    const int lo = branch(item.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : branch(item.substr(dash + 1));
    if (hi < lo) throw bad("range " + quoted(item) + " runs backwards");
    for (int b = lo; b <= hi; ++b) out.push_back(b);
  }
  std::sort(out.begin(), out.end());
  if (std::adjacent_find(out.begin(), out.end()) != out.end()) throw bad("a branch repeats");
  return out;
}

// `grid`: the sweep's, in `units`, the unit the plot is drawn in (and its ranges read in).
PlotStyle parse_plot_style(const po::variables_map& vm, bool plotting, const Grid<double>& grid,
                           Units units) {
  const std::string unit = units_label(units);
  PlotStyle style;
  for (const char* o : {"omega-range", "show-branches", "title", "legend", "inset"})
    if (vm.count(o) && !plotting) throw UsageError(std::string("--") + o + " needs --plot FILE");
  if (vm.count("omega-range")) {
    const std::string t = vm["omega-range"].as<std::string>();
    const std::size_t colon = t.find(':');
    auto bad = [&] {
      return UsageError("--omega-range must be LO:HI in " + unit + " with 0 <= LO < HI, got " +
                        quoted(t));
    };
    if (colon == std::string::npos) throw bad();
    double lo = 0, hi = 0;
    try {
      lo = parse_number("omega-range", t.substr(0, colon), "LO");
      hi = parse_number("omega-range", t.substr(colon + 1), "HI");
    } catch (const UsageError&) {
      throw bad();
    }
    if (!(lo >= 0 && lo < hi)) throw bad();
    style.omega_range = std::make_pair(lo, hi);
  }
  if (vm.count("inset")) {
    const std::string t = vm["inset"].as<std::string>();
    auto bad = [&](const std::string& why) {
      return UsageError("--inset must be OMIN:OMAX:WMIN:WMAX in " + unit +
                        " with OMIN < OMAX and 0 <= WMIN < WMAX" + why + ", got " + quoted(t));
    };
    const std::vector<std::string> parts = split_list(t, ':');
    if (parts.size() != 4) throw bad("");
    std::vector<double> v;
    try {
      for (const std::string& part : parts) v.push_back(parse_number("inset", part, "a bound"));
    } catch (const UsageError&) {
      throw bad("");
    }
    if (!(v[0] < v[1] && v[2] >= 0 && v[2] < v[3])) throw bad("");
    if (!(v[1] > grid.omin && v[0] < grid.omax))
      throw bad(" and the window's Omega within the sweep's (" + shortest(grid.omin) + " to " +
                shortest(grid.omax) + ")");
    style.inset = PlotStyle::Inset{v[0], v[1], v[2], v[3]};
  }
  if (vm.count("show-branches"))
    style.branches = parse_branch_list(vm["show-branches"].as<std::string>());
  if (vm.count("title")) style.title = vm["title"].as<std::string>();
  if (vm.count("legend")) {
    const std::string t = vm["legend"].as<std::string>();
    if (t == "none") {
      style.legend = false;
    } else if (t != "auto") {
      style.labels = split_list(t);
      for (const std::string& l : style.labels)
        if (l.empty())
          throw UsageError("--legend must be none, auto or a list of labels A,B,...: an "
                           "empty label in " + quoted(t));
    }
  }
  return style;
}

// The Ω grid, in help and INI order.
struct GridOption {
  const char* option;
  const char* what;
  const char* range;
  double Grid<double>::*field;
};
constexpr const char* grid_heading = "Gyricity grid (Omega = omin, omin + step, ..., up to omax)";
const GridOption grid_options[] = {
    {"omin", "first Omega [rad/s]", "any finite value", &Grid<double>::omin},
    {"omax", "last Omega [rad/s]", ">= omin; included when on the grid", &Grid<double>::omax},
    {"step", "Omega step [rad/s]", "> 0; at most 1e8 grid points", &Grid<double>::step},
};

po::typed_value<std::string>* text(const char* name) {
  return po::value<std::string>()->value_name(name);
}
po::typed_value<std::string>* number(double default_value) {
  return text("N")->default_value(shortest(default_value));
}

// Options that describe the computation: accepted on the command line and in --config files.
// `compare` runs fixed models and has no --model (a config file's model key is read, unused).
po::options_description model_options(bool with_model = true, bool with_grid = true) {
  po::options_description all = option_group();
  po::options_description model = option_group("Model");
  if (with_model)
    model.add_options()("model", text("NAME")->default_value(models.front()),
                        "perpendicular (two beams) | ex-ctbc (the X-beam with the paper's "
                        "extended tip conditions; same branches) | parallel (spinner on the "
                        "X-beam's top, spin axis along it; 5 branches, no Z-beam)");
  model.add_options()("base", text("NAME")->default_value(to_string(BaseKind::clamped)),
                      "X-beam base: clamped | log-plate | circular-plate | square-plate | "
                      "rectangular-plate (the last two: springs computed numerically)")(
      "side", text("N"), "square or rectangular plate: both sides [m] (--side-y and --side-z)");
  all.add(model);
  const Grid<double> g;
  po::options_description grid = option_group(grid_heading);
  for (const GridOption& o : grid_options) {
    const std::string help = std::string(o.what) + ", " + o.range;
    grid.add_options()(o.option, number(g.*o.field), help.c_str());
  }
  if (with_grid) all.add(grid);

  const P defaults;
  std::optional<po::options_description> group;
  for (const ParamOption& o : param_options()) {
    if (*o.group) {
      if (group) all.add(*group);
      group.emplace(option_group(o.group));
    }
    const std::string help = o.described() + ", " + o.range() +
                             (o.field ? "" : std::string(" (default: ") + o.unset + ")");
    group->add_options()(o.option, o.field ? number(defaults.*o.field) : text("N"), help.c_str());
  }
  all.add(*group);
  return all;
}

po::options_description io_options(Command command) {
  if (command == Command::plot) {  // no parameters: it draws what other commands wrote
    po::options_description io = option_group("Output");
    io.add_options()("plot", text("FILE"), "required: the drawing, .svg, .png or .pdf")(
        "omega-range", text("LO:HI"),
        "the omega axis, in the first file's unit, 0 <= LO < HI (default: fitted to the branches "
        "drawn)")("show-branches", text("LIST"),
                  "the branches to draw, as 1-3,6 (default: all), of every file")(
        "inset", text("OMIN:OMAX:WMIN:WMAX"),
        "draw the window Omega = OMIN..OMAX, omega = WMIN..WMAX (the first file's unit) zoomed "
        "inside the plot")("title", text("TEXT"), "the plot's title (default: the files' names)")(
        "legend", text("none|auto|LABELS"),
        "the legend: none, auto (default: --labels, the meta files' differences, or the file "
        "names), or its entries as A,B,... (one per file and model)")("help,h", "show this help");
    return io;
  }
  const bool writes = command != Command::params;
  const bool sweeps = command == Command::sweep || command == Command::compare;
  po::options_description io = option_group(writes ? "Input and output" : "Input");
  io.add_options()("config", text("FILE"),
                   "INI file with any of the options above (key = value); the command line wins");
  if (command == Command::map)
    io.add_options()("output,o", text("FILE"),
                     "write the CSV to FILE (atomically) instead of stdout")(
        "plot", text("FILE"), "also draw the map to FILE: .svg, .png or .pdf (see --branch, --contours)")(
        "omega-range", text("LO:HI"),
        "the colour map's scale, or the range of the contour levels, in omega [rad/s, or "
        "--units], 0 <= LO < HI (default: the branch's values)")(
        "show-branches", text("LIST"), "with --contours: the branches to contour, as 1-3,6")(
        "legend", text("none|auto|LABELS"),
        "with --contours: the legend: none, auto (default), or its entries as A,B,... (one per "
        "branch contoured)")(
        "title", text("TEXT"), "the plot's title (default: the model, base and branch)")(
        "threads", text("N"), "worker threads (default: all cores)")(
        "quiet,q", po::bool_switch(), "no progress bar and no notes on stderr");
  else if (command == Command::modes || command == Command::plate)
    io.add_options()("output,o", text("FILE"),
                     command == Command::modes
                         ? "write the CSV to FILE (atomically) instead of stdout"
                         : "write the plate field on a polar grid as CSV to FILE ('-': stdout)")(
        "plot", text("FILE"),
        command == Command::modes ? "also draw each mode (L-frame and tip orbit) to FILE: .svg, .png or .pdf"
                                  : "draw the plate field over --frames phases to FILE: .svg, .png or .pdf")(
        "title", text("TEXT"), "the plot's title (default: the model, Omega and base)");
  else if (writes && !sweeps)  // critical, asymptotes: one small table
    io.add_options()("output,o", text("FILE"),
                     "write the CSV to FILE (atomically) instead of stdout")(
        "quiet,q", po::bool_switch(),
        command == Command::critical ? "no progress bar and no notes on stderr"
                                     : "no notes on stderr");
  else if (sweeps)
    io.add_options()("output,o", text("FILE"),
                     "write the CSV to FILE (atomically) instead of stdout")(
        "format", text("NAME")->default_value("wide"),
        command == Command::compare
            ? "CSV layout: wide (Omega,perpendicular_omega_1..6,parallel_omega_1..5,"
              "perpendicular_status,parallel_status) | long (Omega,model,branch,omega,status)"
            : "CSV layout: wide (Omega,omega_1..omega_N,status; N branches of the model) | "
              "long (Omega,branch,omega,status)")(
        "plot", text("FILE"),
        command == Command::compare
            ? "also draw both models' branches to FILE (.svg, .png or .pdf; perpendicular dashed)"
            : "also draw the Campbell diagram omega(Omega) to FILE: .svg, .png or .pdf")(
        "omega-range", text("LO:HI"),
        "the plot's omega axis [rad/s, or --units], 0 <= LO < HI (default: fitted to the "
        "branches drawn, "
        "from 0 unless their lowest value is over half their highest)")(
        "show-branches", text("LIST"),
        "the branches to draw, as 1-3,6 (default: all; compare: of every model)")(
        "inset", text("OMIN:OMAX:WMIN:WMAX"),
        "draw the window Omega = OMIN..OMAX, omega = WMIN..WMAX [rad/s, or --units] zoomed "
        "inside the plot, "
        "its frame marked on the axes (placed in the emptiest corner)")(
        "title", text("TEXT"), "the plot's title (default: the model, base and L)")(
        "legend", text("none|auto|LABELS"),
        "the plot's legend: none, auto (default), or its entries as A,B,... (one per branch "
        "drawn; compare: one per model or base)")(
        "threads", text("N"), "worker threads (default: all cores)")(
        "quiet,q", po::bool_switch(), "no progress bar and no notes on stderr");
  if (command == Command::modes)  // after the chain of output options above
    io.add_options()("show-branches", text("LIST"),
                     "the modes --plot draws, as 1-3,6 (default: all, or --branch's); the CSV "
                     "keeps every branch (or --branch's)");
  if (writes)
    io.add_options()("meta", text("FILE"),
                     "also write what produced the data to FILE as JSON (atomically, after "
                     "it): the version and command line, the date, the model, base, units and "
                     "grid, every parameter's effective value, the base springs with their "
                     "error estimates, the outputs and the exit status");
  if (writes && command != Command::plate)
    io.add_options()("units", text("NAME")->default_value("rad/s"),
                     "rad/s | hz | rpm: the unit of every Omega and omega written, in the CSV "
                     "(columns suffixed _hz or _rpm) and on the plot's axes; --omega-range and "
                     "--inset are read in it; the inputs (--omin, --omax, --step, --Omega) stay "
                     "in rad/s");
  io.add_options()("help,h", "show this help");
  return io;
}

std::string command_name(Command command) {
  return command == Command::sweep        ? "perpgyro sweep"
         : command == Command::compare    ? "perpgyro compare"
         : command == Command::map        ? "perpgyro map"
         : command == Command::critical   ? "perpgyro critical"
         : command == Command::asymptotes ? "perpgyro asymptotes"
         : command == Command::modes      ? "perpgyro modes"
         : command == Command::plate      ? "perpgyro plate"
         : command == Command::plot       ? "perpgyro plot"
                                          : "perpgyro params";
}

po::options_description all_options(Command command, const po::options_description* extra) {
  po::options_description all = option_group();
  if (command == Command::plot) {
    if (extra) all.add(*extra);
    all.add(io_options(command));
    return all;
  }
  all.add(model_options(command != Command::compare,
                        command != Command::modes && command != Command::plate));
  if (extra) all.add(*extra);
  all.add(io_options(command));
  return all;
}

std::vector<std::string> option_names(const po::options_description& d) {
  std::vector<std::string> names;
  for (const auto& o : d.options()) names.push_back(o->long_name());
  return names;
}

}  // namespace

std::string option_message(const ParameterError& e) {
  return e.message([](const std::string& member) {
    const ParamOption* o = find_parameter(member);
    return "--" + (o ? std::string(o->option) : member);
  });
}

namespace {

// Rewrites a library ParameterError in the CLI's terms (option names, valid range).
[[noreturn]] void rethrow_as_usage(const ParameterError& e, const Settings& s) {
  const std::string& name = e.parameter();
  if (name == "omax")
    throw UsageError("--omax must be >= --omin (" + shortest(s.grid.omin) + "), got " +
                     shortest(s.grid.omax));
  if (name == "step")
    throw UsageError(s.grid.step > 0 ? "--step " + shortest(s.grid.step) +
                                           " gives more than 1e8 grid points from --omin " +
                                           shortest(s.grid.omin) + " to --omax " +
                                           shortest(s.grid.omax) + "; use a larger step"
                                     : "--step must be > 0, got " + shortest(s.grid.step));
  throw UsageError(option_message(e));
}

void validate(const Settings& s) {
  try {
    check_parameters(s.params);
    s.grid.validate();
  } catch (const ParameterError& e) {
    rethrow_as_usage(e, s);
  }
}

Settings settings_from(const po::variables_map& vm, Command command) {
  auto get = [&](const char* key) { return vm[key].as<std::string>(); };
  Settings s;
  if (command == Command::plot) {
    if (vm.count("input")) s.inputs = vm["input"].as<std::vector<std::string>>();
    if (s.inputs.empty())
      throw UsageError("plot needs one or more CSV files, e.g. 'perpgyro plot a.csv b.csv "
                       "--plot ab.svg'");
    if (!vm.count("plot")) throw UsageError("plot needs --plot FILE (.svg, .png or .pdf)");
    s.plot = get("plot");
    s.model.reset();
    // the window's Omega is checked against the files' grid once they are read
    Grid<double> any;
    any.omin = -std::numeric_limits<double>::max(), any.omax = std::numeric_limits<double>::max();
    s.style = parse_plot_style(vm, true, any, Units::rad_s);
    return s;
  }
  if (command == Command::compare)
    s.model.reset();
  else
    s.model = parse_model(parse_name("model", get("model"), models));
  s.params.base = *parse_base(parse_name("base", get("base"), bases));
  for (const GridOption& o : grid_options)
    if (vm.count(o.option)) s.grid.*o.field = parse_number(o.option, get(o.option), o.what);
  for (const ParamOption& o : param_options())
    if (vm.count(o.option)) assign_parameter(s.params, o.option, get(o.option));
  if (vm.count("side")) {
    if (vm.count("side-y") || vm.count("side-z"))
      throw UsageError("--side sets both --side-y and --side-z; give either --side or those");
    assign_parameter(s.params, "side", get("side"));
  }
  if (command != Command::params) {
    if (vm.count("output")) s.output = get("output");
    if (vm.count("plot")) s.plot = get("plot");
    if (vm.count("units")) {
      const std::vector<std::string>& units = units_names();
      const std::string& u = parse_name("units", get("units"), units);
      s.units = static_cast<Units>(std::find(units.begin(), units.end(), u) - units.begin());
    }
    // the plot's ranges are read in the unit it is drawn in
    Grid<double> drawn = s.grid;
    drawn.omin = in_units(s.grid.omin, s.units), drawn.omax = in_units(s.grid.omax, s.units);
    s.style = parse_plot_style(vm, !s.plot.empty(), drawn, s.units);
    if (vm.count("format"))  // map, critical, asymptotes, modes and plate have one layout
      s.format =
          parse_name("format", get("format"), formats) == "long" ? Format::long_ : Format::wide;
    if (vm.count("threads")) s.threads = parse_threads(get("threads"));
    if (vm.count("quiet")) s.quiet = vm["quiet"].as<bool>();
    if (vm.count("meta")) {
      s.meta = get("meta");
      if (s.meta.empty() || s.meta == "-")
        throw UsageError("--meta needs a file name (the data may be on stdout), got " +
                         quoted(s.meta));
    }
  }
  return s;
}

}  // namespace

int branch_request(const Settings& s) {
  if (!s.values.count("n-branches")) return 0;
  return static_cast<int>(parse_integer("n-branches", s.values["n-branches"].as<std::string>(), 1,
                                        max_massive_branches, "branches computed and written"));
}

void check_massive_model(const Settings& s) {
  const Model m = s.model.value_or(Model::perpendicular);
  if (m == Model::parallel && s.params.rho_z != 0)
    throw UsageError("--rho-z " + shortest(s.params.rho_z) +
                     ": the parallel gyroscope has no Z-beam, so --rho-z must be 0");
  if (m == Model::perpendicular || m == Model::parallel) return;
  throw UsageError("--rho-x and --rho-z (beams with mass) are solved for --model perpendicular "
                   "and parallel, got '" + std::string(to_string(m)) +
                   "' (its tip conditions carry the spinner along a massless Z-beam)");
}

std::string model_title(const Settings& s) {
  return visit_model(s.model.value_or(Model::perpendicular),
                     [](auto m) { return std::string(ModelTraits<decltype(m)::value>::title); });
}

void check_massless_branches(int shown, int all, const char* model) {
  if (shown > all)
    throw UsageError("--n-branches " + std::to_string(shown) + ": massless beams have " +
                     std::to_string(all) + " branches (--model " + model +
                     "), so it must be in [1, " + std::to_string(all) +
                     "]; more need beams with mass (--rho-x, --rho-z)");
}

double in_units(double rad_per_s, Units u) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  switch (u) {
    case Units::hz: return rad_per_s / two_pi;
    case Units::rpm: return rad_per_s * (60 / two_pi);
    case Units::rad_s: break;
  }
  return rad_per_s;
}

const char* units_suffix(Units u) {
  return u == Units::hz ? "_hz" : u == Units::rpm ? "_rpm" : "";
}

const char* units_label(Units u) {
  return u == Units::hz ? "Hz" : u == Units::rpm ? "rpm" : "rad/s";
}

namespace {

}  // namespace

std::string read_text_file(const std::string& path, const std::string& who) {
  // fopen, not ifstream: errno gives the reason, and a directory is refused, not read as empty
  auto cannot = [&](int err) {
    throw UsageError(who + ": cannot read " + quoted(path) + ": " + std::strerror(err));
  };
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "r"),
                                                              &std::fclose);
  if (!file) cannot(errno);
  struct stat st {};
  if (::fstat(::fileno(file.get()), &st) != 0) cannot(errno);
  if (S_ISDIR(st.st_mode)) cannot(EISDIR);
  std::string text;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), file.get())) > 0;)
    text.append(buf.data(), n);
  if (std::ferror(file.get())) cannot(errno);
  return text;
}

namespace {

// Why a command's drawing takes no `option` of the Campbell plots' (null: it is not one of
// them, or the command takes it).
const char* plot_option_absent(Command command, const std::string& option) {
  const bool axis = option == "omega-range" || option == "inset";
  if (!axis && option != "show-branches" && option != "legend" && option != "title") return nullptr;
  switch (command) {
    case Command::critical:
    case Command::asymptotes:
    case Command::params:
      return "it draws no plot (sweep --plot draws the Campbell diagram)";
    case Command::plate:
      return option == "title" ? nullptr
                               : "it draws one mode's plate field, with no omega axis and no "
                                 "branches to label (--branch picks the mode)";
    case Command::modes:
      return option == "show-branches" || option == "title"
                 ? nullptr
                 : "its panels draw mode shapes, each captioned by its branch and omega: there "
                   "is no omega axis to range or zoom, and its key (the line styles) is fixed "
                   "(--show-branches picks the panels)";
    case Command::map:
      return option == "inset" ? "omega is the map's colour, not an axis (--omega-range sets "
                                 "its scale; narrow --omin/--omax and --from/--to to zoom)"
                               : nullptr;
    default:
      return nullptr;
  }
}

void read_config(const std::string& path, const po::options_description& keys,
                 po::variables_map& vm) {
  std::istringstream in(read_text_file(path, "--config"));
  try {
    po::store(po::parse_config_file(in, keys), vm);
  } catch (const po::unknown_option& e) {
    const std::string key = e.get_option_name();
    throw UsageError("--config " + quoted(path) + ": unknown key " + quoted(key) +
                     suggestion(key, option_names(keys)));
  } catch (const po::error& e) {
    throw UsageError("--config " + quoted(path) + ": " + e.what());
  }
}

}  // namespace

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> out;
  for (std::size_t at = 0;;) {
    const std::size_t end = text.find(separator, at);
    out.push_back(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (end == std::string::npos) return out;
    at = end + 1;
  }
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = word.size() / 4 + 2;  // anything farther is not a plausible typo
  for (const std::string& c : candidates) {
    std::size_t d = edit_distance(word, c);
    if (word.size() >= 2 && c.size() > word.size() &&
        edit_distance(word, c.substr(0, word.size())) == 0)
      d = 1;  // an unfinished name
    else if (d >= word.size())
      continue;  // nothing in common but the length
    if (d < best_d) best = c, best_d = d;
  }
  return best;
}

std::string suggestion(std::string_view word, const std::vector<std::string>& candidates,
                       std::string_view prefix) {
  const std::string c = closest(word, candidates);
  return c.empty() ? "" : "; did you mean " + quoted(std::string(prefix) + c) + "?";
}

std::string to_ini(const Settings& s) {
  auto entry = [](const std::string& key, const std::string& value, const char* what) {
    std::string line = key + " = " + value;
    line.resize(std::max<std::size_t>(line.size() + 2, 22), ' ');
    return line + "# " + what + "\n";
  };
  std::string out = (s.model ? "model = " + std::string(to_string(*s.model)) + "\n" : "") + "base = " +
                    to_string(s.params.base) + "\n\n# " + grid_heading + "\n";
  for (const GridOption& o : grid_options)
    out += entry(o.option, shortest(s.grid.*o.field), o.what);
  for (const ParamOption& o : param_options()) {
    if (*o.group) out += std::string("\n# ") + o.group + "\n";
    if (o.is_set(s.params))
      out += entry(o.option, shortest(o.given(s.params)), o.described().c_str());
    else  // left unset, so that it keeps its default rule when the file is read back
      out += "# " + entry(o.option, shortest(o.value(s.params)),
                          (o.described() + "; unset: " + o.unset).c_str());
  }
  return out;
}

std::string help_intro(Command command) {
  std::ostringstream s;  // the usage line, then the description
  if (command == Command::sweep)
    s << "Usage: perpgyro sweep [options]\n"
         "Computes the eigenfrequency branches omega(Omega) of a model (the perpendicular\n"
         "gyroscope's six by default) over a grid of gyricities Omega and writes them as CSV;\n"
         "optionally draws them as SVG, PNG or PDF.\n";
  else if (command == Command::compare)
    s << "Usage: perpgyro compare [options]\n"
         "Sweeps the perpendicular gyroscope (six branches) and the parallel gyroscope (five;\n"
         "the spinner on the X-beam's top, no Z-beam) on the same base and Omega grid and\n"
         "writes both as one CSV, columns prefixed by the model; --plot overlays them in one\n"
         "SVG, the perpendicular dashed and the parallel solid. A 'model' key in a --config\n"
         "file is ignored.\n";
  else if (command == Command::critical)
    s << "Usage: perpgyro critical --orders K1,K2,... [options]\n"
         "Finds where every branch meets each excitation line omega = k Omega, exactly (the\n"
         "eigenvalues of the Hermitian pencil K - omega^2 (M - (i/k) G)), and writes the CSV\n"
         "order,branch,Omega,omega,status. A branch that never meets a line (the nutation\n"
         "branch when I1/I0 >= k) has no row; a note on stderr says which and why. The Omega\n"
         "grid options are accepted and not used.\n";
  else if (command == Command::asymptotes)
    s << "Usage: perpgyro asymptotes [options]\n"
         "Prints the high-spin asymptotes of every branch as CSV\n"
         "branch,asymptote,coefficient,correction: branch 1 omega ~ P/|Omega| (precession,\n"
         "coefficient P), the middle branches omega ~ the locked-tilt frequencies, the top one\n"
         "omega ~ (I1/I0)|Omega| (nutation); omega = asymptote * (1 + correction/Omega^2 + ...),\n"
         "correction nan where the error is O(1/Omega) (double locked frequencies). With beams\n"
         "with mass (--rho-x, --rho-z) the rows are branches 1..N (--n-branches, default 6):\n"
         "the precession and the frequencies of the frame with the tip's tilts held; a last row\n"
         "with an empty branch gives the nutation slope, whose branch rises through the others\n"
         "(correction nan). The Omega grid options are accepted and not used.\n";
  else if (command == Command::map)
    s << "Usage: perpgyro map --vary NAME --from N --to N --count N [options]\n"
         "Computes the branches over a 2-D grid: the Omega grid times --count values of one\n"
         "physical parameter (--vary, overriding its option), and writes them as long CSV\n"
         "NAME,Omega,branch,omega,status; --plot draws one branch as a colour map, or every\n"
         "branch as contour lines.\n";
  else if (command == Command::modes)
    s << "Usage: perpgyro modes --Omega N [--branch K] [options]\n"
         "Computes the mode shapes of the perpendicular gyroscope at one gyricity Omega and\n"
         "writes one CSV row per branch: branch,omega,whirl,ellipticity,residual (whirl of the\n"
         "tip in the x-y plane, relative to the spin: forward | backward | linear), then the\n"
         "status, the whirl of the junction and of the spin axis, and the complex amplitudes\n"
         "(re, im) of the tip, the junction and the base, scaled so that the largest junction\n"
         "unknown is 1. --plot draws each mode's deformed L-frame and tip orbit.\n";
  else if (command == Command::plate)
    s << "Usage: perpgyro plate --Omega N --branch K [--frames F] [options]\n"
         "Draws the massless circular plate's deflection under one mode (a plate base:\n"
         "circular-plate, or log-plate with the same exact annulus field) as colour maps over F\n"
         "phases of one period (--plot), and writes the complex field on a polar grid as CSV\n"
         "(-o): r,theta,y,z,u_re,u_im, the deflection at phase wt being\n"
         "u_re cos(wt) - u_im sin(wt).\n";
  else if (command == Command::plot)
    s << "Usage: perpgyro plot A.csv [B.csv ...] --plot OUT [--labels a,b,...] [options]\n"
         "Overlays the branches of CSV files written by sweep or compare (wide or long, any\n"
         "--units and Omega grid; each file over its own Omega range, all in the first file's\n"
         "unit) in one Campbell diagram, one colour and line style per file and model. The\n"
         "legend takes --labels, else the parameters in which the files' meta files (A.json\n"
         "beside A.csv, from --meta) differ, else the file names.\n";
  else
    s << "Usage: perpgyro params [options]\n"
         "Prints the effective parameters (defaults, --config file and options combined) as an\n"
         "INI file that 'perpgyro sweep --config FILE' reads back.\n";
  return s.str();
}

std::string help_text(Command command, const po::options_description* extra) {
  const unsigned width = help_width();
  const std::string intro = help_intro(command);
  const std::size_t usage_end = intro.find('\n');
  std::ostringstream out;
  out << fill(intro.substr(0, usage_end), width, 4) << fill(intro.substr(usage_end + 1), width);
  std::ostringstream table;
  table << all_options(command, extra);
  std::string options = table.str();
  // Nested option groups each open with a blank line; keep one.
  for (std::size_t at; (at = options.find("\n\n\n")) != std::string::npos;) options.erase(at, 1);
  // Boost pads wrapped descriptions with a trailing space: drop it.
  for (std::size_t at; (at = options.find(" \n")) != std::string::npos;) options.erase(at, 1);
  // Boost fills the descriptions to the width, not the groups' captions.
  std::istringstream lines(options);
  options.clear();
  for (std::string line; std::getline(lines, line);)
    options += line.size() > width && line[0] != ' ' ? fill(line, width, 2) : line + '\n';
  if (command != Command::plot)
    out << fill("Defaults are the paper's Table 1 with L = 0.5 m; SI units throughout.", width);
  out << options;
  const std::string exits = exit_status_text(command);
  if (!exits.empty()) out << '\n' << fill(exits, width);
  return out.str();
}

std::string exit_status_text(Command command) {
  const std::string exits = "Exit status: 0 done, 1 output write failed, 2 bad input (nothing "
                            "written), 3 ";
  if (command == Command::critical || command == Command::asymptotes)
    return exits + "some values are not usable (see the status column and stderr).";
  if (command == Command::modes || command == Command::plate)
    return exits + "some branch has no usable mode (see its status).";
  if (command == Command::plot)
    return "Exit status: 0 done, 1 output write failed, 2 bad input (nothing written).";
  if (command != Command::params)
    return exits + "sweep incomplete (some rows have a status other than ok, multiple or "
                   "ill_conditioned; see the status column and stderr).";
  return "";
}

po::options_description command_options(Command command, const po::options_description* extra) {
  return all_options(command, extra);
}

void check_parameters(const Parameters<double>& p) {
  p.validate();
  // Plate values are checked on a clamped base too, so that a typo never passes silently;
  // a_x >= R only matters where there is a plate.
  if (is_plate(p.base)) return;
  P plate = p;
  plate.base = BaseKind::circular_plate;
  try {
    plate.validate();
  } catch (const ParameterError& e) {
    if (e.parameter() != "a_x") throw;
  }
}

void validate_settings(const Settings& s) { validate(s); }

std::optional<Settings> parse(Command command, const std::vector<std::string>& args,
                              const po::options_description* extra) {
  po::options_description options = all_options(command, extra);
  po::positional_options_description positional;
  if (command == Command::plot) {  // the input files: positional, not listed as an option
    po::options_description inputs;
    inputs.add_options()("input", po::value<std::vector<std::string>>());
    options.add(inputs);
    positional.add("input", -1);
  }
  po::variables_map vm;
  try {
    // No abbreviations: a shortened name would silently change meaning as options are added.
    const int style =
        po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
    po::store(po::command_line_parser(args)
                  .options(options)
                  .positional(positional)
                  .style(style)
                  .run(),
              vm);
  } catch (const po::unknown_option& e) {
    const std::string name = e.get_option_name();
    const std::size_t start = name.find_first_not_of('-');  // npos: dashes only ("---")
    const std::string bare = start == std::string::npos ? "" : name.substr(start);
    if (const char* why = plot_option_absent(command, bare))
      throw UsageError("--" + bare + " is not an option of '" + command_name(command) + "': " + why);
    const std::string hint = suggestion(bare, option_names(options), "--");
    throw UsageError("unknown option " + quoted(name) +
                     (hint.empty() ? "; see '" + command_name(command) + " --help'" : hint));
  } catch (const po::too_many_positional_options_error&) {
    throw UsageError("unexpected argument; options are written --name VALUE");
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  if (vm.count("help")) {
    std::cout << help_text(command, extra);
    return std::nullopt;
  }
  if (vm.count("config")) read_config(vm["config"].as<std::string>(), model_options(), vm);
  Settings s = settings_from(vm, command);
  validate(s);
  // beams with mass: the sweep's solver has them; every other command's route would refuse
  // the density deep inside (model_system), so say so here, before anything is written
  if (!s.params.massless_beams() && command != Command::sweep && command != Command::map &&
      command != Command::compare && command != Command::critical && command != Command::modes &&
      command != Command::asymptotes && command != Command::plate &&
      command != Command::params) {
    const bool x = s.params.rho_x != 0;
    throw UsageError(std::string(x ? "--rho-x " : "--rho-z ") +
                     shortest(x ? s.params.rho_x : s.params.rho_z) +
                     ": beams with mass are solved by 'perpgyro sweep', 'map', 'critical', "
                     "'modes', 'asymptotes', 'plate' and 'compare' only so far; '" +
                     command_name(command) + "' solves massless beams (--rho-x and --rho-z 0)");
  }
  s.values = std::move(vm);
  return s;
}

}  // namespace perpgyro::cli
