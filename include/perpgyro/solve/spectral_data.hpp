// The Ω-independent data of a gyroscopic system with a rank-2 gyroscopic term, from which each
// Ω point becomes a real polynomial equation in s = ω² (docs/equations.md §12.2, §12.6).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/solve/linalg.hpp>
#include <perpgyro/solve/result.hpp>
#include <perpgyro/solve/small_symmetric.hpp>

namespace perpgyro {
namespace detail {

/// The eigenvalues of the blocks of the pencils met so far, in both forms: a block that
/// appears again in another pencil (the same DOFs, so the same entries of K and M) is not
/// solved twice (docs/equations.md §12.2).
template <class W, int M>
struct PencilBlocks {
  struct Block {
    unsigned dofs = 0;  // bit i: DOF i
    std::array<W, M> k{}, f{};  // eigenvalues of M^{-1/2} K M^{-1/2} and of its inverse, ascending
  };
  std::array<Block, std::size_t{3} * M> known{};
  int count = 0;
  const Block* find(unsigned dofs) const {
    for (int i = 0; i < count; ++i)
      if (known[i].dofs == dofs) return &known[i];
    return nullptr;
  }
  void add(const Block& b) {
    if (count < int(known.size())) known[count++] = b;
  }
};

/// Ascending eigenvalues of the pencil (K, diag(mass)) for the DOFs in `keep`, each taken from
/// the form that resolves it to full relative precision: the large ones from M^{-1/2} K M^{-1/2},
/// the small ones from the inverse of that matrix (docs/equations.md §12.2). Block by block
/// where the matrix splits; `blocks`, when given, holds the blocks already solved. Fixed-size
/// routines (solve/small_symmetric.hpp): this runs once per parameter set, where a general
/// eigensolver would spend most of the set-up on its own machinery.
template <int N, class W, int M>
std::array<W, N> pencil_eigenvalues(const Eigen::Matrix<W, M, M>& K,
                                    const Eigen::Matrix<W, M, 1>& mass,
                                    const std::array<int, N>& keep,
                                    PencilBlocks<W, M>* blocks = nullptr) {
  static_assert(M <= 32, "DOF sets are bit masks");
  using MatN = Eigen::Matrix<W, N, N>;
  MatN Kt;  // symmetrised: (K_ij/√(m_i m_j) + K_ji/√(m_j m_i)) / 2, formed once per pair
  for (int i = 0; i < N; ++i)
    for (int j = 0; j <= i; ++j) {
      const W root = std::sqrt(mass(keep[i]) * mass(keep[j]));
      Kt(i, j) = Kt(j, i) = (K(keep[i], keep[j]) / root + K(keep[j], keep[i]) / root) / 2;
    }
  using Block = typename PencilBlocks<W, M>::Block;
  std::array<W, N> from_k{}, from_f{};  // each eigenvalue in both forms, block by block
  int filled = 0;
  for_each_block<N, W>(Kt, [&](const std::array<int, N>& rows, int m) {
    unsigned dofs = 0;
    for (int i = 0; i < m; ++i) dofs |= 1u << keep[rows[i]];
    const Block* known = blocks ? blocks->find(dofs) : nullptr;
    Block fresh;
    if (!known) {
      fresh.dofs = dofs;
      with_block_size<N>(m, [&](auto size) {
        constexpr int B = decltype(size)::value;
        const Eigen::Matrix<W, B, B> k = gather<B, N, W>(Kt, rows);
        const std::array<W, B> ek = dense_symmetric_eigenvalues<B, W>(k);
        const std::array<W, B> ef = dense_symmetric_eigenvalues<B, W>(dense_cholesky_inverse<B, W>(k));
        std::copy(ek.begin(), ek.end(), fresh.k.begin());
        std::copy(ef.begin(), ef.end(), fresh.f.begin());
      });
      if (blocks) blocks->add(fresh);
      known = &fresh;
    }
    for (int i = 0; i < m; ++i) {
      from_k[filled + i] = known->k[i];
      from_f[filled + i] = 1 / known->f[m - 1 - i];
    }
    filled += m;
  });
  W lo = from_k[0], hi = from_k[0];
  for (W x : from_k) lo = std::min(lo, x), hi = std::max(hi, x);
  std::array<W, N> out;
  for (int i = 0; i < N; ++i)
    out[i] = std::isnan(from_k[i]) || from_k[i] * from_k[i] > lo * hi ? from_k[i] : from_f[i];
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace detail

/// The Ω-independent data of an N-DOF gyroscopic system K − ω²M + iωΩG (M diagonal, G of rank
/// 2 coupling DOFs a and b) that turn each Ω point into a real degree-N equation in s = ω².
template <class T, int N>
struct SpectralData {
  static_assert(N >= 3, "the gyroscopic pair and at least one other DOF");
  std::array<T, N> lambda;   ///< squared frequencies of the non-spinning system, ascending
  std::array<T, N - 2> mu;   ///< the same with DOFs a and b locked
  std::array<T, N - 1> nu;   ///< the same with b alone locked
  T c;                       ///< I1² det K_r / det K = I1² det F_ab  [s⁴]
  T I1_over_I0;              ///< I1 / M_aa: slope of the nutation asymptote ω ~ (I1/I0) Ω
  // A mode in which DOFs a and b do not move is a mode of all three pencils (λ = μ = ν): its
  // frequency does not change with Ω and f(s) has the factor (1 − s/λ) in both terms. Such
  // modes are taken out, and the solver works on the reduced sets below (the first
  // N − decoupled, N − 2 − decoupled and N − 1 − decoupled entries).
  int decoupled = 0;            ///< how many modes the gyroscopic pair does not reach
  std::array<T, N> fixed{};     ///< their squared frequencies, ascending
  std::array<T, N> fixed_gap{};  ///< 1/μ − 1/λ of each, in the precision of the computation
  std::array<T, N> lambda_r{};  ///< λ without them
  std::array<T, N> mu_r{};      ///< μ without them
  std::array<T, N> nu_r{};      ///< ν without them
  bool valid = true;  ///< every value finite and positive (false: the data could not be formed)
  T accuracy = 0;     ///< estimated relative error of the data, from a lower-precision rerun
  /// The best status a root can carry: that of the data's inputs (the base springs of a plate
  /// solve, docs/equations.md §6.7), applied to every root.
  Status floor = Status::ok;
};

namespace detail {

// Takes out the modes with λ = μ = ν (to 64 ε relative: the rounding of one mode computed from
// three pencils, far below any accidental match of three spectra) and records the reduced sets.
// A weakly coupled mode (λ and μ apart by more) stays in f. The gap of a mode taken out is kept
// from the working precision W (lambda, mu: the values before rounding to T), where rounding
// to T may have erased it: near a crossing with a moving branch a gap δ moves the pair by up to
// √δ, which the solver checks at each Ω (check_decoupled).
template <class T, int N, class W>
void take_out_decoupled(SpectralData<T, N>& d, const std::array<W, N>& lambda,
                        const std::array<W, N - 2>& mu) {
  std::array<bool, N> used_mu{}, used_nu{};
  int nl = 0;
  d.decoupled = 0;
  for (int i = 0; i < N; ++i) {
    const T x = d.lambda[i],
            tol = Tolerances<T>::decoupled_eps * std::numeric_limits<T>::epsilon() * x;
    int j = -1, k = -1;
    for (int m = 0; m < N - 2 && j < 0; ++m)
      if (!used_mu[m] && std::abs(d.mu[m] - x) <= tol) j = m;
    for (int m = 0; m < N - 1 && k < 0; ++m)
      if (!used_nu[m] && std::abs(d.nu[m] - x) <= tol) k = m;
    if (j >= 0 && k >= 0) {
      used_mu[j] = used_nu[k] = true;
      d.fixed_gap[d.decoupled] = static_cast<T>(1 / mu[j] - 1 / lambda[i]);
      d.fixed[d.decoupled++] = x;
    } else {
      d.lambda_r[nl++] = x;
    }
  }
  for (int m = 0, j = 0; m < N - 2; ++m)
    if (!used_mu[m]) d.mu_r[j++] = d.mu[m];
  for (int m = 0, k = 0; m < N - 1; ++m)
    if (!used_nu[m]) d.nu_r[k++] = d.nu[m];
  bool ok = std::isfinite(d.c) && d.c >= 0;
  for (T x : d.lambda) ok &= std::isfinite(x) && x > 0;
  for (T x : d.mu) ok &= std::isfinite(x) && x > 0;
  for (T x : d.nu) ok &= std::isfinite(x) && x > 0;
  d.valid = ok;
}

}  // namespace detail

/// Spectral data of K − ω²M + iωΩG with G(a, b) = I1 = −G(b, a), from the flexibility F = K⁻¹
/// (symmetric positive definite) and the diagonal of M, computed in the precision W.
/// `F_double`, the same flexibility formed in double, lets the accuracy estimate see the
/// rounding in F's own formation; without it only the eigenvalue step is rerun.
template <class T, int N, class W>
SpectralData<T, N> gyroscopic_spectral_data(Eigen::Matrix<W, N, N> F,
                                            const Eigen::Matrix<W, N, 1>& mass, int a, int b,
                                            W I1,
                                            const Eigen::Matrix<double, N, N>* F_double = nullptr) {
  using MatN = Eigen::Matrix<W, N, N>;
  F = (F + F.transpose()).eval() / 2;
  MatN K = detail::small_cholesky_inverse<N, W>(F);
  K = (K + K.transpose()).eval() / 2;
  std::array<int, N> all{};
  std::array<int, N - 2> locked{};
  std::array<int, N - 1> b_locked{};
  for (int i = 0, l = 0, m = 0; i < N; ++i) {
    all[i] = i;
    if (i != a && i != b) locked[l++] = i;
    if (i != b) b_locked[m++] = i;
  }
  detail::PencilBlocks<W, N> blocks;  // ν's blocks are often λ's and μ's
  const auto lambda = detail::pencil_eigenvalues<N>(K, mass, all, &blocks);
  const auto mu = detail::pencil_eigenvalues<N - 2>(K, mass, locked, &blocks);
  const auto nu = detail::pencil_eigenvalues<N - 1>(K, mass, b_locked, &blocks);
  SpectralData<T, N> d;
  for (int i = 0; i < N; ++i) d.lambda[i] = static_cast<T>(lambda[i]);
  for (int i = 0; i < N - 2; ++i) d.mu[i] = static_cast<T>(mu[i]);
  for (int i = 0; i < N - 1; ++i) d.nu[i] = static_cast<T>(nu[i]);
  d.c = static_cast<T>(I1 * I1 * (F(a, a) * F(b, b) - F(a, b) * F(b, a)));
  d.I1_over_I0 = static_cast<T>(I1 / mass(a));
  detail::take_out_decoupled<T, N, W>(d, lambda, mu);
  // The rounding loss grows with the stiffness contrast; rerunning in double measures it, and
  // the loss in W is smaller by about the ratio of the two machine epsilons.
  if constexpr (!std::is_same_v<W, double>) {
    using MatD = Eigen::Matrix<double, N, N>;
    const MatD Fd = F_double ? MatD((*F_double + F_double->transpose()) / 2)
                             : MatD(F.template cast<double>());
    MatD Kd = detail::small_cholesky_inverse<N, double>(Fd);
    Kd = (Kd + Kd.transpose()).eval() / 2;
    const Eigen::Matrix<double, N, 1> md = mass.template cast<double>();
    const auto ld = detail::pencil_eigenvalues<N>(Kd, md, all);
    const double ratio = double(std::numeric_limits<W>::epsilon()) /
                         std::numeric_limits<double>::epsilon();
    double gap = 0;
    for (int i = 0; i < N; ++i) {
      const double g = std::abs(ld[i] / double(lambda[i]) - 1);
      gap = std::max(gap, std::isfinite(g) ? g : 1.0);
    }
    // 16: a margin, since rounding errors do not scale with ε exactly
    d.accuracy = static_cast<T>(Tolerances<T>::accuracy_margin *
                                 std::max(gap, 4 * std::numeric_limits<double>::epsilon()) * ratio);
  }
  return d;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template SpectralData<double, 6> gyroscopic_spectral_data<double, 6, long double>(
    Eigen::Matrix<long double, 6, 6>, const Eigen::Matrix<long double, 6, 1>&, int, int,
    long double, const Eigen::Matrix<double, 6, 6>*);
extern template SpectralData<double, 5> gyroscopic_spectral_data<double, 5, long double>(
    Eigen::Matrix<long double, 5, 5>, const Eigen::Matrix<long double, 5, 1>&, int, int,
    long double, const Eigen::Matrix<double, 5, 5>*);
#endif

}  // namespace perpgyro
