// The determinant solver's robust path (docs/equations.md §12.5): counts at the Ω = 0
// frequencies split the axis, clusters are bisected on the count, and each isolated root is
// refined by safeguarded Newton. Included by solve/gyroscopic.hpp, out of the class so that
// `extern template` keeps it in the compiled library.
#pragma once

#include <algorithm>
#include <cmath>

#include <perpgyro/solve/gyroscopic.hpp>

namespace perpgyro {

// Robust path: counts at the Ω = 0 frequencies split the axis; clusters are bisected further.
template <class T, int N>
void GyroscopicSolver<T, N>::bisection(const CharacteristicFunction<T, N>& f,
                                         Spectrum<T, N>& out, T gyricity) const {
  const int n = f.degree();
  Work work{f, out, 0};
  T top = d_.lambda_r[n - 1];
  if (n > 2) top = std::max(top, d_.mu_r[n - 3]);
  top = std::max(top, std::pow(d_.I1_over_I0 * gyricity, 2)) * 2;
  int n_top = f.count_moving(top);
  for (int i = 0; n_top < n && i < Tolerances<T>::max_doublings && std::isfinite(top); ++i)
    n_top = f.count_moving(top *= 2);
  if (n_top != n) return;  // status failed
  T lo = 0;
  int n_lo = 0;
  for (int i = 0; i <= n; ++i) {
    const T hi = (i < n) ? f.off_pole(d_.lambda_r[i]) : top;
    if (hi <= lo) continue;
    const int n_hi = (i < n) ? f.count_moving_if_clear(hi) : n_top;
    if (n_hi < 0) continue;  // λ_i within rounding of a root: the next split point serves
    isolate(work, lo, n_lo, hi, std::max(n_lo, n_hi), 0);
    if (n_hi >= n_lo) lo = hi, n_lo = n_hi;
  }
}

// Splits (lo, hi], holding roots n_lo+1 .. n_hi, until each part holds one root.
template <class T, int N>
void GyroscopicSolver<T, N>::isolate(Work& work, T lo, int n_lo, T hi, int n_hi,
                                     int depth) const {
  if (n_hi <= n_lo) return;
  if (n_hi - n_lo == 1) {
    refine(work, lo, hi, n_lo);
    return;
  }
  const T width_floor = std::max(tol_.request, 16 * eps()) * hi;
  const bool splittable = hi - lo > width_floor && depth < Tolerances<T>::max_bisection_depth;
  T mid = split(lo, hi);
  int n_mid = -1;
  // a point within rounding of a root gives no count: two more beside it
  for (int attempt = 0; splittable && n_mid < 0 && attempt < 3; ++attempt) {
    if (attempt > 0) mid = lo + (hi - lo) * (attempt == 1 ? T(0.375) : T(0.625));
    n_mid = work.f.count_moving_if_clear(mid);
    ++work.bisections;
  }
  if (n_mid < n_lo || n_mid > n_hi) {
    // Unresolvable cluster: too close to separate, or counts inconsistent through rounding.
    cluster(work, lo, hi, n_lo, n_hi, !splittable ? Status::multiple : Status::ill_conditioned);
    return;
  }
  isolate(work, lo, n_lo, mid, n_mid, depth + 1);
  isolate(work, mid, n_mid, hi, n_hi, depth + 1);
}

template <class T, int N>
void GyroscopicSolver<T, N>::cluster(Work& work, T lo, T hi, int n_lo, int n_hi,
                                     Status st) const {
  const T s = lo + (hi - lo) / 2;
  const auto v = work.f(s);
  for (int k = n_lo; k < n_hi; ++k) {
    Root<T>& r = work.out.roots[k];
    r.omega = std::sqrt(s);
    r.multiplicity = n_hi - n_lo;
    r.status = st;
    r.iterations = work.bisections;
    r.residual = std::abs(v.f) / std::max(std::abs(v.df * s), v.scale * eps());
  }
  work.bisections = 0;
}

// One simple root in (lo, hi): f has sign (−1)^k at lo and (−1)^(k+1) at hi.
template <class T, int N>
void GyroscopicSolver<T, N>::refine(Work& work, T lo, T hi, int k) const {
  const T sign_lo = (k % 2) ? T(-1) : T(1);
  const T tol = tol_.request;
  int it = work.bisections;
  work.bisections = 0;
  // first iterate: a Newton step from whichever end lands inside the bracket
  T x = split(lo, hi);
  {
    const auto vl = work.f(lo), vh = work.f(hi);
    const T xl = lo - vl.f / vl.df, xh = hi - vh.f / vh.df;
    const bool l_in = xl > lo && xl < hi, h_in = xh > lo && xh < hi;
    if (l_in && (!h_in || xl - lo < hi - xh)) x = xl;
    else if (h_in) x = xh;
    it += 2;
  }
  T step = hi - lo, step_before = step;
  typename CharacteristicFunction<T, N>::Value v{};
  Status st = Status::not_converged;
  for (; it < opt_.max_iterations; ++it) {
    v = work.f(x);
    if (v.f == 0) {
      st = Status::ok;
      step = 0;
      break;
    }
    if ((v.f > 0) == (sign_lo > 0)) lo = x; else hi = x;
    T xn = x - v.f / v.df;
    const bool outside = !(xn > lo && xn < hi);
    const bool slow = std::abs(xn - x) > step_before / 2;
    if (outside || slow) xn = split(lo, hi);
    step_before = step;
    step = std::abs(xn - x);
    x = xn;
    if (step <= tol * x || hi - lo <= tol * x) {
      st = Status::ok;
      break;
    }
    if (hi - lo <= 4 * eps() * x) {  // the bracket cannot shrink further in this precision
      st = Status::ill_conditioned;
      break;
    }
  }
  if (st == Status::not_converged) x = split(lo, hi);
  finish(work.f, work.out.roots[k], x, st, it + 1);
}

}  // namespace perpgyro
