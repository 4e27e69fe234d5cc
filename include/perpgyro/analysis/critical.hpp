// Critical speeds: where the eigenfrequency branches ω_b(Ω) meet an excitation line ω = kΩ
// (k = 1 the spinner's own unbalance, k = 3 a three-bladed rotor's blade passing, any k > 0).
//
// On the line Ω = ω/k the dynamic stiffness of docs/equations.md §12.1 becomes
//   P = K − ω²M + iω(ω/k)G = K − ω² B,   B = M − (i/k) G  (Hermitian),
// so the crossings are the eigenvalues s = ω² of the Hermitian pencil (K, B), all at once and
// exactly, with no sampling of the branches. K is positive definite, so the pencil is definite
// whatever B is, and its eigenvalues are real. B's gyroscopic block [[I0, −iI1/k], [iI1/k, I0]]
// has eigenvalues I0 ± I1/k: when I1/k ≥ I0 (a disc-like spinner at k = 1) B has one eigenvalue
// ≤ 0, the pencil one eigenvalue s ≤ 0 or at infinity, and one branch has no crossing. That
// branch is the nutation branch (the top one): its slope tends to I1/I0 ≥ k
// (docs/equations.md §18.1), so it stays above the line, while every lower branch starts above it
// (ω > 0 at Ω = 0) and ends below it (it levels off or falls). By Sylvester's law of inertia the
// pencil has exactly as many positive eigenvalues as B has, N or N − 1, so each branch crosses the
// line once, or, the nutation branch, not at all; ascending ω, crossing i lies on branch i.
//
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/solve/linalg.hpp>
#include <perpgyro/solve/model_solver.hpp>

namespace perpgyro {

/// The system behind a model's solver, from the solver's springs, in its work precision.
template <class SolverT>
auto model_system(const SolverT& s) {
  return s.system();
}

/// Why a branch has no crossing with the line ω = kΩ.
enum class NoCrossing {
  none,            ///< every branch crosses the line
  nutation_above,  ///< I1/I0 > k: the nutation branch's slope tends to I1/I0, above the line's
  nutation_parallel  ///< I1/I0 = k: the nutation branch tends to the line, meeting it at infinity
};

constexpr const char* to_string(NoCrossing n) noexcept {
  switch (n) {
    case NoCrossing::none: return "none";
    case NoCrossing::nutation_above: return "nutation_above";
    case NoCrossing::nutation_parallel: return "nutation_parallel";
  }
  return "none";
}

/// One crossing of branch `branch` (1-based) with the line ω = kΩ.
template <class T>
struct CriticalSpeed {
  int branch = 0;
  T gyricity = std::numeric_limits<T>::quiet_NaN();  ///< Ω [rad/s]
  T omega = std::numeric_limits<T>::quiet_NaN();     ///< ω = kΩ [rad/s]
  Status status = Status::failed;
  /// |ω − ω_b(Ω)| / ω, ω_b the determinant solver's branch at Ω: the two routes' agreement
  T mismatch = std::numeric_limits<T>::quiet_NaN();
};

/// Every crossing of one excitation order, ascending in ω.
template <class T, int N>
struct CriticalSpeeds {
  T order = 1;  ///< k
  int count = 0;  ///< crossings found: N, or N − 1 when `missing` is not `none`
  std::array<CriticalSpeed<T>, N> crossings{};  ///< the first `count` entries are used
  NoCrossing missing = NoCrossing::none;
  int missing_branch = 0;  ///< the branch without a crossing (N), 0 when none
  Status status = Status::failed;  ///< the worst status of the crossings
};

namespace detail {

/// 1 − g, g = I1/(k √(M_aa M_bb)): from the inputs with one rounding (a fused k M_aa − I1), so
/// that its sign, the count of crossings, is exact and a crossing next to g = 1, whose s grows
/// as 1/(1 − g), keeps its digits (docs/equations.md §17.3).
template <class W, int N>
W line_gap(const GyroscopicSystem<W, N>& sys, W k) {
  const W ma = sys.mass(sys.a), mb = sys.mass(sys.b);
  const W root = ma == mb ? ma : std::sqrt(ma * mb);
  return std::fma(k, root, -sys.I1) / (k * root);
}

/// ω of the positive eigenvalues s = ω² of the pencil (K, M − (i/k)G), ascending, in W; the
/// first `count` entries are used. Each is taken from whichever of two Hermitian forms resolves
/// it to full relative precision (absolute errors are ε times the largest eigenvalue of the
/// form): σ = 1/s from R* B̃ R (F̃ = R R*) for the low crossings, s from R⁻¹ B̃⁻¹ R⁻* for the
/// high ones (tilde: mass-scaled; K̃ = R⁻* R⁻¹).
template <class W, int N>
std::array<W, N> line_crossings(const GyroscopicSystem<W, N>& sys, W k, int& count) {
  using C = std::complex<W>;
  using MatC = Eigen::Matrix<C, N, N>;
  using MatW = Eigen::Matrix<W, N, N>;
  using std::sqrt;
  Eigen::Matrix<W, N, 1> root_m;
  for (int i = 0; i < N; ++i) root_m(i) = sqrt(sys.mass(i));
  MatW Ft = root_m.asDiagonal() * ((sys.F + sys.F.transpose()) / 2) * root_m.asDiagonal();
  const W ma = sys.mass(sys.a), mb = sys.mass(sys.b);
  const W g = sys.I1 / ((ma == mb ? ma : sqrt(ma * mb)) * k);  // B̃ = I − i g (e_a e_bᵀ − e_b e_aᵀ)
  const W gap = line_gap(sys, k);                                 // 1 − g
  MatC Bt = MatC::Identity();
  Bt(sys.a, sys.b) = C(0, -g);
  Bt(sys.b, sys.a) = C(0, g);
  count = gap > 0 ? N : N - 1;  // B̃'s gyroscopic block has eigenvalues 1 ± g

  const Eigen::LLT<MatW> llt = linalg::cholesky(Ft);
  const MatW Rw = llt.matrixL();
  const MatC R = Rw.template cast<C>();
  const MatC Cm = R.adjoint() * Bt * R;
  const auto ec = linalg::self_adjoint(Cm, Eigen::EigenvaluesOnly);
  std::array<W, N> omega;
  omega.fill(std::numeric_limits<W>::quiet_NaN());
  W sigma_max = 0;
  for (int i = 0; i < N; ++i) sigma_max = std::max(sigma_max, std::abs(ec.eigenvalues()(i)));
  // the `count` largest σ, descending, are the crossings ascending
  for (int i = 0; i < count; ++i) omega[i] = 1 / sqrt(ec.eigenvalues()(N - 1 - i));
  if (gap == 0) return omega;  // B̃ singular: the second form does not exist

  // R⁻¹ by a triangular solve keeps the stiff directions' relative digits, which K̃^{1/2} from
  // F̃'s eigenvectors lost (their eigenvalues of F̃ have absolute errors ε‖F̃‖)
  const MatC Ri =
      MatW(Rw.template triangularView<Eigen::Lower>().solve(MatW::Identity())).template cast<C>();
  MatC Binv = MatC::Identity();
  const W d = 1 / (gap * (1 + g));  // 1/(1 − g²)
  Binv(sys.a, sys.a) = Binv(sys.b, sys.b) = d;
  Binv(sys.a, sys.b) = C(0, g * d);
  Binv(sys.b, sys.a) = C(0, -g * d);
  MatC H = Ri * Binv * Ri.adjoint();
  H = (H + H.adjoint()).eval() / W(2);
  const auto ee = linalg::self_adjoint<MatC>(H, Eigen::EigenvaluesOnly);
  W s_max = 0;
  for (int i = 0; i < N; ++i) s_max = std::max(s_max, std::abs(ee.eigenvalues()(i)));
  // positive s ascending are the last `count` eigenvalues
  for (int i = 0; i < count; ++i) {
    const W s = ee.eigenvalues()(N - count + i);
    const W sigma = 1 / (omega[i] * omega[i]);
    if (s > 0 && s_max / s < sigma_max / sigma) omega[i] = sqrt(s);
  }
  return omega;
}

}  // namespace detail

/// The crossings of every branch of `solver`'s model with the line ω = kΩ, `order` = k > 0.
/// Each crossing's branch is located on the determinant solver's spectrum at that Ω (an
/// independent route); `mismatch` is their relative disagreement, and a crossing whose branch
/// cannot be located to 1e-8 is flagged ill_conditioned (to 1e-6: failed).
template <class SolverT>
CriticalSpeeds<typename SolverT::real_type, SolverT::branches> critical_speeds(
    const SolverT& solver, typename SolverT::real_type order) {
  using T = typename SolverT::real_type;
  constexpr int N = SolverT::branches;
  if (!(order > 0) || !std::isfinite(static_cast<double>(order)))
    throw ParameterError("order", "order (k of the line omega = k Omega) must be finite and > 0");
  const auto sys = model_system(solver);
  using W = decltype(sys.I1);
  CriticalSpeeds<T, N> out;
  out.order = order;
  int count = 0;
  const std::array<W, N> omega = detail::line_crossings(sys, W(order), count);
  out.count = count;
  if (count < N) {
    out.missing_branch = N;
    // from the same exact 1 − g as the count
    out.missing = detail::line_gap(sys, W(order)) == 0 ? NoCrossing::nutation_parallel
                                                        : NoCrossing::nutation_above;
  }
  Status worst_status = Status::ok;
  for (int i = 0; i < count; ++i) {
    CriticalSpeed<T>& c = out.crossings[i];
    c.omega = static_cast<T>(omega[i]);
    c.gyricity = static_cast<T>(omega[i] / W(order));
    c.branch = i + 1;
    if (!(c.omega > 0) || !std::isfinite(static_cast<double>(c.omega))) {
      c.status = Status::failed;
      worst_status = worst(worst_status, c.status);
      continue;
    }
    // locate it on the spectrum at that Ω: the nearest root names the branch
    const auto spectrum = solver.solve(c.gyricity);
    int nearest = -1;
    T best = std::numeric_limits<T>::infinity();
    for (int b = 0; b < N; ++b) {
      const T d = std::abs(spectrum.roots[b].omega - c.omega);
      if (d < best) best = d, nearest = b;
    }
    c.mismatch = best / c.omega;
    c.status = Status::ok;
    if (nearest < 0 || !usable(spectrum.roots[nearest].status)) {
      c.status = Status::failed;
    } else {
      c.branch = nearest + 1;
      if (spectrum.roots[nearest].multiplicity > 1) c.status = Status::multiple;
      if (c.mismatch > T(1e-8)) c.status = worst(c.status, Status::ill_conditioned);
      if (c.mismatch > T(1e-6)) c.status = Status::failed;
      if (spectrum.roots[nearest].status == Status::ill_conditioned)
        c.status = worst(c.status, Status::ill_conditioned);
    }
    worst_status = worst(worst_status, c.status);
  }
  out.status = worst_status;
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template CriticalSpeeds<double, 6> critical_speeds(const Solver<double>&, double);
extern template CriticalSpeeds<double, 6> critical_speeds(const ExCtbcSolver<double>&, double);
extern template CriticalSpeeds<double, 5> critical_speeds(const ParallelSolver<double>&, double);
#endif

}  // namespace perpgyro
