// The tests' own reference eigenproblems, compiled once (eigen_reference.cpp) in long double at
// dynamic size, on the library's compiled decompositions where it has them: each fixed-size
// Eigen eigensolver costs about ten seconds of compile time in every file that instantiates it.
// Fixed-size arguments convert on the call.
#pragma once

#include <complex>

#include <Eigen/Core>

namespace perpgyro_test {

using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorXld = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
using MatrixXcld = Eigen::Matrix<std::complex<long double>, Eigen::Dynamic, Eigen::Dynamic>;
using VectorXcld = Eigen::Matrix<std::complex<long double>, Eigen::Dynamic, 1>;

/// Ascending eigenvalues λ of K x = λ M x, K symmetric and M symmetric positive definite
/// (Eigen's GeneralizedSelfAdjointEigenSolver: Cholesky of M, then the symmetric eigenproblem).
VectorXld pencil_eigenvalues(const MatrixXld& K, const MatrixXld& M);

/// Ascending eigenvalues of the Hermitian matrix H (its lower triangle is read).
VectorXld hermitian_eigenvalues(const MatrixXcld& H);

/// The eigenvalues of the general real matrix A, in Eigen's (unspecified) order.
VectorXcld general_eigenvalues(const MatrixXld& A);

}  // namespace perpgyro_test
