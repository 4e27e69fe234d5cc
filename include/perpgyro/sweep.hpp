// Ω grids and the parallel sweep: one independent solve per grid point (OpenMP when the
// compiler enables it, serial otherwise), results identical whatever the thread count.
#pragma once

#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include "roots.hpp"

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

/// Solves the grid points [first, first + count) into out[0 .. count), in parallel. Works with
/// any solver of this library (`Solver`, `GyroscopicSolver<T, N>`, ...).
template <class SolverT, class T = typename SolverT::real_type>
void solve_range(const SolverT& solver, const Grid<T>& grid, std::size_t first,
                 std::size_t count, typename SolverT::spectrum_type* out, int threads = 0) {
  const long long n = static_cast<long long>(count);
#if defined(_OPENMP)
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(static) num_threads(nt) if (n > 64)
#else
  (void)threads;
#endif
  for (long long i = 0; i < n; ++i) out[i] = solver.solve(grid.at(first + i));  // noexcept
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
