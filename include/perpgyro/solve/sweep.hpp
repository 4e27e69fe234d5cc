// Ω grids and the parallel sweep: grid points solved in aligned runs that continue from point
// to point (OpenMP across runs when the compiler enables it, serial otherwise), results
// identical whatever the thread count or block size.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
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

namespace detail {

/// `v` as m·10^e, m an integer of at most 17 digits, read from its shortest round-trip text:
/// the decimal the user typed. False for a non-finite v.
inline bool decimal_parts(double v, long long& m, int& e) {
  std::array<char, 32> buf;
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (r.ec != std::errc()) return false;
  const char* p = buf.data();
  const bool negative = *p == '-';
  p += negative;
  long long mantissa = 0;
  int decimals = 0, digits = 0;
  bool fraction = false;
  for (; p < r.ptr && *p != 'e'; ++p) {
    if (*p == '.') {
      fraction = true;
      continue;
    }
    if (*p < '0' || *p > '9') return false;  // inf, nan
    mantissa = mantissa * 10 + (*p - '0');
    decimals += fraction;
    if (mantissa > 0 && ++digits > 17) return false;
  }
  int exponent = 0;
  if (p < r.ptr && std::from_chars(p + 1 + (p[1] == '+'), r.ptr, exponent).ec != std::errc())
    return false;
  m = negative ? -mantissa : mantissa;
  e = exponent - decimals;
  return true;
}

}  // namespace detail

/// The points of a grid, worked out once: omin + i·step as the decimal it means when omin and
/// step are decimals (0.1 + 2·0.1 is 0.3, not 0.30000000000000004), else the plain sum. The
/// decimal is (A + i·B) / 10^k with integers A, B and A + i·B below 2^53 and k <= 22: every
/// operand exact, so the one division rounds the exact decimal correctly (Clinger's fast
/// path); grids beyond that (a tiny step on a huge omin) keep the sums.
template <class T>
class GridPoints {
 public:
  GridPoints(T omin, T step, std::size_t points) : omin_(omin), step_(step) {
    if constexpr (std::is_same_v<T, double>) {
      long long ma = 0, mb = 0;
      int ea = 0, eb = 0;
      if (!detail::decimal_parts(omin, ma, ea) || !detail::decimal_parts(step, mb, eb)) return;
      // 10^n for n <= 22: exact doubles
      constexpr double ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
      const int k = std::max({0, -ea, -eb});  // decimal places
      if (k > 22 || points == 0) return;
      auto scaled = [&](long long m, int e) {  // m·10^(e + k), an integer
        return m == 0 ? 0.0 : e + k > 22 ? HUGE_VAL : static_cast<double>(m) * ten[e + k];
      };
      const double a = scaled(ma, ea), b = scaled(mb, eb);
      constexpr double exact = 9007199254740992.0;  // 2^53: integers below it are exact
      if (!(std::abs(a) + static_cast<double>(points - 1) * std::abs(b) < exact)) return;
      a_ = a;
      b_ = b;
      divisor_ = ten[k];
      decimal_ = true;
    }
  }
  T at(std::size_t i) const {
    if (decimal_) return static_cast<T>((a_ + static_cast<double>(i) * b_) / divisor_);
    return omin_ + static_cast<T>(i) * step_;
  }

 private:
  T omin_, step_;
  bool decimal_ = false;
  double a_ = 0, b_ = 0, divisor_ = 1;
};

/// Ω = omin + i·step for i = 0 .. size() − 1 (GridPoints: the decimal it means); omax is
/// included when it lies on the grid, and no point lies above it (the count allows 1e-9 of a
/// step for the quotient's rounding; a last point that then lies above omax is left out).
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
    const std::size_t n = count();
    // within the tolerance, but above omax: left out
    return n > 1 && GridPoints<T>(omin, step, n).at(n - 1) > omax ? n - 1 : n;
  }
  /// The points, for loops (at() works them out anew on every call).
  GridPoints<T> points() const { return GridPoints<T>(omin, step, count()); }
  T at(std::size_t i) const { return points().at(i); }

 private:
  std::size_t count() const {
    return static_cast<std::size_t>(
               std::floor((static_cast<long double>(omax) - omin) / step + 1e-9L)) + 1;
  }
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
                       T(), std::declval<typename SolverT::continuation_type&>()))>>
    : std::true_type {};

}  // namespace detail

namespace detail {

/// Points first .. first + count − 1 of a sequence Ω_i = at(i) into out[0 .. count), in
/// parallel, in the aligned continuation runs (solve_range, solve_points).
template <class SolverT, class At>
void solve_runs(const SolverT& solver, const At& at, std::size_t first, std::size_t count,
                typename SolverT::spectrum_type* out, int threads) {
  using T = typename SolverT::real_type;
#if defined(_OPENMP)
  const int nt = threads > 0 ? threads : omp_get_max_threads();
#else
  (void)threads;
#endif
  if constexpr (continuable<SolverT, T>::value) {
    if (count == 0) return;
    constexpr std::size_t run = continuation_run;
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
      typename SolverT::continuation_type c;
      // points before `first` in the first run are solved only to continue from them
      for (std::size_t i = begin; i < end; ++i) {
        auto result = solver.solve(static_cast<T>(at(i)), c);  // noexcept
        if (i >= first) out[i - first] = result;
      }
    }
  } else {
    const long long n = static_cast<long long>(count);
#if defined(_OPENMP)
#pragma omp parallel for schedule(static) num_threads(nt) if (n > 64)
#endif
    for (long long i = 0; i < n; ++i)
      out[i] = solver.solve(static_cast<T>(at(first + static_cast<std::size_t>(i))));  // noexcept
  }
}

}  // namespace detail

/// Solves the grid points [first, first + count) into out[0 .. count), in parallel. Works with
/// any solver of this library (`Solver`, `GyroscopicSolver<T, N>`, ...); solvers that can
/// continue from the previous point (all of this library's) do so within aligned runs.
template <class SolverT, class T = typename SolverT::real_type>
void solve_range(const SolverT& solver, const Grid<T>& grid, std::size_t first,
                 std::size_t count, typename SolverT::spectrum_type* out, int threads = 0) {
  const GridPoints<T> points = grid.points();
  detail::solve_runs(solver, [&](std::size_t i) { return points.at(i); }, first, count, out,
                     threads);
}

/// Solves the gyricities gyricity[0 .. n) (any values, any order) into out[0 .. n), in
/// parallel, in the runs solve_range uses: where the values are a grid's points, the results
/// are that grid's sweep, bit for bit. Non-finite values give points with status `failed`.
template <class SolverT, class T = typename SolverT::real_type>
void solve_points(const SolverT& solver, const T* gyricity, std::size_t n,
                  typename SolverT::spectrum_type* out, int threads = 0) {
  detail::solve_runs(solver, [gyricity](std::size_t i) { return gyricity[i]; }, 0, n, out,
                     threads);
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
