// The 50-digit dense decompositions the reference checks need, compiled once (mp50_linalg.cpp):
// each Eigen decomposition on a multiprecision type costs several seconds of compile time in
// every file that instantiates it.
#pragma once

#include <Eigen/Core>

#include "mp50.hpp"

namespace perpgyro_test {

using MatrixX50 = Eigen::Matrix<mp50, Eigen::Dynamic, Eigen::Dynamic>;
using VectorX50 = Eigen::Matrix<mp50, Eigen::Dynamic, 1>;

/// a⁻¹ by full-pivot LU.
MatrixX50 inverse50(const MatrixX50& a);
/// a b.
MatrixX50 multiply50(const MatrixX50& a, const MatrixX50& b);
/// L of a = L Lᵀ (a symmetric positive definite); false if the factorisation fails.
bool cholesky50(const MatrixX50& a, MatrixX50& L);
/// Ascending eigenvalues of the symmetric a (its lower triangle is read).
VectorX50 symmetric_eigenvalues50(const MatrixX50& a);
/// The positive square root of the symmetric positive definite a.
MatrixX50 symmetric_sqrt50(const MatrixX50& a);

}  // namespace perpgyro_test
