// Eigenfrequencies of the perpendicular gyroscope on beams with mass (docs/equations.md §26.6):
// every branch below the N-th isolated by bisection on the Wittrick–Williams count, then
// polished by safeguarded regula falsi on the assembled determinant inside the certified
// bracket. The count certifies every bracket, so a root is never skipped or repeated.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <perpgyro/model/massive_frame.hpp>
#include <perpgyro/solve/result.hpp>

namespace perpgyro {

/// The N lowest eigenfrequencies at one gyricity, ascending.
template <class T>
struct MassiveSpectrum {
  T gyricity = 0;
  std::vector<Root<T>> roots;
  Status status = Status::failed;  ///< the worst status of the roots
};

/// Largest number of branches one solve may ask for.
inline constexpr int max_massive_branches = 200;
/// The branches the tool and the Python package compute with mass unless told (--n-branches):
/// as many as the massless model has.
inline constexpr int default_massive_branches = 6;

template <class T = double>
class MassiveSolver {
 public:
  using work_type = typename detail::work_precision<T>::type;

  /// Validates the parameters (the densities p.rho_x and p.rho_z among them) and the options
  /// (ParameterError naming the culprit) and computes the base springs once.
  explicit MassiveSolver(const Parameters<T>& p, SolverOptions options = {})
      : frame_(make_frame(p, options)), massless_(p.massless_beams()), options_(options) {}

  /// The count of eigenfrequencies in (0, ω) at gyricity Ω, docs/equations.md §26.5.
  int count(T omega, T gyricity) const {
    return frame_count(frame_, work_type(omega), work_type(gyricity)).count;
  }

  const MassiveFrame<work_type>& frame() const noexcept { return frame_; }

  /// ParameterError unless 1 ≤ branches ≤ 200, and ≤ 6 on massless beams (only six exist).
  void check_branches(int branches) const {
    if (branches < 1 || branches > max_massive_branches)
      throw ParameterError("n_branches", "n_branches must be in 1..200, got " +
                                             std::to_string(branches));
    if (massless_ && branches > 6)
      throw ParameterError("n_branches", "massless beams have 6 branches; asked for " +
                                             std::to_string(branches));
  }

  /// The `branches` lowest eigenfrequencies at gyricity Ω. ParameterError unless
  /// 1 ≤ branches ≤ 200, and ≤ 6 on massless beams (only six exist there).
  MassiveSpectrum<T> solve(T gyricity, int branches) const {
    using W = work_type;
    check_branches(branches);
    if (!std::isfinite(static_cast<double>(gyricity)))
      throw ParameterError("gyricity", "gyricity must be finite");
    const W Om = W(gyricity);
    const W tol = W(options_.rel_tol);
    MassiveSpectrum<T> out;
    out.gyricity = gyricity;
    out.roots.resize(static_cast<std::size_t>(branches));
    const auto eval = [&](W w) { return frame_count(frame_, w, Om); };

    // An upper bound: double until the count reaches the request.
    W top = initial_scale();
    int c_top = eval(top).count;
    for (int d = 0; c_top < branches && d < Tolerances<W>::max_doublings; ++d) {
      top *= 2;
      c_top = eval(top).count;
    }
    if (c_top < branches || !std::isfinite(static_cast<double>(top))) {
      out.status = Status::failed;
      return out;
    }
    // Brackets (lo_k, hi_k] with counts, tightened by every evaluation (the count is monotone).
    const std::size_t n = out.roots.size();
    std::vector<W> lo(n, W(0)), hi(n, top);
    std::vector<int> c_lo(n, 0), c_hi(n, c_top), evals(n, 0);
    const auto record = [&](W x, int c) {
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
             depth < Tolerances<W>::max_bisection_depth) {
        const W a = lo[k], b = hi[k];
        const W mid = a == 0 ? b / 4 : b > 4 * a ? std::sqrt(a * b) : (a + b) / 2;
        record(mid, eval(mid).count);
        ++evals[k];
        ++depth;
      }
      Root<T>& r = out.roots[k];
      const int jump = c_hi[k] - c_lo[k];
      if (c_lo[k] == want && jump == 1) {
        polish(eval, k, lo[k], hi[k], tol, r, evals[k]);
        record(lo[k], want);
        record(hi[k], want + 1);
        worst_status = worst(worst_status, r.status);
        ++k;
        continue;
      }
      // a cluster: every root in it gets the bracket's midpoint
      const W mid = (lo[k] + hi[k]) / 2;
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

 private:
  static MassiveFrame<work_type> make_frame(const Parameters<T>& p, const SolverOptions& o) {
    p.validate();
    o.validate();
    const Parameters<work_type> pw = detail::cast_parameters<work_type>(p);
    return MassiveFrame<work_type>(pw, base_springs(pw));
  }

  // A frequency of the order of the lowest branches: √(k/m) of the static tip.
  work_type initial_scale() const {
    const Matrix6<work_type> K = frame_.state(work_type(0)).D_tip;
    const Vector6<work_type> M = spinner_mass(frame_.parameters());
    work_type s = std::numeric_limits<work_type>::infinity();
    for (int i = 0; i < 6; ++i) s = std::min(s, K(i, i) / M(i));
    return std::isfinite(static_cast<double>(s)) && s > 0 ? std::sqrt(s) / 4 : work_type(1);
  }

  // Regula falsi (Illinois) on the determinant between (a, b], each new point placed by the
  // count, so the bracket stays certified whatever the determinant does near a member's pole.
  template <class Eval>
  void polish(const Eval& eval, std::size_t k, work_type& a, work_type& b, work_type tol,
              Root<T>& r, int& evals) const {
    using W = work_type;
    const int want = static_cast<int>(k);
    W fa = eval(a).det, fb = eval(b).det;
    int side = 0;
    int it = 0;
    W checkpoint = b - a;
    for (; it < options_.max_iterations && b - a > tol * b; ++it) {
      // every fourth step: bisect unless the last four halved the bracket
      bool bisect = false;
      if (it > 0 && it % 4 == 0) {
        bisect = b - a > checkpoint / 2;
        checkpoint = b - a;
      }
      W x = (a + b) / 2;
      if (!bisect && std::isfinite(fa) &&
          std::isfinite(fb) && (fa < 0) != (fb < 0)) {
        const W s = b - fb * (b - a) / (fb - fa);
        if (s > a && s < b) x = s;
      }
      if (!(x > a && x < b)) break;  // adjacent numbers
      const FrameCount<W> e = eval(x);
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
    evals += it + 2;
    r.omega = T((a + b) / 2);
    r.iterations = evals;
    r.multiplicity = 1;
    r.residual = T((b - a) / b);  // the certified relative bracket width
    const bool within = b - a <= tol * b;
    r.status = within ? Status::ok
               : (b - a) <= W(Tolerances<W>::usable_limit) * b ? Status::ill_conditioned
                                                               : Status::not_converged;
  }

  MassiveFrame<work_type> frame_;
  bool massless_;
  SolverOptions options_;
};

/// A MassiveSolver fixed to its `branches` lowest roots: what the sweeps take (solve_range,
/// sweep, sweep_blocks in solve/sweep.hpp). solve() never throws: a point it cannot solve
/// has status `failed`.
template <class T = double>
class MassiveBranches {
 public:
  using real_type = T;
  using spectrum_type = MassiveSpectrum<T>;

  /// ParameterError as MassiveSolver's, and for `branches` out of its range.
  MassiveBranches(const Parameters<T>& p, int branches, SolverOptions options = {})
      : solver_(p, options), branches_(branches) {
    solver_.check_branches(branches);
  }

  int branches() const noexcept { return branches_; }
  const MassiveSolver<T>& solver() const noexcept { return solver_; }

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

}  // namespace perpgyro
