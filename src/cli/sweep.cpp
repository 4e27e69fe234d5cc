// `perpgyro sweep` and `perpgyro compare`: one or more models (or bases) over the Omega grid,
// as one CSV and optionally one Campbell diagram.
#include <algorithm>
#include <boost/program_options.hpp>
#include <functional>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/analysis/massive_critical.hpp>
#include <perpgyro/analysis/massive_modes.hpp>
#include <perpgyro/analysis/tip_modes.hpp>
#include <string>
#include <utility>
#include <vector>

#include "campbell.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"
#include "refine.hpp"
#include "svg.hpp"
#include "sweep_loop.hpp"

namespace perpgyro::cli {

namespace {

// What `sweep --orders/--asymptotes/--sensitivity/--whirl` adds: lines and markers on the
// plot, per-point sensitivity columns and per-branch text columns in the CSV.
struct SweepExtras {
  Overlay overlay;
  RowExtras row;
};

std::string base_text(const Settings& s) {
  return std::string(to_string(s.params.base)) + " base" + plate_outline(s.params);
}
std::string length_text(const Settings& s) { return "L = " + shortest(s.params.L) + " m"; }

// Sweeps the grid with every family's solver and writes one table (and plot) whose families
// are the solvers' results in the order given; observe(Omega, views) sees each point. The
// outputs are opened first (output.hpp), the block loop solves, labels and formats
// (sweep_loop.hpp), the plot and the report see every point, and the outputs are committed
// last; before_commit() runs between the two (--crossings writes its report there).
template <class Observe, class Sources, class BeforeCommit = void (*)()>
int run_observed(const Settings& s, const char* command, const std::vector<Family>& families,
                 const std::string& title, const SweepExtras* extras, Observe&& observe,
                 Sources&& sources, BeforeCommit&& before_commit = [] {}) {
  check_style(s.style, families);       // before any output is opened
  CommandOutputs out(s.output, s.plot);  // an unwritable path is bad input, reported at once
  const std::size_t points = s.grid.size();
  CsvWriter csv(*out.table, s.format, families,
                extras ? extras->row.columns : std::vector<std::string>{},
                extras && extras->row.label ? extras->row.labels : std::vector<std::string>{}, "",
                s.units);
  std::optional<CampbellPlot> plot;
  if (out.plot) plot.emplace(points, families);
  if (plot) plot->set_units(s.units);
  if (plot && extras) plot->set_overlay(extras->overlay);
  if (plot) plot->set_style(s.style);
  Progress progress(!s.quiet, points);
  Report report(families);
  sweep_blocks(s.grid, s.threads, sources, csv, extras ? &extras->row : nullptr, &progress,
               [&](std::size_t, double gyricity, const RootsView* views) {
                 if (plot) plot->add(gyricity, views);
                 report.add(gyricity, views, &progress);
                 observe(gyricity, views);
               });
  progress.clear();
  before_commit();
  out.commit(plot ? plot->svg(title, provenance(s, command)) : std::string());
  return report.finish(points, s.quiet);
}

template <class... Solvers>
int run_families(const Settings& s, const char* command, const std::vector<Family>& families,
                 const std::string& title, const SweepExtras* extras, const Solvers&... solvers) {
  return run_observed(s, command, families, title, extras, [](double, const RootsView*) {},
                      SolverTuple<Solvers...>(solvers...));
}

// compare --bases a,b,c: the perpendicular gyroscope on each base (the paper's figure 7), each
// base's solver made by make(parameters) (with beams with mass: MassiveBranches). An item may
// change parameters for its base alone: square-plate:side=3.14159:L=0.1.
template <class SolverT, class Make>
int compare_bases(const Settings& s, const std::string& list, int branches, Make&& make,
                  const std::string& what) {
  if (!s.values["base"].defaulted())
    throw UsageError("--bases replaces --base; give one of them");
  if (list.find(',') == std::string::npos)
    throw UsageError("--bases needs at least two bases, got '" + list + "'");
  std::vector<Family> families;
  std::vector<SolverT> solvers;
  std::string names;
  for (const std::string& item : split_list(list)) {
    const std::vector<std::string> parts = split_list(item, ':');
    const std::optional<BaseKind> base = parse_base(parts.front());
    if (!base)
      throw UsageError("--bases must be a comma-separated list of clamped, log-plate, "
                       "circular-plate, square-plate, rectangular-plate (each optionally "
                       "followed by :option=value), got '" + item + "'");
    for (const Family& f : families)
      if (f.name == item) throw UsageError("--bases names '" + item + "' twice");
    Parameters<double> p = s.params;
    p.base = *base;
    std::string changed;  // the item's own values, for its label (the sides are in the outline)
    for (std::size_t i = 1; i < parts.size(); ++i) {
      const std::size_t eq = parts[i].find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError("--bases: '" + item + "': each change must be option=value, got '" +
                         parts[i] + "'");
      const std::string option = parts[i].substr(0, eq);
      try {
        assign_parameter(p, option, parts[i].substr(eq + 1));
      } catch (const UsageError& e) {
        throw UsageError("--bases: in '" + item + "': " + e.what());
      }
      if (option.rfind("side", 0) != 0)
        changed += (changed.empty() ? " [" : ", ") + option + " " + parts[i].substr(eq + 1);
    }
    if (!changed.empty()) changed += "]";
    try {
      check_parameters(p);
      solvers.push_back(make(p));
    } catch (const ParameterError& e) {
      throw UsageError("--bases: on the " + item + " base: " + option_message(e));
    }
    families.push_back(
        {item, branches, families.size() % 2 == 1, parts.front() + plate_outline(p) + changed});
    names += (names.empty() ? "" : ", ") + families.back().label;
  }
  return run_observed(s, "compare", families, what + " on " + names + ", " + length_text(s),
                      nullptr, [](double, const RootsView*) {}, SolverList<SolverT>(solvers));
}

int run_compare_bases(const Settings& s, const std::string& list) {
  if (s.params.massless_beams())
    return compare_bases<Solver<double>>(
        s, list, Solver<double>::branches, [](const Parameters<double>& p) { return Solver<double>(p); },
        "Perpendicular gyroscope");
  return compare_bases<MassiveBranches<double>>(
      s, list, default_massive_branches,
      [](const Parameters<double>& p) {
        return MassiveBranches<double>(p, default_massive_branches);
      },
      "Perpendicular gyroscope, beams of " + shortest(s.params.rho_x) + " and " +
          shortest(s.params.rho_z) + " kg/m³,");
}

namespace po = boost::program_options;

po::options_description campbell_options() {
  po::options_description o = option_group("Campbell analysis");
  o.add_options()("orders", po::value<std::string>()->value_name("K1,K2,..."),
                  "with --plot: draw the excitation lines omega = k Omega (each k > 0) and mark "
                  "their exact crossings with the branches")(
      "asymptotes", po::bool_switch(),
      "with --plot: draw the high-spin asymptotes of the branches as dotted lines")(
      "sensitivity", po::value<std::string>()->value_name("P1,P2,..."),
      ("extra CSV columns d omega_k / d P for each P of " + sensitivity_names() +
       " (Omega: the branch slope), in rad/s per unit of P as its option states it (per degree "
       "for junction-angle); with beams with mass also rho-x and rho-z; --model parallel has "
       "no L, junction-angle, az, Ez, Gz, rho-z (no Z-beam); wide: domega_<k>_d<P> after "
       "status, long: domega_d<P>; nan where a root is multiple or unusable")
          .c_str())(
      "whirl", po::bool_switch(),
      "extra CSV columns: the whirl of each branch's tip orbit relative to the spin, "
      "forward|backward|linear, or undetermined where the root or its mode is not ok "
      "(wide: whirl_<k> after the other columns, long: whirl)");
  return o;
}

// A branch's whirl label, or "undetermined" when its root is anything but ok or its mode has a
// close neighbour: a flagged root or a nearly repeated one has no trustworthy orbit.
template <class ModeT>
const char* whirl_label(const ModeT& m) {
  const bool trusted =
      m.status == Status::ok && !(m.separation < ModeShapes<double>::close_threshold);
  return to_string(trusted ? m.whirl : Whirl::undetermined);
}

template <int N>
std::function<void(double, const RootsView&, const char**)> tip_whirl_labels(TipModes<double, N> m) {
  const auto shapes = std::make_shared<const TipModes<double, N>>(std::move(m));
  return [shapes](double gyricity, const RootsView& v, const char** out) {
    for (int k = 0; k < v.branches; ++k)
      out[k] = whirl_label(shapes->mode(v.roots[k].omega, gyricity, k + 1, v.roots[k].status));
  };
}

// The perpendicular model's whirl from the null vector of Q, as `perpgyro modes` computes it
// (at the right angle; at others from the tip pencil, as for the tip-level models).
std::function<void(double, const RootsView&, const char**)> whirl_labels(const Solver<double>& s) {
  if (!right_angle(s.parameters())) return tip_whirl_labels(tip_modes(s));  // no beam fields
  const auto shapes = std::make_shared<const ModeShapes<double>>(s);  // the solver's springs
  return [shapes](double gyricity, const RootsView& v, const char** out) {
    for (int k = 0; k < v.branches; ++k)
      out[k] = whirl_label(shapes->mode(v.roots[k].omega, gyricity, k + 1, v.roots[k].status));
  };
}

template <Model M>
std::function<void(double, const RootsView&, const char**)> whirl_labels(
    const ModelSolver<double, M>& s) {
  return tip_whirl_labels(tip_modes(s));
}

template <class SolverT>
SweepExtras sweep_extras(const Settings& s, const SolverT& solver) {
  constexpr int N = SolverT::branches;
  SweepExtras x;
  const po::variables_map& vm = s.values;
  if (vm.count("orders")) add_orders(x.overlay, solver, s.grid, parse_orders(vm["orders"].as<std::string>()));
  if (vm["asymptotes"].as<bool>()) add_asymptotes(x.overlay, solver, s.grid);
  if (vm.count("sensitivity")) {
    const std::vector<Sensitivity> list = parse_sensitivities(
        vm["sensitivity"].as<std::string>(), false, s.model.value_or(Model::perpendicular));
    for (Sensitivity p : list) x.row.columns.push_back(sensitivity_name(p));
    const auto sens = std::make_shared<const SensitivitySolver<SolverT>>(solver);
    x.row.compute = [sens, list](double gyricity, const RootsView& v, std::vector<double>& out) {
      Spectrum<double, N> sp;  // the view's roots are a whole spectrum's (--n-branches shows fewer)
      sp.gyricity = gyricity;
      sp.status = v.status;
      for (int k = 0; k < N; ++k) sp.roots[k] = v.roots[k];
      const auto d = sens->at(sp);
      out.resize(static_cast<std::size_t>(v.branches) * list.size());
      for (int k = 0; k < v.branches; ++k)
        for (std::size_t p = 0; p < list.size(); ++p)
          out[k * list.size() + p] = usable(d[k].status) ? d[k][list[p]]
                                                          : std::numeric_limits<double>::quiet_NaN();
    };
  }
  if (vm["whirl"].as<bool>()) {
    x.row.labels = {"whirl"};
    x.row.label = whirl_labels(solver);
  }
  return x;
}

// One model's sweep, with --orders/--asymptotes/--sensitivity and --refine's report after it;
// its `shown` lowest branches (--n-branches), all when 0.
template <class SolverT>
int sweep_model(const Settings& s, const std::string& title, const SolverT& solver, int shown) {
  Refiner<SolverT> refine(s, SolverT::branches);  // opens --crossings FILE at once
  const SweepExtras x = sweep_extras(s, solver);
  const std::vector<Family> families = {{"", shown > 0 ? shown : SolverT::branches}};
  if (!refine.active()) {
    SolverTuple<SolverT> sources(solver);
    sources.limit_branches(shown);
    return run_observed(s, "sweep", families, title, &x, [](double, const RootsView*) {},
                        sources);
  }
  // the report is written before, and renamed into place after, the table and the plot
  const int code = run_observed(s, "sweep", families, title, &x,
                                [&](double, const RootsView* v) { refine.add(v); },
                                SolverTuple<SolverT>(solver), [&] { refine.finish(solver); });
  refine.commit();
  return code;
}

}  // namespace

po::options_description sweep_options() {
  po::options_description extra = option_group("Branches");
  extra.add_options()("n-branches", po::value<std::string>()->value_name("N"),
                      "how many of the lowest branches to compute and write, 1..200 (default: "
                      "all six, five for --model parallel); more than that needs beams with mass "
                      "(--rho-x, --rho-z), whose every branch is certified by the "
                      "Wittrick-Williams count");
  extra.add(campbell_options());
  extra.add(refine_options());
  return extra;
}

po::options_description compare_options() {
  po::options_description extra = option_group("Several bases");
  extra.add_options()("bases", po::value<std::string>()->value_name("LIST"),
                      "instead of the two models on --base: the perpendicular gyroscope on each "
                      "base of the comma-separated LIST (e.g. circular-plate,square-plate), "
                      "columns prefixed by the item; an item may change parameters for its "
                      "base alone, as square-plate:side=3.14159:L=0.1");
  return extra;
}

namespace {

// The first of `options` given: a value, or a switch turned on; null when none is.
const char* first_given(const po::variables_map& vm, std::initializer_list<const char*> options) {
  for (const char* o : options) {
    if (!vm.count(o)) continue;
    const bool* on = boost::any_cast<bool>(&vm[o].value());
    if (!on || *on) return o;
  }
  return nullptr;
}

// Beams with mass (--rho-x, --rho-z): the N lowest branches of the perpendicular or the parallel
// gyroscope (§26.11), each certified by the Wittrick–Williams count (MassiveBranches). --orders
// marks the crossings of docs/equations.md §26.7, --asymptotes draws those of §26.10,
// --sensitivity and --refine take the slopes of §26.12.
int sweep_massive(const Settings& s, int branches) {
  check_massive_model(s);
  Refiner<MassiveBranches<double>> refine(s, branches);  // opens --crossings FILE at once
  std::optional<MassiveBranches<double>> solver;
  try {
    solver.emplace(s.params, branches, SolverOptions{}, *s.model);
  } catch (const ParameterError& e) {
    throw UsageError(option_message(e));
  }
  SweepExtras extras;
  const MassiveSolver<double>& massive = solver->solver();
  if (s.values.count("orders"))
    add_order_lines(extras.overlay, s.grid, parse_orders(s.values["orders"].as<std::string>()),
                    [&](double k) { return massive_critical_speeds(massive, k, branches).crossings; });
  if (s.values["asymptotes"].as<bool>())
    add_asymptotes(extras.overlay, massive_asymptotes(massive, branches), s.grid);
  if (s.values.count("sensitivity")) {  // docs/equations.md §26.12
    const std::vector<Sensitivity> list =
        parse_sensitivities(s.values["sensitivity"].as<std::string>(), true, *s.model);
    for (Sensitivity p : list) extras.row.columns.push_back(sensitivity_name(p));
    const MassiveSolver<double>* m = &massive;
    extras.row.compute = [m, list](double gyricity, const RootsView& v, std::vector<double>& out) {
      out.resize(static_cast<std::size_t>(v.branches) * list.size());
      for (int k = 0; k < v.branches; ++k) {
        const Root<double>& r = v.roots[k];
        const RootSensitivity<double> d =
            massive_sensitivity(*m, r.omega, gyricity, r.status, r.multiplicity);
        for (std::size_t p = 0; p < list.size(); ++p)
          out[k * list.size() + p] =
              usable(d.status) ? d[list[p]] : std::numeric_limits<double>::quiet_NaN();
      }
    };
  }
  if (s.values["whirl"].as<bool>()) {  // the tip pencil's null vector (docs/equations.md §26.8)
    extras.row.labels = {"whirl"};
    const MassiveSolver<double>* m = &solver->solver();
    const bool parallel = *s.model == Model::parallel;  // its tip: the X-beam's top (§26.11)
    extras.row.label = [m, parallel](double gyricity, const RootsView& v, const char** out) {
      for (int k = 0; k < v.branches; ++k) {
        const Root<double>& r = v.roots[k];
        out[k] = parallel
                     ? whirl_label(massive_parallel_tip_mode(*m, r.omega, gyricity, k + 1, r.status))
                     : whirl_label(massive_tip_mode(*m, r.omega, gyricity, k + 1, r.status));
      }
    };
  }
  const std::string title =
      model_title(s) + ", " +
      (*s.model == Model::parallel ? "a beam of " + shortest(s.params.rho_x)
                                   : "beams of " + shortest(s.params.rho_x) + " and " +
                                         shortest(s.params.rho_z)) +
      " kg/m³, " + base_text(s) +
      (*s.model == Model::parallel ? std::string() : ", " + length_text(s));  // no Z-beam
  if (!refine.active())
    return run_observed(s, "sweep", {{"", branches}}, title, &extras,
                        [](double, const RootsView*) {},
                        SolverTuple<MassiveBranches<double>>(*solver));
  // the minima located with roots to 1e-15: the slopes come from their null vectors, which
  // near a narrow avoided crossing move by the root's error over the gap (§26.12)
  SolverOptions fine;
  fine.rel_tol = 1e-15;
  const MassiveBranches<double> locate(s.params, branches, fine, *s.model);
  const int code = run_observed(s, "sweep", {{"", branches}}, title, &extras,
                                [&](double, const RootsView* v) { refine.add(v); },
                                SolverTuple<MassiveBranches<double>>(*solver),
                                [&] { refine.finish(locate); });
  refine.commit();
  return code;
}

}  // namespace

int run_sweep(const Settings& s) {
  // the plot-only options, and every list, checked before anything is computed or written
  if (s.plot.empty() && (s.values.count("orders") || s.values["asymptotes"].as<bool>()))
    throw UsageError(std::string(s.values.count("orders") ? "--orders" : "--asymptotes") +
                     " draws on the Campbell diagram and needs --plot FILE");
  if (s.values.count("orders")) parse_orders(s.values["orders"].as<std::string>());
  if (s.values.count("sensitivity")) {
    parse_sensitivities(s.values["sensitivity"].as<std::string>(), !s.params.massless_beams(),
                        s.model.value_or(Model::perpendicular));
    if (is_polygon_plate(s.params.base))
      throw UsageError("--sensitivity is available on the clamped, log-plate and circular-plate "
                       "bases, not on " + std::string(to_string(s.params.base)));
  }
  const int shown = branch_request(s);
  if (!s.params.massless_beams())
    return sweep_massive(s, shown > 0 ? shown : default_massive_branches_of(*s.model));
  return with_solver(s, [&](const auto& solver) {
    using SolverT = std::decay_t<decltype(solver)>;
    using Traits = typename SolverT::traits;
    check_massless_branches(shown, SolverT::branches, Traits::name);
    if (shown > 0 && shown < SolverT::branches)
      if (const char* o = first_given(s.values, {"orders", "crossings", "asymptotes", "refine"}))
        throw UsageError(std::string("--") + o + " needs every branch; leave out --n-branches");
    // the L of a model without a Z-beam is not part of its title
    const std::string where =
        base_text(s) + (Traits::has_z_beam ? ", " + length_text(s) : std::string());
    return sweep_model(s, std::string(Traits::title) + ", " + where, solver, shown);
  });
}

int run_compare(const Settings& s) {
  if (s.values.count("bases")) return run_compare_bases(s, s.values["bases"].as<std::string>());
  if (!s.params.massless_beams()) {
    // docs/equations.md §26.11: the parallel gyroscope has no Z-beam, so no Z-beam density
    Parameters<double> x_beam = s.params;
    x_beam.rho_z = 0;
    std::optional<MassiveBranches<double>> perpendicular, parallel;
    try {
      perpendicular.emplace(s.params, default_massive_branches, SolverOptions{},
                            Model::perpendicular);
      parallel.emplace(x_beam, default_massive_branches_of(Model::parallel), SolverOptions{},
                       Model::parallel);
    } catch (const ParameterError& e) {
      throw UsageError(option_message(e));
    }
    const std::vector<Family> families = {
        {"perpendicular", perpendicular->branches(), true},
        {"parallel", parallel->branches(), false}};
    const std::string title = "Perpendicular (dashed, " + length_text(s) +
                              ") and parallel (solid) gyroscopes, beams of " +
                              shortest(s.params.rho_x) + " and " + shortest(s.params.rho_z) +
                              " kg/m³, " + base_text(s);
    return run_families(s, "compare", families, title, nullptr, *perpendicular, *parallel);
  }
  const std::vector<Family> families = {{"perpendicular", Solver<double>::branches, true},
                                        {"parallel", ParallelSolver<double>::branches, false}};
  const std::string title = "Perpendicular (dashed, " + length_text(s) +
                            ") and parallel (solid) gyroscopes, " + base_text(s);
  return run_families(s, "compare", families, title, nullptr, Solver<double>(s.params),
                      ParallelSolver<double>(s.params));
}

}  // namespace perpgyro::cli
