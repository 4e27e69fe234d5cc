// Formulation B (docs/equations.md §16): the two massless beams as standard 3-D Euler–Bernoulli
// frame elements, assembled with the base conditions of docs/equations.md §4 and reduced to the 6x6
// tip stiffness K seen by the spinner, in the tip unknowns [u, v, w, θx, θy, θz] of
// docs/equations.md §2 (at a junction angle other than 90°, in the tip frame of
// docs/equations.md §23.1). This route shares nothing with the polynomial fields of
// docs/equations.md §7-§10 and the junction closed forms, so it can check them.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <perpgyro/model/base.hpp>
#include <perpgyro/model/junction.hpp>
#include <perpgyro/model/member.hpp>
#include <perpgyro/model/parameters.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {
namespace detail {

template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
// The assembled system mixes EA/ℓ with EI/ℓ³, whose ratio (ℓ/radius)² reaches 1e5-1e6 for
// slender beams; extended precision keeps the soft directions at full double accuracy.
template <class T>
using frame_work_t = std::conditional_t<std::is_same_v<T, double>, long double, T>;

/// Local stiffness of a frame element lying along its local x' axis, node DOFs
/// [u', v', w', θx', θy', θz'] (Przemieniecki's element, no shear deformation).
template <class T>
Matrix12<T> frame_element_stiffness(const Section<T>& s, T length) {
  const T l = length;
  Matrix12<T> k = Matrix12<T>::Zero();
  const T ka = s.EA / l;
  const T kt = s.GJ / l;
  k(0, 0) = k(6, 6) = ka;
  k(0, 6) = k(6, 0) = -ka;
  k(3, 3) = k(9, 9) = kt;
  k(3, 9) = k(9, 3) = -kt;
  // One bending plane, scattered into both (scatter_bending)
  const T b[4][4] = {{12 / (l * l), 6 / l, -12 / (l * l), 6 / l},
                     {6 / l, 4, -6 / l, 2},
                     {-12 / (l * l), -6 / l, 12 / (l * l), -6 / l},
                     {6 / l, 2, -6 / l, 4}};
  const T EI_l = s.EI / l;
  scatter_bending(k, b, EI_l);
  return k;
}

/// Direction cosines of an element: rows are the local axes x' (along `axis`), y' (the part of
/// `ref` normal to the axis) and z' = x' × y', in global components.
template <class T>
Matrix3<T> frame_rotation(const Vector3<T>& axis, const Vector3<T>& ref) {
  const Vector3<T> e1 = axis.normalized();
  const Vector3<T> e2 = (ref - ref.dot(e1) * e1).normalized();
  Matrix3<T> R;
  R.row(0) = e1.transpose();
  R.row(1) = e2.transpose();
  R.row(2) = e1.cross(e2).transpose();
  return R;
}

/// True when R is a signed permutation, R(π(i), i) = ±1, with `at` then the placement of
/// Λᵀ k Λ: local DOF 3a + π(i) goes to 3a + i with R's sign.
template <class T>
bool signed_permutation(const Matrix3<T>& R, Placement<T>& at) {
  for (int i = 0; i < 3; ++i) {
    int nonzero = 0, pi = 0;
    for (int p = 0; p < 3; ++p)
      if (R(p, i) != 0) pi = p, ++nonzero;
    if (nonzero != 1 || (R(pi, i) != 1 && R(pi, i) != -1)) return false;
    for (int a = 0; a < 4; ++a) at.index[3 * a + pi] = 3 * a + i, at.sign[3 * a + pi] = R(pi, i);
  }
  return true;
}

/// A local element matrix in global DOFs: Λᵀ k Λ with Λ = diag(R, R, R, R).
/// Formed as the 16 blocks Rᵀ k_ab R, skipping R's zeros, or as a signed permutation when R
/// is one (both beams at the junction angle 90°; the frame with mass places its members so
/// directly, detail::Placement).
template <class T>
Matrix12<T> element_to_global(const Matrix12<T>& local, const Matrix3<T>& R) {
  Placement<T> at;
  if (signed_permutation(R, at)) {
    Matrix12<T> out;
    for (int c = 0; c < 12; ++c)
      for (int r = 0; r < 12; ++r) at.put(out, r, c, local(r, c));
    return out;
  }
  Matrix12<T> kr = Matrix12<T>::Zero(), out = Matrix12<T>::Zero();
  for (int q = 0; q < 3; ++q)
    for (int j = 0; j < 3; ++j) {
      if (R(q, j) == 0) continue;
      for (int b = 0; b < 4; ++b) kr.col(3 * b + j) += local.col(3 * b + q) * R(q, j);
    }
  for (int p = 0; p < 3; ++p)
    for (int i = 0; i < 3; ++i) {
      if (R(p, i) == 0) continue;
      for (int a = 0; a < 4; ++a) out.row(3 * a + i) += R(p, i) * kr.row(3 * a + p);
    }
  return out;
}

template <class T>
Matrix12<T> frame_element_global(const Section<T>& s, T length, const Matrix3<T>& R) {
  return element_to_global(frame_element_stiffness(s, length), R);
}


/// What the assembly of the two members shares between the static and the dynamic routes
/// (docs/equations.md §16.2, §26.4): the element rotations, the tip frame, the base springs and
/// the held DOFs of the 18 (base, junction, tip).
template <class W>
struct FrameLayout {
  Matrix3<W> R_x, R_z;  ///< direction cosines of the X- and Z-beam's elements
  Matrix3<W> turned;    ///< columns: the tip frame's axes in global components (§23.1)
  bool held[18] = {};
  Eigen::Matrix<W, 18, 1> spring = Eigen::Matrix<W, 18, 1>::Zero();

  /// Adds the base springs; a held DOF becomes a decoupled unit equation (zero load gives
  /// exactly zero there, the size stays fixed and its eigenvalue 1 counts as positive).
  template <class Matrix>
  void apply_base(Matrix& K) const {
    for (int i = 0; i < 18; ++i) K(i, i) += spring(i);
    for (int i = 0; i < 18; ++i) {
      if (!held[i]) continue;
      K.row(i).setZero();
      K.col(i).setZero();
      K(i, i) = 1;
    }
  }
};

template <class W>
FrameLayout<W> frame_layout(const Parameters<W>& p, const BaseSprings<W>& s) {
  constexpr int base = 0;
  FrameLayout<W> lay;
  lay.R_x = frame_rotation<W>(Vector3<W>::UnitX(), Vector3<W>::UnitY());
  // The Z-beam and the tip frame: the global axes turned about y by α − 90° (docs/equations.md
  // §23.1), so that the Z-beam runs along the turned z. The identity at α = 90°.
  const W turn = (p.junction_angle - 90) * W(3.14159265358979323846264338327950288L) / 180;
  lay.turned = p.junction_angle == 90
                   ? Matrix3<W>::Identity()
                   : Matrix3<W>(Eigen::AngleAxis<W>(turn, Vector3<W>::UnitY()));
  lay.R_z = frame_rotation<W>(lay.turned.col(2), Vector3<W>::UnitY());
  lay.held[base + dof::v] = lay.held[base + dof::w] = lay.held[base + dof::theta_x] = true;
  if (s.clamped) {
    lay.held[base + dof::u] = lay.held[base + dof::theta_y] = lay.held[base + dof::theta_z] = true;
  } else {
    lay.spring(base + dof::u) = s.k_axial;
    lay.spring(base + dof::theta_y) = s.k_tilt_y;
    lay.spring(base + dof::theta_z) = s.k_tilt_z;
  }
  return lay;
}

// A displacement carried to about twice the working precision as hi + lo. The flexibility
// solve needs it: where a stiff beam meets a soft one, the stiff beam's deformation is a tiny
// difference of large end displacements, and one rounding of those ends already spoils the
// forces it transmits.
template <class W>
struct Split6 {
  Vector6<W> hi, lo;
};

// l·θ − (d2 − d1) for θ, d1, d2 each given as hi + lo: l times an end rotation relative to the
// chord. The hi parts nearly cancel for a nearly rigid element, so they are combined exactly
// (fma, two-sum) and rounded once. Relies on IEEE arithmetic: not valid under -ffast-math.
template <class W>
W chord_relative(W theta, W theta_lo, W d1, W d1_lo, W d2, W d2_lo, W l) {
  using std::fma;
  const W p = l * theta;
  const W p_err = fma(l, theta, -p);
  const W d = d2 - d1;
  const W bv = d - d2;
  const W d_err = (d2 - (d - bv)) + (-d1 - bv);  // two-sum: d2 - d1 = d + d_err exactly
  return (p - d) + ((p_err - d_err) + (l * theta_lo - (d2_lo - d1_lo)));
}

/// Global end forces k·[x1; x2] of a frame element, from its deformations rather than its
/// matrix, so that the rigid-body part of the motion cancels exactly: a stiff element on a
/// nearly rigid motion still gives forces with small relative error (the solve's residual).
template <class W>
Eigen::Matrix<W, 12, 1> frame_element_forces(const Section<W>& s, W l, const Matrix3<W>& R,
                                             const Split6<W>& x1, const Split6<W>& x2) {
  const auto local = [&R](const Vector6<W>& x) {
    Vector6<W> y;
    y << R * x.template head<3>(), R * x.template tail<3>();
    return y;
  };
  const Vector6<W> a = local(x1.hi), al = local(x1.lo), b = local(x2.hi), bl = local(x2.lo);
  const auto diff = [&](int i) { return (b(i) - a(i)) + (bl(i) - al(i)); };
  Vector6<W> f1 = Vector6<W>::Zero(), f2 = Vector6<W>::Zero();
  const W N = s.EA / l * diff(0);
  const W Mt = s.GJ / l * diff(3);
  f1(0) = -N;
  f2(0) = N;
  f1(3) = -Mt;
  f2(3) = Mt;
  const W EI_l2 = s.EI / (l * l);
  // Plane x'-y': rotation θz' = +v'. Plane x'-z': rotation θy' = -w', hence the sign.
  const auto plane = [&](int d, int r, W sign) {
    const W r1 = chord_relative(sign * a(r), sign * al(r), a(d), al(d), b(d), bl(d), l);
    const W r2 = chord_relative(sign * b(r), sign * bl(r), a(d), al(d), b(d), bl(d), l);
    const W m1 = EI_l2 * (4 * r1 + 2 * r2);
    const W m2 = EI_l2 * (2 * r1 + 4 * r2);
    const W V = (m1 + m2) / l;
    f1(d) = V;
    f2(d) = -V;
    f1(r) = sign * m1;
    f2(r) = sign * m2;
  };
  plane(1, 5, W(1));
  plane(2, 4, W(-1));
  Eigen::Matrix<W, 12, 1> f;
  f << R.transpose() * f1.template head<3>(), R.transpose() * f1.template tail<3>(),
      R.transpose() * f2.template head<3>(), R.transpose() * f2.template tail<3>();
  return f;
}

/// Tip flexibility at the working precision W; NaN if the assembled system is not positive
/// definite (non-physical parameters).
template <class W>
Matrix6<W> frame_tip_flexibility_work(const Parameters<W>& p, const BaseSprings<W>& springs) {
  using Matrix18 = Eigen::Matrix<W, 18, 18>;
  using Vector18 = Eigen::Matrix<W, 18, 1>;
  constexpr int base = 0, junction = 6, tip = 12;  // first DOF of each node
  require_massless(p);  // the static frame: massless beams (model/massive_frame.hpp has mass)
  const FrameLayout<W> lay = frame_layout(p, springs);
  const Matrix3<W>&R_x = lay.R_x, &R_z = lay.R_z, &turned = lay.turned;
  const Section<W> X = p.x_section(), Z = p.z_section();
  const Vector18& spring = lay.spring;
  const bool* held = lay.held;

  Matrix18 K = Matrix18::Zero();
  K.template block<12, 12>(base, base) += frame_element_global(X, p.H, R_x);
  K.template block<12, 12>(junction, junction) += frame_element_global(Z, p.L, R_z);
  lay.apply_base(K);

  Matrix6<W> F;
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;  // one Cholesky (linalg)
  const Eigen::LLT<MatX> llt = linalg::cholesky(MatX(K));
  if (llt.info() != Eigen::Success) {
    F.setConstant(std::numeric_limits<W>::quiet_NaN());
    return F;
  }
  // Load case j: unit load on tip DOF j. The first solve is only as good as the rounded entries
  // of K allow (the junction diagonal adds a stiff beam's terms to a soft one's). Iterative
  // refinement with residuals formed element by element from deformations of the hi + lo
  // iterate recovers the accuracy the data carry; the factorisation only has to shrink the
  // error on each pass, which it does while cond(K)·ε < 1.
  const auto node = [](const Vector18& hi, const Vector18& lo, int first) {
    return Split6<W>{hi.template segment<6>(first), lo.template segment<6>(first)};
  };
  const auto residual = [&](const Vector18& hi, const Vector18& lo, int j) {
    Vector18 r = Vector18::Zero();
    r(tip + j) = 1;
    r.template segment<12>(base) -=
        frame_element_forces(X, p.H, R_x, node(hi, lo, base), node(hi, lo, junction));
    r.template segment<12>(junction) -=
        frame_element_forces(Z, p.L, R_z, node(hi, lo, junction), node(hi, lo, tip));
    r -= spring.cwiseProduct(hi) + spring.cwiseProduct(lo);
    for (int i = 0; i < 18; ++i)
      if (held[i]) r(i) = 0;
    return r;
  };
  for (int j = 0; j < 6; ++j) {
    Vector18 hi = llt.solve(Vector18::Unit(tip + j));
    Vector18 lo = Vector18::Zero();
    Vector18 r = residual(hi, lo, j);
    W r_norm = r.cwiseAbs().maxCoeff();
    for (int pass = 0; pass < 5 && r_norm > 0; ++pass) {
      const Vector18 delta = llt.solve(r);
      Vector18 hi_new = hi + delta;
      Vector18 lo_new = lo + ((hi - hi_new) + delta);  // |delta| << |hi|: exact rounding error
      const Vector18 r_new = residual(hi_new, lo_new, j);
      const W n_new = r_new.cwiseAbs().maxCoeff();
      if (!(n_new < r_norm)) break;  // at rounding level, or diverging: keep the best
      hi = hi_new;
      lo = lo_new;
      r = r_new;
      r_norm = n_new;
    }
    F.col(j) = hi.template segment<6>(tip) + lo.template segment<6>(tip);
  }
  // global components to the tip frame's: F' = Λ F Λᵀ, Λ = diag(turnedᵀ, turnedᵀ)
  Matrix6<W> Lam = Matrix6<W>::Zero();
  Lam.template topLeftCorner<3, 3>() = turned.transpose();
  Lam.template bottomRightCorner<3, 3>() = turned.transpose();
  F = Lam * F * Lam.transpose();
  return (F + F.transpose()) / 2;
}

template <class W>
Matrix6<W> frame_tip_flexibility_work(const Parameters<W>& p) {
  return frame_tip_flexibility_work(p, base_springs(p));
}

// K = F⁻¹ in W, rounded to T; NaN when F is not positive definite.
template <class T, class W>
Matrix6<T> frame_stiffness_of(const Matrix6<W>& F) {
  const Eigen::LLT<Matrix6<W>> llt = linalg::cholesky(F);
  if (llt.info() != Eigen::Success)
    return Matrix6<T>::Constant(std::numeric_limits<T>::quiet_NaN());
  const Matrix6<W> K = llt.solve(Matrix6<W>::Identity());
  return ((K + K.transpose()) / 2).template cast<T>();
}

}  // namespace detail

/// Tip flexibility F = K⁻¹ (tip displacements per unit tip load) of the frame model,
/// docs/equations.md §16. Expects validated parameters; NaN entries signal
/// a non-positive-definite system.
template <class T>
Matrix6<T> frame_tip_flexibility(const Parameters<T>& p) {
  using W = detail::frame_work_t<T>;
  return detail::frame_tip_flexibility_work(detail::cast_parameters<W>(p)).template cast<T>();
}

/// Tip stiffness K of the frame model. Formed as the inverse of the tip flexibility rather than
/// by static condensation: condensation subtracts large axial terms and loses the soft
/// directions' relative accuracy, the flexibility adds positive terms and does not.
template <class T>
Matrix6<T> frame_tip_stiffness(const Parameters<T>& p) {
  using W = detail::frame_work_t<T>;
  return detail::frame_stiffness_of<T>(
      detail::frame_tip_flexibility_work(detail::cast_parameters<W>(p)));
}

/// The same on given base springs (in the work precision), e.g. a plate solved once and
/// rescaled (docs/equations.md §6.6).
template <class T>
Matrix6<T> frame_tip_stiffness(const Parameters<T>& p,
                               const BaseSprings<detail::frame_work_t<T>>& springs) {
  using W = detail::frame_work_t<T>;
  return detail::frame_stiffness_of<T>(
      detail::frame_tip_flexibility_work(detail::cast_parameters<W>(p), springs));
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template Matrix6<double> frame_tip_flexibility<double>(const Parameters<double>&);
extern template Matrix6<double> frame_tip_stiffness<double>(const Parameters<double>&);
extern template Matrix6<double> frame_tip_stiffness<double>(const Parameters<double>&,
                                                            const BaseSprings<long double>&);
extern template Matrix6<long double> frame_tip_flexibility<long double>(
    const Parameters<long double>&);
extern template Matrix6<long double> frame_tip_stiffness<long double>(
    const Parameters<long double>&);
#endif

}  // namespace perpgyro
