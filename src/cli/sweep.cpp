#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <perpgyro/ex_ctbc.hpp>
#include <perpgyro/parallel.hpp>
#include <perpgyro/version.hpp>
#include <tuple>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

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

std::string base_text(const Settings& s) { return std::string(to_string(s.params.base)) + " base"; }
std::string length_text(const Settings& s) { return "L = " + shortest(s.params.L) + " m"; }

// Sweeps the grid with every solver at once, block by block, and writes one table (and plot)
// whose families are the solvers' results in the order given; observe(Ω, views) sees each point.
template <class Observe, class... Solvers>
int run_observed(const Settings& s, const char* command, const std::vector<Family>& families,
                 const std::string& title, Observe&& observe, const Solvers&... solvers) {
  static_assert(sizeof...(Solvers) >= 1);
  if (!s.plot.empty() && s.plot == s.output)
    throw UsageError("--plot and --output name the same file '" + s.plot + "'");

  // Open every output before computing: an unwritable path is bad input, reported at once.
  OutputFile csv_file(s.output, "--output");
  std::optional<OutputFile> svg_file;
  if (!s.plot.empty()) svg_file.emplace(s.plot, "--plot");

  const std::size_t points = s.grid.size(), block = std::min<std::size_t>(4096, points);
  CsvWriter csv(csv_file, s.format, families);
  std::optional<CampbellPlot> plot;
  if (svg_file) plot.emplace(points, families);
  Progress progress(!s.quiet, points);
  Report report(families);
#if defined(_OPENMP)
  const int threads = s.threads > 0 ? s.threads : omp_get_max_threads();
#else
  const int threads = 1;
#endif
  std::vector<std::string> chunks;
  std::tuple<std::vector<typename Solvers::spectrum_type>...> buffers;
  std::apply([&](auto&... b) { (b.resize(block), ...); }, buffers);
  for (std::size_t first = 0; first < points; first += block) {
    const std::size_t count = std::min(block, points - first);
    std::apply(
        [&](auto&... b) { (solve_range(solvers, s.grid, first, count, b.data(), s.threads), ...); },
        buffers);
    using Views = std::array<RootsView, sizeof...(Solvers)>;
    auto views_at = [&](std::size_t i) {
      return std::apply([&](const auto&... b) { return Views{view(b[i])...}; }, buffers);
    };
    // Formatting the numbers costs about half as much as solving: the threads format
    // consecutive parts of the block into their own strings, written in order.
    const int parts = std::max(1, std::min<int>(threads, static_cast<int>(count / 256)));
    chunks.resize(static_cast<std::size_t>(parts));
#if defined(_OPENMP)
#pragma omp parallel for schedule(static, 1) num_threads(parts) if (parts > 1)
#endif
    for (int part = 0; part < parts; ++part) {
      std::string& out = chunks[static_cast<std::size_t>(part)];
      out.clear();
      for (std::size_t i = count * part / parts; i < count * (part + 1) / parts; ++i)
        csv.format(out, s.grid.at(first + i), views_at(i).data());
    }
    for (const std::string& c : chunks) csv.write(c);
    for (std::size_t i = 0; i < count; ++i) {
      const double gyricity = s.grid.at(first + i);
      const Views views = views_at(i);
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
                 const std::string& title, const Solvers&... solvers) {
  return run_observed(s, command, families, title, [](double, const RootsView*) {}, solvers...);
}

// One model's sweep, with --refine's report after it.
template <class SolverT>
int sweep_model(const Settings& s, const std::string& title, const SolverT& solver) {
  Refiner<SolverT> refine(s);  // opens --crossings FILE before anything is computed
  const std::vector<Family> families = {{"", SolverT::branches}};
  if (!refine.active()) return run_families(s, "sweep", families, title, solver);
  const int code = run_observed(
      s, "sweep", families, title, [&](double, const RootsView* v) { refine.add(v); }, solver);
  refine.finish(solver);
  return code;
}

}  // namespace

int run_sweep(const std::vector<std::string>& args) {
  const std::optional<Settings> parsed = parse(Command::sweep, args, &refine_options());
  if (!parsed) return exit_ok;  // --help
  const Settings& s = *parsed;
  const std::string where = base_text(s) + ", " + length_text(s);
  if (s.model == "parallel")
    return sweep_model(s, "Parallel gyroscope, " + base_text(s), ParallelSolver<double>(s.params));
  if (s.model == "ex-ctbc")
    return sweep_model(s, "Ex-CTBC model, " + where, ExCtbcSolver<double>(s.params));
  return sweep_model(s, "Perpendicular gyroscope, " + where, Solver<double>(s.params));
}

int run_compare(const std::vector<std::string>& args) {
  const std::optional<Settings> parsed = parse(Command::compare, args);
  if (!parsed) return exit_ok;  // --help
  const Settings& s = *parsed;
  const std::vector<Family> families = {{"perpendicular", Solver<double>::branches, true},
                                        {"parallel", ParallelSolver<double>::branches, false}};
  const std::string title = "Perpendicular (dashed, " + length_text(s) +
                            ") and parallel (solid) gyroscopes, " + base_text(s);
  return run_families(s, "compare", families, title, Solver<double>(s.params),
                      ParallelSolver<double>(s.params));
}

}  // namespace perpgyro::cli
