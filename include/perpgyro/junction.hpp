// The massless X-beam seen from the junction: its 6x6 stiffness K_X and flexibility
// K_X^{-1} in the junction unknowns r = [u0, v0, w0, θx, θy, θz], for every base
// (EQUATIONS.md §4).
#pragma once

#include <Eigen/Core>

#include "base.hpp"

namespace perpgyro {

template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;

/// Indices of the six degrees of freedom, in the order used everywhere.
namespace dof {
enum : int { u = 0, v = 1, w = 2, theta_x = 3, theta_y = 4, theta_z = 5 };
}

/// Junction loads (F, M) = K_X r exerted by the X-beam, eq. §4 of the model notes.
template <class T>
Matrix6<T> junction_stiffness(const Parameters<T>& p) {
  const Section<T> X = p.x_section();
  using namespace dof;
  const BaseSprings<T> s = base_springs(p);
  const T H = p.H;
  // beta = EI / (k_tilt H): zero for a clamped base
  const T beta = s.clamped ? T(0) : X.EI / (s.k_tilt * H);
  const T k_u = s.clamped ? X.EA / H : X.EA * s.k_axial / (X.EA + s.k_axial * H);
  const T den = 1 + 4 * beta;
  const T a = 12 * X.EI * (1 + beta) / (H * H * H * den);
  const T b = 6 * X.EI * (1 + 2 * beta) / (H * H * den);
  const T c = 4 * X.EI * (1 + 3 * beta) / (H * den);
  Matrix6<T> K = Matrix6<T>::Zero();
  K(u, u) = k_u;
  K(v, v) = a;
  K(v, theta_z) = K(theta_z, v) = -b;
  K(theta_z, theta_z) = c;
  K(w, w) = a;
  K(w, theta_y) = K(theta_y, w) = b;
  K(theta_y, theta_y) = c;
  K(theta_x, theta_x) = X.GJ / H;
  return K;
}

/// K_X^{-1} written as a sum of flexibilities (beam plus base springs), which keeps full
/// relative accuracy however stiff the axial direction is.
template <class T>
Matrix6<T> junction_flexibility(const Parameters<T>& p) {
  const Section<T> X = p.x_section();
  using namespace dof;
  const BaseSprings<T> s = base_springs(p);
  const T H = p.H;
  const T ka = s.clamped ? T(0) : 1 / s.k_axial;  // spring flexibilities
  const T kr = s.clamped ? T(0) : 1 / s.k_tilt;
  Matrix6<T> C = Matrix6<T>::Zero();
  C(u, u) = H / X.EA + ka;
  C(theta_x, theta_x) = H / X.GJ;
  // (v0, θz): cantilever plus tilt spring along g = [H, 1]
  C(v, v) = H * H * H / (3 * X.EI) + kr * H * H;
  C(v, theta_z) = C(theta_z, v) = H * H / (2 * X.EI) + kr * H;
  C(theta_z, theta_z) = H / X.EI + kr;
  // (w0, θy): the same with g = [H, -1]
  C(w, w) = C(v, v);
  C(w, theta_y) = C(theta_y, w) = -C(v, theta_z);
  C(theta_y, theta_y) = C(theta_z, theta_z);
  return C;
}

}  // namespace perpgyro
