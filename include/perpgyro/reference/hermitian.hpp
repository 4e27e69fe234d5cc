// The eigenfrequencies of the spinner on any symmetric positive definite tip stiffness K as the
// eigenvalues of a 12x12 Hermitian linearisation of P(ω) = K − ω²M + iωΩG (docs/equations.md §15),
// and the inertia count of P (docs/equations.md §12.3) that tells how many
// eigenfrequencies lie below a given ω.
#pragma once

#include <array>
#include <complex>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/model/junction.hpp>
#include <perpgyro/model/parameters.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {
namespace detail {

// The eigenvalues carry absolute errors of order ε·ω_max, which on the lowest branch at high
// gyricity is a large relative error; extended precision buys three decades of it.
template <class T>
using hermitian_work_t = std::conditional_t<std::is_same_v<T, double>, long double, T>;

}  // namespace detail

/// The six positive eigenfrequencies [rad/s], ascending, of det(K − ω²M + iΩωG) = 0 for a tip
/// stiffness `K_tip` (symmetric positive definite) and the spinner of `p` at gyricity Ω.
/// With K̃ = M^{-1/2} K M^{-1/2}, S = K̃^{1/2} and G̃ = M^{-1/2} G M^{-1/2}, the eigenvalues of
/// H = [[0, S], [S, iΩG̃]] are ±ω: H [x; y] = ω [x; y] gives (K̃ − ω² + iωΩG̃) y = 0.
/// Absolute accuracy is about ε·ω_max (docs/equations.md §15): polish tiny roots elsewhere.
template <class T>
std::array<T, 6> hermitian_eigenfrequencies(const Matrix6<T>& K_tip, const Parameters<T>& p,
                                            T gyricity) {
  using W = detail::hermitian_work_t<T>;
  using C = std::complex<W>;
  using std::sqrt;
  const Vector6<W> mass = spinner_mass(p).template cast<W>();
  Vector6<W> scale;
  for (int i = 0; i < 6; ++i) scale(i) = 1 / sqrt(mass(i));
  const Matrix6<W> K_sym =
      (K_tip.template cast<W>() + K_tip.transpose().template cast<W>()) / 2;
  const Matrix6<W> Kt = scale.asDiagonal() * K_sym * scale.asDiagonal();
  const Matrix6<W> Gt =
      scale.asDiagonal() * gyroscopic_matrix(p).template cast<W>() * scale.asDiagonal();
  const Matrix6<W> S = linalg::self_adjoint(Kt).operatorSqrt();

  using MatC = Eigen::Matrix<C, Eigen::Dynamic, Eigen::Dynamic>;  // one eigensolver (linalg)
  MatC Hm = MatC::Zero(12, 12);
  Hm.template topRightCorner<6, 6>() = S.template cast<C>();
  Hm.template bottomLeftCorner<6, 6>() = S.template cast<C>();
  Hm.template bottomRightCorner<6, 6>() = C(0, W(gyricity)) * Gt.template cast<C>();
  const auto es = linalg::self_adjoint(Hm, Eigen::EigenvaluesOnly);

  std::array<T, 6> omega;
  for (int i = 0; i < 6; ++i) omega[i] = T(es.eigenvalues()(6 + i));  // ascending: ±ω pairs
  return omega;
}

/// Number of negative eigenvalues of the Hermitian 6x6 matrix `P`. For P = P(ω) with ω > 0 this
/// is the number of eigenfrequencies in (0, ω) (docs/equations.md §12.3): a root-free oracle.
template <class T>
int inertia_count(const Matrix6<std::complex<T>>& P) {
  const auto es = linalg::self_adjoint(P, Eigen::EigenvaluesOnly);
  int n = 0;
  for (int i = 0; i < 6; ++i) n += es.eigenvalues()(i) < 0 ? 1 : 0;
  return n;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template std::array<double, 6> hermitian_eigenfrequencies<double>(
    const Matrix6<double>&, const Parameters<double>&, double);
extern template int inertia_count<double>(const Matrix6<std::complex<double>>&);
extern template std::array<long double, 6> hermitian_eigenfrequencies<long double>(
    const Matrix6<long double>&, const Parameters<long double>&, long double);
extern template int inertia_count<long double>(const Matrix6<std::complex<long double>>&);
#endif

}  // namespace perpgyro
