// Eigenfrequencies of the perpendicular gyroscope on beams with mass (docs/equations.md §26.6):
// every branch below the N-th isolated by bisection on the Wittrick–Williams count, then
// polished by safeguarded regula falsi on the assembled determinant inside the certified
// bracket, all in double; then each root confirmed by the count in long double. The long double
// count certifies every bracket, so a root is never skipped or repeated.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <perpgyro/model/massive_frame.hpp>
#include <perpgyro/solve/extrapolation.hpp>
#include <perpgyro/solve/result.hpp>

namespace perpgyro {

/// The N lowest eigenfrequencies at one gyricity, ascending.
template <class T>
struct MassiveSpectrum {
  T gyricity = 0;
  std::vector<Root<T>> roots;
  Status status = Status::failed;  ///< the worst status of the roots
};

namespace detail {

/// Regula falsi (Illinois) on the determinant between (a, b], which holds the root numbered
/// want + 1 alone, each new point placed by the count, so the bracket stays certified whatever
/// the determinant does near a member's pole (docs/equations.md §26.6); every fourth step
/// bisects unless the last four halved the bracket. Stops at b − a ≤ tol·b, adjacent numbers
/// or max_iterations; returns the steps taken. `eval(ω)` returns a FrameCount; `seen(ω, count)`
/// is told every count taken. With `settled`, it also stops once two successive interpolated
/// points lie within tol/8 of each other, the last of them (not evaluated) in *settled (else
/// left alone): an estimate, not a certified bracket (§26.6).
template <class W, class Eval, class Seen>
int certified_regula_falsi(const Eval& eval, const Seen& seen, int want, W& a, W& b, W fa, W fb,
                           W tol, int max_iterations, W* settled = nullptr) {
  using std::abs;  // and the multiprecision types' own, by argument lookup
  int side = 0;
  int it = 0;
  W checkpoint = b - a;
  W previous = 0;  // the last interpolated point, 0 before the first
  for (; it < max_iterations && b - a > tol * b; ++it) {
    bool bisect = false;
    if (it > 0 && it % 4 == 0) {
      bisect = b - a > checkpoint / 2;
      checkpoint = b - a;
    }
    W x = (a + b) / 2;
    bool interpolated = false;
    if (!bisect && std::isfinite(static_cast<double>(fa)) &&
        std::isfinite(static_cast<double>(fb)) && (fa < 0) != (fb < 0)) {
      const W s = b - fb * (b - a) / (fb - fa);
      if (s > a && s < b) x = s, interpolated = true;
    }
    if (!(x > a && x < b)) break;  // adjacent numbers
    if (settled && interpolated) {  // settled: the estimate needs no evaluation at x
      if (previous > 0 && abs(x - previous) <= tol * x / 8) {
        *settled = x;
        return it;
      }
      previous = x;
    }
    const auto e = eval(x);
    seen(x, e.count);
    if (e.count >= want + 1) {
      b = x, fb = e.det;
      if (side == 1) fa /= 2;
      side = 1;
    } else {
      a = x, fa = e.det;
      if (side == -1) fb /= 2;
      side = -1;
    }
  }
  return it;
}

}  // namespace detail

/// The roots at the last points of a sweep, for MassiveBranches::solve(Ω, c).
template <class T>
struct MassiveContinuation {
  static constexpr int depth = 8;  ///< extrapolation in Ω over 8 points (degree 7)
  int points = 0;                  ///< filled entries below (0 .. depth)
  std::array<T, depth> gyricity{};
  std::array<std::vector<T>, depth> roots;
  /// Per root: at the last point it lay within an eighth of the tolerance of its
  /// extrapolation, so the next point takes its extrapolation straight to the long double
  /// confirmation, without the double search (docs/equations.md §26.6).
  std::vector<char> settled;
};

/// Largest number of branches one solve may ask for.
inline constexpr int max_massive_branches = 200;
/// The branches the tool and the Python package compute with mass unless told (--n-branches):
/// as many as the massless model has, 6 for the perpendicular gyroscope ...
inline constexpr int default_massive_branches = 6;
/// ... and 5 for the parallel one.
inline int default_massive_branches_of(Model m) {
  return visit_model(m, [](auto model) { return ModelTraits<decltype(model)::value>::dofs; });
}

template <class T = double, class W = typename detail::work_precision<T>::type>
class MassiveSolver {
 public:
  using work_type = W;

  /// Validates the parameters (the densities p.rho_x and p.rho_z among them) and the options
  /// (ParameterError naming the culprit) and computes the base springs once. The model is the
  /// perpendicular gyroscope, or the parallel one (docs/equations.md §26.11); ParameterError
  /// ("model") for the Ex-CTBC model.
  explicit MassiveSolver(const Parameters<T>& p, SolverOptions options = {},
                         Model model = Model::perpendicular)
      : MassiveSolver(p, springs_of(p, options), options, model) {}
  MassiveSolver(const Parameters<T>& p, Model model) : MassiveSolver(p, SolverOptions{}, model) {}

  /// The count of eigenfrequencies in (0, ω) at gyricity Ω, docs/equations.md §26.5.
  int count(T omega, T gyricity) const {
    return frame_count(frame_, work_type(omega), work_type(gyricity)).count;
  }

  const MassiveFrame<work_type>& frame() const noexcept { return frame_; }
  const SolverOptions& options() const noexcept { return options_; }

  /// ParameterError unless 1 ≤ branches ≤ 200, and on massless beams ≤ the model's DOFs
  /// (only 6, or 5 for the parallel model, exist).
  void check_branches(int branches) const {
    if (branches < 1 || branches > max_massive_branches)
      throw ParameterError("n_branches", "n_branches must be in 1..200, got " +
                                             std::to_string(branches));
    if (massless_branches_ > 0 && branches > massless_branches_)
      throw ParameterError("n_branches", "massless beams have " +
                                             std::to_string(massless_branches_) +
                                             " branches; asked for " + std::to_string(branches));
  }

  /// The `branches` lowest eigenfrequencies at gyricity Ω. ParameterError unless
  /// 1 ≤ branches ≤ 200, and ≤ 6 on massless beams (only six exist there).
  MassiveSpectrum<T> solve(T gyricity, int branches) const {
    check_branches(branches);
    return floored(cold(gyricity, branches));
  }

  /// The same, started from the roots at the previous points of a sweep held in `c` (and
  /// recorded there for the next point), docs/equations.md §26.6: each root bracketed about
  /// its extrapolation, the bracket accepted only when the count at its ends says it holds
  /// that root alone, then polished in it; solve(Ω, branches) is the fallback. The result
  /// agrees with it to the requested accuracy, not bit for bit.
  MassiveSpectrum<T> solve(T gyricity, int branches, MassiveContinuation<T>& c) const {
    check_branches(branches);
    MassiveSpectrum<T> out;
    std::vector<T> guess;
    const bool warm = continued(gyricity, branches, c, out, guess);
    if (!warm) out = cold(gyricity, branches);
    record(c, out, warm ? &guess : nullptr, options_.rel_tol);
    return floored(std::move(out));
  }

 private:
  MassiveSolver(const Parameters<T>& p, const BaseSprings<work_type>& springs,
                SolverOptions options, Model model)
      : frame_(detail::cast_parameters<work_type>(p), springs, model),
        fast_(detail::cast_parameters<double>(p), detail::cast_springs<double>(springs), model),
        scale_(initial_scale()),
        massless_branches_(p.massless_beams() ? default_massive_branches_of(model) : 0),
        options_(options),
        floor_(root_status_floor(springs)) {}

  static BaseSprings<work_type> springs_of(const Parameters<T>& p, const SolverOptions& o) {
    p.validate();
    o.validate();
    return base_springs(detail::cast_parameters<work_type>(p));
  }

  // No root is better than the springs it stands on (docs/equations.md §6.7).
  MassiveSpectrum<T> floored(MassiveSpectrum<T> s) const {
    if (floor_ == Status::ok) return s;
    s.status = worst(s.status, floor_);
    for (Root<T>& r : s.roots) r.status = worst(r.status, floor_);
    return s;
  }

  // The roots found in double on fast_, each confirmed in W (confirmed()), else found in W on
  // frame_: what is returned is certified in W either way (docs/equations.md §26.6).
  MassiveSpectrum<T> cold(T gyricity, int branches) const;
  // The search of §26.6 on `frame`, in its precision V.
  template <class V>
  MassiveSpectrum<T> cold_in(const MassiveFrame<V>& frame, T gyricity, int branches, V tol) const;

  // Each root of s is bracketed in W about its value by counts within the tolerance (or, when
  // the root lies outside, a bracket 64, 64², 64³ times wider, then polished): false unless
  // every bracket holds its root alone, s updated with the certified roots.
  bool confirmed(T gyricity, MassiveSpectrum<T>& s) const;
  double fast_tolerance() const {
    return std::max(options_.rel_tol / 4, 16 * std::numeric_limits<double>::epsilon());
  }

 private:
  // Every root with status ok is kept for the extrapolation; anything else starts afresh.
  // guess: the extrapolations the point started from (null after a cold solve), which say
  // which roots are settled.
  static void record(MassiveContinuation<T>& c, const MassiveSpectrum<T>& s,
                     const std::vector<T>* guess, double rel_tol) {
    using std::abs;
    c.settled.assign(s.roots.size(), 0);
    if (s.status != Status::ok) {
      c.points = 0;
      return;
    }
    if (guess && guess->size() == s.roots.size())
      for (std::size_t k = 0; k < s.roots.size(); ++k)
        c.settled[k] = abs(s.roots[k].omega - (*guess)[k]) <= T(rel_tol / 8) * s.roots[k].omega;
    for (int j = MassiveContinuation<T>::depth - 1; j > 0; --j) {
      c.gyricity[j] = c.gyricity[j - 1];
      std::swap(c.roots[j], c.roots[j - 1]);
    }
    c.gyricity[0] = s.gyricity;
    c.roots[0].resize(s.roots.size());
    for (std::size_t k = 0; k < s.roots.size(); ++k) c.roots[0][k] = s.roots[k].omega;
    c.points = std::min(c.points + 1, MassiveContinuation<T>::depth);
  }

  // Root k is sought in (a_k, b_k] about its extrapolation p_k, of half-width a quarter of the
  // change from the extrapolation one order lower (degree 7 against 6, ... linear against
  // constant), four times wider while the root lies outside: the bracket holds root k alone
  // when count(a_k) = k and count(b_k) = k + 1, which is all the certificate of the cold solve
  // asks. In double when mixed, then confirmed(). A settled root (mixed only) skips the double
  // search: its extrapolation goes to confirmed() as it is. False on any doubt: the caller
  // solves cold. guess: the extrapolations p_k.
  bool continued(T gyricity, int branches, const MassiveContinuation<T>& c,
                 MassiveSpectrum<T>& out, std::vector<T>& guess) const;
  template <class V>
  bool continued_in(const MassiveFrame<V>& frame, T gyricity, int branches,
                    const MassiveContinuation<T>& c, V tol, MassiveSpectrum<T>& out,
                    std::vector<T>& guess) const;

  // A frequency of the order of the lowest branches: √(k/m) of the static tip.
  work_type initial_scale() const;

  // The certified regula falsi in (a, b] (detail::certified_regula_falsi), then the root. In
  // double, when W confirms (mixed), a settled interpolation ends it: an estimate for confirmed().
  template <class V, class Eval>
  void polish(const Eval& eval, std::size_t k, V& a, V& b, V fa, V fb, V tol, Root<T>& r,
              int& evals) const {
    constexpr bool estimate = mixed && std::is_same_v<V, double>;
    V settled = 0;
    evals += detail::certified_regula_falsi(
        eval, [](V, int) {}, static_cast<int>(k), a, b, fa, fb, tol, options_.max_iterations,
        estimate ? &settled : nullptr);
    r.omega = T(settled > 0 ? settled : (a + b) / 2);
    r.iterations = evals;
    r.multiplicity = 1;
    r.residual = T((b - a) / b);  // the certified relative bracket width
    const bool within = b - a <= tol * b || settled > 0;
    r.status = within                                          ? Status::ok
               : (b - a) <= V(Tolerances<V>::usable_limit) * b ? Status::ill_conditioned
                                                               : Status::not_converged;
  }

  // Double finds the roots, W confirms them: a double evaluation costs a seventh of a long
  // double one (§26.6).
  static constexpr bool mixed = !std::is_same_v<W, double>;
  MassiveFrame<work_type> frame_;
  MassiveFrame<double> fast_;
  work_type scale_;        // initial_scale()
  int massless_branches_;  // the model's DOFs on massless beams, else 0 (no limit)
  SolverOptions options_;
  Status floor_;  // the base springs' (docs/equations.md §6.7)
};

// Out of the class, for `extern template` (solve/model_solver.hpp): compiled once.
template <class T, class W>
MassiveSpectrum<T> MassiveSolver<T, W>::cold(T gyricity, int branches) const {
  if (!std::isfinite(static_cast<double>(gyricity)))
    throw ParameterError("gyricity", "gyricity must be finite");
  if constexpr (mixed) {
    MassiveSpectrum<T> s = cold_in(fast_, gyricity, branches, fast_tolerance());
    if (s.status == Status::ok && confirmed(gyricity, s)) return s;
  }
  return cold_in(frame_, gyricity, branches, W(options_.rel_tol));
}

template <class T, class W>
template <class V>
MassiveSpectrum<T> MassiveSolver<T, W>::cold_in(const MassiveFrame<V>& frame, T gyricity,
                                                int branches, V tol) const {
  using std::sqrt;  // and the multiprecision types' own, by argument lookup
  const V Om = V(gyricity);
  MassiveSpectrum<T> out;
  out.gyricity = gyricity;
  out.roots.resize(static_cast<std::size_t>(branches));
  const auto eval = [&](V w) { return frame_count(frame, w, Om); };

  // An upper bound: double until the count reaches the request.
  V top = V(scale_);
  int c_top = eval(top).count;
  for (int d = 0; c_top < branches && d < Tolerances<V>::max_doublings; ++d) {
    top *= 2;
    c_top = eval(top).count;
  }
  if (c_top < branches || !std::isfinite(static_cast<double>(top))) {
    out.status = Status::failed;
    return out;
  }
  // Brackets (lo_k, hi_k] with counts, tightened by every evaluation (the count is monotone).
  const std::size_t n = out.roots.size();
  std::vector<V> lo(n, V(0)), hi(n, top);
  std::vector<int> c_lo(n, 0), c_hi(n, c_top), evals(n, 0);
  const auto record = [&](V x, int c) {
    for (std::size_t k = 0; k < n; ++k) {
      if (c >= static_cast<int>(k) + 1) {
        if (x < hi[k]) hi[k] = x, c_hi[k] = c;
      } else if (x > lo[k]) {
        lo[k] = x, c_lo[k] = c;
      }
    }
  };
  Status worst_status = Status::ok;
  for (std::size_t k = 0; k < n;) {
    const int want = static_cast<int>(k);
    // isolate: exactly one root in (lo, hi], or a cluster narrower than the tolerance
    int depth = 0;
    while ((c_lo[k] != want || c_hi[k] != want + 1) && hi[k] - lo[k] > tol * hi[k] &&
           depth < Tolerances<V>::max_bisection_depth) {
      const V a = lo[k], b = hi[k];
      const V mid = a == 0 ? b / 4 : b > 4 * a ? V(sqrt(a * b)) : (a + b) / 2;
      record(mid, eval(mid).count);
      ++evals[k];
      ++depth;
    }
    Root<T>& r = out.roots[k];
    const int jump = c_hi[k] - c_lo[k];
    if (c_lo[k] == want && jump == 1) {
      evals[k] += 2;
      polish(eval, k, lo[k], hi[k], eval(lo[k]).det, eval(hi[k]).det, tol, r, evals[k]);
      record(lo[k], want);
      record(hi[k], want + 1);
      worst_status = worst(worst_status, r.status);
      ++k;
      continue;
    }
    // a cluster: every root in it gets the bracket's midpoint
    const V mid = (lo[k] + hi[k]) / 2;
    const bool narrow = hi[k] - lo[k] <= tol * hi[k];
    const int members = std::max(1, c_hi[k] - want);
    for (int j = 0; j < members && k < n; ++j, ++k) {
      Root<T>& rj = out.roots[k];
      rj.omega = T(mid);
      rj.multiplicity = jump;
      rj.iterations = evals[k - j];
      rj.status = narrow ? (jump > 1 ? Status::multiple : Status::ok) : Status::not_converged;
      worst_status = worst(worst_status, rj.status);
    }
  }
  out.status = worst_status;
  return out;
}

template <class T, class W>
bool MassiveSolver<T, W>::continued(T gyricity, int branches, const MassiveContinuation<T>& c,
                                    MassiveSpectrum<T>& out, std::vector<T>& guess) const {
  const std::size_t n = static_cast<std::size_t>(branches);
  if (c.points < 2 || !std::isfinite(static_cast<double>(gyricity))) return false;
  for (int i = 0; i < c.points; ++i)
    if (c.roots[static_cast<std::size_t>(i)].size() != n) return false;
  if constexpr (mixed)
    return continued_in(fast_, gyricity, branches, c, fast_tolerance(), out, guess) &&
           confirmed(gyricity, out);
  else
    return continued_in(frame_, gyricity, branches, c, W(options_.rel_tol), out, guess);
}

template <class T, class W>
template <class V>
bool MassiveSolver<T, W>::continued_in(const MassiveFrame<V>& frame, T gyricity, int branches,
                                       const MassiveContinuation<T>& c, V tol,
                                       MassiveSpectrum<T>& out, std::vector<T>& guess) const {
  using std::abs;  // and the multiprecision types' own, by argument lookup
  const std::size_t n = static_cast<std::size_t>(branches);
  const V Om = V(gyricity);
  const auto eval = [&](V w) { return frame_count(frame, w, Om); };
  // Lagrange weights of the last m and m − 1 points at Ω
  constexpr std::size_t depth = MassiveContinuation<T>::depth;
  std::array<V, depth> g{}, hi_w{}, lo_w{};
  for (std::size_t i = 0; i < depth; ++i) g[i] = V(c.gyricity[i]);
  const int m = c.points;
  if (!detail::lagrange_weights(g, m, Om, hi_w) || !detail::lagrange_weights(g, m - 1, Om, lo_w))
    return false;
  out.gyricity = gyricity;
  out.roots.resize(n);
  guess.resize(n);
  const bool skip = mixed && std::is_same_v<V, double> && c.settled.size() == n;
  V previous_b = 0;
  Status worst_status = Status::ok;
  for (std::size_t k = 0; k < n; ++k) {
    V p = 0, q = 0;
    for (int i = 0; i < m; ++i) p += hi_w[i] * V(c.roots[i][k]);
    for (int i = 0; i < m - 1; ++i) q += lo_w[i] * V(c.roots[i][k]);
    guess[k] = T(p);
    if (skip && c.settled[k]) {  // to confirmed() as it is: its counts certify or refuse it
      if (!(p > previous_b) || !std::isfinite(static_cast<double>(p))) return false;
      Root<T>& r = out.roots[k];
      r.omega = T(p);
      r.iterations = 0;
      r.multiplicity = 1;
      r.residual = 0;
      r.status = Status::ok;
      previous_b = p;
      continue;
    }
    // a quarter of the change first, four times wider while the root lies outside
    V half = std::max(V(abs(p - q) / 4), V(8 * tol * abs(p)));
    V a = p - half, b = p + half;
    if (!(a > previous_b)) return false;
    FrameCount<V> ea = eval(a), eb = eval(b);
    const int want = static_cast<int>(k);
    int evals = 2;
    for (int widen = 0; ea.count != want || eb.count != want + 1; ++widen, ++evals) {
      if (widen == 3 || ea.count < want || eb.count > want + 1) return false;
      half *= 4;
      if (ea.count > want) {  // below a
        b = a, eb = ea;
        a = p - half;
        if (!(a > previous_b)) return false;
        ea = eval(a);
      } else {  // above b
        a = b, ea = eb;
        b = p + half;
        eb = eval(b);
      }
    }
    if (!std::isfinite(static_cast<double>(b))) return false;
    Root<T>& r = out.roots[k];
    polish(eval, k, a, b, ea.det, eb.det, tol, r, evals);
    if (r.status != Status::ok) return false;
    worst_status = worst(worst_status, r.status);
    previous_b = b;
  }
  out.status = worst_status;
  return true;
}

template <class T, class W>
bool MassiveSolver<T, W>::confirmed(T gyricity, MassiveSpectrum<T>& s) const {
  using std::abs;  // and the multiprecision types' own, by argument lookup
  const W Om = W(gyricity);
  const W tol = W(options_.rel_tol);
  const auto eval = [&](W w) { return frame_count(frame_, w, Om); };
  W previous_b = 0;
  for (std::size_t k = 0; k < s.roots.size(); ++k) {
    Root<T>& r = s.roots[k];
    const int want = static_cast<int>(k);
    const W x = W(r.omega);
    bool done = false;
    int evals = r.iterations;  // the double search's, then every count taken here
    W half = W(0.49) * tol * x;  // just inside the tolerance, then 64 times wider each try
    for (int attempt = 0; attempt < 4 && !done; ++attempt, half *= 64) {
      W a = x - half, b = x + half;
      if (!(a > previous_b)) return false;
      const FrameCount<W> ea = eval(a), eb = eval(b);
      evals += 2;
      if (ea.count > want || eb.count < want + 1) continue;  // the root is outside: wider
      if (ea.count != want || eb.count != want + 1) return false;
      if (attempt == 0) {  // certified to the tolerance: placed by the determinant
        W w = (a + b) / 2;
        if ((ea.det < 0) != (eb.det < 0)) {
          const W t = a - ea.det * (b - a) / (eb.det - ea.det);
          if (t > a && t < b) w = t;
        }
        r.omega = T(w);
        r.iterations = evals;
        r.residual = T((b - a) / b);
        r.status = Status::ok;
      } else {
        polish(eval, k, a, b, ea.det, eb.det, tol, r, evals);
        if (r.status != Status::ok) return false;
      }
      // W's count resolves the root to the rounding of W's condensation, not better (§26.6)
      const W unit = 2 * std::numeric_limits<W>::epsilon();
      const W rounding =
          unit * W(root_rounding(fast_, double(r.omega), double(gyricity), double(tol / unit)));
      if (rounding > tol) {
        r.residual = T(rounding);
        r.status = rounding <= W(Tolerances<W>::usable_limit) ? Status::ill_conditioned
                                                              : Status::not_converged;
      }
      previous_b = b;
      done = true;
    }
    if (!done) return false;
  }
  s.status = Status::ok;
  for (const Root<T>& r : s.roots) s.status = worst(s.status, r.status);
  return true;
}

template <class T, class W>
auto MassiveSolver<T, W>::initial_scale() const -> work_type {
  const Matrix6<work_type> K = frame_.state(work_type(0)).D_tip;
  work_type s = std::numeric_limits<work_type>::infinity();
  visit_model(frame_.model(), [&](auto m) {
    using Tr = ModelTraits<decltype(m)::value>;
    const auto M = Tr::mass(frame_.parameters());
    for (int i = 0; i < Tr::dofs; ++i)
      s = std::min(s, K(Tr::tip_index[i], Tr::tip_index[i]) / M(i));
  });
  using std::sqrt;
  return std::isfinite(static_cast<double>(s)) && s > 0 ? work_type(sqrt(s) / 4) : work_type(1);
}

/// A MassiveSolver fixed to its `branches` lowest roots: what the sweeps take (solve_range,
/// sweep, sweep_blocks in solve/sweep.hpp). solve() never throws: a point it cannot solve
/// has status `failed`.
template <class T = double>
class MassiveBranches {
 public:
  using real_type = T;
  using spectrum_type = MassiveSpectrum<T>;

  /// ParameterError as MassiveSolver's, and for `branches` out of its range.
  MassiveBranches(const Parameters<T>& p, int branches, SolverOptions options = {},
                  Model model = Model::perpendicular)
      : solver_(p, options, model), branches_(branches) {
    solver_.check_branches(branches);
  }

  int branches() const noexcept { return branches_; }
  const MassiveSolver<T>& solver() const noexcept { return solver_; }
  const SolverOptions& options() const noexcept { return solver_.options(); }

  using continuation_type = MassiveContinuation<T>;

  /// Continued from the previous points of a sweep (MassiveSolver::solve(Ω, N, c)).
  spectrum_type solve(T gyricity, continuation_type& c) const noexcept {
    try {
      return solver_.solve(gyricity, branches_, c);
    } catch (...) {
      c.points = 0;
      return solve(gyricity);
    }
  }

  spectrum_type solve(T gyricity) const noexcept {
    try {
      return solver_.solve(gyricity, branches_);
    } catch (...) {  // a non-finite gyricity, or memory
      spectrum_type s;
      s.gyricity = gyricity;
      try {
        s.roots.resize(static_cast<std::size_t>(branches_));
      } catch (...) {
      }
      return s;
    }
  }

 private:
  MassiveSolver<T> solver_;
  int branches_;
};

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class MassiveSolver<double, long double>;
#endif

}  // namespace perpgyro
