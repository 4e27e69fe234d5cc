// The spinner at the Z-beam's tip: its mass matrix M and gyroscopic matrix G in the tip
// unknowns [u, v, w, θx, θy, θz], and the Hermitian dynamic stiffness
// P(ω) = K − ω²M + iωΩG of any tip stiffness K (docs/equations.md §3, §12.1).
#pragma once

#include <complex>

#include <Eigen/Core>

#include <perpgyro/model/junction.hpp>

namespace perpgyro {

template <class T>
using Vector6 = Eigen::Matrix<T, 6, 1>;

/// Diagonal of M = diag(m, m, m, I0, I0, Iz).
template <class T>
Vector6<T> spinner_mass(const Parameters<T>& p) {
  Vector6<T> d;
  d << p.m, p.m, p.m, p.I0, p.I0, p.Iz();
  return d;
}

/// Real skew G with G(θx, θy) = I1 and G(θy, θx) = −I1.
template <class T>
Matrix6<T> gyroscopic_matrix(const Parameters<T>& p) {
  Matrix6<T> G = Matrix6<T>::Zero();
  G(dof::theta_x, dof::theta_y) = p.I1;
  G(dof::theta_y, dof::theta_x) = -p.I1;
  return G;
}

/// P(ω, Ω) = K − ω²M + iωΩG; Hermitian for real ω.
template <class T>
Matrix6<std::complex<T>> dynamic_stiffness(const Matrix6<T>& K, const Parameters<T>& p, T omega,
                                           T gyricity) {
  Matrix6<std::complex<T>> P = K.template cast<std::complex<T>>();
  const Vector6<T> M = spinner_mass(p);
  for (int i = 0; i < 6; ++i) P(i, i) -= omega * omega * M(i);
  const std::complex<T> g(0, omega * gyricity * p.I1);
  P(dof::theta_x, dof::theta_y) += g;
  P(dof::theta_y, dof::theta_x) -= g;
  return P;
}

}  // namespace perpgyro
