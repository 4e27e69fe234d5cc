// Ω grids and the parallel sweep: grid points solved in aligned runs that continue from point
// to point (OpenMP across runs when the compiler enables it, serial otherwise), results
// identical whatever the thread count or block size.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include <perpgyro/solve/model_solver.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace perpgyro {

/// Ω = omin + i·step for i = 0 .. size() − 1; omax is included when it lies on the grid
/// (to within a relative 1e-9 of a step, so that decimal steps such as 0.1 behave).
template <class T = double>
struct Grid {
  static constexpr std::size_t max_points = 100000000;  ///< 10^8
  T omin = 0;     ///< [rad/s]
  T omax = 1600;  ///< [rad/s]
  T step = 1;     ///< [rad/s]

  /// Throws ParameterError ("omin", "omax" or "step") naming the valid range.
  void validate() const {
    auto bad = [](const char* name, const std::string& what) {
      throw ParameterError(name, std::string(name) + " " + what);
    };
    auto num = [](T x) {
      std::ostringstream s;
      s.precision(17);
      s << static_cast<double>(x);
      return s.str();
    };
    if (!std::isfinite(static_cast<double>(omin))) bad("omin", "must be finite, got " + num(omin));
    if (!std::isfinite(static_cast<double>(omax))) bad("omax", "must be finite, got " + num(omax));
    if (!std::isfinite(static_cast<double>(step)) || !(step > 0))
      bad("step", "must be finite and > 0, got " + num(step));
    if (!(omax >= omin))
      bad("omax", "must be >= omin = " + num(omin) + ", got " + num(omax));
    const long double n = std::floor((static_cast<long double>(omax) - omin) / step + 1e-9L) + 1;
    if (!(n <= static_cast<long double>(max_points)))
      bad("step", "gives " + num(static_cast<T>(n)) + " grid points; at most 1e8 allowed");
  }

  std::size_t size() const {
    return static_cast<std::size_t>(
               std::floor((static_cast<long double>(omax) - omin) / step + 1e-9L)) + 1;
  }
  T at(std::size_t i) const { return omin + static_cast<T>(i) * step; }
};

namespace detail {

/// Grid points are solved in runs of this many, aligned to the grid index: each run starts cold
/// and continues from point to point, so a point's result depends on the grid and its index
/// only, never on the thread count or on how the sweep is cut into blocks.
constexpr std::size_t continuation_run = 256;

template <class SolverT, class T, class = void>
struct continuable : std::false_type {};
template <class SolverT, class T>
struct continuable<SolverT, T,
                   std::void_t<decltype(std::declval<const SolverT&>().solve(
                       T(), std::declval<Continuation<T, SolverT::branches>&>()))>>
    : std::true_type {};

}  // namespace detail

/// Solves the grid points [first, first + count) into out[0 .. count), in parallel. Works with
/// any solver of this library (`Solver`, `GyroscopicSolver<T, N>`, ...); solvers that can
/// continue from the previous point (all of this library's) do so within aligned runs.
template <class SolverT, class T = typename SolverT::real_type>
void solve_range(const SolverT& solver, const Grid<T>& grid, std::size_t first,
                 std::size_t count, typename SolverT::spectrum_type* out, int threads = 0) {
#if defined(_OPENMP)
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#else
  (void)threads;
#endif
  if constexpr (detail::continuable<SolverT, T>::value) {
    if (count == 0) return;
    constexpr std::size_t run = detail::continuation_run;
    const std::size_t r0 = first / run, r1 = (first + count - 1) / run + 1;
    const long long runs = static_cast<long long>(r1 - r0);
    // dynamic: runs differ in cost (avoided crossings) and cores in speed (a shared machine);
    // each run is independent, so the results do not depend on which thread takes it
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic) num_threads(nt) if (runs > 1)
#endif
    for (long long r = 0; r < runs; ++r) {
      const std::size_t begin = (r0 + static_cast<std::size_t>(r)) * run;
      const std::size_t end = std::min(begin + run, first + count);
      Continuation<T, SolverT::branches> c;
      // points before `first` in the first run are solved only to continue from them
      for (std::size_t i = begin; i < end; ++i) {
        auto result = solver.solve(grid.at(i), c);  // noexcept
        if (i >= first) out[i - first] = result;
      }
    }
  } else {
    const long long n = static_cast<long long>(count);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(nt) if (n > 64)
#endif
    for (long long i = 0; i < n; ++i) out[i] = solver.solve(grid.at(first + i));  // noexcept
  }
}

/// Sweeps the whole grid in blocks of `block` points, handing each finished block, in order,
/// to sink(const spectrum_type* first, std::size_t n) on the calling thread. Memory stays flat
/// in the number of points. `threads` = 0 means all available.
template <class SolverT, class Sink, class T = typename SolverT::real_type>
void sweep_blocks(const SolverT& solver, const Grid<T>& grid, Sink&& sink, int threads = 0,
                  std::size_t block = 16384) {
  using S = typename SolverT::spectrum_type;
  grid.validate();
  const std::size_t n = grid.size();
  std::vector<S> buf(std::min(block, n));
  for (std::size_t first = 0; first < n; first += buf.size()) {
    const std::size_t count = std::min(buf.size(), n - first);
    solve_range(solver, grid, first, count, buf.data(), threads);
    sink(static_cast<const S*>(buf.data()), count);
  }
}

/// The whole sweep in memory.
template <class SolverT, class T = typename SolverT::real_type>
std::vector<typename SolverT::spectrum_type> sweep(const SolverT& solver, const Grid<T>& grid,
                                                   int threads = 0) {
  grid.validate();
  std::vector<typename SolverT::spectrum_type> out(grid.size());
  solve_range(solver, grid, 0, out.size(), out.data(), threads);
  return out;
}

}  // namespace perpgyro
