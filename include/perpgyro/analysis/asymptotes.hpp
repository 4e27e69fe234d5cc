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
//    ω = √μ_j (1 − Π_i(1 − μ_j/λ_i) / (2cΩ²μ_j Π_{l≠j}(1 − μ_j/μ_l)) + O(Ω⁻⁴)).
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
  const Eigen::Matrix<W, N, N> K = linalg::cholesky_inverse(sys.F);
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
  const W c = W(1) / (P * P);
  for (int j = 0; j < N - 2; ++j) {
    const W mu = d.mu[j];
    a.locked[j] = static_cast<T>(std::sqrt(mu));
    W num = 1, den = 2 * c * mu;
    bool repeated = false;
    for (int i = 0; i < N; ++i) num *= 1 - mu / W(d.lambda[i]);
    for (int l = 0; l < N - 2; ++l) {
      if (l == j) continue;
      repeated |= std::abs(W(d.mu[l]) - mu) <= W(1e-9) * mu;
      den *= 1 - mu / W(d.mu[l]);
    }
    a.error_order[j + 1] = repeated ? 1 : 2;
    a.correction[j + 1] =
        repeated ? std::numeric_limits<T>::quiet_NaN() : static_cast<T>(-num / den);
  }
  return a;
}

}  // namespace perpgyro
