// The block loop shared by `sweep`, `compare` and `map`: the grid solved block by block with
// one or more solvers ("families"), each block's per-branch labels and extra values computed,
// its CSV rows formatted on the threads and written in order, then every point handed on (to
// the plot, the report, --refine). Also the progress bar and the report of unusable points.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <functional>
#include <perpgyro/sweep.hpp>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "csv.hpp"
#include "options.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// A progress bar on stderr, only when stderr is a terminal and the sweep takes more than a
/// second: short runs and redirected output stay clean.
class Progress {
 public:
  Progress(bool enabled, std::size_t total);
  void advance(std::size_t n);
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  std::size_t total_, done_ = 0;
  Clock::time_point start_, last_;
  bool shown_ = false;
};

/// How the report names things: "<run> incomplete: F of N <points> have no usable values";
/// a bad point's status was "written, with that status, to <rows>".
struct ReportWords {
  const char* run = "sweep";
  const char* points = "Omega points";
  const char* rows = "its row";
};

/// Points whose values are unusable are reported on stderr (the first few, as they come) and
/// make the exit status 3; flagged but usable points only get a note.
class Report {
 public:
  static constexpr std::size_t max_lines = 5;

  explicit Report(const std::vector<Family>& families, const ReportWords& words = {})
      : families_(families), words_(words) {}

  /// Text put before "Omega = " in the error lines from now on (map: "L = 0.3, ").
  void set_place(std::string place) { place_ = std::move(place); }
  void add(double gyricity, const RootsView* views, Progress* progress);
  /// The summary lines; returns the exit code.
  int finish(std::size_t points, bool quiet) const;

 private:
  const std::vector<Family>& families_;
  ReportWords words_;
  std::string place_;
  std::size_t failed_ = 0, flagged_ = 0;
};

/// The views of every family's spectrum at one point of a block (compare: up to three models,
/// or the five bases).
constexpr std::size_t max_families = 8;
struct Views {
  std::array<RootsView, max_families> v{};
  const RootsView* data() const { return v.data(); }
  const RootsView& operator[](std::size_t f) const { return v[f]; }
};

/// The families' solvers as the block loop sees them: solvers of different types, fixed at
/// compile time (a tuple), ...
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

/// ... or solvers of one type, as many as given at run time (a list: compare --bases).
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

/// What a single-family sweep adds to each CSV row (sweep --sensitivity, --whirl).
struct RowExtras {
  std::vector<std::string> columns;  ///< sensitivity names, in CSV order
  /// fills the sensitivity values of one point, branch-major
  std::function<void(double, const RootsView&, std::vector<double>&)> compute;
  std::vector<std::string> labels;  ///< text column names (whirl)
  /// writes labels.size() texts per branch, branch-major; const and thread-safe
  std::function<void(double, const RootsView&, const char**)> label;
};

/// The threads that label and format a block: --threads, or all cores when 0.
int worker_threads(int threads_option);

/// Sweeps the grid block by block with `sources` (a SolverTuple or SolverList): solves a block,
/// computes its labels and extra values (`extras`, may be null), writes its CSV rows, then calls
/// visit(index, gyricity, views) for each of its points, in order, and advances `progress`
/// (may be null).
template <class Sources, class Visit>
void sweep_blocks(const Grid<double>& grid, int threads_option, Sources& sources, CsvWriter& csv,
                  const RowExtras* extras, Progress* progress, Visit&& visit) {
  const std::size_t points = grid.size(), block = std::min<std::size_t>(4096, points);
  const bool with_values = extras && extras->compute;
  const bool with_labels = extras && extras->label;
  const int threads = worker_threads(threads_option);
  const GridPoints<double> gyricities = grid.points();  // written as solved
  std::size_t label_width = 0;  // labels per point, known once the first block is solved
  std::vector<double> extra_values;
  std::vector<const char*> labels;
  std::vector<std::string> chunks;
  sources.resize(block);
  for (std::size_t first = 0; first < points; first += block) {
    const std::size_t count = std::min(block, points - first);
    sources.solve(grid, first, count, threads_option);
    // compute: a mode per branch and point for the labels, worth the threads
    if (with_labels) {
      label_width = extras->labels.size() * static_cast<std::size_t>(sources.at(0)[0].branches);
      labels.resize(count * label_width);
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic, 64) num_threads(threads) if (threads > 1 && count > 64)
#endif
      for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(count); ++i)
        extras->label(gyricities.at(first + static_cast<std::size_t>(i)),
                      sources.at(static_cast<std::size_t>(i))[0],
                      labels.data() + static_cast<std::size_t>(i) * label_width);
    }
    auto labels_at = [&](std::size_t i) {
      return with_labels ? labels.data() + i * label_width : nullptr;
    };
    // format
    if (with_values) {  // sensitivity columns: computed and formatted point by point
      for (std::size_t i = 0; i < count; ++i) {
        const double gyricity = gyricities.at(first + i);
        const Views views = sources.at(i);
        extras->compute(gyricity, views[0], extra_values);
        csv.add(gyricity, views.data(), extra_values.data(), labels_at(i));
      }
      csv.flush();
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
          csv.format(out, gyricities.at(first + i), sources.at(i).data(), nullptr, labels_at(i));
        chunks[static_cast<std::size_t>(part)] = std::move(out);
      }
      for (const std::string& c : chunks) csv.write(c);
    }
    for (std::size_t i = 0; i < count; ++i) {
      const Views views = sources.at(i);
      visit(first + i, gyricities.at(first + i), views.data());
    }
    if (progress) progress->advance(count);
  }
}

}  // namespace perpgyro::cli
