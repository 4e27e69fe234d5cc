// Avoided crossings of the branches ω_k(Ω) (docs/equations.md §19: branches 1–2 near Ω = 0, 2–3
// near 65 rad/s in the paper's figure 3 inset): where two neighbouring branches come closest.
//
// A scan over the Ω grid finds the local minima of each consecutive gap g_k = ω_{k+1} − ω_k;
// each one is then located as the root of g_k'(Ω) inside its grid bracket (Boost's TOMS 748).
// Minimising g_k by its values alone cannot locate Ω* better than about √(ε_g / g_k'') (1e-5
// rad/s at the paper's 2–3 crossing, ε_g being the rounding of the computed gap), far from the
// 1e-9 asked; the slopes ω_k'(Ω) come in closed form from the rank-2 structure
// (docs/equations.md §12.2, §19.2): with s = ω², f(s, Ω) = Π_i (1 − s/λ_i) − c Ω² s Π_j
// (1 − s/μ_j) and f = C Π_m (s − s_m),
//   ds_k/dΩ = −f_Ω / f_s = 2 c Ω s_k Π_j (1 − s_k/μ_j) / (C Π_{m≠k} (s_k − s_m)),
// a ratio of products with no cancellation beyond the root differences.
//
// Some modes are not reached by the gyroscopic pair (the parallel gyroscope's axial mode, say):
// their frequency does not move with Ω, and a moving branch crosses them exactly. Such a
// minimum has gap 0 to rounding and a kink in g_k; it is reported as a crossing.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/math/tools/toms748_solve.hpp>

#include <perpgyro/solve/gyroscopic.hpp>
#include <perpgyro/solve/sweep.hpp>

namespace perpgyro {

/// What a located gap minimum is.
enum class CrossingKind {
  avoided,     ///< a smooth minimum of the gap, > 0 (at Ω = 0 by symmetry when the grid starts there)
  crossing,    ///< the gap is 0 to rounding: branches that do not interact cross
  at_end,      ///< the gap still falls at an end of the grid; Ω* is that end
  not_located  ///< the slope of the gap has no sign change near the grid minimum, or the solver
               ///< gave no usable values there; Ω* is the grid point
};

constexpr const char* to_string(CrossingKind k) noexcept {
  switch (k) {
    case CrossingKind::avoided: return "avoided";
    case CrossingKind::crossing: return "crossing";
    case CrossingKind::at_end: return "at_end";
    case CrossingKind::not_located: return "not_located";
  }
  return "not_located";
}

/// One minimum of the gap between branches `lower` and `lower + 1` (numbered from 1).
template <class T>
struct GapMinimum {
  int lower = 0;
  T gyricity = 0;        ///< Ω* [rad/s]
  T gyricity_error = 0;  ///< half-width of the final bracket of Ω* [rad/s]
  T gap = 0;             ///< ω_{lower+1} − ω_lower at Ω* [rad/s]
  T omega_lower = 0, omega_upper = 0;  ///< the two branches at Ω* [rad/s]
  CrossingKind kind = CrossingKind::not_located;
  Status status = Status::failed;  ///< worst status of the two roots at Ω*
  int evaluations = 0;             ///< solves spent on locating it
};

struct CrossingOptions {
  double tolerance = 1e-9;  ///< Ω* to within this [rad/s] (or 8 ulp of Ω*, if larger)
  /// A dip of a gap counts once it has risen again on both sides by this fraction of the upper
  /// branch: ~1000 times the solver's default accuracy, so rounding makes no minima.
  double min_depth = 1e-9;
  int max_iterations = 200;  ///< TOMS 748 steps per minimum
};

/// dω_k/dΩ for every root of `s` (NaN where a root is not usable or coincides with another),
/// from the solver's Ω-independent spectral data. A solver of another kind provides its own
/// `branch_slopes(solver, spectrum)`, found by argument-dependent lookup.
template <class T, int N>
std::array<T, N> branch_slopes(const GyroscopicSolver<T, N>& solver, const Spectrum<T, N>& s) {
  using W = typename detail::work_precision<T>::type;
  const SpectralData<T, N>& d = solver.spectral();
  std::array<T, N> out;
  out.fill(std::numeric_limits<T>::quiet_NaN());
  // All N roots of f (the ones that Ω does not move included) and the full λ, μ sets: f then
  // has degree N, leading coefficient C = Π (−1/λ_i), and f_Ω vanishes at the fixed roots.
  W C = 1;
  for (const T& l : d.lambda) C *= -1 / W(l);
  std::array<W, N> sq;
  for (int k = 0; k < N; ++k) sq[k] = W(s.roots[k].omega) * W(s.roots[k].omega);
  const W gyricity = W(s.gyricity);
  for (int k = 0; k < N; ++k) {
    if (!usable(s.roots[k].status)) continue;
    W num = 2 * W(d.c) * gyricity * sq[k], den = C;
    for (const T& m : d.mu) num *= 1 - sq[k] / W(m);
    for (int m = 0; m < N; ++m)
      if (m != k) den *= sq[k] - sq[m];
    const W ds = num / den;
    out[k] = std::isfinite(double(ds)) ? T(ds / (2 * W(s.roots[k].omega)))
                                       : std::numeric_limits<T>::quiet_NaN();
  }
  return out;
}

namespace detail {
// The number of branches of a solver: its `branches` constant, or branches() when it is set at
// run time (MassiveBranches).
template <class S>
auto branch_count(const S& s, int) -> decltype(s.branches(), int()) {
  return s.branches();
}
template <class S>
int branch_count(const S&, long) {
  return S::branches;
}
}  // namespace detail

/// The grid points where a gap has a local minimum, found from the sweep one point at a time
/// (memory independent of the grid size). Feed every grid point in order, then `finish()`.
/// `branches` is N unless given (a solver whose count is set at run time: N = 0).
template <class T, int N = 0>
class GapScanner {
 public:
  /// A local minimum on the grid: the gap between branches `lower`, `lower + 1` is lowest at
  /// grid point `index` of those around it.
  struct Candidate {
    int lower;
    std::size_t index;
    T gap;
    bool at_end;  ///< the grid's first or last point, with the gap still falling towards it
  };

  explicit GapScanner(const Grid<T>& grid, const CrossingOptions& options = {},
                      int branches = N)
      : grid_(grid), options_(options), points_(grid.size()),
        tracks_(static_cast<std::size_t>(std::max(branches, 0))) {}

  /// The roots at the next grid point.
  void add(const Root<T>* roots) {
    const std::size_t i = seen_++;
    const int n = static_cast<int>(tracks_.size());
    for (int k = 0; k + 1 < n; ++k) {
      Track& t = tracks_[k];
      const Root<T>& a = roots[k];
      const Root<T>& b = roots[k + 1];
      if (!usable(a.status) || !usable(b.status)) {  // no values: start afresh after the gap
        t = Track{};
        continue;
      }
      const T g = b.omega - a.omega, depth = T(options_.min_depth) * b.omega;
      if (!t.started) {
        t.started = true;
        t.first = t.low_at = t.high_at = i;
        t.low = t.high = g;
        continue;
      }
      if (g < t.low) t.low = g, t.low_at = i;
      if (g > t.high) t.high = g, t.high_at = i;
      if (t.dir <= 0 && g > t.low + depth) {
        // Risen from the lowest value. Before any confirmed fall, a minimum on the first point
        // counts only on the grid's first point (else the run of usable values starts there).
        if (t.low_at != t.first)
          found_.push_back({k + 1, t.low_at, t.low, false});
        else if (t.first == 0)
          found_.push_back({k + 1, t.low_at, t.low, true});
        t.dir = 1, t.high = g, t.high_at = i;
      } else if (t.dir >= 0 && g < t.high - depth) {
        t.dir = -1, t.low = g, t.low_at = i;
      }
    }
  }

  /// The minima found; a gap still falling at the last point adds that point.
  std::vector<Candidate> finish() {
    std::vector<Candidate> out = found_;
    if (seen_ == points_ && points_ > 1)
      for (int k = 0; k + 1 < static_cast<int>(tracks_.size()); ++k) {
        const Track& t = tracks_[k];
        if (t.started && t.dir < 0 && t.low_at == points_ - 1)
          out.push_back({k + 1, t.low_at, t.low, true});
      }
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
      return a.index != b.index ? a.index < b.index : a.lower < b.lower;
    });
    return out;
  }

  const Grid<T>& grid() const noexcept { return grid_; }
  const CrossingOptions& options() const noexcept { return options_; }

 private:
  // Per gap: direction since the last confirmed turn (0: none yet, −1 falling, +1 rising), the
  // lowest and highest values since then and where they were.
  struct Track {
    bool started = false;
    int dir = 0;
    T low = 0;
    std::size_t low_at = 0;
    T high = 0;
    std::size_t high_at = 0;
    std::size_t first = 0;
  };
  Grid<T> grid_;
  CrossingOptions options_;
  std::size_t points_, seen_ = 0;
  std::vector<Track> tracks_;
  std::vector<Candidate> found_;
};

namespace detail {

// g'(Ω) of one branch pair, with the spectrum it came from.
template <class SolverT, class T>
std::pair<T, typename SolverT::spectrum_type> gap_slope(const SolverT& solver, int lower, T x) {
  const auto s = solver.solve(x);
  const auto slopes = branch_slopes(solver, s);
  return {slopes[lower] - slopes[lower - 1], s};
}

}  // namespace detail

/// Locates one candidate of a GapScanner: the root of g'(Ω) in the candidate's grid bracket
/// (widened by up to 8 steps when the slope does not change sign in it) to the tolerance.
template <class SolverT, class Candidate, class T = typename SolverT::real_type>
GapMinimum<T> locate_gap_minimum(const SolverT& solver, const Grid<T>& grid,
                                 const Candidate& c, CrossingOptions options = {}) {
  if (!(options.tolerance > 0) || !std::isfinite(options.tolerance))
    throw ParameterError("tolerance", "tolerance must be finite and > 0");
  if (c.lower < 1 || c.lower >= detail::branch_count(solver, 0))
    throw ParameterError("lower", "lower must be in [1, branches - 1]");
  GapMinimum<T> m;
  m.lower = c.lower;
  auto fill = [&](T x, const typename SolverT::spectrum_type& s) {
    m.gyricity = x;
    m.omega_lower = s.roots[c.lower - 1].omega;
    m.omega_upper = s.roots[c.lower].omega;
    m.gap = m.omega_upper - m.omega_lower;
    m.status = worst(s.roots[c.lower - 1].status, s.roots[c.lower].status);
  };
  const std::size_t n = grid.size();
  const T centre = grid.at(c.index);
  // Ω = 0 starting the grid: every branch is even in Ω, so a gap rising from there has its
  // minimum exactly at 0.
  if (c.at_end && c.index == 0 && centre == 0) {
    fill(centre, solver.solve(centre));
    m.evaluations = 1;
    m.kind = CrossingKind::avoided;
  } else if (c.at_end) {
    fill(centre, solver.solve(centre));
    m.evaluations = 1;
    m.kind = CrossingKind::at_end;
  } else {
    std::size_t ia = c.index > 0 ? c.index - 1 : 0, ib = std::min(c.index + 1, n - 1);
    auto [fa, sa] = detail::gap_slope(solver, c.lower, grid.at(ia));
    auto [fb, sb] = detail::gap_slope(solver, c.lower, grid.at(ib));
    m.evaluations = 2;
    for (int widen = 0; widen < 8 && fa > 0 && ia > 0; ++widen, ++m.evaluations)
      std::tie(fa, sa) = detail::gap_slope(solver, c.lower, grid.at(--ia));
    for (int widen = 0; widen < 8 && fb < 0 && ib + 1 < n; ++widen, ++m.evaluations)
      std::tie(fb, sb) = detail::gap_slope(solver, c.lower, grid.at(++ib));
    if (!(fa <= 0 && fb >= 0)) {  // no sign change (or NaN): report the grid point
      fill(centre, solver.solve(centre));
      ++m.evaluations;
      m.kind = CrossingKind::not_located;
      return m;
    }
    T a = grid.at(ia), b = grid.at(ib);
    if (fa == 0 || fb == 0) {
      a = b = fa == 0 ? a : b;
    } else {
      const T ulp8 = 8 * std::numeric_limits<T>::epsilon() * std::max(std::abs(a), std::abs(b));
      const T width = 2 * std::max(T(options.tolerance), ulp8);
      auto tol = [width](T x, T y) { return std::abs(y - x) <= width; };
      auto f = [&](T x) { return detail::gap_slope(solver, c.lower, x).first; };
      std::uintmax_t iterations = static_cast<std::uintmax_t>(options.max_iterations);
      try {
        std::tie(a, b) = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, iterations);
      } catch (const std::exception&) {  // Boost's evaluation error: treat as not located
        iterations = static_cast<std::uintmax_t>(options.max_iterations);
      }
      m.evaluations += static_cast<int>(iterations);
      if (!tol(a, b)) {
        fill(centre, solver.solve(centre));
        m.kind = CrossingKind::not_located;
        return m;
      }
    }
    const T x = a + (b - a) / 2;
    const auto [fx, sx] = detail::gap_slope(solver, c.lower, x);
    (void)fx;
    fill(x, sx);
    m.gyricity_error = (b - a) / 2;
    ++m.evaluations;
    // A kink is a crossing: the gap is no larger than the jump of its slope across the final
    // bracket allows, or than the rounding of the two roots.
    const T ga = detail::gap_slope(solver, c.lower, a).first;
    const T gb = detail::gap_slope(solver, c.lower, b).first;
    m.evaluations += 2;
    const T jump = std::abs(gb - ga) * std::max(b - a, T(options.tolerance));
    const T rounding = T(64) * std::numeric_limits<T>::epsilon() * m.omega_upper +
                       T(2 * solver.options().rel_tol) * m.omega_upper;
    m.kind = m.gap <= jump + rounding ? CrossingKind::crossing : CrossingKind::avoided;
  }
  if (m.gap <= T(2 * solver.options().rel_tol) * m.omega_upper) m.kind = CrossingKind::crossing;
  if (!usable(m.status)) m.kind = CrossingKind::not_located;
  return m;
}

/// Sweeps the grid and locates every local minimum of every consecutive gap, in order of Ω.
template <class SolverT, class T = typename SolverT::real_type>
std::vector<GapMinimum<T>> gap_minima(const SolverT& solver, const Grid<T>& grid,
                                      CrossingOptions options = {}, int threads = 0) {
  GapScanner<T> scan(grid, options, detail::branch_count(solver, 0));
  sweep_blocks(
      solver, grid,
      [&](const typename SolverT::spectrum_type* s, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) scan.add(s[i].roots.data());
      },
      threads);
  std::vector<GapMinimum<T>> out;
  for (const auto& c : scan.finish()) out.push_back(locate_gap_minimum(solver, grid, c, options));
  return out;
}

}  // namespace perpgyro
