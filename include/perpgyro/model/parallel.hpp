// The parallel gyroscope (docs/equations.md §14; Nieves et al., the paper's §6e): the X-beam alone,
// upright on the same bases, with the spinner at its top and the spin axis along the beam.
// Torsion is left out, so the top has five degrees of freedom r = [u0, v0, w0, θy, θz]: three
// force balances with the mass m and two moment balances with the transverse inertia I0,
// coupled by the gyroscopic term iωΩ I1 (docs/equations.md §14.1, rows P1-P5):
//   (K − ω² M + iωΩ G) r = 0,  K = K_X on those DOFs,  M = diag(m, m, m, I0, I0),
//   G(θy, θz) = +I1 = −G(θz, θy).
// The Z-beam's parameters (L, a_z, E_z, G_z) and I_z play no part.
#pragma once

#include <array>

#include <Eigen/Core>

#include <perpgyro/model/junction.hpp>

namespace perpgyro {

/// Indices of the parallel gyroscope's five degrees of freedom.
namespace parallel_dof {
enum : int { u = 0, v = 1, w = 2, theta_y = 3, theta_z = 4 };
/// Where each one sits among the junction unknowns of junction.hpp.
inline constexpr std::array<int, 5> junction_index = {dof::u, dof::v, dof::w, dof::theta_y,
                                                      dof::theta_z};
}  // namespace parallel_dof

template <class T>
using Matrix5 = Eigen::Matrix<T, 5, 5>;
template <class T>
using Vector5 = Eigen::Matrix<T, 5, 1>;

namespace detail {

template <class T>
Matrix5<T> restrict_to_parallel(const Matrix6<T>& A) {
  Matrix5<T> out;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      out(i, j) = A(parallel_dof::junction_index[i], parallel_dof::junction_index[j]);
  return out;
}

}  // namespace detail

/// The top stiffness K of the parallel gyroscope: the X-beam's junction stiffness without the
/// twist (rows P1-P5 at ω = 0).
template <class T>
Matrix5<T> parallel_stiffness(const Parameters<T>& p, const BaseSprings<T>& s) {
  return detail::restrict_to_parallel(junction_stiffness(p, s));
}
template <class T>
Matrix5<T> parallel_stiffness(const Parameters<T>& p) {
  return parallel_stiffness(p, base_springs(p));
}

/// K⁻¹. The twist does not couple to the other five DOFs of the X-beam, so restricting the
/// junction flexibility is the exact inverse of `parallel_stiffness`.
template <class T>
Matrix5<T> parallel_flexibility(const Parameters<T>& p, const BaseSprings<T>& s) {
  return detail::restrict_to_parallel(junction_flexibility(p, s));
}
template <class T>
Matrix5<T> parallel_flexibility(const Parameters<T>& p) {
  return parallel_flexibility(p, base_springs(p));
}

/// Diagonal of M = diag(m, m, m, I0, I0).
template <class T>
Vector5<T> parallel_mass(const Parameters<T>& p) {
  Vector5<T> d;
  d << p.m, p.m, p.m, p.I0, p.I0;
  return d;
}

}  // namespace perpgyro
