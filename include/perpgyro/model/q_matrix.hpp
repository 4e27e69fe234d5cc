// The paper's own formulation (docs/equations.md §7-§10; paper eqs. 2.4-2.12, 3.1-3.7, 4.1-4.9 and
// appendix C): the Z-beam's polynomial fields written through the six junction unknowns
// r = [u0, v0, w0, θx, θy, θz], and the chiral-torsional tip conditions that make
// Q(ω, Ω) r = 0.
//
// The junction loads of the X-beam are (F, M) = K_X r; junction balance hands them to the
// Z-beam, whose cubic/linear fields then follow (docs/equations.md §9.1). Evaluating those fields
// at z = L gives the tip kinematics q_tip = A r and the tip loads f_tip = B r, and the six tip
// balances are Q(ω, Ω) = B − ω² M A + iωΩ G A  (docs/equations.md §10).
#pragma once

#include <algorithm>
#include <complex>

#include <Eigen/Core>
#include <Eigen/LU>

#include <perpgyro/model/junction.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {

/// The Z-beam's polynomial coefficients (docs/equations.md §9.1) for one junction state.
template <class T>
struct ZBeamField {
  T u0, u1, u2, u3;  ///< u_z(z) = u0 + u1 z + u2 z² + u3 z³
  T v0, v1, v2, v3;  ///< v_z(z)
  T w0, w1;          ///< w_z(z) = w0 + w1 z
  T t0, t1;          ///< twist τ_z(z) = t0 + t1 z
};

/// Coefficients for junction state r, given the X-beam's junction loads K_X r.
template <class T>
ZBeamField<T> z_beam_field(const Parameters<T>& p, const Matrix6<T>& K_X, const Vector6<T>& r) {
  using namespace dof;
  const Section<T> Z = p.z_section();
  const Vector6<T> f = K_X * r;  // F_x, F_y, F_z, M_x, M_y, M_z at the junction
  ZBeamField<T> c;
  c.u0 = r(u);
  c.u1 = r(theta_y);
  c.u2 = f(theta_y) / (2 * Z.EI);
  c.u3 = -f(u) / (6 * Z.EI);
  c.v0 = r(v);
  c.v1 = -r(theta_x);
  c.v2 = -f(theta_x) / (2 * Z.EI);
  c.v3 = -f(v) / (6 * Z.EI);
  c.w0 = r(w);
  c.w1 = f(w) / Z.EA;
  c.t0 = r(theta_z);
  c.t1 = f(theta_z) / Z.GJ;
  return c;
}

/// Kinematics [u, v, w, θx, θy, θz] of the Z-beam at z (slopes: θx = −v′, θy = u′).
template <class T>
Vector6<T> z_beam_kinematics(const ZBeamField<T>& c, T z) {
  Vector6<T> q;
  q << c.u0 + z * (c.u1 + z * (c.u2 + z * c.u3)), c.v0 + z * (c.v1 + z * (c.v2 + z * c.v3)),
      c.w0 + z * c.w1, -(c.v1 + z * (2 * c.v2 + 3 * z * c.v3)),
      c.u1 + z * (2 * c.u2 + 3 * z * c.u3), c.t0 + z * c.t1;
  return q;
}

/// Stress resultants [F_x, F_y, F_z, M_x, M_y, M_z] on the Z-beam's +z face at z
/// (F_x = −EI u‴, F_y = −EI v‴, F_z = EA w′, M_x = −EI v″, M_y = EI u″, M_z = GJ τ′).
template <class T>
Vector6<T> z_beam_resultants(const Parameters<T>& p, const ZBeamField<T>& c, T z) {
  const Section<T> Z = p.z_section();
  Vector6<T> f;
  f << -Z.EI * 6 * c.u3, -Z.EI * 6 * c.v3, Z.EA * c.w1, -Z.EI * (2 * c.v2 + 6 * c.v3 * z),
      Z.EI * (2 * c.u2 + 6 * c.u3 * z), Z.GJ * c.t1;
  return f;
}

/// Q(ω, Ω) = Q0 + ω² Q2 + iωΩ Q1: the paper's 6×6 matrix, quadratic in ω.
template <class T>
struct QMatrix {
  Matrix6<T> A;   ///< tip kinematics q_tip = A r
  Matrix6<T> B;   ///< tip loads f_tip = B r (= Q0)
  Matrix6<T> Q2;  ///< −M A
  Matrix6<T> Q1;  ///< G A (multiplies iωΩ)

  /// The complex matrix at real (ω, Ω).
  Matrix6<std::complex<T>> operator()(T omega, T gyricity) const {
    Matrix6<std::complex<T>> Q;
    Q.real() = B + omega * omega * Q2;
    Q.imag() = omega * gyricity * Q1;
    return Q;
  }

  /// K_tip = B A⁻¹: the tip stiffness implied by the polynomial route.
  Matrix6<T> tip_stiffness() const;

  /// F_tip = A B⁻¹: the tip flexibility implied by the polynomial route.
  Matrix6<T> tip_flexibility() const;
};

// Out of the class, for `extern template` (PERPGYRO_EXTERN_TEMPLATES): each LU costs seconds.
template <class T>
Matrix6<T> QMatrix<T>::tip_stiffness() const {
  return A.transpose().lu().solve(B.transpose()).transpose();
}

template <class T>
Matrix6<T> QMatrix<T>::tip_flexibility() const {
  return B.transpose().lu().solve(A.transpose()).transpose();
}

/// Assembles Q for `p` (any base) with its base springs `s` already computed. Expects
/// validated parameters.
template <class T>
QMatrix<T> assemble_q(const Parameters<T>& p, const BaseSprings<T>& s) {
  const Matrix6<T> K_X = junction_stiffness(p, s);
  QMatrix<T> q;
  for (int j = 0; j < 6; ++j) {
    const ZBeamField<T> c = z_beam_field(p, K_X, Vector6<T>::Unit(j).eval());
    q.A.col(j) = z_beam_kinematics(c, p.L);
    q.B.col(j) = z_beam_resultants(p, c, p.L);
  }
  q.Q2 = -(spinner_mass(p).asDiagonal() * q.A);
  q.Q1 = gyroscopic_matrix(p) * q.A;
  return q;
}

/// The same, computing the base springs.
template <class T>
QMatrix<T> assemble_q(const Parameters<T>& p) {
  return assemble_q(p, base_springs(p));
}

/// Row and column scalings that equilibrate Q (docs/equations.md §11.1): rows by
/// 1/max|[Q0 Q2]|, then columns likewise. det(diag(row) Q diag(col)) = det Q · Π row · Π col.
template <class T>
struct Equilibration {
  Vector6<T> row, col;
};

template <class T>
Equilibration<T> equilibrate(const QMatrix<T>& q) {
  Equilibration<T> e;
  for (int i = 0; i < 6; ++i)
    e.row(i) = 1 / std::max(q.B.row(i).cwiseAbs().maxCoeff(), q.Q2.row(i).cwiseAbs().maxCoeff());
  for (int j = 0; j < 6; ++j)
    e.col(j) = 1 / std::max((e.row.asDiagonal() * q.B.col(j)).cwiseAbs().maxCoeff(),
                            (e.row.asDiagonal() * q.Q2.col(j)).cwiseAbs().maxCoeff());
  return e;
}

/// det Q(ω, Ω) of the equilibrated matrix (real for real ω up to rounding; the constant
/// scaling factor does not move the roots).
template <class T>
std::complex<T> scaled_det_q(const QMatrix<T>& q, const Equilibration<T>& e, T omega, T gyricity) {
  const Matrix6<std::complex<T>> Q = e.row.template cast<std::complex<T>>().asDiagonal() *
                                     q(omega, gyricity) *
                                     e.col.template cast<std::complex<T>>().asDiagonal();
  return linalg::lu_determinant(Q);
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template struct QMatrix<double>;
extern template struct QMatrix<long double>;
extern template QMatrix<double> assemble_q<double>(const Parameters<double>&);
extern template QMatrix<long double> assemble_q<long double>(const Parameters<long double>&);
extern template QMatrix<double> assemble_q<double>(const Parameters<double>&,
                                                   const BaseSprings<double>&);
extern template QMatrix<long double> assemble_q<long double>(const Parameters<long double>&,
                                                             const BaseSprings<long double>&);
#endif

}  // namespace perpgyro
