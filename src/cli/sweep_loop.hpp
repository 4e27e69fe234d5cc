// The sweep loop shared by `sweep`, `compare` and `map`: the grid solved chunk by chunk on the
// threads with one or more solvers ("families"), each chunk's per-branch labels computed and
// its CSV rows formatted there, the chunks written in order, then every point handed on (to
// the plot, the report, --refine). Also the progress bar and the report of unusable points.
#pragma once

#include <array>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <perpgyro/sweep.hpp>
#include <string>
#include <system_error>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>


#include "csv.hpp"
#include "options.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// A progress bar on stderr, only when stderr is a terminal and the sweep takes more than a
/// second: short runs and redirected output stay clean.
class Progress {
 public:
  /// `unit`: what is counted, "points" in the sweeps ("orders" in critical).
  Progress(bool enabled, std::size_t total, const char* unit = "points");
  void advance(std::size_t n);
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  const char* unit_;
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
/// compile time (a tuple), ... Each chunk of the grid has Buffers of its own, so that the
/// threads solve different chunks at once.
template <class... Solvers>
class SolverTuple {
 public:
  static_assert(sizeof...(Solvers) >= 1 && sizeof...(Solvers) <= max_families);
  using Buffers = std::tuple<std::vector<typename Solvers::spectrum_type>...>;
  explicit SolverTuple(const Solvers&... solvers) : solvers_(solvers...) {}
  std::size_t size() const { return sizeof...(Solvers); }
  /// Only the `n` lowest branches of each family from now on (--n-branches); 0: all.
  void limit_branches(int n) { limit_ = n; }
  static void resize(Buffers& b, std::size_t n) {
    std::apply([&](auto&... v) { (v.resize(n), ...); }, b);
  }
  /// Solves points first .. first + count - 1 on the calling thread.
  void solve(const Grid<double>& grid, std::size_t first, std::size_t count, Buffers& b) const {
    solve_each(grid, first, count, b, std::index_sequence_for<Solvers...>{});
  }
  Views at(const Buffers& b, std::size_t i) const {
    Views out;
    std::size_t f = 0;
    std::apply([&](const auto&... v) { ((out.v[f++] = first_branches(view(v[i]), limit_)), ...); },
               b);
    return out;
  }

 private:
  template <std::size_t... I>
  void solve_each(const Grid<double>& grid, std::size_t first, std::size_t count, Buffers& b,
                  std::index_sequence<I...>) const {
    (solve_range(std::get<I>(solvers_), grid, first, count, std::get<I>(b).data(), 1), ...);
  }
  std::tuple<const Solvers&...> solvers_;
  int limit_ = 0;
};

/// ... or solvers of one type, as many as given at run time (a list: compare --bases).
template <class SolverT>
class SolverList {
 public:
  using Buffers = std::vector<std::vector<typename SolverT::spectrum_type>>;
  explicit SolverList(const std::vector<SolverT>& solvers) : solvers_(solvers) {
    if (solvers.empty() || solvers.size() > max_families)
      throw UsageError("between 1 and " + std::to_string(max_families) + " families, got " +
                       std::to_string(solvers.size()));
  }
  std::size_t size() const { return solvers_.size(); }
  void resize(Buffers& b, std::size_t n) const {
    b.resize(solvers_.size());
    for (auto& v : b) v.resize(n);
  }
  void solve(const Grid<double>& grid, std::size_t first, std::size_t count, Buffers& b) const {
    for (std::size_t f = 0; f < solvers_.size(); ++f)
      solve_range(solvers_[f], grid, first, count, b[f].data(), 1);
  }
  Views at(const Buffers& b, std::size_t i) const {
    Views out;
    for (std::size_t f = 0; f < b.size(); ++f) out.v[f] = view(b[f][i]);
    return out;
  }

 private:
  const std::vector<SolverT>& solvers_;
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

/// Sweeps the grid with `sources` (a SolverTuple or SolverList): the threads take chunks of the
/// grid in turn and solve each, label it and format its CSV rows (`extras`, may be null); the
/// chunks are written in order, then visit(index, gyricity, views) sees each of their points,
/// in order, and `progress` (may be null) advances. Any exception ends the sweep and is
/// rethrown here.
///
/// Why a pipeline: a thread that finishes a chunk does not wait for the others. Whichever
/// thread completes the next chunk to be written writes it (one writer at a time, in order)
/// while the others go on solving, so a thread slowed by a busy core delays only its own chunk,
/// and the waits block instead of spinning. The chunks are whole continuation runs, so the
/// values do not depend on the number of threads.
template <class Sources, class Visit>
void sweep_blocks(const Grid<double>& grid, int threads_option, Sources& sources, CsvWriter& csv,
                  const RowExtras* extras, Progress* progress, Visit&& visit) {
  constexpr std::size_t chunk = 4 * detail::continuation_run;  // points per chunk
  static_assert(chunk % detail::continuation_run == 0);
  const std::size_t points = grid.size(), chunks = (points + chunk - 1) / chunk;
  const bool with_values = extras && extras->compute;
  const bool with_labels = extras && extras->label;
  const int threads = static_cast<int>(std::max<std::size_t>(
      1, std::min<std::size_t>(static_cast<std::size_t>(worker_threads(threads_option)), chunks)));
  const GridPoints<double> gyricities = grid.points();  // written as solved
  // chunks in flight: enough that a thread held up for a few time slices does not stop the
  // others, few enough that memory stays flat in the number of points (each slot's first use
  // faults its pages in: with 8 per thread, a 10^5-point sweep took twice the page faults)
  const std::size_t window = 3 * static_cast<std::size_t>(threads);
  struct Slot {
    typename Sources::Buffers buffers;
    std::vector<const char*> labels;  // label_width per point
    std::size_t label_width = 0;
    std::string rows;
    bool ready = false;
    const char* const* labels_at(std::size_t i) const {
      return label_width > 0 ? labels.data() + i * label_width : nullptr;
    }
  };
  std::vector<Slot> slots(std::min(window, std::max<std::size_t>(chunks, 1)));
  std::mutex mutex;
  std::condition_variable freed;
  std::size_t next_claim = 0, next_write = 0;
  bool writing = false, stop = false;
  std::exception_ptr error;

  auto count_of = [&](std::size_t k) { return std::min(chunk, points - k * chunk); };
  // solve, label and format chunk k into its slot (any thread, no lock held)
  auto fill = [&](std::size_t k, Slot& slot) {
    const std::size_t first = k * chunk, count = count_of(k);
    sources.resize(slot.buffers, count);
    sources.solve(grid, first, count, slot.buffers);
    if (with_labels) {
      slot.label_width = extras->labels.size() *
                         static_cast<std::size_t>(sources.at(slot.buffers, 0)[0].branches);
      slot.labels.resize(count * slot.label_width);
      for (std::size_t i = 0; i < count; ++i)
        extras->label(gyricities.at(first + i), sources.at(slot.buffers, i)[0],
                      slot.labels.data() + i * slot.label_width);
    }
    slot.rows.clear();
    if (with_values) return;  // the sensitivity columns are computed by the writer
    for (std::size_t i = 0; i < count; ++i)
      csv.format(slot.rows, gyricities.at(first + i), sources.at(slot.buffers, i).data(),
                 nullptr, slot.labels_at(i));
  };
  // write chunk k and hand on its points (the writer only, in order)
  std::vector<double> extra_values;
  auto write = [&](std::size_t k, const Slot& slot) {
    const std::size_t first = k * chunk, count = count_of(k);
    if (with_values) {
      for (std::size_t i = 0; i < count; ++i) {
        const double gyricity = gyricities.at(first + i);
        const Views views = sources.at(slot.buffers, i);
        extras->compute(gyricity, views[0], extra_values);
        csv.add(gyricity, views.data(), extra_values.data(), slot.labels_at(i));
      }
      csv.flush();
    } else {
      csv.write(slot.rows);
    }
    for (std::size_t i = 0; i < count; ++i)
      visit(first + i, gyricities.at(first + i), sources.at(slot.buffers, i).data());
    if (progress) progress->advance(count);
  };
  auto work = [&] {
    try {
      std::unique_lock<std::mutex> lock(mutex);
      for (;;) {
        if (stop || next_claim >= chunks) return;
        const std::size_t k = next_claim++;
        Slot& slot = slots[k % slots.size()];
        freed.wait(lock, [&] { return stop || k < next_write + slots.size(); });
        if (stop) return;
        lock.unlock();
        fill(k, slot);
        lock.lock();
        slot.ready = true;
        // the thread that completes the next chunk to be written writes every ready chunk
        while (!writing && !stop && next_write < chunks && slots[next_write % slots.size()].ready) {
          writing = true;
          const std::size_t j = next_write;
          Slot& s = slots[j % slots.size()];
          lock.unlock();
          write(j, s);
          lock.lock();
          s.ready = false;
          ++next_write;
          writing = false;
          freed.notify_all();
        }
      }
    } catch (...) {
      const std::lock_guard<std::mutex> guard(mutex);
      if (!error) error = std::current_exception();
      stop = true;
      freed.notify_all();
    }
  };
  // Plain threads, not an OpenMP team: the team's closing barrier and its idle workers spin
  // (OMP_WAIT_POLICY cannot be set once the runtime has started), while a join blocks.
  std::vector<std::thread> helpers;
  // reserved first: a vector that grew would throw with threads running, never joined
  helpers.reserve(static_cast<std::size_t>(threads - 1));
  try {
    for (int t = 1; t < threads; ++t) helpers.emplace_back(work);
  } catch (const std::system_error&) {
    // no more threads to be had: those started and this one share the chunks
  }
  work();
  for (std::thread& h : helpers) h.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace perpgyro::cli
