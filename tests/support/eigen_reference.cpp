// See eigen_reference.hpp.
#include "eigen_reference.hpp"

#include <Eigen/Eigenvalues>

namespace perpgyro_test {

VectorXld pencil_eigenvalues(const MatrixXld& K, const MatrixXld& M) {
  return Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXld>(K, M, Eigen::EigenvaluesOnly)
      .eigenvalues();
}

VectorXld hermitian_eigenvalues(const MatrixXcld& H) {
  return Eigen::SelfAdjointEigenSolver<MatrixXcld>(H, Eigen::EigenvaluesOnly).eigenvalues();
}

VectorXcld general_eigenvalues(const MatrixXld& A) {
  return Eigen::EigenSolver<MatrixXld>(A, false).eigenvalues();
}

}  // namespace perpgyro_test
