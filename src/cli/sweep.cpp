#include <unistd.h>

#include <algorithm>
#include <boost/program_options/value_semantic.hpp>
#include <limits>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <boost/program_options.hpp>
#include <perpgyro/ex_ctbc.hpp>
#include <perpgyro/parallel.hpp>
#include <perpgyro/tip_modes.hpp>
#include <perpgyro/version.hpp>
#include <tuple>
#include <utility>
#include <vector>

#include <functional>
#include <memory>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "campbell.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"
#include "refine.hpp"
#include "svg.hpp"

namespace perpgyro::cli {

namespace {

using Clock = std::chrono::steady_clock;

// A progress bar on stderr, only when stderr is a terminal and the sweep takes more than a
// second: short runs and redirected output stay clean.
class Progress {
 public:
  Progress(bool enabled, std::size_t total)
      : enabled_(enabled && ::isatty(STDERR_FILENO)), total_(total), start_(Clock::now()) {}

  void advance(std::size_t n) {
    done_ += n;
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(100))
      return;
    last_ = now;
    const int width = 40, filled = static_cast<int>(width * done_ / total_);
    std::fprintf(stderr, "\r[%s%s] %3d%% of %zu points", std::string(filled, '#').c_str(),
                 std::string(width - filled, '.').c_str(), static_cast<int>(100 * done_ / total_),
                 total_);
    shown_ = true;
  }

  void clear() {
    if (shown_) std::fputs("\r\033[K", stderr);
    shown_ = false;
  }

 private:
  bool enabled_;
  std::size_t total_, done_ = 0;
  Clock::time_point start_, last_;
  bool shown_ = false;
};

// Points whose values are unusable are reported on stderr (the first few, as they come) and
// make the exit status 3; flagged but usable points only get a note.
class Report {
 public:
  static constexpr std::size_t max_lines = 5;

  explicit Report(const std::vector<Family>& families) : families_(families) {}

  void add(double gyricity, const RootsView* views, Progress& progress) {
    std::string bad;
    bool flagged = false;
    for (std::size_t f = 0; f < families_.size(); ++f) {
      if (usable(views[f].status)) {
        flagged |= views[f].status != Status::ok;
        continue;
      }
      if (!bad.empty()) bad += ", ";
      if (families_.size() > 1) bad += families_[f].name + " ";
      bad += to_string(views[f].status);
    }
    if (bad.empty()) {
      flagged_ += flagged;
      return;
    }
    if (++failed_ > max_lines) return;
    progress.clear();
    std::cerr << "error: Omega = " << shortest(gyricity) << " rad/s: " << bad
              << " (written, with that status, to its row)\n";
  }

  int finish(std::size_t points, bool quiet) const {
    if (failed_ > max_lines)
      std::cerr << "error: ... and " << failed_ - max_lines << " more such points\n";
    if (failed_ > 0)
      std::cerr << "error: sweep incomplete: " << failed_ << " of " << points
                << " Omega points have no usable values\n";
    if (flagged_ > 0 && !quiet)
      std::cerr << "note: " << flagged_ << " Omega points carry a multiple or ill_conditioned "
                << "status; their values are usable\n";
    return failed_ > 0 ? exit_incomplete : exit_ok;
  }

 private:
  const std::vector<Family>& families_;
  std::size_t failed_ = 0, flagged_ = 0;
};

// What `sweep --orders/--asymptotes/--sensitivity/--whirl` adds: lines and markers on the
// plot, per-point sensitivity columns and per-branch text columns in the CSV.
struct SweepExtras {
  Overlay overlay;
  std::vector<std::string> columns;  // sensitivity names, in CSV order
  std::function<void(double, const RootsView&, std::vector<double>&)> compute;
  std::vector<std::string> labels;   // text column names (whirl)
  // writes labels.size() texts per branch, branch-major; const and thread-safe
  std::function<void(double, const RootsView&, const char**)> label;
};

std::string base_text(const Settings& s) { return std::string(to_string(s.params.base)) + " base"; }
std::string length_text(const Settings& s) { return "L = " + shortest(s.params.L) + " m"; }

// The views of every family's spectrum at one point of a block (compare: up to three models,
// or the five bases).
constexpr std::size_t max_families = 8;
struct Views {
  std::array<RootsView, max_families> v{};
  const RootsView* data() const { return v.data(); }
  const RootsView& operator[](std::size_t f) const { return v[f]; }
};

// The families' solvers as the block loop sees them: solvers of different types, fixed at
// compile time (a tuple), ...
template <class... Solvers>
class SolverTuple {
 public:
  static_assert(sizeof...(Solvers) >= 1 && sizeof...(Solvers) <= max_families);
  explicit SolverTuple(const Solvers&... solvers) : solvers_(solvers...) {}
  std::size_t size() const { return sizeof...(Solvers); }
  void resize(std::size_t block) {
    std::apply([&](auto&... b) { (b.resize(block), ...); }, buffers_);
  }
  void solve(const Grid<double>& grid, std::size_t first, std::size_t count, int threads) {
    solve_each(grid, first, count, threads, std::index_sequence_for<Solvers...>{});
  }
  Views at(std::size_t i) const {
    Views out;
    std::size_t f = 0;
    std::apply([&](const auto&... b) { ((out.v[f++] = view(b[i])), ...); }, buffers_);
    return out;
  }

 private:
  template <std::size_t... I>
  void solve_each(const Grid<double>& grid, std::size_t first, std::size_t count, int threads,
                  std::index_sequence<I...>) {
    (solve_range(std::get<I>(solvers_), grid, first, count, std::get<I>(buffers_).data(),
                 threads),
     ...);
  }
  std::tuple<const Solvers&...> solvers_;
  std::tuple<std::vector<typename Solvers::spectrum_type>...> buffers_;
};

// ... or solvers of one type, as many as given at run time (a list: compare --bases).
template <class SolverT>
class SolverList {
 public:
  explicit SolverList(const std::vector<SolverT>& solvers) : solvers_(solvers) {
    if (solvers.empty() || solvers.size() > max_families)
      throw UsageError("between 1 and " + std::to_string(max_families) + " families, got " +
                       std::to_string(solvers.size()));
  }
  std::size_t size() const { return solvers_.size(); }
  void resize(std::size_t block) {
    buffers_.assign(solvers_.size(), std::vector<typename SolverT::spectrum_type>(block));
  }
  void solve(const Grid<double>& grid, std::size_t first, std::size_t count, int threads) {
    for (std::size_t f = 0; f < solvers_.size(); ++f)
      solve_range(solvers_[f], grid, first, count, buffers_[f].data(), threads);
  }
  Views at(std::size_t i) const {
    Views out;
    for (std::size_t f = 0; f < buffers_.size(); ++f) out.v[f] = view(buffers_[f][i]);
    return out;
  }

 private:
  const std::vector<SolverT>& solvers_;
  std::vector<std::vector<typename SolverT::spectrum_type>> buffers_;
};

// Sweeps the grid with every family's solver, block by block, and writes one table (and plot)
// whose families are the solvers' results in the order given; observe(Ω, views) sees each point.
template <class Observe, class Sources>
int run_observed(const Settings& s, const char* command, const std::vector<Family>& families,
                 const std::string& title, const SweepExtras* extras, Observe&& observe,
                 Sources&& sources) {
  if (!s.plot.empty() && s.plot == s.output)
    throw UsageError("--plot and --output name the same file '" + s.plot + "'");

  // Open every output before computing: an unwritable path is bad input, reported at once.
  OutputFile csv_file(s.output, "--output");
  std::optional<OutputFile> svg_file;
  if (!s.plot.empty()) svg_file.emplace(s.plot, "--plot");

  const std::size_t points = s.grid.size(), block = std::min<std::size_t>(4096, points);
  CsvWriter csv(csv_file, s.format, families,
                extras ? extras->columns : std::vector<std::string>{},
                extras && extras->label ? extras->labels : std::vector<std::string>{});
  std::optional<CampbellPlot> plot;
  if (svg_file) plot.emplace(points, families);
  if (plot && extras) plot->set_overlay(extras->overlay);
  const bool with_values = extras && extras->compute;
  const bool with_labels = extras && extras->label;
  const std::size_t label_width =
      with_labels ? extras->labels.size() * static_cast<std::size_t>(families.front().branches) : 0;
  std::vector<double> extra_values;
  std::vector<const char*> labels;
  Progress progress(!s.quiet, points);
  Report report(families);
#if defined(_OPENMP)
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
#else
  const int threads = 1;
#endif
  std::vector<std::string> chunks;
  sources.resize(block);
  for (std::size_t first = 0; first < points; first += block) {
    const std::size_t count = std::min(block, points - first);
    sources.solve(s.grid, first, count, s.threads);
    if (with_labels) {  // a mode per branch and point: worth the threads
      labels.resize(count * label_width);
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads) if (threads > 1 && count > 64)
#endif
      for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(count); ++i)
        extras->label(s.grid.at(first + static_cast<std::size_t>(i)),
                      sources.at(static_cast<std::size_t>(i))[0],
                      labels.data() + static_cast<std::size_t>(i) * label_width);
    }
    auto labels_at = [&](std::size_t i) {
      return with_labels ? labels.data() + i * label_width : nullptr;
    };
    if (with_values) {  // sensitivity columns: computed and formatted point by point
      for (std::size_t i = 0; i < count; ++i) {
        const double gyricity = s.grid.at(first + i);
        const Views views = sources.at(i);
        extras->compute(gyricity, views[0], extra_values);
        csv.add(gyricity, views.data(), extra_values.data(), labels_at(i));
      }
    } else {
      // Formatting the numbers costs about half as much as solving: the threads format
      // consecutive parts of the block into their own strings, written in order.
      const int parts = std::max(1, std::min<int>(threads, static_cast<int>(count / 256)));
      chunks.resize(static_cast<std::size_t>(parts));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static, 1) num_threads(parts) if (parts > 1)
#endif
      for (int part = 0; part < parts; ++part) {
        // a local string, moved in and out (keeping its capacity): appending to neighbouring
        // elements of `chunks` would share their cache line and halve the speed on 2 threads
        std::string out = std::move(chunks[static_cast<std::size_t>(part)]);
        out.clear();
        for (std::size_t i = count * part / parts; i < count * (part + 1) / parts; ++i)
          csv.format(out, s.grid.at(first + i), sources.at(i).data(), nullptr, labels_at(i));
        chunks[static_cast<std::size_t>(part)] = std::move(out);
      }
      for (const std::string& c : chunks) csv.write(c);
    }
    for (std::size_t i = 0; i < count; ++i) {
      const double gyricity = s.grid.at(first + i);
      const Views views = sources.at(i);
      if (plot) plot->add(gyricity, views.data());
      report.add(gyricity, views.data(), progress);
      observe(gyricity, views.data());
    }
    csv.flush();
    progress.advance(count);
  }
  progress.clear();

  if (svg_file) {
    svg_file->write(plot->svg(title, "perpgyro " + std::string(version) + " " + command +
                                         ", parameters:\n" + to_ini(s)));
    svg_file->commit();
  }
  csv_file.commit();
  return report.finish(points, s.quiet);
}

template <class... Solvers>
int run_families(const Settings& s, const char* command, const std::vector<Family>& families,
                 const std::string& title, const SweepExtras* extras, const Solvers&... solvers) {
  return run_observed(s, command, families, title, extras, [](double, const RootsView*) {},
                      SolverTuple<Solvers...>(solvers...));
}

// compare --bases a,b,c: the perpendicular gyroscope on each base (the paper's figure 7).
int run_compare_bases(const Settings& s, const std::string& list) {
  if (!s.values["base"].defaulted())
    throw UsageError("--bases replaces --base; give one of them");
  if (list.find(',') == std::string::npos)
    throw UsageError("--bases needs at least two bases, got '" + list + "'");
  std::vector<Family> families;
  std::vector<Solver<double>> solvers;
  std::string names;
  for (std::size_t at = 0; at <= list.size();) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, comma - at);
    const std::optional<BaseKind> base = parse_base(name);
    if (!base)
      throw UsageError("--bases must be a comma-separated list of clamped, log-plate, "
                       "circular-plate, square-plate, rectangular-plate; got '" + name + "'");
    for (const Family& f : families)
      if (f.name == name) throw UsageError("--bases names '" + name + "' twice");
    Parameters<double> p = s.params;
    p.base = *base;
    try {
      solvers.emplace_back(p);
    } catch (const ParameterError& e) {
      throw UsageError("--bases: on the " + name + " base: " + e.what());
    }
    families.push_back({name, Solver<double>::branches, families.size() % 2 == 1});
    names += (names.empty() ? "" : ", ") + name;
    at = comma + 1;
  }
  return run_observed(s, "compare", families,
                      "Perpendicular gyroscope on " + names + ", " + length_text(s), nullptr,
                      [](double, const RootsView*) {}, SolverList<Solver<double>>(solvers));
}

namespace po = boost::program_options;

po::options_description campbell_options() {
  po::options_description o("Campbell analysis", 100);
  o.add_options()("orders", po::value<std::string>()->value_name("K1,K2,..."),
                  "with --plot: draw the excitation lines omega = k Omega (each k > 0) and mark "
                  "their exact crossings with the branches")(
      "asymptotes", po::bool_switch(),
      "with --plot: draw the high-spin asymptotes of the branches as dotted lines")(
      "sensitivity", po::value<std::string>()->value_name("P1,P2,..."),
      ("extra CSV columns d omega_k / d P for each P of " + sensitivity_names() +
       " (Omega: the branch slope); wide: domega_<k>_d<P> after status, long: domega_d<P>; "
       "nan where a root is multiple or unusable")
          .c_str())(
      "whirl", po::bool_switch(),
      "extra CSV columns: the whirl of each branch's tip orbit relative to the spin, "
      "forward|backward|linear, or undetermined where the root or its mode is not ok "
      "(wide: whirl_<k> after the other columns, long: whirl)");
  return o;
}

// A branch's whirl label, or "undetermined" when its mode is anything but ok: a flagged root
// or a nearly repeated one has no trustworthy orbit.
template <class ModeT>
const char* whirl_label(const ModeT& m) {
  return m.status == Status::ok ? to_string(m.whirl) : to_string(Whirl::undetermined);
}

// The perpendicular model's whirl from the null vector of Q, as `perpgyro modes` computes it.
std::function<void(double, const RootsView&, const char**)> whirl_labels(const Solver<double>& s) {
  const auto shapes = std::make_shared<const ModeShapes<double>>(s.parameters());
  return [shapes](double gyricity, const RootsView& v, const char** out) {
    for (int k = 0; k < v.branches; ++k)
      out[k] = whirl_label(shapes->mode(v.roots[k].omega, gyricity, k + 1, v.roots[k].status));
  };
}

template <int N>
std::function<void(double, const RootsView&, const char**)> tip_whirl_labels(TipModes<double, N> m) {
  const auto shapes = std::make_shared<const TipModes<double, N>>(std::move(m));
  return [shapes](double gyricity, const RootsView& v, const char** out) {
    for (int k = 0; k < v.branches; ++k)
      out[k] = whirl_label(shapes->mode(v.roots[k].omega, gyricity, k + 1, v.roots[k].status));
  };
}

std::function<void(double, const RootsView&, const char**)> whirl_labels(
    const ExCtbcSolver<double>& s) {
  return tip_whirl_labels(ex_ctbc_tip_modes(s.parameters()));
}

std::function<void(double, const RootsView&, const char**)> whirl_labels(
    const ParallelSolver<double>& s) {
  return tip_whirl_labels(parallel_tip_modes(s.parameters()));
}

template <class SolverT>
SweepExtras sweep_extras(const Settings& s, const SolverT& solver) {
  constexpr int N = SolverT::branches;
  SweepExtras x;
  const po::variables_map& vm = s.values;
  if (vm.count("orders")) add_orders(x.overlay, solver, s.grid, parse_orders(vm["orders"].as<std::string>()));
  if (vm["asymptotes"].as<bool>()) add_asymptotes(x.overlay, solver, s.grid);
  if (vm.count("sensitivity")) {
    const std::vector<Sensitivity> list = parse_sensitivities(vm["sensitivity"].as<std::string>());
    for (Sensitivity p : list) x.columns.push_back(to_string(p));
    const auto sens = std::make_shared<const SensitivitySolver<SolverT>>(solver);
    x.compute = [sens, list](double gyricity, const RootsView& v, std::vector<double>& out) {
      Spectrum<double, N> sp;
      sp.gyricity = gyricity;
      sp.status = v.status;
      for (int k = 0; k < N; ++k) sp.roots[k] = v.roots[k];
      const auto d = sens->at(sp);
      out.resize(N * list.size());
      for (int k = 0; k < N; ++k)
        for (std::size_t p = 0; p < list.size(); ++p)
          out[k * list.size() + p] = usable(d[k].status) ? d[k][list[p]]
                                                          : std::numeric_limits<double>::quiet_NaN();
    };
  }
  if (vm["whirl"].as<bool>()) {
    x.labels = {"whirl"};
    x.label = whirl_labels(solver);
  }
  return x;
}

// One model's sweep, with --orders/--asymptotes/--sensitivity and --refine's report after it.
template <class SolverT>
int sweep_model(const Settings& s, const std::string& title, const SolverT& solver) {
  Refiner<SolverT> refine(s);  // opens --crossings FILE before anything is computed
  const SweepExtras x = sweep_extras(s, solver);
  const std::vector<Family> families = {{"", SolverT::branches}};
  if (!refine.active()) return run_families(s, "sweep", families, title, &x, solver);
  const int code = run_observed(s, "sweep", families, title, &x,
                                [&](double, const RootsView* v) { refine.add(v); },
                                SolverTuple<SolverT>(solver));
  refine.finish(solver);
  return code;
}

}  // namespace

po::options_description sweep_options() {
  po::options_description extra = campbell_options();
  extra.add(refine_options());
  return extra;
}

po::options_description compare_options() {
  po::options_description extra("Several bases", 100);
  extra.add_options()("bases", po::value<std::string>()->value_name("LIST"),
                      "instead of the two models on --base: the perpendicular gyroscope on each "
                      "base of the comma-separated LIST (e.g. circular-plate,square-plate), "
                      "columns prefixed by the base");
  return extra;
}

int run_sweep(const Settings& s) {
  // the plot-only options, and every list, checked before anything is computed or written
  if (s.plot.empty() && (s.values.count("orders") || s.values["asymptotes"].as<bool>()))
    throw UsageError(std::string(s.values.count("orders") ? "--orders" : "--asymptotes") +
                     " draws on the Campbell diagram and needs --plot FILE");
  if (s.values.count("orders")) parse_orders(s.values["orders"].as<std::string>());
  if (s.values.count("sensitivity")) {
    parse_sensitivities(s.values["sensitivity"].as<std::string>());
    if (is_polygon_plate(s.params.base))
      throw UsageError("--sensitivity is available on the clamped, log-plate and circular-plate "
                       "bases, not on " + std::string(to_string(s.params.base)));
  }
  const std::string where = base_text(s) + ", " + length_text(s);
  if (s.model == "parallel")
    return sweep_model(s, "Parallel gyroscope, " + base_text(s), ParallelSolver<double>(s.params));
  if (s.model == "ex-ctbc")
    return sweep_model(s, "Ex-CTBC model, " + where, ExCtbcSolver<double>(s.params));
  return sweep_model(s, "Perpendicular gyroscope, " + where, Solver<double>(s.params));
}

int run_compare(const Settings& s) {
  if (s.values.count("bases")) return run_compare_bases(s, s.values["bases"].as<std::string>());
  const std::vector<Family> families = {{"perpendicular", Solver<double>::branches, true},
                                        {"parallel", ParallelSolver<double>::branches, false}};
  const std::string title = "Perpendicular (dashed, " + length_text(s) +
                            ") and parallel (solid) gyroscopes, " + base_text(s);
  return run_families(s, "compare", families, title, nullptr, Solver<double>(s.params),
                      ParallelSolver<double>(s.params));
}

}  // namespace perpgyro::cli
