// The Z-beam at any junction angle α (docs/equations.md §23): the tip frame, the rigid transport
// from the junction to the tip, and the tip flexibility F = Λ T C_X Tᵀ Λᵀ + C_Z written in the
// tip frame, whose third axis is the spin axis, so that M and G keep their form at every angle.
// At α = 90° the models take the paper's Q route instead (model/system.hpp); this one agrees
// with it there to rounding, which the tests check.
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include <perpgyro/model/junction.hpp>

namespace perpgyro {

/// Whether `p` is the paper's right angle, where the models keep the Q route bit for bit. A dual
/// number always takes the angled route, which carries the angle's derivative.
template <class W>
bool right_angle(const Parameters<W>& p) {
  if constexpr (std::is_floating_point_v<W>)
    return p.junction_angle == 90;
  else
    return false;
}

/// Rows: the tip frame's axes in global components, e1 = (sin α, 0, cos α), e2 = y and
/// e3 = (−cos α, 0, sin α) along the Z-beam (docs/equations.md §23.1). The identity at 90°.
template <class T>
Eigen::Matrix<T, 3, 3> tip_frame(const Parameters<T>& p) {
  const detail::SinCos<T> a = detail::sin_cos_degrees(p.junction_angle);
  Eigen::Matrix<T, 3, 3> R;
  R << a.sin, T(0), a.cos, T(0), T(1), T(0), -a.cos, T(0), a.sin;
  return R;
}

namespace detail {
// r = L e3 = (rx, 0, rz): the Z-beam's span from junction to tip, in global components
template <class T>
struct Span {
  T rx, rz;
};
template <class T>
Span<T> z_span(const Parameters<T>& p, const SinCos<T>& a) {
  return {-p.L * a.cos, p.L * a.sin};
}
}  // namespace detail

/// The rigid transport T from junction to tip in global components: u_tip = u + θ × r with
/// r = L e3, θ_tip = θ (docs/equations.md §23.2).
template <class T>
Matrix6<T> junction_to_tip(const Parameters<T>& p) {
  const auto [rx, rz] = detail::z_span(p, detail::sin_cos_degrees(p.junction_angle));
  Matrix6<T> Tr = Matrix6<T>::Identity();
  // θ × r = (θy rz, θz rx − θx rz, −θy rx)
  Tr(dof::u, dof::theta_y) = rz;
  Tr(dof::v, dof::theta_x) = -rz;
  Tr(dof::v, dof::theta_z) = rx;
  Tr(dof::w, dof::theta_y) = -rx;
  return Tr;
}

/// The Z-beam's cantilever flexibility (clamped at the junction, loaded at the tip) in the tip
/// frame, where the beam lies along the third axis (docs/equations.md §9.2).
template <class T>
Matrix6<T> z_beam_flexibility(const Parameters<T>& p) {
  using namespace dof;
  const Section<T> Z = p.z_section();
  const T L = p.L;
  Matrix6<T> C = Matrix6<T>::Zero();
  C(u, u) = C(v, v) = L * L * L / (3 * Z.EI);
  C(u, theta_y) = C(theta_y, u) = L * L / (2 * Z.EI);
  C(v, theta_x) = C(theta_x, v) = -L * L / (2 * Z.EI);
  C(theta_x, theta_x) = C(theta_y, theta_y) = L / Z.EI;
  C(w, w) = L / Z.EA;
  C(theta_z, theta_z) = L / Z.GJ;
  return C;
}

/// Λ = diag(R, R), R = tip_frame(p): global components to the tip frame's, for a 6-vector.
template <class T>
Matrix6<T> tip_frame_6(const Parameters<T>& p) {
  const Eigen::Matrix<T, 3, 3> R = tip_frame(p);
  Matrix6<T> Lam = Matrix6<T>::Zero();
  Lam.template topLeftCorner<3, 3>() = R;
  Lam.template bottomRightCorner<3, 3>() = R;
  return Lam;
}

namespace detail {

// Rows of the transport T = junction_to_tip(p) applied to a: T a, as the four row updates of
// its off-diagonal entries, where a dense product would spend 36 multiplications per row.
template <class T>
void transport_rows(Matrix6<T>& a, T rx, T rz) {
  using namespace dof;
  a.row(u) += rz * a.row(theta_y);
  a.row(v) += rx * a.row(theta_z) - rz * a.row(theta_x);
  a.row(w) -= rx * a.row(theta_y);
}

// Rows of Λ = tip_frame_6(p) applied to a: the rotation in the (1, 3) plane of each triple.
template <class T>
void rotate_rows(Matrix6<T>& a, T sin, T cos) {
  for (int k = 0; k < 6; k += 3) {
    const Eigen::Matrix<T, 1, 6> r1 = a.row(k), r3 = a.row(k + 2);
    a.row(k) = sin * r1 + cos * r3;
    a.row(k + 2) = sin * r3 - cos * r1;
  }
}

}  // namespace detail

/// Tip flexibility in the tip frame at any junction angle: the X-beam's junction flexibility
/// carried rigidly to the tip and turned into the tip frame, plus the Z-beam's own
/// (docs/equations.md §23.2). Sums of flexibilities keep the soft directions' accuracy.
/// Λ T C Tᵀ Λᵀ is formed as row updates, applied to C, its transpose, and again (Λ and T are
/// sparse): the same value as the dense products to rounding, at a fifth of the cost.
template <class T>
Matrix6<T> angled_tip_flexibility(const Parameters<T>& p, const BaseSprings<T>& s) {
  const detail::SinCos<T> a = detail::sin_cos_degrees(p.junction_angle);
  const auto [rx, rz] = detail::z_span(p, a);
  Matrix6<T> F = junction_flexibility(p, s);
  bool identity = false;  // Λ = I exactly (90°); a dual number keeps the angle's derivative
  if constexpr (std::is_floating_point_v<T>) identity = a.cos == 0 && a.sin == 1;
  for (int pass = 0; pass < 2; ++pass) {  // X ↦ Λ T X, then transposed: Λ T C Tᵀ Λᵀ
    detail::transport_rows(F, rx, rz);
    if (!identity) detail::rotate_rows(F, a.sin, a.cos);
    F.transposeInPlace();
  }
  F += z_beam_flexibility(p);
  return (F + F.transpose()) / 2;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template Matrix6<double> angled_tip_flexibility(const Parameters<double>&,
                                                       const BaseSprings<double>&);
extern template Matrix6<long double> angled_tip_flexibility(const Parameters<long double>&,
                                                            const BaseSprings<long double>&);
#endif

}  // namespace perpgyro
