// See eigen_reference.hpp.
#include "eigen_reference.hpp"

#include <Eigen/Eigenvalues>

#include <perpgyro/solve/linalg.hpp>

namespace perpgyro_test {

// As Eigen's GeneralizedSelfAdjointEigenSolver forms it, through the library's compiled
// Cholesky and eigensolver.
VectorXld pencil_eigenvalues(const MatrixXld& K, const MatrixXld& M) {
  const Eigen::LLT<MatrixXld> llt = perpgyro::linalg::cholesky(M);
  MatrixXld C = K.selfadjointView<Eigen::Lower>();  // L⁻¹ K L⁻ᵀ
  llt.matrixL().solveInPlace<Eigen::OnTheLeft>(C);
  llt.matrixU().solveInPlace<Eigen::OnTheRight>(C);
  return perpgyro::linalg::self_adjoint(C, Eigen::EigenvaluesOnly).eigenvalues();
}

VectorXld hermitian_eigenvalues(const MatrixXcld& H) {
  return perpgyro::linalg::self_adjoint(H, Eigen::EigenvaluesOnly).eigenvalues();
}

VectorXcld general_eigenvalues(const MatrixXld& A) {
  return Eigen::EigenSolver<MatrixXld>(A, false).eigenvalues();
}

}  // namespace perpgyro_test
