// The Ex-CTBC model (docs/equations.md §13; paper §5, eqs. 5.3-5.8): a single upright beam, the
// X-beam, whose top end carries the extended chiral-torsional boundary conditions. The Z-beam and
// the spinner are not modelled as a second beam; they enter only as six tip conditions that relate
// the X-beam's own end loads to its own end kinematics (docs/equations.md §13.1).
//
// Assembly path, independent of q_matrix.hpp and of the junction closed forms:
//  1. the massless X-beam is a polynomial in s = x + H with nine coefficients
//     c = [U1, Up, V3, V2, phi_z, W3, W2, phi_y, T1]
//       u = U1 s + Up,  v = V3 s³ + V2 s² + phi_z s,  w = W3 s³ + W2 s² + phi_y s,  τ = T1 s,
//     which already satisfy the held base motions (v = w = τ = 0 at the base);
//  2. three base rows (the springs on Up, phi_y, phi_z, or their clamping) and the six end
//     kinematics r = [u, v, w, τ, −w′, v′] at x = 0 give c as a linear map of r;
//  3. the end loads (F, M) follow from the X-beam's derivatives at x = 0, and the six
//     conditions, each written as "tip load = spinner inertia × tip kinematics" with the tip
//     quantities carried along the massless Z-beam in closed form, give the rows of
//     Q_ex(ω, Ω) = Q0 + ω² Q2 + iωΩ Q1 acting on r.
// The unknowns r are the same six numbers as the junction unknowns of the two-beam model, so
// Q_ex must equal the paper's Q entry by entry; the tests check that, and the roots. At a
// junction angle other than 90° the Z-beam's transfer is carried along the turned beam and the
// rows are written in the tip frame (docs/equations.md §23.3).
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>

#include <perpgyro/model/angle.hpp>
#include <perpgyro/model/base.hpp>
#include <perpgyro/model/q_matrix.hpp>
#include <perpgyro/model/spinner.hpp>

namespace perpgyro {
namespace detail {

/// Positions of the X-beam polynomial's coefficients in c.
namespace xcoef {
enum : int { U1 = 0, Up, V3, V2, phi_z, W3, W2, phi_y, T1, count };
}

template <class T>
using XRow = Eigen::Matrix<T, 1, xcoef::count>;

/// The X-beam's end kinematics, end derivatives and end loads at x = 0 (s = H) as row vectors
/// acting on the coefficients c.
template <class T>
struct XBeamEnd {
  XRow<T> u, v, w, tau, theta_y, theta_z;  ///< kinematics: τ = θx, θy = −w′, θz = v′
  XRow<T> Fx, Fy, Fz, Mx, My, Mz;          ///< loads, X-beam sign table (docs/equations.md §2.3)
};

template <class T>
XBeamEnd<T> x_beam_end(const Parameters<T>& p) {
  using namespace xcoef;
  const Section<T> X = p.x_section();
  const T H = p.H;
  XBeamEnd<T> e;
  for (XRow<T>* r : {&e.u, &e.v, &e.w, &e.tau, &e.theta_y, &e.theta_z, &e.Fx, &e.Fy, &e.Fz,
                     &e.Mx, &e.My, &e.Mz})
    r->setZero();
  e.u(U1) = H, e.u(Up) = 1;
  e.v(V3) = H * H * H, e.v(V2) = H * H, e.v(phi_z) = H;
  e.w(W3) = H * H * H, e.w(W2) = H * H, e.w(phi_y) = H;
  e.tau(T1) = H;
  e.theta_y(W3) = -3 * H * H, e.theta_y(W2) = -2 * H, e.theta_y(phi_y) = -1;  // −w′
  e.theta_z(V3) = 3 * H * H, e.theta_z(V2) = 2 * H, e.theta_z(phi_z) = 1;     // v′
  // F_x = EA u′, F_y = −EI v‴, F_z = −EI w‴, M_x = GJ τ′, M_y = −EI w″, M_z = EI v″
  e.Fx(U1) = X.EA;
  e.Fy(V3) = -6 * X.EI;
  e.Fz(W3) = -6 * X.EI;
  e.Mx(T1) = X.GJ;
  e.My(W3) = -6 * H * X.EI, e.My(W2) = -2 * X.EI;
  e.Mz(V3) = 6 * H * X.EI, e.Mz(V2) = 2 * X.EI;
  return e;
}

/// The 9×6 map r ↦ c: the three base rows (zero right-hand side) stacked on the six end
/// kinematics. The base rows are written in flexibility form, spring flexibility × spring load
/// = spring displacement, so that a clamped base (zero flexibility) needs no special case:
///   (EA/k_a) U1 = Up,  (2EI/k_φz) V2 = phi_z,  (2EI/k_φy) W2 = phi_y.
template <class T>
Eigen::Matrix<T, xcoef::count, 6> x_beam_coefficients(const Parameters<T>& p,
                                                      const XBeamEnd<T>& e,
                                                      const BaseSprings<T>& s) {
  using namespace xcoef;
  using Square = Eigen::Matrix<T, count, count>;
  const Section<T> X = p.x_section();
  const T flex_axial = s.clamped ? T(0) : 1 / s.k_axial;
  const T flex_tilt_z = s.clamped ? T(0) : 1 / s.k_tilt_z;  // phi_z: the (v, θz) plane
  const T flex_tilt_y = s.clamped ? T(0) : 1 / s.k_tilt_y;  // phi_y: the (w, θy) plane
  Square E = Square::Zero();
  E(0, U1) = X.EA * flex_axial, E(0, Up) = -1;
  E(1, V2) = 2 * X.EI * flex_tilt_z, E(1, phi_z) = -1;
  E(2, W2) = 2 * X.EI * flex_tilt_y, E(2, phi_y) = -1;
  E.row(3) = e.u, E.row(4) = e.v, E.row(5) = e.w;
  E.row(6) = e.tau, E.row(7) = e.theta_y, E.row(8) = e.theta_z;
  Eigen::Matrix<T, count, 6> rhs = Eigen::Matrix<T, count, 6>::Zero();
  rhs.template bottomRows<6>().setIdentity();
  return E.fullPivLu().solve(rhs);
}

}  // namespace detail

/// The Ex-CTBC matrix Q_ex(ω, Ω) = Q0 + ω² Q2 + iωΩ Q1 on the X-beam's end kinematics
/// r = [u, v, w, τ, −w′, v′] at x = 0, for `p` (any base; expects validated parameters).
/// Row i is condition i of paper eqs. (5.3)-(5.8): tip load − ω² M q_tip + iωΩ G q_tip, where
/// the tip quantities come from the X-beam's end loads carried along the massless Z-beam:
///   u_L  = u + L θy + L² M_y/(2EI) − L³ F_x/(6EI)    θx_L = θx + L M_x/EI + L² F_y/(2EI)
///   v_L  = v − L θx − L² M_x/(2EI) − L³ F_y/(6EI)    θy_L = θy + L M_y/EI − L² F_x/(2EI)
///   w_L  = w + L F_z/EA                              θz_L = θz + L M_z/GJ
/// (Z-beam constants), and the tip loads (F_x, F_y, F_z, M_x + L F_y, M_y − L F_x, M_z).
/// Returned in the QMatrix container: A = tip kinematics, B = tip loads (= Q0), Q2, Q1.
template <class T>
QMatrix<T> assemble_ex_ctbc(const Parameters<T>& p, const BaseSprings<T>& springs) {
  using Row = detail::XRow<T>;
  const detail::XBeamEnd<T> e = detail::x_beam_end(p);
  const Section<T> Z = p.z_section();
  const T L = p.L, L2 = L * L, L3 = L2 * L;
  Eigen::Matrix<T, 6, detail::xcoef::count> kin, load;  // on c
  kin.row(0) = e.u + L * e.theta_y + L2 / (2 * Z.EI) * e.My - L3 / (6 * Z.EI) * e.Fx;
  kin.row(1) = e.v - L * e.tau - L2 / (2 * Z.EI) * e.Mx - L3 / (6 * Z.EI) * e.Fy;
  kin.row(2) = e.w + L / Z.EA * e.Fz;
  kin.row(3) = e.tau + L / Z.EI * e.Mx + L2 / (2 * Z.EI) * e.Fy;
  kin.row(4) = e.theta_y + L / Z.EI * e.My - L2 / (2 * Z.EI) * e.Fx;
  kin.row(5) = e.theta_z + L / Z.GJ * e.Mz;
  const Row tip_loads[6] = {e.Fx, e.Fy, e.Fz, e.Mx + L * e.Fy, e.My - L * e.Fx, e.Mz};
  for (int i = 0; i < 6; ++i) load.row(i) = tip_loads[i];
  if (!right_angle(p)) {
    // Any angle (docs/equations.md §23.3): the end state carried rigidly to the tip, the tip
    // load (F, M − r × F), both turned into the tip frame, plus the Z-beam's own bending.
    Eigen::Matrix<T, 6, detail::xcoef::count> end_kin, end_load;
    const Row kinematics[6] = {e.u, e.v, e.w, e.tau, e.theta_y, e.theta_z};
    const Row loads[6] = {e.Fx, e.Fy, e.Fz, e.Mx, e.My, e.Mz};
    for (int i = 0; i < 6; ++i) end_kin.row(i) = kinematics[i], end_load.row(i) = loads[i];
    const Matrix6<T> Tr = junction_to_tip(p), Lam = tip_frame_6(p);
    // T = I + N with N² = 0, so T⁻¹ = I − N
    const Matrix6<T> Tr_inv_t = (2 * Matrix6<T>::Identity() - Tr).transpose();
    load = Lam * (Tr_inv_t * end_load);
    kin = Lam * (Tr * end_kin) + z_beam_flexibility(p) * load;
  }
  const Eigen::Matrix<T, detail::xcoef::count, 6> c = detail::x_beam_coefficients(p, e, springs);
  QMatrix<T> q;
  q.A = kin * c;
  q.B = load * c;
  q.Q2 = -(spinner_mass(p).asDiagonal() * q.A);
  q.Q1 = gyroscopic_matrix(p) * q.A;
  return q;
}

/// The same, computing the base springs.
template <class T>
QMatrix<T> assemble_ex_ctbc(const Parameters<T>& p) {
  return assemble_ex_ctbc(p, base_springs(p));
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template QMatrix<double> assemble_ex_ctbc<double>(const Parameters<double>&,
                                                         const BaseSprings<double>&);
extern template QMatrix<long double> assemble_ex_ctbc<long double>(
    const Parameters<long double>&, const BaseSprings<long double>&);
extern template QMatrix<double> assemble_ex_ctbc<double>(const Parameters<double>&);
extern template QMatrix<long double> assemble_ex_ctbc<long double>(const Parameters<long double>&);
#endif

}  // namespace perpgyro
