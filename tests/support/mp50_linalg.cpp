// See mp50_linalg.hpp.
#include "mp50_linalg.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

namespace perpgyro_test {

MatrixX50 inverse50(const MatrixX50& a) { return a.fullPivLu().inverse(); }

MatrixX50 multiply50(const MatrixX50& a, const MatrixX50& b) { return a * b; }

bool cholesky50(const MatrixX50& a, MatrixX50& L) {
  const Eigen::LLT<MatrixX50> llt(a);
  if (llt.info() != Eigen::Success) return false;
  L = llt.matrixL();
  return true;
}

VectorX50 symmetric_eigenvalues50(const MatrixX50& a) {
  return Eigen::SelfAdjointEigenSolver<MatrixX50>(a, Eigen::EigenvaluesOnly).eigenvalues();
}

MatrixX50 symmetric_sqrt50(const MatrixX50& a) {
  return Eigen::SelfAdjointEigenSolver<MatrixX50>(a).operatorSqrt();
}

}  // namespace perpgyro_test
