// The massless X-beam seen from the junction: its 6x6 stiffness K_X and flexibility
// K_X^{-1} in the junction unknowns r = [u0, v0, w0, θx, θy, θz], for every base
// (docs/equations.md §7.2, §7.3).
#pragma once

#include <Eigen/Core>

#include <perpgyro/model/base.hpp>

namespace perpgyro {

template <class T>
using Matrix6 = Eigen::Matrix<T, 6, 6>;

/// Indices of the six degrees of freedom, in the order used everywhere.
namespace dof {
enum : int { u = 0, v = 1, w = 2, theta_x = 3, theta_y = 4, theta_z = 5 };
}

/// Junction loads (F, M) = K_X r exerted by the X-beam, docs/equations.md §7.2, with the
/// base springs `s` of `p` already computed (a plate solve is not repeated).
template <class T>
Matrix6<T> junction_stiffness(const Parameters<T>& p, const BaseSprings<T>& s) {
  const Section<T> X = p.x_section();
  using namespace dof;
  const T H = p.H;
  const T k_u = s.clamped ? X.EA / H : X.EA * s.k_axial / (X.EA + s.k_axial * H);
  // one bending plane with tilt spring k: beta = EI / (k H), zero for a clamped base
  struct Plane {
    T a, b, c;
  };
  const auto plane = [&](T k_tilt) {
    const T beta = s.clamped ? T(0) : X.EI / (k_tilt * H);
    const T den = 1 + 4 * beta;
    return Plane{12 * X.EI * (1 + beta) / (H * H * H * den),
                 6 * X.EI * (1 + 2 * beta) / (H * H * den), 4 * X.EI * (1 + 3 * beta) / (H * den)};
  };
  const Plane vz = plane(s.k_tilt_z);  // (v0, θz): the base tilt about z
  const Plane wy = plane(s.k_tilt_y);  // (w0, θy): the base tilt about y
  Matrix6<T> K = Matrix6<T>::Zero();
  K(u, u) = k_u;
  K(v, v) = vz.a;
  K(v, theta_z) = K(theta_z, v) = -vz.b;
  K(theta_z, theta_z) = vz.c;
  K(w, w) = wy.a;
  K(w, theta_y) = K(theta_y, w) = wy.b;
  K(theta_y, theta_y) = wy.c;
  K(theta_x, theta_x) = X.GJ / H;
  return K;
}

/// The same, computing the base springs.
template <class T>
Matrix6<T> junction_stiffness(const Parameters<T>& p) {
  return junction_stiffness(p, base_springs(p));
}

/// K_X^{-1} written as a sum of flexibilities (beam plus base springs), which keeps full
/// relative accuracy however stiff the axial direction is.
template <class T>
Matrix6<T> junction_flexibility(const Parameters<T>& p, const BaseSprings<T>& s) {
  const Section<T> X = p.x_section();
  using namespace dof;
  const T H = p.H;
  const T ka = s.clamped ? T(0) : 1 / s.k_axial;  // spring flexibilities
  const T kz = s.clamped ? T(0) : 1 / s.k_tilt_z;
  const T ky = s.clamped ? T(0) : 1 / s.k_tilt_y;
  Matrix6<T> C = Matrix6<T>::Zero();
  C(u, u) = H / X.EA + ka;
  C(theta_x, theta_x) = H / X.GJ;
  // (v0, θz): cantilever plus the tilt-about-z spring along g = [H, 1]
  C(v, v) = H * H * H / (3 * X.EI) + kz * H * H;
  C(v, theta_z) = C(theta_z, v) = H * H / (2 * X.EI) + kz * H;
  C(theta_z, theta_z) = H / X.EI + kz;
  // (w0, θy): the same with the tilt-about-y spring and g = [H, -1]
  C(w, w) = H * H * H / (3 * X.EI) + ky * H * H;
  C(w, theta_y) = C(theta_y, w) = -(H * H / (2 * X.EI) + ky * H);
  C(theta_y, theta_y) = H / X.EI + ky;
  return C;
}

/// The same, computing the base springs.
template <class T>
Matrix6<T> junction_flexibility(const Parameters<T>& p) {
  return junction_flexibility(p, base_springs(p));
}

}  // namespace perpgyro
