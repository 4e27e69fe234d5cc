#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <perpgyro/version.hpp>

#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"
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

  void add(const Spectrum<double>& s, Progress& progress) {
    if (usable(s.status)) {
      flagged_ += s.status != Status::ok;
      return;
    }
    if (++failed_ > max_lines) return;
    progress.clear();
    std::cerr << "error: Omega = " << shortest(s.gyricity) << " rad/s: " << to_string(s.status)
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
  std::size_t failed_ = 0, flagged_ = 0;
};

std::string plot_title(const Settings& s) {
  std::string model = s.model;
  model[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(model[0])));
  return model + " gyroscope, " + to_string(s.params.base) + " base, L = " + shortest(s.params.L) +
         " m";
}

}  // namespace

int run_sweep(const std::vector<std::string>& args) {
  const std::optional<Settings> parsed = parse(Command::sweep, args);
  if (!parsed) return exit_ok;  // --help
  const Settings& s = *parsed;
  if (!s.plot.empty() && s.plot == s.output)
    throw UsageError("--plot and --output name the same file '" + s.plot + "'");

  // Open every output before computing: an unwritable path is bad input, reported at once.
  OutputFile csv_file(s.output, "--output");
  std::optional<OutputFile> svg_file;
  if (!s.plot.empty()) svg_file.emplace(s.plot, "--plot");

  const Solver<double> solver(s.params);
  const std::size_t points = s.grid.size();
  CsvWriter csv(csv_file, s.format);
  std::optional<CampbellPlot> plot;
  if (svg_file) plot.emplace(points);
  Progress progress(!s.quiet, points);
  Report report;
  auto sink = [&](const Spectrum<double>* first, std::size_t n) {
    csv.write(first, n);
    if (plot) plot->add(first, n);
    for (std::size_t i = 0; i < n; ++i) report.add(first[i], progress);
    progress.advance(n);
  };
  sweep_blocks(solver, s.grid, sink, s.threads, 4096);
  progress.clear();

  if (svg_file) {
    svg_file->write(plot->svg(
        plot_title(s), "perpgyro " + std::string(version) + " sweep, parameters:\n" + to_ini(s)));
    svg_file->commit();
  }
  csv_file.commit();
  return report.finish(points, s.quiet);
}

}  // namespace perpgyro::cli
