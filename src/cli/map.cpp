// `perpgyro map`: the branches over a 2-D grid, the Ω grid times the values of one physical
// parameter, as long CSV and optionally as a colour map or contour plot (heatmap.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <type_traits>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "commands.hpp"
#include "csv.hpp"
#include "heatmap.hpp"
#include "options.hpp"
#include "output.hpp"
#include "sweep_loop.hpp"

namespace perpgyro::cli {

namespace {

namespace po = boost::program_options;

constexpr std::size_t max_count = 100000;

const po::options_description& axis_options() {
  static const po::options_description d = [] {
    po::options_description o = option_group("Parameter axis (command line only)");
    o.add_options()("vary", po::value<std::string>()->value_name("NAME"),
                    "the parameter to vary: any physical parameter option's name (H, ax, "
                    "..., L, m, I0, I1, Iz, R, thickness, Ep, nu), or side (a square plate's side, as "
                    "--side); overrides its option")(
        "from", po::value<std::string>()->value_name("N"), "its first value")(
        "to", po::value<std::string>()->value_name("N"), "its last value")(
        "count", po::value<std::string>()->value_name("N")->default_value("32"),
        "number of values, from --from to --to inclusive, in [1, 100000]")(
        "log", po::bool_switch(), "space the values geometrically (--from, --to > 0)")(
        "branch", po::value<std::string>()->value_name("K"),
        "the branch the --plot colour map shows (default 1)")(
        "contours", po::bool_switch(), "--plot draws every branch as contour lines instead")(
        "n-branches", po::value<std::string>()->value_name("N"),
        "the N lowest branches, 1..200 (default: the model's all, six with beams with mass); "
        "more than the massless model's need beams with mass (--rho-x, --rho-z, or --vary "
        "rho-x or rho-z)");
    return o;
  }();
  return d;
}

struct Axis {
  const ParamOption* option = nullptr;
  std::string name, described;  // the option's, or "side" for a square plate's side-y
  std::vector<double> values;
  bool log = false;
  int branch = 1;  // 0: contours
};

std::string get(const po::variables_map& vm, const char* key) {
  return vm[key].as<std::string>();
}

double number(const po::variables_map& vm, const char* key) {
  if (!vm.count(key)) throw UsageError(std::string("--") + key + " is required (see 'perpgyro map --help')");
  const std::string text = get(vm, key);
  double x = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(x))
    throw UsageError(std::string("--") + key + " must be a finite number, got '" + text + "'");
  return x;
}

// The parameter axis, every value checked as a full parameter set (and by `check`) before
// anything is written.
template <class Check>
Axis parse_axis(const Settings& s, int branches, Check&& check) {
  const po::variables_map& vm = s.values;
  std::vector<std::string> names;
  for (const ParamOption& o : param_options()) names.push_back(o.option);
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : "|") + n;
  if (!vm.count("vary")) throw UsageError("--vary is required: one of " + list);
  const std::string name = get(vm, "vary");
  Axis a;
  for (const ParamOption& o : param_options())
    if (name == o.option) a.option = &o;
  if (name == "side") {  // as --side: on a square plate, side-z follows side-y
    if (s.params.base != BaseKind::square_plate)
      throw UsageError("--vary side is the square plate's side (--base square-plate); on a "
                       "rectangular plate vary side-y or side-z");
    a.option = find_parameter("side-y");
  }
  if (!a.option)
    throw UsageError("--vary must be one of " + list + " (or side on a square plate), got '" +
                     name + "'" + suggestion(name, names));
  a.name = name;
  a.described = name == "side" ? std::string("square plate: side [m]") : a.option->described();
  const double from = number(vm, "from"), to = number(vm, "to");
  const long count = parse_integer("count", get(vm, "count"), 1, max_count);
  a.log = vm["log"].as<bool>();
  if (count == 1 && from != to)
    throw UsageError("--count 1 needs --from = --to, got " + shortest(from) + " and " +
                     shortest(to));
  if (a.log && !(from > 0 && to > 0))
    throw UsageError("--log needs --from and --to > 0, got " + shortest(from) + " and " +
                     shortest(to));
  if (static_cast<double>(count) * static_cast<double>(s.grid.size()) > 1e8)
    throw UsageError("--count " + std::to_string(count) + " times " +
                     std::to_string(s.grid.size()) + " Omega points is more than 1e8 points");
  const bool contours = vm["contours"].as<bool>();
  if (vm.count("branch")) {
    if (contours) throw UsageError("--branch and --contours exclude each other");
    a.branch = static_cast<int>(parse_integer("branch", get(vm, "branch"), 1, branches));
  }
  if (contours) a.branch = 0;
  if ((vm.count("branch") || contours) && s.plot.empty())
    throw UsageError(std::string("--") + (contours ? "contours" : "branch") + " needs --plot FILE");
  for (long j = 0; j < count; ++j) {
    const double n = count == 1 ? 1 : static_cast<double>(count - 1),
                 t = static_cast<double>(j) / n;
    double v = j == count - 1 ? to : a.log ? from * std::pow(to / from, t) : from + t * (to - from);
    // 15 significant digits, so that 0.05 + 0.01 is used (and written) as 0.06
    char digits[32];
    std::snprintf(digits, sizeof digits, "%.15g", v);
    v = std::strtod(digits, nullptr);
    Settings probe = s;
    a.option->set(probe.params, v);
    try {
      validate_settings(probe);
      check(probe.params);
    } catch (const UsageError& e) {
      throw UsageError("--vary " + name + " = " + shortest(v) + " (value " + std::to_string(j + 1) +
                       " of " + std::to_string(count) + "): " + e.what());
    }
    a.values.push_back(v);
  }
  return a;
}

// The map of `branches` branches, each value's solver made by make(parameters): the model's
// massless solver (its lowest `shown`, all when 0), or MassiveBranches. `check` refuses a value
// its solver cannot take, before anything is written.
template <class Make, class Check>
int run_model(const Settings& s, const std::string& model_title, int branches, int shown,
              Make&& make, Check&& check) {
  const Axis axis = parse_axis(s, branches, check);
  if (!s.plot.empty()) check_map_style(s.style, branches, axis.branch);
  CommandOutputs out(s.output, s.plot);

  const std::string& name = axis.name;
  const std::size_t points = s.grid.size();
  std::optional<MapPlot> plot;
  if (out.plot) {
    plot.emplace(axis.values.size(), points, branches, axis.branch,
                 MapPlot::Axes{axis.described, axis.log, s.units});
    plot->set_style(s.style);
  }
  // the sweep's long rows, each after the parameter's value
  const std::vector<Family> families = {{"", branches}};
  CsvWriter csv(*out.table, Format::long_, families, {}, {}, name, s.units);
  Report report(families, {"map", "points", "its rows"});
  Progress progress(!s.quiet, points * axis.values.size());  // over every value
  // a square or rectangular plate's thickness, Ep or nu only scale its springs: one plate solve
  // (docs/equations.md §6.6)
  const bool rescale = axis.option->plate_rigidity && is_polygon_plate(s.params.base);
  std::optional<std::pair<Parameters<long double>, BaseSprings<long double>>> plate;
  for (std::size_t j = 0; j < axis.values.size(); ++j) {
    const double v = axis.values[j];
    Parameters<double> p = s.params;
    axis.option->set(p, v);
    std::optional<BaseSprings<long double>> springs;
    if (rescale) {
      const Parameters<long double> pw = detail::cast_parameters<long double>(p);
      if (!plate) plate.emplace(pw, base_springs(pw));
      springs = rescaled_springs(plate->second, plate->first, pw);
    }
    const auto solver = make(p, springs ? &*springs : nullptr);  // once per parameter value
    csv.set_lead(shortest(v));
    report.set_place(name + " = " + shortest(v) + ", ");
    SolverTuple<std::decay_t<decltype(solver)>> sources(solver);
    sources.limit_branches(shown);
    sweep_blocks(s.grid, s.threads, sources, csv, nullptr, &progress,
                 [&](std::size_t i, double gyricity, const RootsView* views) {
                   report.add(gyricity, views, &progress);
                   if (plot) plot->add(j, i, v, gyricity, views[0].roots);
                 });
  }
  progress.clear();
  std::string drawing;
  if (plot) {
    std::string what = axis.branch > 0 ? "branch " + std::to_string(axis.branch)
                                       : std::string("contours of every branch");
    if (axis.branch == 0 && !s.style.branches.empty()) {
      what = "contours of branch" + std::string(s.style.branches.size() > 1 ? "es " : " ");
      for (std::size_t i = 0; i < s.style.branches.size(); ++i)
        what += (i ? ", " : "") + std::to_string(s.style.branches[i]);
    }
    drawing = plot->svg(s.style.title.value_or(model_title + " (" + to_string(s.params.base) +
                                               " base" + plate_outline(s.params) + "): " + what),
                        provenance(s, "map --vary " + name));
  }
  out.commit(drawing);
  return report.finish(points * axis.values.size(), s.quiet);
}

}  // namespace

po::options_description map_options() { return axis_options(); }

int run_map(const Settings& s) {
  const int shown = branch_request(s);
  // beams with mass: a density given, or varied
  const ParamOption* varied =
      s.values.count("vary") ? find_parameter(s.values["vary"].as<std::string>()) : nullptr;
  if (!s.params.massless_beams() || (varied && varied->beam_mass)) {
    check_massive_model(s);
    const Model model = *s.model;
    if (model == Model::parallel && varied && varied->field == &Parameters<double>::rho_z)
      throw UsageError("--vary rho-z: the parallel gyroscope has no Z-beam");
    const int massless = default_massive_branches_of(model);
    const int n = shown > 0 ? shown : massless;
    return run_model(
        s, model_title(s) + ", beams with mass", n, 0,
        [n, model](const Parameters<double>& p, const BaseSprings<long double>*) {
          try {
            return MassiveBranches<double>(p, n, SolverOptions{}, model);
          } catch (const ParameterError& e) {
            throw UsageError(option_message(e));
          }
        },
        [n, massless](const Parameters<double>& p) {
          if (p.massless_beams() && n > massless)
            throw UsageError("massless beams have " + std::to_string(massless) +
                             " branches, --n-branches " + std::to_string(n) +
                             " needs a density > 0");
        });
  }
  return visit_model(*s.model, [&](auto m) {
    using SolverT = ModelSolver<double, decltype(m)::value>;
    using Traits = ModelTraits<decltype(m)::value>;
    check_massless_branches(shown, SolverT::branches, Traits::name);
    return run_model(
        s, Traits::title, shown > 0 ? shown : SolverT::branches, shown,
        [](const Parameters<double>& p, const BaseSprings<long double>* springs) {
          return springs ? SolverT(p, *springs) : SolverT(p);
        },
        [](const Parameters<double>&) {});
  });
}

}  // namespace perpgyro::cli
