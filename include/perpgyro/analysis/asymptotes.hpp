// High-spin asymptotes of the branches (docs/equations.md §18), from the factorised characteristic
// function of docs/equations.md §12.2, f(s) = Π_i (1 − s/λ_i) − cΩ² s Π_j (1 − s/μ_j), s = ω²:
//  - nutation (top branch): the first term has degree N, the second N − 1, so the largest
//    root has s/(cΩ²) → Πλ/Πμ, i.e.
//    ω_N ≈ (I1/I0) Ω; the next term gives ω_N² = (I1Ω/I0)² + Σλ − Σμ + O(Ω⁻²), and
//    Σλ − Σμ = tr(M⁻¹K) − tr(M_r⁻¹K_r) = (K_aa + K_bb)/I0, the tip's tilt stiffnesses;
//  - precession (lowest branch): for s → 0, f ≈ 1 − cΩ²s, so ω_1 ≈ P/Ω with
//    P = 1/√c = 1/(I1 √det F_ab) (F_ab: the tilt block of the flexibility), and
//    ω_1 = (P/Ω)(1 + P²(Σ1/μ − Σ1/λ)/(2Ω²) + O(Ω⁻⁴));
//  - locked tilt (the middle branches): f = 0 forces Π(1 − s/μ_j) → 0, so branch j + 1 tends
//    to √μ_j, the frequencies with the tip's two tilts held, and
//    ω = √μ_j (1 − Π_i(1 − μ_j/λ_i) / (2cΩ²μ_j Π_{l≠j}(1 − μ_j/μ_l)) + O(Ω⁻⁴)),
//    the coefficient evaluated as a residue from the locked modes (docs/equations.md §18.3).
// So every leading asymptote has a relative error of order Ω⁻², with the coefficient given,
// except where two μ_j coincide (the parallel gyroscope's two identical bending planes): there
// f has a double root at Ω = ∞ and the two branches split from √μ_j by O(Ω⁻¹).
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {
namespace detail {

/// The O(Ω⁻²) coefficients of the locked-tilt asymptotes, branch j + 2 ↔ μ_j ascending, as
/// the residue of det S(s)/det S(0) at μ_j (docs/equations.md §18.3), from the locked modes:
/// the product of factors 1 − μ_j/λ_i cancels when the tilts hardly move mode j (λ_i ≈ μ_j),
/// while here that mode's coupling u_j enters squared and no two eigenvalues are subtracted
/// but μ_l − μ_j. Each mode comes from whichever of the locked stiffness and the locked
/// flexibility resolves it (as in spectral_data.hpp), and u_j from the flexibility, whose
/// entries the tilts' weak coupling does not make small.
template <class W, int N>
std::array<W, N - 2> locked_corrections(const GyroscopicSystem<W, N>& sys) {
  constexpr int R = N - 2;
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  using Vec2 = Eigen::Matrix<W, 2, 1>;
  using std::sqrt;
  const int a = sys.a, b = sys.b;
  const Eigen::Matrix<W, N, N> F = (sys.F + sys.F.transpose()) / 2;
  const Eigen::Matrix<W, N, N> K = small_cholesky_inverse<N, W>(F);  // as the spectral data's
  std::array<int, R> r{};
  for (int i = 0, l = 0; i < N; ++i)
    if (i != a && i != b) r[l++] = i;
  // F_ab = L Lᵀ; the locked flexibility K_rr⁻¹ = F_rr − YᵀY with Y = L⁻¹ F_ab,r (§18.2)
  const W fa = sqrt(F(a, a)), det_ab = F(a, a) * F(b, b) - F(a, b) * F(b, a);
  const W l21 = F(b, a) / fa, l22 = sqrt(det_ab) / fa;
  Eigen::Matrix<W, 2, R> Y;
  Eigen::Matrix<W, R, 1> rm;
  for (int i = 0; i < R; ++i) {
    rm(i) = sqrt(sys.mass(r[i]));
    Y(0, i) = F(r[i], a) / fa;
    Y(1, i) = (F(r[i], b) - l21 * Y(0, i)) / l22;
  }
  MatX Kt(R, R), Ft(R, R);  // mass-scaled
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j) {
      Kt(i, j) = (K(r[i], r[j]) + K(r[j], r[i])) / (2 * rm(i) * rm(j));
      Ft(i, j) = (F(r[i], r[j]) - Y(0, i) * Y(0, j) - Y(1, i) * Y(1, j)) * rm(i) * rm(j);
    }
  Ft = (Ft + Ft.transpose()).eval() / 2;
  const auto ek = linalg::self_adjoint(Kt);
  const auto ef = linalg::self_adjoint(Ft);
  const W lo = ek.eigenvalues()(0), hi = ek.eigenvalues()(R - 1);
  Eigen::Matrix<W, 2, 2> Kc;  // F_ab⁻¹, the tip stiffness condensed on the tilts
  Kc << F(b, b), -F(a, b), -F(b, a), F(a, a);
  Kc /= det_ab;
  std::array<W, R> mu{};
  std::array<Vec2, R> u{};
  for (int j = 0; j < R; ++j) {
    mu[j] = ek.eigenvalues()(j);
    const bool from_k = mu[j] * mu[j] > lo * hi;
    if (!from_k) mu[j] = 1 / ef.eigenvalues()(R - 1 - j);
    const auto y = from_k ? ek.eigenvectors().col(j) : ef.eigenvectors().col(R - 1 - j);
    // u_j = K_ab,r φ_j = −μ_j K_c F_ab,r M_r φ_j, φ_j = M_r^{-1/2} y (the tilts held: F K = I)
    Vec2 z = Vec2::Zero();
    for (int i = 0; i < R; ++i) z += Vec2(F(a, r[i]), F(b, r[i])) * (rm(i) * y(i));
    u[j] = -mu[j] * (Kc * z);
  }
  std::array<W, R> out{};
  for (int j = 0; j < R; ++j) {
    const Vec2 w(u[j](1), -u[j](0));  // wᵀ X w = uᵀ adj(X) u
    W q = w.dot(Kc * w) - mu[j] * (sys.mass(a) * w(0) * w(0) + sys.mass(b) * w(1) * w(1));
    for (int l = 0; l < R; ++l) {
      if (l == j) continue;
      const W p = w.dot(u[l]);
      q -= mu[j] * p * p / (mu[l] * (mu[l] - mu[j]));
    }
    out[j] = q / (2 * sys.I1 * sys.I1 * mu[j] * mu[j]);
  }
  return out;
}

}  // namespace detail

/// The high-spin asymptotes of an N-branch model.
template <class T, int N>
struct Asymptotes {
  T nutation_slope = 0;   ///< I1/I0: ω_N ~ nutation_slope · |Ω|
  T nutation_offset = 0;  ///< ω_N² − (nutation_slope Ω)² → nutation_offset [rad²/s²]
  T precession = 0;       ///< P: ω_1 ~ P / |Ω| [rad²/s]
  std::array<T, N - 2> locked{};  ///< √μ_j ascending: branches 2 .. N − 1 tend to them [rad/s]
  /// Branch k (0-based) is leading(k, Ω)·(1 + correction[k]/Ω² + O(Ω⁻⁴)) when
  /// error_order[k] = 2; NaN correction and error_order 1 where two μ_j coincide.
  std::array<T, N> correction{};
  std::array<int, N> error_order{};

  /// The leading-order asymptote of branch k (0-based) at gyricity Ω ≠ 0 [rad/s].
  T leading(int k, T gyricity) const {
    const T g = std::abs(gyricity);
    if (k == 0) return precession / g;
    if (k == N - 1) return nutation_slope * g;
    return locked[k - 1];
  }
};

/// The asymptotes of `solver`'s model, from its spectral data and its flexibility.
template <class SolverT>
auto asymptotes(const SolverT& solver) {
  using T = typename SolverT::real_type;
  constexpr int N = SolverT::branches;
  const SpectralData<T, N>& d = solver.spectral();
  const auto sys = model_system(solver);
  using W = decltype(sys.I1);
  Asymptotes<T, N> a;
  a.nutation_slope = static_cast<T>(sys.I1 / sys.mass(sys.a));
  const Eigen::Matrix<W, N, N> K = detail::small_cholesky_inverse<N, W>(sys.F);
  a.nutation_offset = static_cast<T>(K(sys.a, sys.a) / sys.mass(sys.a) +
                                     K(sys.b, sys.b) / sys.mass(sys.b));
  const W det_ab = sys.F(sys.a, sys.a) * sys.F(sys.b, sys.b) - sys.F(sys.a, sys.b) * sys.F(sys.b, sys.a);
  const W P = 1 / (sys.I1 * std::sqrt(det_ab));
  a.precession = static_cast<T>(P);
  // Σ1/λ − Σ1/μ = tr(F M) − tr(K_rr⁻¹ M_r), written as the sum of the positive terms it is
  // (docs/equations.md §18.2): subtracting the two sums cancels when a mode the pair hardly
  // moves dominates both (a soft torsion, say)
  const W fa = std::sqrt(sys.F(sys.a, sys.a));
  const W l21 = sys.F(sys.b, sys.a) / fa, l22 = std::sqrt(det_ab) / fa;  // F_ab,ab = L Lᵀ
  W gap = sys.mass(sys.a) * sys.F(sys.a, sys.a) + sys.mass(sys.b) * sys.F(sys.b, sys.b);
  for (int r = 0; r < N; ++r) {
    if (r == sys.a || r == sys.b) continue;
    const W y1 = sys.F(r, sys.a) / fa, y2 = (sys.F(r, sys.b) - l21 * y1) / l22;  // L⁻¹ F_ab,r
    gap += sys.mass(r) * (y1 * y1 + y2 * y2);
  }
  a.correction[0] = static_cast<T>(-P * P * gap / 2);
  a.error_order[0] = 2;
  const T slope = a.nutation_slope;
  a.correction[N - 1] = a.nutation_offset / (2 * slope * slope);
  a.error_order[N - 1] = 2;
  const std::array<W, N - 2> locked = detail::locked_corrections(sys);
  for (int j = 0; j < N - 2; ++j) {
    const W mu = d.mu[j];
    a.locked[j] = static_cast<T>(std::sqrt(mu));
    bool repeated = false;
    for (int l = 0; l < N - 2; ++l)
      repeated |= l != j && std::abs(W(d.mu[l]) - mu) <= W(1e-9) * mu;
    a.error_order[j + 1] = repeated ? 1 : 2;
    a.correction[j + 1] =
        repeated ? std::numeric_limits<T>::quiet_NaN() : static_cast<T>(locked[j]);
  }
  return a;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
namespace detail {
extern template std::array<long double, 4> locked_corrections(
    const GyroscopicSystem<long double, 6>&);
extern template std::array<long double, 3> locked_corrections(
    const GyroscopicSystem<long double, 5>&);
}  // namespace detail
#endif

}  // namespace perpgyro
