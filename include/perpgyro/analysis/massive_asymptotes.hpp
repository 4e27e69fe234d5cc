// High-spin asymptotes of the N lowest branches with beams of mass (docs/equations.md §26.10):
// the precession P/|Ω| from the static tip stiffness, the locked-tilt frequencies √μ_j of the
// frame whose tip tilts are held (each certified by that frame's Wittrick–Williams count), the
// nutation slope I1/I0, and the O(Ω⁻²) corrections from the condensed tip pencil.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <Eigen/Core>

#include <perpgyro/analysis/dual.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

/// The asymptotes of the `branches` lowest branches of a model with beams of mass.
template <class T>
struct MassiveAsymptotes {
  T nutation_slope = 0;  ///< I1/I0: the nutation branch ~ nutation_slope · |Ω|
  /// ω = slope|Ω|(1 + nutation_correction/Ω² + …) on massless beams; NaN with mass, where the
  /// nutation meets every locked frequency in turn and has no such expansion (§26.10)
  T nutation_correction = std::numeric_limits<T>::quiet_NaN();
  T precession = 0;       ///< P: branch 1 ~ P / |Ω| [rad²/s]
  std::vector<T> locked;  ///< √μ_j ascending: branch j + 1 (1-based) tends to locked[j − 1]
  /// per branch (0-based k): ω = leading(k, Ω)(1 + correction[k]/Ω² + O(Ω⁻⁴)) where
  /// error_order[k] = 2; NaN and 1 where two μ_j coincide; NaN and 0 where the root failed
  std::vector<T> correction;
  std::vector<int> error_order;
  std::vector<Status> status;  ///< per branch: the locked root's status (ok for the precession)
  /// the 0-based branch that is the nutation (5 on massless beams asked for all six), or −1:
  /// with mass the nutation rises through the locked branches and is none of them for long
  int nutation_branch = -1;

  int branches() const { return static_cast<int>(correction.size()); }

  /// The leading asymptote of branch k (0-based) at gyricity Ω ≠ 0 [rad/s].
  T leading(int k, T gyricity) const {
    const T g = std::abs(gyricity);
    if (k == 0) return precession / g;
    if (k == nutation_branch) return nutation_slope * g;
    return locked[static_cast<std::size_t>(k - 1)];
  }

  /// The 0-based branch the nutation is at Ω (1 + the locked frequencies below slope·|Ω|).
  int nutation_position(T gyricity) const {
    const T w = nutation_slope * std::abs(gyricity);
    return 1 + static_cast<int>(std::lower_bound(locked.begin(), locked.end(), w) - locked.begin());
  }
};

namespace detail {

template <class W>
using Matrix18 = Eigen::Matrix<W, 18, 18>;

/// dD/dω of a member (docs/equations.md §26.10), exact, by forward-mode dual numbers through
/// member_dynamic_stiffness; zero for a massless member (static at every ω). ω > 0.
template <class W>
Matrix12<W> member_stiffness_derivative(const Member<W>& m, W omega) {
  if (!(m.rhoA > 0)) return Matrix12<W>::Zero();
  using D = Dual<W>;
  const Member<D> md{{D(m.section.EA), D(m.section.EI), D(m.section.GJ)}, D(m.rhoA), D(m.rhoJ),
                     D(m.length)};
  const Matrix12<D> k = member_dynamic_stiffness(md, D(omega, W(1)));
  Matrix12<W> out;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) out(i, j) = k(i, j).d;
  return out;
}

/// The consistent mass of a member (cubic bending, linear axial and torsion), local axes:
/// D(ω) = K − ω² M_c + O(ω⁴) (docs/equations.md §26.2).
template <class W>
Matrix12<W> member_consistent_mass(const Member<W>& m) {
  Matrix12<W> k = Matrix12<W>::Zero();
  const W l = m.length;
  const auto rod = [&](int i, W inertia) {
    k(i, i) = k(i + 6, i + 6) = inertia * l / 3;
    k(i, i + 6) = k(i + 6, i) = inertia * l / 6;
  };
  rod(0, m.rhoA);
  rod(3, m.rhoJ);
  const W b[4][4] = {{156, 22 * l, 54, -13 * l},
                     {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                     {54, 13 * l, 156, -22 * l},
                     {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  scatter_bending(k, b, m.rhoA * l / 420);
  return k;
}

// Two member matrices (local axes) on the 18 DOFs of the frame, held DOFs cleared: the shape
// of a derivative of assembled(ω), whose held rows are constant.
template <class W>
Matrix18<W> assemble_members(const MassiveFrame<W>& f, const Matrix12<W>& x, const Matrix12<W>& z) {
  Matrix18<W> K = Matrix18<W>::Zero();
  K.template block<12, 12>(0, 0) += element_to_global(x, f.layout().R_x);
  K.template block<12, 12>(6, 6) += element_to_global(z, f.layout().R_z);
  for (int i = 0; i < 18; ++i)
    if (f.layout().held[i]) K.row(i).setZero(), K.col(i).setZero();
  return K;
}

/// The tip-condensed stiffness of an assembled K (18×18) and the map T from the tip's
/// displacements (tip frame) to all 18 (global): D = Tᵀ K T (docs/equations.md §26.4), and the
/// condensation of any other 18×18 matrix X on the same shapes is Tᵀ X T (§26.10).
template <class W>
struct TipCondensation {
  Matrix6<W> D;
  Eigen::Matrix<W, 18, 6> T;
  Matrix6<W> reduce(const Matrix18<W>& X) const {
    const Matrix6<W> r = T.transpose() * X * T;
    return (r + r.transpose()) / 2;
  }
};

template <class W>
TipCondensation<W> condense_tip(const MassiveFrame<W>& f, const Matrix18<W>& K) {
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  const auto es = linalg::self_adjoint<MatX>(K.template topLeftCorner<12, 12>());
  Eigen::Matrix<W, 12, 6> Y = es.eigenvectors().transpose() * K.template block<12, 6>(0, 12);
  for (int i = 0; i < 12; ++i) Y.row(i) /= es.eigenvalues()(i);
  Matrix6<W> Lam = Matrix6<W>::Zero();  // tip frame → global: d_global = Λᵀ d_tip
  Lam.template topLeftCorner<3, 3>() = f.layout().turned.transpose();
  Lam.template bottomRightCorner<3, 3>() = f.layout().turned.transpose();
  TipCondensation<W> c;
  c.T.template topRows<12>() = -(es.eigenvectors() * Y) * Lam.transpose();
  c.T.template bottomRows<6>() = Lam.transpose();
  c.D = c.reduce(K);
  return c;
}

// The non-tilt DOFs (u, v, w, θz) and the tilts (θx, θy) of the tip frame.
inline constexpr int tip_free[4] = {dof::u, dof::v, dof::w, dof::theta_z};
inline constexpr int tip_tilt[2] = {dof::theta_x, dof::theta_y};

/// The count of §26.5 on the frame with the tip's tilts held (docs/equations.md §26.10), and a
/// determinant changing sign at its simple roots.
template <class W>
FrameCount<W> locked_count(const MassiveFrame<W>& f, W omega) {
  const MassiveFrameState<W> st = f.state(omega);
  const Vector6<W> M = spinner_mass(f.parameters());
  Eigen::Matrix<W, 4, 4> A;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) A(i, j) = st.D_tip(tip_free[i], tip_free[j]);
  for (int i = 0; i < 4; ++i) A(i, i) -= omega * omega * M(tip_free[i]);
  const HermitianLdl<W, 4> ldl(A);  // the inertia and determinant, as frame_count's (§26.5)
  FrameCount<W> r;
  r.count = st.members + st.interior + ldl.negatives();
  r.det = st.interior_det * ldl.determinant();
  return r;
}

/// The n lowest roots of the locked frame: bisection on the count isolates each, regula falsi
/// (Illinois) on the determinant, each point placed by the count, polishes it (as §26.6 does
/// for the full frame). Fewer than n when the frame has fewer (massless beams: four).
template <class W>
std::vector<std::pair<W, Status>> locked_roots(const MassiveFrame<W>& f, int n, W tol) {
  std::map<W, int> seen;  // every count taken: the brackets tighten from all of them
  const auto count = [&](W w) {
    const auto it = seen.find(w);
    return it != seen.end() ? it->second : (seen[w] = locked_count(f, w).count);
  };
  const Matrix6<W> K0 = f.state(W(0)).D_tip;
  const Vector6<W> M = spinner_mass(f.parameters());
  W top = std::numeric_limits<W>::infinity();
  for (int i : tip_free) top = std::min(top, K0(i, i) / M(i));
  top = std::isfinite(static_cast<double>(top)) && top > 0 ? std::sqrt(top) / 4 : W(1);
  for (int d = 0; count(top) < n && d < Tolerances<W>::max_doublings; ++d) top *= 2;
  n = std::min(n, count(top));
  std::vector<std::pair<W, Status>> out;
  for (int k = 0; k < n; ++k) {
    const auto bracket = [&](W& lo, int& c_lo, W& hi, int& c_hi) {
      lo = 0, c_lo = 0, hi = top, c_hi = count(top);
      for (const auto& [w, c] : seen) {
        if (c <= k && w > lo) lo = w, c_lo = c;
        if (c >= k + 1 && w < hi) hi = w, c_hi = c;
      }
    };
    W lo, hi;
    int c_lo, c_hi;
    bracket(lo, c_lo, hi, c_hi);
    for (int depth = 0; (c_lo != k || c_hi != k + 1) && hi - lo > tol * hi &&
                        depth < Tolerances<W>::max_bisection_depth;
         ++depth) {
      count(lo == 0 ? hi / 4 : hi > 4 * lo ? std::sqrt(lo * hi) : (lo + hi) / 2);
      bracket(lo, c_lo, hi, c_hi);
    }
    if (c_lo != k || c_hi != k + 1) {  // a cluster the count cannot split
      const bool narrow = hi - lo <= tol * hi;
      for (int j = k; j < std::min(n, c_hi); ++j)
        out.emplace_back((lo + hi) / 2, narrow ? Status::multiple : Status::not_converged);
      k = static_cast<int>(out.size()) - 1;
      continue;
    }
    detail::certified_regula_falsi(
        [&](W w) { return locked_count(f, w); }, [&](W w, int c) { seen[w] = c; }, k, lo, hi,
        locked_count(f, lo).det, locked_count(f, hi).det, tol, 200);
    out.emplace_back((lo + hi) / 2, hi - lo <= tol * hi ? Status::ok : Status::not_converged);
  }
  return out;
}

/// The relative O(Ω⁻²) coefficient of a locked root ω0 (docs/equations.md §26.10): the second
/// order of the eigenvalue of the tip pencil condensed onto (u, v, w, θz) that vanishes at ω0,
/// over its ω-derivative. NaN with `repeated` set when another eigenvalue vanishes too.
template <class W>
W locked_correction(const MassiveFrame<W>& f, W w0, bool& repeated) {
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  repeated = false;
  const TipCondensation<W> c = condense_tip(f, f.assembled(w0));
  const Matrix6<W> dD =
      c.reduce(assemble_members(f, member_stiffness_derivative(f.x_member(), w0),
                                member_stiffness_derivative(f.z_member(), w0)));
  const Parameters<W>& p = f.parameters();
  const Vector6<W> M = spinner_mass(p);
  // mass-scaled A = D − ω²M and A' = D' − 2ωM (a congruence: the same roots, better scaled)
  Matrix6<W> A, dA;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const W s = 1 / std::sqrt(M(i) * M(j));
      A(i, j) = (c.D(i, j) - (i == j ? w0 * w0 * M(i) : W(0))) * s;
      dA(i, j) = (dD(i, j) - (i == j ? 2 * w0 * M(i) : W(0))) * s;
    }
  MatX S0(4, 4), dS0(4, 4), Art(4, 2);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      S0(i, j) = A(tip_free[i], tip_free[j]);
      dS0(i, j) = dA(tip_free[i], tip_free[j]);
    }
    for (int j = 0; j < 2; ++j) Art(i, j) = A(tip_free[i], tip_tilt[j]);
  }
  const W a = A(dof::theta_x, dof::theta_x), b = A(dof::theta_x, dof::theta_y),
          d = A(dof::theta_y, dof::theta_y);
  Eigen::Matrix<W, 2, 2> J, adj;
  J << 0, 1, -1, 0;
  adj << d, -b, -b, a;
  const W g = w0 * p.I1 / p.I0;  // the scaled gyroscopic coefficient: B = iΩ g J
  const MatX C = Art * J * Art.transpose();    // S1 = −(i/g) C, real antisymmetric C
  const MatX S2 = Art * adj * Art.transpose() / (g * g);
  const auto es = linalg::self_adjoint<MatX>(S0);
  const auto& sig = es.eigenvalues();
  int j0 = 0;
  for (int i = 1; i < 4; ++i)
    if (std::abs(sig(i)) < std::abs(sig(j0))) j0 = i;
  // ω0 is a root of the frame but not of the tip block: a mode that leaves the tip still, so
  // the spinner never sees it and its frequency does not move with Ω
  if (!(std::abs(sig(j0)) <= W(1e-8) * w0 * w0)) return 0;
  const auto x = es.eigenvectors().col(j0);
  W s2 = x.dot(S2 * x);
  for (int i = 0; i < 4; ++i) {
    if (i == j0) continue;
    if (std::abs(sig(i)) <= W(1e-9) * w0 * w0) repeated = true;
    const W yc = es.eigenvectors().col(i).dot(C * x);
    s2 -= yc * yc / (g * g * sig(i));
  }
  if (repeated) return std::numeric_limits<W>::quiet_NaN();
  const W ds = x.dot(dS0 * x);
  return -s2 / (ds * w0);
}

}  // namespace detail

/// The asymptotes of the `branches` lowest branches (1..200) of `solver`'s model, the
/// perpendicular gyroscope, as Ω → ∞ (docs/equations.md §26.10). ParameterError for
/// `branches` out of range, and for the parallel model (its locked frame is not built yet).
template <class T>
MassiveAsymptotes<T> massive_asymptotes(const MassiveSolver<T>& solver, int branches,
                                        T rel_tol = T(1e-15)) {
  using W = typename MassiveSolver<T>::work_type;
  solver.check_branches(branches);
  if (solver.frame().model() != Model::perpendicular)
    throw ParameterError("model", "the high-spin asymptotes with beams with mass are the "
                                  "perpendicular model's only so far");
  const MassiveFrame<W>& f = solver.frame();
  const Parameters<W>& p = f.parameters();
  const bool massless = !(f.x_member().rhoA > 0) && !(f.z_member().rhoA > 0);
  MassiveAsymptotes<T> a;
  a.nutation_slope = T(p.I1 / p.I0);
  a.correction.assign(static_cast<std::size_t>(branches), T(0));
  a.error_order.assign(static_cast<std::size_t>(branches), 2);
  a.status.assign(static_cast<std::size_t>(branches), Status::ok);

  // Precession (§26.10): the static tip stiffness K (as ω → 0), K_c its condensation on the
  // tilts, P = √det K_c / I1; the correction −P²τ/2 with τ the kinetic-energy trace of the
  // static shapes Z of unit tip tilts, spinner and beams (consistent mass) together.
  const detail::TipCondensation<W> c0 = detail::condense_tip(f, f.assembled(W(0)));
  const Matrix6<W>& K = c0.D;
  Eigen::Matrix<W, 4, 4> Krr;
  Eigen::Matrix<W, 4, 2> Krt;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) Krr(i, j) = K(detail::tip_free[i], detail::tip_free[j]);
    for (int j = 0; j < 2; ++j) Krt(i, j) = K(detail::tip_free[i], detail::tip_tilt[j]);
  }
  const Eigen::Matrix<W, 4, 2> X = Krr.llt().solve(Krt);
  Eigen::Matrix<W, 2, 2> Kc;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) Kc(i, j) = K(detail::tip_tilt[i], detail::tip_tilt[j]);
  Kc -= Krt.transpose() * X;
  const W P = std::sqrt(Kc.determinant()) / p.I1;
  a.precession = T(P);
  // W6 = Z L with L Lᵀ = K_c⁻¹: τ = Σ m_i |W6_i|² + tr(Uᵀ M_c U), U = T W6 (all positive)
  const Eigen::Matrix<W, 2, 2> Fab = Kc.inverse();
  const Eigen::Matrix<W, 2, 2> L = Fab.llt().matrixL();
  Eigen::Matrix<W, 6, 2> Z = Eigen::Matrix<W, 6, 2>::Zero();
  for (int i = 0; i < 4; ++i) Z.row(detail::tip_free[i]) = -X.row(i);
  for (int j = 0; j < 2; ++j) Z(detail::tip_tilt[j], j) = 1;
  const Eigen::Matrix<W, 6, 2> W6 = Z * L;
  const Vector6<W> M = spinner_mass(p);
  W tau = 0;
  for (int i = 0; i < 6; ++i) tau += M(i) * W6.row(i).squaredNorm();
  if (!massless) {
    const detail::Matrix18<W> Mc =
        detail::assemble_members(f, detail::member_consistent_mass(f.x_member()),
                                 detail::member_consistent_mass(f.z_member()));
    const Eigen::Matrix<W, 18, 2> U = c0.T * W6;
    tau += (U.transpose() * Mc * U).trace();
  }
  a.correction[0] = T(-P * P * tau / 2);

  // Nutation: on massless beams ω² = (I1Ω/I0)² + (K_θxθx + K_θyθy)/I0 + … (§18.1)
  const int want_locked = massless && branches == 6 ? 4 : branches - 1;
  if (massless) {
    const W slope = p.I1 / p.I0;
    a.nutation_correction = T((K(dof::theta_x, dof::theta_x) + K(dof::theta_y, dof::theta_y)) /
                              p.I0 / (2 * slope * slope));
    if (branches == 6) {
      a.nutation_branch = 5;
      a.correction[5] = a.nutation_correction;
    }
  }

  // Locked tilts: the certified roots of the frame with the tip's tilts held, and theirs
  const auto roots = detail::locked_roots(f, want_locked, W(rel_tol));
  for (int j = 0; j < want_locked; ++j) {
    const std::size_t k = static_cast<std::size_t>(j) + 1;
    if (j >= static_cast<int>(roots.size())) {  // the count never reached it
      a.locked.push_back(std::numeric_limits<T>::quiet_NaN());
      a.correction[k] = std::numeric_limits<T>::quiet_NaN();
      a.error_order[k] = 0;
      a.status[k] = Status::failed;
      continue;
    }
    const auto [w0, st] = roots[static_cast<std::size_t>(j)];
    a.locked.push_back(T(w0));
    a.status[k] = st;
    bool repeated = false;
    const W corr = st == Status::ok ? detail::locked_correction(f, w0, repeated)
                                    : std::numeric_limits<W>::quiet_NaN();
    a.correction[k] = T(corr);
    a.error_order[k] = repeated || st == Status::multiple ? 1 : std::isfinite(corr) ? 2 : 0;
  }
  return a;
}

}  // namespace perpgyro
