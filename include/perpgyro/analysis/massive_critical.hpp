// Critical speeds with beams of mass (docs/equations.md §26.7): where the N lowest branches
// meet the line ω = kΩ, located by bisection on the Wittrick–Williams count taken on the line
// itself, which counts the branches below it.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

/// The crossings of the `branches` lowest branches with the line ω = kΩ, Ω > 0, ascending in
/// branch and then in Ω. A branch that stays above the line (the nutation branch when
/// I1/I0 ≥ k) has no entry: fewer rows than branches.
template <class T>
struct MassiveCriticalSpeeds {
  T order = 1;
  std::vector<CriticalSpeed<T>> crossings;
  Status status = Status::failed;  ///< the worst status of the crossings (ok when none)
  /// the scan's step in Ω [rad/s]: two crossings of one branch closer than this can be missed
  T resolution = 0;
  /// the branches (1-based, ascending) with no crossing: they stay above the line
  std::vector<int> above;
};

namespace detail {

// N(Ω), the branches below the line at Ω: the count of §26.5 at ω = kΩ.
template <class T>
struct LineCount {
  const MassiveSolver<T>& solver;
  T k;
  int operator()(T gyricity) const { return solver.count(k * gyricity, gyricity); }
};

// The jumps of N between lo and hi (N(lo) = n_lo, N(hi) = n_hi), bisected until the bracket is
// within rel_tol: each jump between levels j − 1 and j is a crossing of branch j.
template <class T>
void locate_jumps(const LineCount<T>& n, T lo, int n_lo, T hi, int n_hi, T tol, int depth,
                  std::vector<CriticalSpeed<T>>& out) {
  if (n_lo == n_hi) return;
  if (hi - lo <= tol * hi || depth > 200) {
    const T at = (lo + hi) / 2;
    const int step = std::abs(n_hi - n_lo);
    for (int j = std::min(n_lo, n_hi) + 1; j <= std::max(n_lo, n_hi); ++j) {
      CriticalSpeed<T> c;
      c.branch = j;
      c.gyricity = at;
      c.omega = n.k * at;
      // one bracket, several branches: they meet the line together (a multiple root there)
      c.status = depth > 200 ? Status::failed : step > 1 ? Status::multiple : Status::ok;
      c.mismatch = (hi - lo) / hi;  // the certified bracket's relative width
      out.push_back(c);
    }
    return;
  }
  const T mid = (lo + hi) / 2;
  const int n_mid = n(mid);
  locate_jumps(n, lo, n_lo, mid, n_mid, tol, depth + 1, out);
  locate_jumps(n, mid, n_mid, hi, n_hi, tol, depth + 1, out);
}

}  // namespace detail

/// Every crossing of the `branches` lowest branches (1..200) with ω = kΩ, k > 0. The count
/// on the line is scanned at `scan` points up to where it first exceeds `branches`, and every
/// change of it is bisected to rel_tol (of the solver's options) in Ω: each crossing is
/// certified by the count, to the bracket's width. Two crossings of one branch within one scan
/// step (a branch touching the line) cancel in the count and are not seen. ParameterError for
/// k ≤ 0, non-finite k, or branches out of range.
template <class T>
MassiveCriticalSpeeds<T> massive_critical_speeds(const MassiveSolver<T>& solver, T k,
                                                 int branches, int scan = 4096,
                                                 T rel_tol = T(1e-14)) {
  solver.check_branches(branches);
  if (!(k > 0) || !std::isfinite(static_cast<double>(k)))
    throw ParameterError("order", "the order k must be finite and > 0");
  const detail::LineCount<T> n{solver, k};
  MassiveCriticalSpeeds<T> out;
  out.order = k;
  out.status = Status::ok;
  // the top of the scan: N(Ω) > branches there (a branch staying above the line stays above
  // every higher one at large Ω only if it is the nutation branch: the beams' own modes do not
  // rise with Ω, so N grows without bound)
  T top = solver.solve(T(0), 1).roots[0].omega / k;
  if (!(top > 0) || !std::isfinite(static_cast<double>(top))) {
    out.status = Status::failed;
    return out;
  }
  // N stuck for 16 doublings (a factor 65 536): the branches left above the line stay there
  // (massless beams, whose nutation branch rises at least as fast as the line)
  int last = n(top), stuck = 0;
  while (last <= branches && stuck < 16) {
    top *= 2;
    const int now = n(top);
    stuck = now == last ? stuck + 1 : 0;
    last = now;
  }
  if (stuck == 16) top = std::ldexp(top, -16);  // the scan ends where N last changed
  const T step = top / T(scan);
  out.resolution = step;
  T lo = 0;
  int n_lo = 0;  // at Ω → 0 the line lies below every branch
  for (int i = 1; i <= scan; ++i) {
    const T hi = i == scan ? top : step * T(i);
    const int n_hi = n(hi);
    detail::locate_jumps(n, lo, n_lo, hi, n_hi, rel_tol, 0, out.crossings);
    lo = hi, n_lo = n_hi;
  }
  out.crossings.erase(std::remove_if(out.crossings.begin(), out.crossings.end(),
                                     [&](const CriticalSpeed<T>& c) { return c.branch > branches; }),
                      out.crossings.end());
  std::stable_sort(out.crossings.begin(), out.crossings.end(),
                   [](const CriticalSpeed<T>& a, const CriticalSpeed<T>& b) {
                     return a.branch < b.branch;
                   });
  std::vector<bool> met(static_cast<std::size_t>(branches) + 1, false);
  for (const CriticalSpeed<T>& c : out.crossings) {
    out.status = worst(out.status, c.status);
    met[static_cast<std::size_t>(c.branch)] = true;
  }
  for (int j = 1; j <= branches; ++j)
    if (!met[static_cast<std::size_t>(j)]) out.above.push_back(j);
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template MassiveCriticalSpeeds<double> massive_critical_speeds(const MassiveSolver<double>&,
                                                                      double, int, int, double);
#endif

}  // namespace perpgyro
