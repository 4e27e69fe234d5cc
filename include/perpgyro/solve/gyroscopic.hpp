// The determinant solver for any gyroscopic system with a rank-2 gyroscopic term
// (docs/equations.md §12): every eigenfrequency ω > 0 of K − ω²M + iωΩG at a given gyricity Ω, each
// certified by the inertia count and polished to the requested accuracy.
//
// With s = ω², det P / det K = f(s) = Π_i (1 − s/λ_i) − c Ω² s Π_j (1 − s/μ_j), where λ are the
// squared frequencies at Ω = 0 and μ those with the two gyroscopic DOFs a, b locked; both are
// Ω-independent and computed once. The number of negative eigenvalues of P(ω) (= the number of
// eigenfrequencies below ω) follows from Haynsworth's inertia additivity over the (a, b) block:
// N(s) = #{μ_j < s} + the negative count of the 2×2 Hermitian Schur complement, whose
// determinant has the sign of f(s)·(−1)^{#μ<s} and whose entry S_aa has the sign
// (−1)^{#ν<s + #μ<s}, ν being the squared frequencies with b alone locked.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <perpgyro/solve/characteristic.hpp>
#include <perpgyro/solve/extrapolation.hpp>
#include <perpgyro/solve/result.hpp>
#include <perpgyro/solve/spectral_data.hpp>

namespace perpgyro {

/// What a sweep carries from one Ω point to the next: the roots of f (s = ω² of the modes that
/// move with Ω) at the last few points, newest first. Start each run of points with a
/// default-constructed one; a point whose roots are not all simple and certified resets it.
template <class T, int N>
struct Continuation {
  static constexpr int depth = 8;  ///< extrapolation in Ω over 8 points (degree 7)
  int points = 0;                  ///< filled entries below (0 .. depth)
  /// The last point's roots all lay within the tolerance of their extrapolated guesses: the
  /// next point is tried at its guesses first, before any Halley step (§12.5).
  bool settled = false;
  std::array<T, depth> gyricity{};
  std::array<std::array<T, N>, depth> s{};
};

/// The cold start's routes one at a time, whichever `solve` would take: defined by the tests,
/// so that each fallback is checked on its own.
template <class Solver>
struct ColdRoutes;

/// Eigenfrequencies of an N-DOF gyroscopic system at any gyricity, from its spectral data.
/// `solve` is const, allocation-free and safe to call from many threads.
template <class T, int N>
class GyroscopicSolver {
 public:
  static constexpr int branches = N;
  using spectrum_type = Spectrum<T, N>;
  using continuation_type = Continuation<T, N>;
  using real_type = T;

  GyroscopicSolver(const SpectralData<T, N>& d, SolverOptions options)
      : opt_(options), d_(d), inv_(d),
        tol_(options) {
    options.validate();
  }

  const SolverOptions& options() const noexcept { return opt_; }
  const SpectralData<T, N>& spectral() const noexcept { return d_; }

  /// All N eigenfrequencies at gyricity Ω [rad/s], ascending, with per-root status.
  Spectrum<T, N> solve(T gyricity) const noexcept { return solve(gyricity, nullptr); }

  /// The same, started from the roots at the previous points of a sweep held in `c` (and
  /// recorded there for the next point): Halley steps from extrapolated guesses, accepted under
  /// the same inertia-count certificate as `solve(Ω)`, which is the fallback. The result agrees
  /// with `solve(Ω)` to the requested accuracy, not bit for bit.
  Spectrum<T, N> solve(T gyricity, Continuation<T, N>& c) const noexcept {
    return solve(gyricity, &c);
  }

 private:
  template <class Solver>
  friend struct ColdRoutes;

  // Defined out of the class, so that `extern template` (PERPGYRO_EXTERN_TEMPLATES) keeps
  // the solver's instantiation out of every translation unit that only calls it.
  Spectrum<T, N> solve(T gyricity, Continuation<T, N>* c) const noexcept;

  static void record(Continuation<T, N>& c, T gyricity, const std::array<T, N>& s, int n,
                     bool simple, bool settled) {
    c.settled = settled;
    if (!simple || n < 1) {
      c.points = 0;
      return;
    }
    for (int j = Continuation<T, N>::depth - 1; j > 0; --j) c.gyricity[j] = c.gyricity[j - 1], c.s[j] = c.s[j - 1];
    c.gyricity[0] = gyricity;
    c.s[0] = s;
    c.points = std::min(c.points + 1, Continuation<T, N>::depth);
  }

  // Continuation path: guesses extrapolated (Lagrange, in Ω) from the recorded points, all
  // roots refined side by side by Halley's method, then the count certificate.
  bool continued(const CharacteristicFunction<T, N>& f, const Continuation<T, N>& c, T gyricity,
                 Spectrum<T, N>& out, bool& settled) const {
    const int n = f.degree();
    std::array<T, Continuation<T, N>::depth> w{};  // Lagrange weights at `gyricity`
    if (!detail::lagrange_weights(c.gyricity, c.points, gyricity, w)) return false;
    std::array<T, N> x{};
    for (int k = 0; k < n; ++k) {
      T g = 0;
      for (int i = 0; i < c.points; ++i) g += w[i] * c.s[i][k];
      // a wild extrapolation (fast-moving branch, large step) falls back to the last value
      if (!(g > 0) || (k > 0 && !(g > x[k - 1]))) g = c.s[0][k];
      if (!(g > 0) || (k > 0 && !(g > x[k - 1]))) return false;
      x[k] = g;
    }
    // a settled sweep (§12.5): the guesses may be the roots already, to the tolerance; the
    // evaluation the certificate needs is then the only one
    if (c.settled && at_guesses(f, x, out)) return settled = true;
    const std::array<T, N> guess = x;
    if (!polish(f, x, out)) return false;
    settled = true;
    for (int k = 0; k < n; ++k) settled &= std::abs(x[k] - guess[k]) <= tol_.polish * x[k];
    return true;
  }

  // The guesses x accepted as they are when f's Newton step there is within the tolerance for
  // every root, and the certificate holds: polish's final test and its output, without a step.
  bool at_guesses(const CharacteristicFunction<T, N>& f, std::array<T, N>& x,
                  Spectrum<T, N>& out) const {
    const int n = f.degree();
    for (int k = n; k < N; ++k) x[k] = x[n - 1];
    std::array<typename CharacteristicFunction<T, N>::Value, N> fin;
    f.values(x, fin);
    for (int k = 0; k < n; ++k)
      if (!converged(fin[k], x[k])) return false;
    if (!certified(f, x, fin, n)) return false;
    accept(x, fin, out, {}, n);
    return true;
  }

  // Cold start, all roots at once (docs/equations.md §12.5): each root's estimate with the
  // other factors of f frozen, then Aberth's steps side by side and the certificate.
  // Laguerre's iteration, one root after the other, is the fallback. Not inlined: in `solve`
  // it moved the continuation's loop and slowed swept points by a few per cent.
  [[gnu::noinline]] bool guessed(const CharacteristicFunction<T, N>& f,
                                 Spectrum<T, N>& out) const {
    const int n = f.degree();
    if (n < 2) return false;
    std::array<T, N> x;
    f.guesses(x, Tolerances<T>::guess_passes);
    for (int k = 0; k < n; ++k)
      if (!(x[k] > (k ? x[k - 1] : T(0)))) return false;
    return polish<true>(f, x, out);
  }

  // Halley steps on all roots side by side from the increasing guesses x, then the certificate.
  // Aberth (the cold start's rough guesses): Newton's step on f deflated by the other
  // approximations instead, which keeps two from converging to one root; a step past 0 is
  // halved, and the roots, found in any order, are sorted.
  // Halley's method is cubic: a root whose Newton step falls below `halley_done` is taken to be
  // within the tolerance after that step, which the evaluation at the final point (needed for
  // the certificate anyway) then confirms; this saves one evaluation of f, f′, f″ per point.
  template <bool Aberth = false>
  bool polish(const CharacteristicFunction<T, N>& f, std::array<T, N>& x,
              Spectrum<T, N>& out) const {
    const int n = f.degree();
    for (int k = n; k < N; ++k) x[k] = x[n - 1];  // unused lanes: harmless copies
    std::array<bool, N> done{};
    std::array<int, N> its{};
    std::array<typename CharacteristicFunction<T, N>::Value2, N> v;
    std::array<typename CharacteristicFunction<T, N>::Value, N> fin;
    int left = n;
    for (int it = 1;; ++it) {
      if (left == 0) {
        f.values(x, fin);
        for (int k = 0; k < n; ++k)
          if (!converged(fin[k], x[k])) done[k] = false, ++left;
        if (left == 0) break;
      }
      const int most = Aberth ? Tolerances<T>::max_aberth_steps : 8;
      if (it > most || it > opt_.max_iterations) return false;  // not converging: cold start
      f.with_curvature(x, v);
      std::array<T, N> before;  // Aberth: the approximations the steps deflate by
      if constexpr (Aberth) before = x;
      for (int k = 0; k < n; ++k) {
        if (done[k]) continue;
        its[k] = it;
        const auto& e = v[k];
        if (e.f == 0) {
          done[k] = true, --left;
          continue;
        }
        T step;
        if constexpr (Aberth) {
          T g = e.df / e.f;
          for (int j = 0; j < n; ++j)
            if (j != k) g -= 1 / (before[k] - before[j]);
          step = 1 / g;
          // a step past 0 is halved: the simultaneous steps recover
          if (std::isfinite(step) && !(x[k] - step > 0)) step = x[k] / 2;
        } else {
          const T den = 2 * e.df * e.df - e.f * e.d2f;
          step = den > 0 ? 2 * e.f * e.df / den : e.f / e.df;  // Halley, else Newton
        }
        if (!std::isfinite(step) || !(x[k] - step > 0)) return false;
        x[k] -= step;
        // judged by the Newton step f/f′: Halley's also vanishes at an extremum of f, not a root
        if (std::abs(e.f) <= tol_.halley_done * x[k] * std::abs(e.df)) done[k] = true, --left;
      }
    }
    if constexpr (Aberth) {  // found in any order: sorted (insertion, n <= N), with their values
      for (int k = 1; k < n; ++k)
        for (int j = k; j > 0 && x[j] < x[j - 1]; --j) {
          std::swap(x[j], x[j - 1]);
          std::swap(fin[j], fin[j - 1]);
          std::swap(its[j], its[j - 1]);
        }
    }
    for (int k = 1; k < n; ++k)
      if (!(x[k] > x[k - 1])) return false;
    if (!certified(f, x, fin, n)) return false;
    accept(x, fin, out, its, n);
    return true;
  }

  // polish's final test, and at_guesses': f's Newton step |f/f′| at s within the tolerance.
  bool converged(const typename CharacteristicFunction<T, N>::Value& v, T s) const {
    return std::abs(v.f) <= tol_.polish * s * std::abs(v.df);
  }

  // Certified roots x (f there: fin) into out, with the Newton step from the final evaluation,
  // for free: it stays inside the certified neighbourhood (within |f/f′| ≤ tol · s); the
  // residual reported is the one before it.
  void accept(const std::array<T, N>& x,
              const std::array<typename CharacteristicFunction<T, N>::Value, N>& fin,
              Spectrum<T, N>& out, const std::array<int, N>& its, int n) const {
    for (int k = 0; k < n; ++k)
      finish(out.roots[k], x[k], fin[k], Status::ok, its[k] + 1,
             fin[k].df != 0 ? x[k] - fin[k].f / fin[k].df : x[k]);
  }

  // The certificate of n increasing approximations s with f and f′ there (fin). The count
  // puts exactly one root of f in each interval between consecutive probes (midpoints between
  // the s, below the first, above the last). f has only real roots, so f′/f = Σ 1/(s − r_i)
  // puts a root within n |f/f′| of s (rounding in f included); that neighbourhood must lie
  // inside s's own interval, so the root there is the one s stands for, and none is taken twice.
  bool certified(const CharacteristicFunction<T, N>& f, const std::array<T, N>& s,
                 const std::array<typename CharacteristicFunction<T, N>::Value, N>& fin,
                 int n) const {
    std::array<T, N + 1> probe;
    probe[0] = s[0] / 2;
    for (int k = 0; k + 1 < n; ++k) probe[k + 1] = split(s[k], s[k + 1]);
    for (int k = n; k <= N; ++k) probe[k] = 2 * s[n - 1];
    for (int k = 0; k < n; ++k) {  // reach < the distance to either probe, times |f′|
      const T reach = n * (std::abs(fin[k].f) + 8 * eps() * fin[k].scale);
      const T df = std::abs(fin[k].df);
      if (!(reach < (s[k] - probe[k]) * df && reach < (probe[k + 1] - s[k]) * df)) return false;
    }
    std::array<int, N + 1> count;
    f.count_moving(probe, count);
    for (int k = 0; k < n; ++k)
      if (count[k] != k) return false;
    return count[n] == n;
  }

  struct Work {
    const CharacteristicFunction<T, N>& f;
    Spectrum<T, N>& out;
    int bisections;  ///< count evaluations spent isolating, charged to the next root found
  };

  static constexpr T eps() { return std::numeric_limits<T>::epsilon(); }

  // The robust path (solve/gyroscopic_bisection.hpp): bisection on the count, then
  // safeguarded Newton in each isolating bracket.
  void bisection(const CharacteristicFunction<T, N>& f, Spectrum<T, N>& out, T gyricity) const;
  void isolate(Work& work, T lo, int n_lo, T hi, int n_hi, int depth) const;
  void cluster(Work& work, T lo, T hi, int n_lo, int n_hi, Status st) const;
  void refine(Work& work, T lo, T hi, int k) const;

  // A mode taken out as decoupled had λ and μ equal to rounding (fixed_gap = 1/μ − 1/λ). Where
  // the gap is not zero, f differs from (1 − s/λ) f_r, f_r the reduced f, by
  // e(s) = cΩ² q(s) s gap: a root r of f_r moves by about e / ((1 − r/λ) f_r′(r)), the fixed
  // one by e(λ) / f_r(λ), both at most √|e(λ) / (λ f_r′(λ))| (the pair at a crossing). Roots
  // moved by more than the tolerance are flagged.
  void check_decoupled(const CharacteristicFunction<T, N>& f, Spectrum<T, N>& moving,
                       std::array<Status, N>& fixed_status) const {
    const T tol = tol_.polish;
    auto flag = [tol](T shift, T pair) {
      shift = std::min(std::abs(shift), pair);
      if (shift <= tol) return Status::ok;
      return shift <= T(Tolerances<T>::usable_limit) ? Status::ill_conditioned : Status::failed;
    };
    std::array<T, N> pair{};
    std::array<bool, N> coupled{};
    bool any = false;
    for (int j = 0; j < d_.decoupled; ++j) {
      fixed_status[j] = Status::ok;
      const T lam = d_.fixed[j];
      const T e = f.gyroscopic_term(lam) * lam * d_.fixed_gap[j];
      if (e == 0) continue;
      const auto v = f(lam);
      pair[j] = std::sqrt(std::abs(e / (lam * v.df)));
      fixed_status[j] = flag(e / v.f, pair[j]);
      coupled[j] = any = true;
    }
    if (!any) return;
    for (int k = 0; k < f.degree(); ++k) {
      Root<T>& r = moving.roots[k];
      if (!usable(r.status)) continue;
      const T s = r.omega * r.omega;
      const T g = f.gyroscopic_term(s) / f(s).df;  // once per root, for every mode
      for (int j = 0; j < d_.decoupled; ++j)
        if (coupled[j])
          r.status = worst(r.status, flag(g * d_.fixed_gap[j] / (1 - s / d_.fixed[j]), pair[j]));
    }
  }

  // The first n roots of `moving` and the decoupled modes, ascending, into out.
  void merge(const Spectrum<T, N>& moving, int n, const std::array<Status, N>& fixed_status,
             Spectrum<T, N>& out) const {
    int i = 0, j = 0;
    for (int k = 0; k < branches; ++k) {
      const bool take_fixed =
          j < d_.decoupled && (i >= n || !(moving.roots[i].omega * moving.roots[i].omega <
                                           d_.fixed[j]));
      if (take_fixed) {
        Root<T>& r = out.roots[k];
        r.status = fixed_status[j];
        r.omega = std::sqrt(d_.fixed[j++]);
        r.multiplicity = 1;
        r.iterations = 0;
        r.residual = 0;
      } else {
        out.roots[k] = moving.roots[i++];
      }
    }
  }

  // Ω = 0: f(s) = Π(1 − s/λ_i) exactly, the roots are the λ_i.
  void at_rest(Spectrum<T, N>& out) const {
    for (int k = 0; k < branches;) {
      int n = 1;
      while (k + n < branches && d_.lambda[k + n] - d_.lambda[k] <= Tolerances<T>::at_rest_eps * eps() * d_.lambda[k + n])
        ++n;
      for (int j = k; j < k + n; ++j) {
        Root<T>& r = out.roots[j];
        r.omega = std::sqrt(d_.lambda[j]);
        r.multiplicity = n;
        r.status = n > 1 ? Status::multiple : Status::ok;
        r.iterations = 0;
        r.residual = 0;
      }
      k += n;
    }
  }

  // Fast path. f is a real polynomial in s (degree N less the decoupled modes) whose roots are all real and positive,
  // so Laguerre's iteration started left of all remaining roots climbs monotonically to the
  // nearest one; deflating the roots already found makes that the next root. The result is
  // accepted only if the inertia count then certifies one root between consecutive midpoints;
  // otherwise the bisection path takes over.
  bool laguerre(const CharacteristicFunction<T, N>& f, Spectrum<T, N>& out) const {
    const T tol = tol_.polish;
    const int n = f.degree();
    std::array<T, branches> s{};
    std::array<int, branches> its{};
    std::array<Status, branches> st{};
    std::array<T, N> guess;  // the middle roots' estimates of §12.5, two passes
    f.guesses(guess, 2);
    for (int k = 0; k < n; ++k) {
      // Start left of root k: root k moves from λ_k (Ω = 0) towards μ_{k−1} (Ω → ∞), so it is
      // not below min(λ_k, μ_{k−1}) (a heuristic; the certificate below does not rely on it).
      // Stay clear of the deflated root: closer, 1/(x − s_j) cancels the digits of G.
      T x = f.lowest_guess();
      if (k > 0) {
        x = s[k - 1] * (1 + T(1e-3));
        if (k < n - 1) x = std::max(x, guess[k]);
        else x = std::max(x, d_.lambda_r[k]);
      }
      const T degree = T(n - k);
      st[k] = Status::not_converged;
      T previous = std::numeric_limits<T>::infinity();
      for (its[k] = 1; its[k] <= opt_.max_iterations; ++its[k]) {
        const auto v = f.with_curvature(x);
        if (v.f == 0) {
          st[k] = Status::ok;
          break;
        }
        const T inv_f = 1 / v.f;
        T G = v.df * inv_f, H = G * G - v.d2f * inv_f;
        for (int j = 0; j < k; ++j) {
          const T r = 1 / (x - s[j]);
          G -= r;
          H -= r * r;
        }
        const T R = std::sqrt(std::max(T(0), (degree - 1) * (degree * H - G * G)));
        const T step = degree / (G < 0 ? G - R : G + R);
        if (!std::isfinite(step)) break;
        x -= step;
        // Laguerre converges cubically: with the rate measured from the last two steps, the
        // error left after this one is about rate·|step|³, so a confirming iteration is rarely
        // needed.
        const T a = std::abs(step), rate = a / (previous * previous * previous);
        const bool predicted = previous < T(1e-2) * x && rate * a * a * a <= T(0.01) * tol * x;
        if (a <= tol * x || predicted) {
          st[k] = Status::ok;
          break;
        }
        previous = a;
        if (std::abs(step) <= 4 * eps() * x) {
          st[k] = Status::ill_conditioned;
          break;
        }
      }
      if (st[k] == Status::not_converged || !(x > (k ? s[k - 1] : T(0)))) return false;
      s[k] = x;
    }
    for (int k = n; k < N; ++k) s[k] = s[n - 1];
    std::array<typename CharacteristicFunction<T, N>::Value, N> fin;
    f.values(s, fin);
    if (!certified(f, s, fin, n)) return false;
    for (int k = 0; k < n; ++k) finish(out.roots[k], s[k], fin[k], st[k], its[k] + 1);
    return true;
  }

  // Fills a simple root at x, estimating from the rounding in f whether `st` can stand.
  void finish(const CharacteristicFunction<T, N>& f, Root<T>& r, T x, Status st,
              int iterations) const {
    finish(r, x, f(x), st, iterations);
  }

  // The same with f evaluated at x already; the root reported is √reported (x, or the Newton
  // step from it).
  void finish(Root<T>& r, T x, const typename CharacteristicFunction<T, N>::Value& v, Status st,
              int iterations) const {
    finish(r, x, v, st, iterations, x);
  }
  void finish(Root<T>& r, T x, const typename CharacteristicFunction<T, N>::Value& v, Status st,
              int iterations, T reported) const {
    r.omega = std::sqrt(reported);
    r.iterations = iterations;
    r.multiplicity = 1;
    const T slope = std::max(std::abs(v.df * x), std::numeric_limits<T>::min());
    r.residual = std::abs(v.f) / slope;
    // rounding in f bounds the attainable relative accuracy in s by about 8 ε scale / |s f'|,
    // in ω by half that: compared with the request as 8 ε scale against 2 tol |s f'|
    const bool attainable = 8 * eps() * v.scale <= 2 * tol_.request * slope;
    if (st == Status::ok && !attainable) st = Status::ill_conditioned;
    if (st == Status::ill_conditioned && attainable) st = Status::ok;
    r.status = st;
  }

  static T split(T lo, T hi) {
    if (lo > 0 && hi > 4 * lo) return std::sqrt(lo * hi);
    return lo + (hi - lo) / 2;
  }

  SolverOptions opt_;
  SpectralData<T, N> d_;
  typename CharacteristicFunction<T, N>::Inverses inv_;
  Tolerances<T> tol_;
};

template <class T, int N>
Spectrum<T, N> GyroscopicSolver<T, N>::solve(T gyricity,
                                             Continuation<T, N>* c) const noexcept {
  Spectrum<T, N> out;
  out.gyricity = gyricity;
  if (!std::isfinite(static_cast<double>(gyricity)) || !d_.valid) {
    if (c) c->points = 0;
    return out;
  }
  const CharacteristicFunction<T, N> f(d_, std::abs(gyricity), inv_);
  if (gyricity == 0) {
    at_rest(out);
    if (c) record(*c, gyricity, d_.lambda_r, f.degree(), d_.lambda_r[0] > 0, false);
  } else {
    // the roots of f (the modes that move with Ω), then the decoupled ones merged in
    Spectrum<T, N> moving;
    bool settled = false;
    const bool warm = c && c->points > 0 && continued(f, *c, gyricity, moving, settled);
    if (!warm && !guessed(f, moving) && !laguerre(f, moving))
      bisection(f, moving, std::abs(gyricity));
    std::array<Status, N> fixed_status{};
    check_decoupled(f, moving, fixed_status);
    merge(moving, f.degree(), fixed_status, out);
    if (c) {
      std::array<T, N> s{};
      bool simple = true;
      for (int k = 0; k < f.degree(); ++k) {
        const Root<T>& r = moving.roots[k];
        s[k] = r.omega * r.omega;
        simple &= r.multiplicity == 1 && usable(r.status);
      }
      record(*c, gyricity, s, f.degree(), simple, warm && settled);
    }
  }
  // Data at the edge of the floating-point range (overflowed or underflowed spectral data)
  // can still yield inf, NaN or unordered values: those are never passed off as usable.
  for (Root<T>& r : out.roots)
    if (!(std::isfinite(static_cast<double>(r.omega)) && r.omega > 0)) r.status = Status::failed;
  for (int k = 1; k < branches; ++k)
    if (out.roots[k].omega < out.roots[k - 1].omega)
      out.roots[k].status = out.roots[k - 1].status = Status::failed;
  // and the usable ones ascend across the failed ones too: a NaN between two roots hides
  // their disorder from the comparison of neighbours (found by fuzz_solver)
  for (bool again = true; again;) {
    again = false;
    for (int k = 0, last = -1; k < branches && !again; ++k) {
      if (!usable(out.roots[k].status)) continue;
      if (last >= 0 && out.roots[k].omega < out.roots[last].omega) {
        out.roots[k].status = out.roots[last].status = Status::failed;
        again = true;
      }
      last = k;
    }
  }
  Status st = Status::ok;
  for (const Root<T>& r : out.roots) st = worst(st, r.status);
  // Data that rounding has spoilt beyond the request cannot give an accurate root; beyond
  // 1e-6 (what ill_conditioned still promises) the values are not to be used at all.
  if (d_.accuracy > tol_.request) {
    const Status flag = d_.accuracy > T(Tolerances<T>::usable_limit) ? Status::failed : Status::ill_conditioned;
    st = worst(st, flag);
    for (Root<T>& r : out.roots) r.status = worst(r.status, flag);
  }
  if (d_.floor != Status::ok) {
    st = worst(st, d_.floor);
    for (Root<T>& r : out.roots) r.status = worst(r.status, d_.floor);
  }
  out.status = st;
  return out;
}

}  // namespace perpgyro

#include <perpgyro/solve/gyroscopic_bisection.hpp>
