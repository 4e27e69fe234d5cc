// What the solvers return and take: the options, one root, the spectrum at one gyricity, and
// the precision of the once-per-parameter-set work (docs/equations.md §12.5).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <perpgyro/solve/status.hpp>

namespace perpgyro {

struct SolverOptions {
  double rel_tol = 1e-12;    ///< requested relative accuracy of every ω
  int max_iterations = 200;  ///< per root, Newton and bisection steps together

  /// ParameterError naming the option unless rel_tol is finite and > 0 and max_iterations ≥ 1.
  void validate() const {
    if (!(rel_tol > 0) || !std::isfinite(rel_tol))
      throw ParameterError("rel_tol", "rel_tol must be finite and > 0");
    if (max_iterations < 1) throw ParameterError("max_iterations", "max_iterations must be >= 1");
  }
};

/// Every tolerance of the determinant solver, in one place (docs/equations.md §12.5). The
/// ones that scale with the request come from SolverOptions; the rest are fixed.
template <class T>
struct Tolerances {
  /// rel_tol: what a root's status `ok` promises, and the bisection's bracket width.
  T request;
  /// rel_tol / 4: the Newton/Halley/Laguerre target, so that the target and the rounding of f
  /// together stay within the request.
  T polish;
  /// min(1e-2, ∛polish / 16): Halley's method is cubic, so a relative Newton step below this
  /// leaves the root within `polish` after the step.
  T halley_done;
  /// Beyond this relative error a value is `failed`, not `ill_conditioned`.
  static constexpr double usable_limit = 1e-6;
  /// λ = μ = ν to this many ε (relative): a mode the gyroscopic pair does not reach. The
  /// rounding of one mode computed from three pencils is far below it, and any accidental
  /// match of three spectra far above.
  static constexpr int decoupled_eps = 64;
  /// Two eigenvalues at rest closer than this many ε (relative) are one double root.
  static constexpr int at_rest_eps = 16;
  /// The margin on the accuracy estimate from the rerun in double: rounding does not scale
  /// with ε exactly.
  static constexpr int accuracy_margin = 16;
  /// Doublings of the upper bracket before the count of roots below it is given up.
  static constexpr int max_doublings = 4096;
  /// Depth of the bisection tree that isolates the roots.
  static constexpr int max_bisection_depth = 400;
  /// The cold start's estimates of all roots (docs/equations.md §12.5): each solved this many
  /// times with the other factors of f frozen, then at most this many Aberth steps.
  static constexpr int guess_passes = 4;
  static constexpr int max_aberth_steps = 16;

  explicit Tolerances(const SolverOptions& o)
      : request(T(o.rel_tol)),
        polish(T(o.rel_tol) / 4),
        halley_done(std::min(T(1e-2), std::cbrt(T(o.rel_tol) / 4) / 16)) {}
};

/// One eigenfrequency.
template <class T>
struct Root {
  T omega = std::numeric_limits<T>::quiet_NaN();  ///< [rad/s]
  Status status = Status::failed;
  int multiplicity = 1;  ///< > 1 when the inertia count could not separate a cluster
  int iterations = 0;    ///< count and Newton evaluations spent on this root
  T residual = std::numeric_limits<T>::quiet_NaN();  ///< |f| / |s f′(s)| at the root s = ω² (docs/equations.md §12.2)
};

/// All eigenfrequencies at one gyricity, ascending: branch k is roots[k − 1].
template <class T, int N = 6>
struct Spectrum {
  static constexpr int branches = N;
  T gyricity = 0;  ///< Ω [rad/s]
  std::array<Root<T>, branches> roots{};
  Status status = Status::failed;  ///< the worst status of the roots
};

namespace detail {

/// Precision for the once-per-parameter-set precomputation.
template <class T>
struct work_precision {
  using type = T;
};
template <>
struct work_precision<double> {
  using type = long double;
};
template <>
struct work_precision<float> {
  using type = long double;
};

}  // namespace detail
}  // namespace perpgyro
