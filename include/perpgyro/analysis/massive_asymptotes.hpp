// High-spin asymptotes of the N lowest branches with beams of mass (docs/equations.md §26.10):
// the precession P/|Ω| from the static tip stiffness, the locked-tilt frequencies √μ_j of the
// frame whose tip tilts are held (each certified by that frame's Wittrick–Williams count), the
// nutation slope I1/I0, and the O(Ω⁻²) corrections from the condensed tip pencil. One route
// for both models with mass: the parallel gyroscope's frame is its X-beam, its tip the top
// (§26.11), its locked DOFs its gyroscopic pair θy, θz.
#pragma once

#include <algorithm>
#include <array>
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

// The frame of model M as the analyses below see it (docs/equations.md §26.4, §26.11): the
// perpendicular gyroscope's 18 DOFs (base, junction, tip), the parallel one's 12 (base, top), the
// tip last in both. A unit equation is a held base DOF or, in the parallel model, the twist.
template <Model M>
inline constexpr int frame_dofs = ModelTraits<M>::has_z_beam ? 18 : 12;
template <class W, Model M = Model::perpendicular>
using FrameMatrix = Eigen::Matrix<W, frame_dofs<M>, frame_dofs<M>>;
template <class W>
using Matrix18 = FrameMatrix<W, Model::perpendicular>;

template <Model M, class W>
bool unit_equation(const MassiveFrame<W>& f, int i) {
  return f.layout().held[i] || (!ModelTraits<M>::has_z_beam && i % 6 == dof::theta_x);
}

// Two member matrices (local axes) on the frame's DOFs (the Z-beam's only where M has one),
// unit equations cleared: the shape of a derivative of the assembled matrix, whose unit rows
// are constant.
template <Model M, class W>
FrameMatrix<W, M> assemble_members(const MassiveFrame<W>& f, const Matrix12<W>& x,
                                   const Matrix12<W>& z) {
  FrameMatrix<W, M> K = FrameMatrix<W, M>::Zero();
  K.template block<12, 12>(0, 0) += element_to_global(x, f.layout().R_x);
  if constexpr (ModelTraits<M>::has_z_beam)
    K.template block<12, 12>(6, 6) += element_to_global(z, f.layout().R_z);
  for (int i = 0; i < frame_dofs<M>; ++i)
    if (unit_equation<M>(f, i)) K.row(i).setZero(), K.col(i).setZero();
  return K;
}

/// Model M's assembled dynamic stiffness at ω: the frame's own for the perpendicular model;
/// for the parallel one the X-beam's with the base springs, unit equations as state() has them.
template <Model M, class W>
FrameMatrix<W, M> model_assembled(const MassiveFrame<W>& f, W omega) {
  if constexpr (ModelTraits<M>::has_z_beam) {
    return f.assembled(omega);
  } else {
    FrameMatrix<W, M> K = assemble_members<M>(
        f, member_dynamic_stiffness(f.x_member(), omega), Matrix12<W>::Zero().eval());
    for (int i = 0; i < 6; ++i) K(i, i) += f.layout().spring(i);
    for (int i = 0; i < frame_dofs<M>; ++i)
      if (unit_equation<M>(f, i)) K(i, i) = 1;
    return K;
  }
}

/// The tip-condensed stiffness of an assembled K and the map T from the tip's displacements
/// (the tip frame; the parallel model's top in global components) to all the frame's DOFs
/// (global): D = Tᵀ K T (docs/equations.md §26.4), and the condensation of any other matrix X
/// on the same shapes is Tᵀ X T (§26.10).
template <class W, Model M = Model::perpendicular>
struct TipCondensation {
  Matrix6<W> D;
  Eigen::Matrix<W, frame_dofs<M>, 6> T;
  Matrix6<W> reduce(const FrameMatrix<W, M>& X) const {
    const Matrix6<W> r = T.transpose() * X * T;
    return (r + r.transpose()) / 2;
  }
};

template <Model M = Model::perpendicular, class W>
TipCondensation<W, M> condense_tip(const MassiveFrame<W>& f, const FrameMatrix<W, M>& K) {
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  constexpr int all = frame_dofs<M>;
  constexpr int n = all - 6;  // the interior
  const auto es = linalg::self_adjoint<MatX>(K.template topLeftCorner<n, n>());
  Eigen::Matrix<W, n, 6> Y = es.eigenvectors().transpose() * K.template block<n, 6>(0, n);
  for (int i = 0; i < n; ++i) Y.row(i) /= es.eigenvalues()(i);
  Matrix6<W> Lam = Matrix6<W>::Identity();  // tip frame → global: d_global = Λᵀ d_tip
  if constexpr (ModelTraits<M>::has_z_beam) {
    Lam.template topLeftCorner<3, 3>() = f.layout().turned.transpose();
    Lam.template bottomRightCorner<3, 3>() = f.layout().turned.transpose();
  }
  TipCondensation<W, M> c;
  c.T.template topRows<n>() = -(es.eigenvectors() * Y) * Lam.transpose();
  c.T.template bottomRows<6>() = Lam.transpose();
  c.D = c.reduce(K);
  return c;
}

/// Model M's spinner on the six DOFs of the frame's tip node (0 on the parallel model's twist,
/// which it leaves out), and which of those DOFs the high-spin limit locks (the gyroscopic pair,
/// in its order) and leaves free (the model's others): docs/equations.md §26.10, §26.11.
template <Model M, class W>
Vector6<W> tip_mass(const Parameters<W>& p) {
  using Tr = ModelTraits<M>;
  const Eigen::Matrix<W, Tr::dofs, 1> m = Tr::mass(p);
  Vector6<W> out = Vector6<W>::Zero();
  for (int i = 0; i < Tr::dofs; ++i) out(Tr::tip_index[i]) = m(i);
  return out;
}
template <Model M>
constexpr std::array<int, 2> tip_tilt() {
  using Tr = ModelTraits<M>;
  return {Tr::tip_index[Tr::gyro_a], Tr::tip_index[Tr::gyro_b]};
}
template <Model M>
constexpr std::array<int, ModelTraits<M>::dofs - 2> tip_free() {
  using Tr = ModelTraits<M>;
  std::array<int, Tr::dofs - 2> r{};
  for (int i = 0, l = 0; i < Tr::dofs; ++i)
    if (i != Tr::gyro_a && i != Tr::gyro_b) r[static_cast<std::size_t>(l++)] = Tr::tip_index[i];
  return r;
}

/// The count of §26.5 on model M's frame with the tip's tilts held (docs/equations.md §26.10),
/// and a determinant changing sign at its simple roots.
template <Model M, class W>
FrameCount<W> locked_count(const MassiveFrame<W>& f, W omega) {
  constexpr auto free = tip_free<M>();
  constexpr int R = static_cast<int>(free.size());
  const MassiveFrameState<W> st = f.state(omega);
  const Vector6<W> mass = tip_mass<M>(f.parameters());
  Eigen::Matrix<W, R, R> A;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j) A(i, j) = st.D_tip(free[i], free[j]);
  for (int i = 0; i < R; ++i) A(i, i) -= omega * omega * mass(free[i]);
  const HermitianLdl<W, R> ldl(A);  // the inertia and determinant, as frame_count's (§26.5)
  FrameCount<W> r;
  r.count = st.members + st.interior + ldl.negatives();
  r.det = st.interior_det * ldl.determinant();
  return r;
}

/// The n lowest roots of the locked frame: bisection on the count isolates each, regula falsi
/// (Illinois) on the determinant, each point placed by the count, polishes it (as §26.6 does
/// for the full frame). Fewer than n when the frame has fewer (massless beams: the model's
/// DOFs less the two tilts).
template <Model M, class W>
std::vector<std::pair<W, Status>> locked_roots(const MassiveFrame<W>& f, int n, W tol) {
  std::map<W, int> seen;  // every count taken: the brackets tighten from all of them
  const auto count = [&](W w) {
    const auto it = seen.find(w);
    return it != seen.end() ? it->second : (seen[w] = locked_count<M>(f, w).count);
  };
  const Matrix6<W> K0 = f.state(W(0)).D_tip;
  const Vector6<W> mass = tip_mass<M>(f.parameters());
  W top = std::numeric_limits<W>::infinity();
  for (int i : tip_free<M>()) top = std::min(top, K0(i, i) / mass(i));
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
        [&](W w) { return locked_count<M>(f, w); }, [&](W w, int c) { seen[w] = c; }, k, lo, hi,
        locked_count<M>(f, lo).det, locked_count<M>(f, hi).det, tol, 200);
    out.emplace_back((lo + hi) / 2, hi - lo <= tol * hi ? Status::ok : Status::not_converged);
  }
  return out;
}

/// The relative O(Ω⁻²) coefficient of a locked root ω0 (docs/equations.md §26.10): the second
/// order of the eigenvalue of the tip pencil condensed onto the free DOFs that vanishes at ω0,
/// over its ω-derivative. NaN with `repeated` set when another eigenvalue vanishes too.
template <Model M, class W>
W locked_correction(const MassiveFrame<W>& f, W w0, bool& repeated) {
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  constexpr auto free = tip_free<M>();
  constexpr auto tilt = tip_tilt<M>();
  constexpr int R = static_cast<int>(free.size());
  repeated = false;
  const TipCondensation<W, M> c = condense_tip<M>(f, model_assembled<M>(f, w0));
  const Matrix6<W> dD =
      c.reduce(assemble_members<M>(f, member_stiffness_derivative(f.x_member(), w0),
                                   member_stiffness_derivative(f.z_member(), w0)));
  const Parameters<W>& p = f.parameters();
  const Vector6<W> mass = tip_mass<M>(p);
  // mass-scaled A = D − ω²M and A' = D' − 2ωM (a congruence: the same roots, better scaled)
  const auto A = [&](int i, int j) {
    return (c.D(i, j) - (i == j ? w0 * w0 * mass(i) : W(0))) / std::sqrt(mass(i) * mass(j));
  };
  MatX S0(R, R), dS0(R, R), Art(R, 2);
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < R; ++j) {
      S0(i, j) = A(free[i], free[j]);
      dS0(i, j) = (dD(free[i], free[j]) - (i == j ? 2 * w0 * mass(free[i]) : W(0))) /
                  std::sqrt(mass(free[i]) * mass(free[j]));
    }
    for (int j = 0; j < 2; ++j) Art(i, j) = A(free[i], tilt[j]);
  }
  const W a = A(tilt[0], tilt[0]), b = A(tilt[0], tilt[1]), d = A(tilt[1], tilt[1]);
  Eigen::Matrix<W, 2, 2> J, adj;
  J << 0, 1, -1, 0;
  adj << d, -b, -b, a;
  const W g = w0 * p.I1 / p.I0;  // the scaled gyroscopic coefficient: B = iΩ g J
  const MatX C = Art * J * Art.transpose();    // S1 = −(i/g) C, real antisymmetric C
  const MatX S2 = Art * adj * Art.transpose() / (g * g);
  const auto es = linalg::self_adjoint<MatX>(S0);
  const auto& sig = es.eigenvalues();
  int j0 = 0;
  for (int i = 1; i < R; ++i)
    if (std::abs(sig(i)) < std::abs(sig(j0))) j0 = i;
  // ω0 is a root of the frame but not of the tip block: a mode that leaves the tip still, so
  // the spinner never sees it and its frequency does not move with Ω
  if (!(std::abs(sig(j0)) <= W(1e-8) * w0 * w0)) return 0;
  const auto x = es.eigenvectors().col(j0);
  W s2 = x.dot(S2 * x);
  for (int i = 0; i < R; ++i) {
    if (i == j0) continue;
    if (std::abs(sig(i)) <= W(1e-9) * w0 * w0) repeated = true;
    const W yc = es.eigenvectors().col(i).dot(C * x);
    s2 -= yc * yc / (g * g * sig(i));
  }
  if (repeated) return std::numeric_limits<W>::quiet_NaN();
  const W ds = x.dot(dS0 * x);
  return -s2 / (ds * w0);
}

// The asymptotes of model M's frame (the public massive_asymptotes below).
template <Model M, class T, class W>
MassiveAsymptotes<T> model_asymptotes(const MassiveFrame<W>& f, int branches, T rel_tol) {
  constexpr int N = ModelTraits<M>::dofs;
  constexpr auto free = tip_free<M>();
  constexpr auto tilt = tip_tilt<M>();
  constexpr int R = N - 2;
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
  const TipCondensation<W, M> c0 = condense_tip<M>(f, model_assembled<M>(f, W(0)));
  const Matrix6<W>& K = c0.D;
  Eigen::Matrix<W, R, R> Krr;
  Eigen::Matrix<W, R, 2> Krt;
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < R; ++j) Krr(i, j) = K(free[i], free[j]);
    for (int j = 0; j < 2; ++j) Krt(i, j) = K(free[i], tilt[j]);
  }
  const Eigen::Matrix<W, R, 2> X = Krr.llt().solve(Krt);
  Eigen::Matrix<W, 2, 2> Kc;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) Kc(i, j) = K(tilt[i], tilt[j]);
  Kc -= Krt.transpose() * X;
  const W P = std::sqrt(Kc.determinant()) / p.I1;
  a.precession = T(P);
  // W6 = Z L with L Lᵀ = K_c⁻¹: τ = Σ m_i |W6_i|² + tr(Uᵀ M_c U), U = T W6 (all positive)
  const Eigen::Matrix<W, 2, 2> Fab = Kc.inverse();
  const Eigen::Matrix<W, 2, 2> L = Fab.llt().matrixL();
  Eigen::Matrix<W, 6, 2> Z = Eigen::Matrix<W, 6, 2>::Zero();
  for (int i = 0; i < R; ++i) Z.row(free[i]) = -X.row(i);
  for (int j = 0; j < 2; ++j) Z(tilt[j], j) = 1;
  const Eigen::Matrix<W, 6, 2> W6 = Z * L;
  const Vector6<W> mass = tip_mass<M>(p);
  W tau = 0;
  for (int i = 0; i < 6; ++i) tau += mass(i) * W6.row(i).squaredNorm();
  if (!massless) {
    const FrameMatrix<W, M> Mc = assemble_members<M>(f, member_consistent_mass(f.x_member()),
                                                     member_consistent_mass(f.z_member()));
    const Eigen::Matrix<W, frame_dofs<M>, 2> U = c0.T * W6;
    tau += (U.transpose() * Mc * U).trace();
  }
  a.correction[0] = T(-P * P * tau / 2);

  // Nutation: on massless beams ω² = (I1Ω/I0)² + (K_aa + K_bb)/I0 + …, the tilts' (§18.1)
  const int want_locked = massless && branches == N ? R : branches - 1;
  if (massless) {
    const W slope = p.I1 / p.I0;
    a.nutation_correction = T((K(tilt[0], tilt[0]) + K(tilt[1], tilt[1])) / p.I0 /
                              (2 * slope * slope));
    if (branches == N) {
      a.nutation_branch = N - 1;
      a.correction[N - 1] = a.nutation_correction;
    }
  }

  // Locked tilts: the certified roots of the frame with the tip's tilts held, and theirs
  const auto roots = locked_roots<M>(f, want_locked, W(rel_tol));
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
    const W corr = st == Status::ok ? locked_correction<M>(f, w0, repeated)
                                    : std::numeric_limits<W>::quiet_NaN();
    a.correction[k] = T(corr);
    a.error_order[k] = repeated || st == Status::multiple ? 1 : std::isfinite(corr) ? 2 : 0;
  }
  return a;
}

}  // namespace detail

/// The asymptotes of the `branches` lowest branches (1..200) of `solver`'s model, the
/// perpendicular or the parallel gyroscope, as Ω → ∞ (docs/equations.md §26.10, §26.11).
/// ParameterError for `branches` out of range.
template <class T>
MassiveAsymptotes<T> massive_asymptotes(const MassiveSolver<T>& solver, int branches,
                                        T rel_tol = T(1e-15)) {
  solver.check_branches(branches);
  if (solver.frame().model() == Model::parallel)
    return detail::model_asymptotes<Model::parallel>(solver.frame(), branches, rel_tol);
  return detail::model_asymptotes<Model::perpendicular>(solver.frame(), branches, rel_tol);
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template MassiveAsymptotes<double> massive_asymptotes(const MassiveSolver<double>&, int,
                                                             double);
#endif

}  // namespace perpgyro
