// The dense decompositions the library uses (Eigen's), behind one function each. An Eigen
// eigensolver costs about ten seconds of compile time per scalar type and size, and most files
// need the same few (the reference routes and the beams with mass, off the tool's paths, use
// dynamic sizes so that they share them): with PERPGYRO_EXTERN_TEMPLATES the common ones below
// are declared `extern` and compiled once, in perpgyro::compiled (src/instances/linalg_*.cpp).
// Each function does exactly what the Eigen call it names does, so results are those of the
// call itself.
#pragma once

#include <complex>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace perpgyro::linalg {

/// Eigen::SelfAdjointEigenSolver<M>(a, options): options is Eigen::ComputeEigenvectors or
/// Eigen::EigenvaluesOnly. Reads the lower triangle of a.
template <class M>
Eigen::SelfAdjointEigenSolver<M> self_adjoint(const M& a,
                                              int options = Eigen::ComputeEigenvectors);

/// Eigen::LLT<M>(a), the Cholesky factorisation.
template <class M>
Eigen::LLT<M> cholesky(const M& a);

/// a⁻¹ of a symmetric positive definite a by Cholesky: a.llt().solve(I).
template <class M>
M cholesky_inverse(const M& a);

/// a.inverse(), as Eigen forms it (partial-pivot LU above 4×4).
template <class M>
M inverse(const M& a);

/// a.partialPivLu().determinant().
template <class M>
typename M::Scalar lu_determinant(const M& a);

template <class M>
Eigen::SelfAdjointEigenSolver<M> self_adjoint(const M& a, int options) {
  return Eigen::SelfAdjointEigenSolver<M>(a, options);
}

template <class M>
Eigen::LLT<M> cholesky(const M& a) {
  return Eigen::LLT<M>(a);
}

template <class M>
M cholesky_inverse(const M& a) {
  return a.llt().solve(M::Identity(a.rows(), a.cols()));
}

template <class M>
M inverse(const M& a) {
  return a.inverse();
}

template <class M>
typename M::Scalar lu_determinant(const M& a) {
  return a.partialPivLu().determinant();
}

/// The matrix types the library decomposes in double and long double, named for the lists.
namespace types {
template <class S, int N>
using Square = Eigen::Matrix<S, N, N>;
using d = double;
using ld = long double;
using cd = std::complex<double>;
using cld = std::complex<long double>;
}  // namespace types

}  // namespace perpgyro::linalg

// The instantiations compiled once, as (scalar, size) lists shared by the `extern`
// declarations below and the definitions in src/instances/linalg_*.cpp, which expand the same
// lists, inside namespace perpgyro::linalg, with PERPGYRO_LINALG_EXTERN empty.
#define PERPGYRO_LINALG_SELF_ADJOINT_REAL(F) \
  F(d, Eigen::Dynamic) F(ld, Eigen::Dynamic) F(ld, 5) F(ld, 6)
#define PERPGYRO_LINALG_SELF_ADJOINT_COMPLEX(F) \
  F(cd, 5) F(cd, 6) F(cld, 5) F(cld, 6) F(cld, Eigen::Dynamic)
#define PERPGYRO_LINALG_CHOLESKY(F) \
  F(d, Eigen::Dynamic) F(ld, Eigen::Dynamic) F(d, 5) F(d, 6) F(ld, 5) F(ld, 6)
#define PERPGYRO_LINALG_INVERSE(F) F(d, 5) F(d, 6) F(ld, 5) F(ld, 6)
#define PERPGYRO_LINALG_DETERMINANT(F) F(cd, 6) F(cld, 6)

#define PERPGYRO_LINALG_DECLARE_SELF_ADJOINT(S, N)                                     \
  PERPGYRO_LINALG_EXTERN template Eigen::SelfAdjointEigenSolver<types::Square<types::S, (N)>> \
  self_adjoint<types::Square<types::S, (N)>>(const types::Square<types::S, (N)>&, int);
#define PERPGYRO_LINALG_DECLARE_CHOLESKY(S, N)                                         \
  PERPGYRO_LINALG_EXTERN template Eigen::LLT<types::Square<types::S, (N)>>              \
  cholesky<types::Square<types::S, (N)>>(const types::Square<types::S, (N)>&);            \
  PERPGYRO_LINALG_EXTERN template types::Square<types::S, (N)>                          \
  cholesky_inverse<types::Square<types::S, (N)>>(const types::Square<types::S, (N)>&);
#define PERPGYRO_LINALG_DECLARE_INVERSE(S, N)                \
  PERPGYRO_LINALG_EXTERN template types::Square<types::S, (N)> \
  inverse<types::Square<types::S, (N)>>(const types::Square<types::S, (N)>&);
#define PERPGYRO_LINALG_DECLARE_DETERMINANT(S, N) \
  PERPGYRO_LINALG_EXTERN template types::S        \
  lu_determinant<types::Square<types::S, (N)>>(const types::Square<types::S, (N)>&);

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
#define PERPGYRO_LINALG_EXTERN extern
namespace perpgyro::linalg {
PERPGYRO_LINALG_SELF_ADJOINT_REAL(PERPGYRO_LINALG_DECLARE_SELF_ADJOINT)
PERPGYRO_LINALG_SELF_ADJOINT_COMPLEX(PERPGYRO_LINALG_DECLARE_SELF_ADJOINT)
PERPGYRO_LINALG_CHOLESKY(PERPGYRO_LINALG_DECLARE_CHOLESKY)
PERPGYRO_LINALG_INVERSE(PERPGYRO_LINALG_DECLARE_INVERSE)
PERPGYRO_LINALG_DETERMINANT(PERPGYRO_LINALG_DECLARE_DETERMINANT)
}  // namespace perpgyro::linalg
#undef PERPGYRO_LINALG_EXTERN
#endif
