// The frame of the beams with mass (docs/equations.md §26.4, §26.5, §26.11): the members' exact
// dynamic stiffnesses assembled on the layout of the frame route (reference/frame.hpp),
// condensed onto the tip, and the Wittrick–Williams count of the spinner's eigenfrequencies
// below ω. The perpendicular gyroscope has both beams; the parallel one the X-beam alone, the
// spinner on its top and its twist left out, as in §14.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <tuple>
#include <type_traits>

#include <Eigen/Core>

#include <perpgyro/model/member.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/model/system.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/solve/hermitian_ldl.hpp>

namespace perpgyro {

/// The frame at one frequency: everything the count and the polish need.
template <class W>
struct MassiveFrameState {
  Matrix6<W> D_tip;      ///< condensed dynamic stiffness at the tip, in the tip frame
  int members = 0;       ///< J₀: clamped–clamped frequencies of both members below ω
  int interior = 0;      ///< negative eigenvalues of the base and junction block (tip held)
  W interior_det = 1;    ///< its determinant (for a determinant continuous between poles)
};

/// The members of `p` with their densities (p.rho_x, p.rho_z), and the shared assembly layout.
/// `model` is Model::perpendicular or Model::parallel (ParameterError for the Ex-CTBC model,
/// whose tip conditions carry the spinner along a massless Z-beam).
template <class W>
class MassiveFrame {
 public:
  MassiveFrame(const Parameters<W>& p, const BaseSprings<W>& s, Model model = Model::perpendicular)
      : p_(p),
        x_(circular_member(p.a_x, p.E_x, p.G_x, p.rho_x, p.H)),
        z_(circular_member(p.a_z, p.E_z, p.G_z, p.rho_z, p.L)),
        layout_(detail::frame_layout(p, s)),
        model_(checked(model, p)),
        all_base_held_(std::all_of(layout_.held, layout_.held + 6, [](bool h) { return h; })),
        straight_(layout_.turned.isIdentity(0)),
        x_placed_(detail::signed_permutation(layout_.R_x, at_x_)),
        z_placed_(detail::signed_permutation(layout_.R_z, at_z_)),
        split_(splits()) {}

  Model model() const noexcept { return model_; }
  /// True when the tip DOFs of even and odd frame index never couple in D_tip (§26.4).
  bool split() const noexcept { return split_; }

  const Member<W>& x_member() const noexcept { return x_; }
  const Member<W>& z_member() const noexcept { return z_; }
  const Parameters<W>& parameters() const noexcept { return p_; }

  const detail::FrameLayout<W>& layout() const noexcept { return layout_; }

  /// The perpendicular gyroscope's assembled dynamic stiffness at ω, docs/equations.md §26.4:
  /// DOFs 0-5 the base node, 6-11 the junction, 12-17 the tip, each [u, v, w, θx, θy, θz] in
  /// global components; a held base DOF is a decoupled unit equation.
  Eigen::Matrix<W, 18, 18> assembled(W omega) const {
    using Matrix18 = Eigen::Matrix<W, 18, 18>;
    Matrix18 K = Matrix18::Zero();
    K.template block<12, 12>(0, 0) +=
        detail::element_to_global(member_dynamic_stiffness(x_, omega), layout_.R_x);
    K.template block<12, 12>(6, 6) +=
        detail::element_to_global(member_dynamic_stiffness(z_, omega), layout_.R_z);
    layout_.apply_base(K);
    return K;
  }

  /// Assembly at ω and condensation onto the tip, docs/equations.md §26.4. The frame is a
  /// chain: the base, then the junction, is eliminated in turn, each by a Bunch–Kaufman
  /// factorisation whose inertia the count adds up (Haynsworth). The blocks are those of
  /// assembled(omega), formed without the 18×18 matrix.
  MassiveFrameState<W> state(W omega, Matrix6<W>* magnitude = nullptr) const;

  /// The first-order rounding of xᴴ D_tip(ω) x, per unit roundoff (docs/equations.md §26.6):
  /// every stage of the condensation's magnitudes met along x's own displacements, those of
  /// the junction z = S₂⁻¹B₂x and of the base A₁⁻¹B₁z. x: the frame's six tip DOFs, in the tip
  /// frame.
  W rounding_along(W omega, const Eigen::Matrix<std::complex<W>, 6, 1>& x) const;

 private:
  static Model checked(Model m, const Parameters<W>& p) {
    if (m == Model::ex_ctbc)
      throw ParameterError("model", "beams with mass are solved for the perpendicular and "
                                    "parallel models; the Ex-CTBC model's tip conditions carry "
                                    "the spinner along a massless Z-beam");
    if (m == Model::parallel && p.rho_z != 0)
      throw ParameterError("rho_z", "the parallel gyroscope has no Z-beam: rho_z must be 0");
    return m;
  }

  Parameters<W> p_;
  Member<W> x_, z_;
  detail::FrameLayout<W> layout_;
  // Each member straight into global components when its rotation is a signed permutation
  // (x_placed_, z_placed_).
  detail::Placement<W> at_x_, at_z_;
  Model model_;
  bool all_base_held_;  // a clamped base: nothing to eliminate there
  bool straight_;       // the tip frame is the global one (the junction angle 90°)
  bool x_placed_, z_placed_;
  bool split_;  // the groups {u, w, θy} and {v, θx, θz} never couple (§26.4)

  // True when no member entry joins the two groups: both beams lie in the x–z plane and the
  // base springs are diagonal, so the condensation splits into two of half the size.
  bool splits() const {
    const auto apart = [](const detail::Matrix12<W>& k) {
      for (int r = 0; r < 12; ++r)
        for (int c = 0; c < 12; ++c)
          if ((r % 6) % 2 != (c % 6) % 2 && k(r, c) != 0) return false;
      return true;
    };
    const W omega = 1;  // any frequency away from the poles shows the pattern
    return apart(global_stiffness(x_, omega, nullptr, true, layout_.R_x, at_x_, x_placed_)) &&
           apart(global_stiffness(z_, omega, nullptr, true, layout_.R_z, at_z_, z_placed_));
  }
  // The X-beam's matrix at ω in global components, the parallel model's twist left out as
  // unit equations at both ends (§26.11); `clamped`, when given, receives its J₀.
  detail::Matrix12<W> x_stiffness(W omega, int* clamped) const;
  // The Z-beam's (none on the parallel model: not formed).
  detail::Matrix12<W> z_stiffness(W omega, int* clamped) const {
    return global_stiffness(z_, omega, clamped, true, layout_.R_z, at_z_, z_placed_);
  }

  // The rows and columns g of k's block at (r0, c0).
  template <int N>
  static Eigen::Matrix<W, N, N> gather(const detail::Matrix12<W>& k, const std::array<int, N>& g,
                                       int r0, int c0) {
    Eigen::Matrix<W, N, N> b;
    for (int c = 0; c < N; ++c)
      for (int r = 0; r < N; ++r) b(r, c) = k(r0 + g[r], c0 + g[c]);
    return b;
  }

  // One group's elimination of §26.4, what condense and rounding_group both read. A1, B1, Y1:
  // the base block (springs added, held DOFs unit equations), its coupling and A₁⁻¹B₁, set
  // when the base is eliminated; B2, Y2 the Z-beam's coupling and S₂⁻¹B₂ (not on the parallel
  // model); D the condensed result.
  template <int N>
  struct Elimination {
    Eigen::Matrix<W, N, N> A1, B1, Y1, B2, Y2, D;
  };
  // With st, the factorisations' inertias and determinants are added to it.
  template <int N>
  Elimination<N> eliminate(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                           const std::array<int, N>& g, MassiveFrameState<W>* st) const;
  template <int N>
  W rounding_group(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                   const std::array<int, N>& g,
                   const Eigen::Matrix<std::complex<W>, 6, 1>& x) const;
  template <int N>
  void condense(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                const std::array<int, N>& g, MassiveFrameState<W>& st, Matrix6<W>& D,
                Matrix6<W>* E) const;

  static detail::Matrix12<W> global_stiffness(const Member<W>& m, W omega, int* clamped, bool twist,
                                              const detail::Matrix3<W>& R,
                                              const detail::Placement<W>& at, bool placed) {
    if (placed) return member_dynamic_stiffness(m, omega, clamped, twist, at);
    return detail::element_to_global(member_dynamic_stiffness(m, omega, clamped, twist), R);
  }
};

// Out of the class, for `extern template` (solve/model_solver.hpp): compiled once.
template <class W>
MassiveFrameState<W> MassiveFrame<W>::state(W omega, Matrix6<W>* magnitude) const {
  using Block = Matrix6<W>;
  const bool parallel = model_ == Model::parallel;
  MassiveFrameState<W> st;
  int clamped = 0;
  const detail::Matrix12<W> kx = x_stiffness(omega, &st.members);
  detail::Matrix12<W> kz;
  if (!parallel) {
    kz = z_stiffness(omega, &clamped);
    st.members += clamped;
  }
  Block D, E;
  if (split_) {
    D.setZero();
    E.setZero();
    condense<3>(kx, kz, {0, 2, 4}, st, D, magnitude ? &E : nullptr);
    condense<3>(kx, kz, {1, 3, 5}, st, D, magnitude ? &E : nullptr);
  } else {
    condense<6>(kx, kz, {0, 1, 2, 3, 4, 5}, st, D, magnitude ? &E : nullptr);
  }
  if (parallel || straight_) {  // the tip frame is the global one (the parallel model's, §14)
    st.D_tip = parallel ? D : Block((D + D.transpose()) / 2);
    if (magnitude) *magnitude = E;
    return st;
  }
  // global components to the tip frame's (§23.1)
  const Eigen::Matrix<W, 3, 3> T = layout_.turned.transpose();
  Block Dt;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c)
      Dt.template block<3, 3>(3 * r, 3 * c) =
          T * D.template block<3, 3>(3 * r, 3 * c) * T.transpose();
  st.D_tip = (Dt + Dt.transpose()) / 2;
  if (magnitude) {
    const Eigen::Matrix<W, 3, 3> aT = T.cwiseAbs();
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c)
        magnitude->template block<3, 3>(3 * r, 3 * c) =
            aT * E.template block<3, 3>(3 * r, 3 * c) * aT.transpose();
  }
  return st;
}

template <class W>
detail::Matrix12<W> MassiveFrame<W>::x_stiffness(W omega, int* clamped) const {
  const bool parallel = model_ == Model::parallel;
  detail::Matrix12<W> k =
      global_stiffness(x_, omega, clamped, !parallel, layout_.R_x, at_x_, x_placed_);
  if (parallel)  // the twist left out (§26.11): unit equations at both ends
    for (int i : {int(dof::theta_x), 6 + dof::theta_x}) {
      k.row(i).setZero();
      k.col(i).setZero();
      k(i, i) = 1;
    }
  return k;
}

template <class W>
template <int N>
inline auto MassiveFrame<W>::eliminate(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                                       const std::array<int, N>& g, MassiveFrameState<W>* st) const
    -> Elimination<N> {
  const bool parallel = model_ == Model::parallel;
  using Block = Eigen::Matrix<W, N, N>;
  Elimination<N> e;
  // the X-beam's top: the junction, or the parallel gyroscope's tip
  Block S2 = gather<N>(kx, g, 6, 6);
  if (!parallel) S2 += gather<N>(kz, g, 0, 0);
  if (!all_base_held_) {  // held DOFs are unit equations, decoupled from the junction
    e.A1 = gather<N>(kx, g, 0, 0), e.B1 = gather<N>(kx, g, 0, 6);
    for (int i = 0; i < N; ++i) e.A1(i, i) += layout_.spring(g[i]);
    for (int i = 0; i < N; ++i) {
      if (!layout_.held[g[i]]) continue;
      e.A1.row(i).setZero();
      e.A1.col(i).setZero();
      e.A1(i, i) = 1;
      e.B1.row(i).setZero();
    }
    const detail::HermitianLdl<W, N> base(e.A1);
    e.Y1 = base.solve(e.B1);
    S2 -= e.B1.transpose() * e.Y1;
    if (st) {
      st->interior += base.negatives();
      st->interior_det *= base.determinant();
    }
  }
  if (parallel) {
    e.D = (S2 + S2.transpose()) / 2;
    return e;
  }
  const detail::HermitianLdl<W, N> junction((S2 + S2.transpose()) / 2);
  e.B2 = gather<N>(kz, g, 0, 6);
  e.Y2 = junction.solve(e.B2);
  e.D = gather<N>(kz, g, 6, 6) - e.B2.transpose() * e.Y2;
  if (st) {
    st->interior += junction.negatives();
    st->interior_det *= junction.determinant();
  }
  return e;
}

// The condensation of §26.4 on the DOFs g of every node (all six, or one of the two groups
// that never couple), its inertia and determinant added to st, its result written to D at g;
// with E, the magnitudes whose rounding reaches that result (§26.6) written to E at g.
template <class W>
template <int N>
void MassiveFrame<W>::condense(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                               const std::array<int, N>& g, MassiveFrameState<W>& st, Matrix6<W>& D,
                               Matrix6<W>* E) const {
  using Block = Eigen::Matrix<W, N, N>;
  const bool parallel = model_ == Model::parallel;
  const Elimination<N> e = eliminate<N>(kx, kz, g, &st);
  Block Eg;
  if (E) {
    Block E2 = gather<N>(kx, g, 6, 6).cwiseAbs();  // |S2|'s terms
    if (!parallel) E2 += gather<N>(kz, g, 0, 0).cwiseAbs();
    if (!all_base_held_) {
      const Block aY1 = e.Y1.cwiseAbs(), aB1 = e.B1.cwiseAbs(), aA1 = e.A1.cwiseAbs();
      E2 += aB1.transpose() * aY1 + aY1.transpose() * aA1 * aY1;
    }
    if (parallel) {
      Eg = E2;
    } else {
      const Block aY2 = e.Y2.cwiseAbs(), aB2 = e.B2.cwiseAbs();
      Eg = gather<N>(kz, g, 6, 6).cwiseAbs() + aB2.transpose() * aY2 + aY2.transpose() * E2 * aY2;
    }
  }
  for (int c = 0; c < N; ++c)
    for (int r = 0; r < N; ++r) {
      D(g[r], g[c]) = e.D(r, c);
      if (E) (*E)(g[r], g[c]) = Eg(r, c);
    }
}

template <class W>
W MassiveFrame<W>::rounding_along(W omega, const Eigen::Matrix<std::complex<W>, 6, 1>& x) const {
  const bool parallel = model_ == Model::parallel;
  const detail::Matrix12<W> kx = x_stiffness(omega, nullptr);
  detail::Matrix12<W> kz;
  if (!parallel) kz = z_stiffness(omega, nullptr);
  Eigen::Matrix<std::complex<W>, 6, 1> xg = x;  // in global components
  if (!parallel && !straight_) {
    const Eigen::Matrix<std::complex<W>, 3, 3> T = layout_.turned.template cast<std::complex<W>>();
    xg.template head<3>() = T * x.template head<3>();
    xg.template tail<3>() = T * x.template tail<3>();
  }
  if (split_)
    return rounding_group<3>(kx, kz, {0, 2, 4}, xg) + rounding_group<3>(kx, kz, {1, 3, 5}, xg);
  return rounding_group<6>(kx, kz, {0, 1, 2, 3, 4, 5}, xg);
}

// One group's part of rounding_along. The displacements are carried with their signs (a pole's
// large entries cancel along the mode), and each stage's magnitudes are met by their moduli.
template <class W>
template <int N>
W MassiveFrame<W>::rounding_group(const detail::Matrix12<W>& kx, const detail::Matrix12<W>& kz,
                                  const std::array<int, N>& g,
                                  const Eigen::Matrix<std::complex<W>, 6, 1>& x) const {
  using VectorC = Eigen::Matrix<std::complex<W>, N, 1>;
  using Vector = Eigen::Matrix<W, N, 1>;
  const bool parallel = model_ == Model::parallel;
  const Elimination<N> e = eliminate<N>(kx, kz, g, nullptr);
  VectorC xt;
  for (int i = 0; i < N; ++i) xt(i) = x(g[i]);
  const Vector at = xt.cwiseAbs();
  W sum = 0;
  VectorC z = xt;  // the top of the X-beam: the tip itself on the parallel model
  if (!parallel) {
    z = e.Y2.template cast<std::complex<W>>() * xt;
    const Vector az = z.cwiseAbs();
    sum += at.dot(gather<N>(kz, g, 6, 6).cwiseAbs() * at) + 2 * az.dot(e.B2.cwiseAbs() * at) +
           az.dot(gather<N>(kz, g, 0, 0).cwiseAbs() * az);
  }
  const Vector az = z.cwiseAbs();
  sum += az.dot(gather<N>(kx, g, 6, 6).cwiseAbs() * az);
  if (!all_base_held_) {
    const Vector az1 = (e.Y1.template cast<std::complex<W>>() * z).cwiseAbs();
    sum += 2 * az1.dot(e.B1.cwiseAbs() * az) + az1.dot(e.A1.cwiseAbs() * az1);
  }
  return sum;
}

/// The Wittrick–Williams count at (ω, Ω) and a determinant that changes sign at each simple
/// root between the members' poles (docs/equations.md §26.5).
template <class W>
struct FrameCount {
  int count = 0;  ///< eigenfrequencies in (0, ω)
  W det = 0;      ///< det of the assembled dynamic stiffness with the spinner, up to scaling
};

namespace detail {
// P = D_tip − ω²M + iωΩG on model M's tip DOFs (§26.5, §26.11), its count and determinant
// added to r.
// With `split` (MassiveFrame::split()), D_tip never couples the tip DOFs of even and odd frame
// index, and the spinner joins the two groups only by iγ, γ = ωΩI₁, between gyro_a and gyro_b:
// P = [E, B; Bᴴ, O] with B = ∓iγ e_b e_aᵀ, and by Haynsworth In(P) = In(E) + In(S), det P =
// det E · det S, where S = O − γ² (E⁻¹)_bb e_a e_aᵀ is real (docs/equations.md §26.5). Two real
// factorisations of half the size replace the complex one; a singular E takes the complex one.
template <Model M>
constexpr int tip_parity(int i) {
  return ModelTraits<M>::tip_index[static_cast<std::size_t>(i)] % 2;
}

template <Model M, class W>
bool add_split_tip_count(const Matrix6<W>& D_tip,
                         const Eigen::Matrix<W, ModelTraits<M>::dofs, 1>& mass, W omega, W gamma,
                         FrameCount<W>& r) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  constexpr auto parity = tip_parity<M>;
  constexpr int b = parity(Tr::gyro_a) == 0 ? Tr::gyro_a : Tr::gyro_b;  // in the even group
  constexpr int a = b == Tr::gyro_a ? Tr::gyro_b : Tr::gyro_a;
  static_assert(parity(a) != parity(b), "the spinner joins the two groups");
  constexpr int NE = [] {
    int n = 0;
    for (int i = 0; i < N; ++i) n += tip_parity<M>(i) == 0;
    return n;
  }();
  std::array<int, NE> even{};
  std::array<int, N - NE> odd{};
  int be = 0, ao = 0;
  for (int i = 0, ne = 0, no = 0; i < N; ++i) {
    if (parity(i) == 0) {
      if (i == b) be = ne;
      even[static_cast<std::size_t>(ne++)] = i;
    } else {
      if (i == a) ao = no;
      odd[static_cast<std::size_t>(no++)] = i;
    }
  }
  const auto block = [&](const auto& idx) {
    constexpr int n = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(idx)>>);
    Eigen::Matrix<W, n, n> X;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        X(i, j) = D_tip(Tr::tip_index[static_cast<std::size_t>(idx[i])],
                        Tr::tip_index[static_cast<std::size_t>(idx[j])]);
    for (int i = 0; i < n; ++i) X(i, i) -= omega * omega * mass(idx[i]);
    return X;
  };
  const HermitianLdl<W, NE> e(block(even));
  if (e.zeros() > 0) return false;
  Eigen::Matrix<W, NE, 1> unit = Eigen::Matrix<W, NE, 1>::Zero();
  unit(be) = 1;
  const W e_bb = e.solve(unit)(be);
  if (!std::isfinite(static_cast<double>(e_bb))) return false;
  Eigen::Matrix<W, N - NE, N - NE> S = block(odd);
  S(ao, ao) -= gamma * gamma * e_bb;
  const HermitianLdl<W, N - NE> o(S);
  r.count += e.negatives() + o.negatives();
  r.det *= e.determinant() * o.determinant();
  return true;
}

// K on model M's tip DOFs, less diag(c), plus iγ at (gyro_a, gyro_b) and −iγ at (gyro_b,
// gyro_a): with K = D_tip, c = ω²m, γ = ωΩI₁ the pencil P(ω) of §26.5; with K = D_tip′,
// c = 2ωm, γ = ΩI₁ its ω-derivative.
template <Model M, class W>
Eigen::Matrix<std::complex<W>, ModelTraits<M>::dofs, ModelTraits<M>::dofs> tip_pencil(
    const Matrix6<W>& K, const Eigen::Matrix<W, ModelTraits<M>::dofs, 1>& c, W gamma) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  Eigen::Matrix<std::complex<W>, N, N> P;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) P(i, j) = K(Tr::tip_index[i], Tr::tip_index[j]);
  for (int i = 0; i < N; ++i) P(i, i) -= c(i);
  const std::complex<W> g(0, gamma);
  P(Tr::gyro_a, Tr::gyro_b) += g;
  P(Tr::gyro_b, Tr::gyro_a) -= g;
  return P;
}

template <Model M, class W>
void add_tip_count(const Matrix6<W>& D_tip, const Parameters<W>& p, W omega, W gyricity,
                   FrameCount<W>& r, bool split = false) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  const Eigen::Matrix<W, N, 1> mass = Tr::mass(p);
  if (split && add_split_tip_count<M>(D_tip, mass, omega, omega * gyricity * p.I1, r)) return;
  const Eigen::Matrix<W, N, 1> inertia = (omega * omega) * mass;
  const HermitianLdl<std::complex<W>, N> tip(
      tip_pencil<M>(D_tip, inertia, omega * gyricity * p.I1));
  r.count += tip.negatives();
  r.det *= tip.determinant();
}
}  // namespace detail

template <class W>
FrameCount<W> frame_count(const MassiveFrame<W>& frame, W omega, W gyricity) {
  const MassiveFrameState<W> st = frame.state(omega);
  FrameCount<W> r;
  r.count = st.members + st.interior;
  r.det = st.interior_det;
  if (frame.model() == Model::parallel)
    detail::add_tip_count<Model::parallel>(st.D_tip, frame.parameters(), omega, gyricity, r,
                                           frame.split());
  else
    detail::add_tip_count<Model::perpendicular>(st.D_tip, frame.parameters(), omega, gyricity, r,
                                                frame.split());
  return r;
}

namespace detail {
template <Model M, class W>
W root_rounding(const MassiveFrame<W>& f, W omega, W gyricity, W enough) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  using C = std::complex<W>;
  using std::abs;
  using std::sqrt;
  Matrix6<W> E;
  const Matrix6<W> D = f.state(omega, &E).D_tip;
  const Eigen::Matrix<W, N, 1> mass = Tr::mass(f.parameters());
  // Without x: 4 (1 + max E_ij / (ω² √(m_i m_j))), never below the estimate on random sets
  // (it reached 1.02 times that sum), so when it suffices the rest is not needed.
  W coarse = 0;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i)
      coarse = std::max(coarse, E(Tr::tip_index[static_cast<std::size_t>(i)],
                                  Tr::tip_index[static_cast<std::size_t>(j)]) /
                                    sqrt(mass(i) * mass(j)));
  coarse = 4 * (1 + coarse / (omega * omega));
  if (coarse <= enough) return coarse;
  const W h = W(1e-6);  // P′ by a forward difference: its error enters the estimate only
  const Matrix6<W> Dh = f.state(omega * (1 + h)).D_tip;
  const W I1 = f.parameters().I1;
  const Eigen::Matrix<W, N, 1> mass_terms = (omega * omega) * mass,
                               their_slope = (2 * omega) * mass;
  const Eigen::Matrix<C, N, N> P = tip_pencil<M>(D, mass_terms, omega * gyricity * I1);
  const Eigen::Matrix<C, N, N> dP =
      tip_pencil<M>(Matrix6<W>((Dh - D) / (h * omega)), their_slope, gyricity * I1);
  // the null vector by inverse iteration: P is singular to rounding at the root
  const HermitianLdl<C, N> ldl(P);
  Eigen::Matrix<C, N, 1> x = Eigen::Matrix<C, N, 1>::Ones();
  for (int it = 0; it < 3; ++it) {
    x = ldl.solve(x);
    x /= x.norm();
  }
  W inertia = 0;
  Eigen::Matrix<C, 6, 1> x6 = Eigen::Matrix<C, 6, 1>::Zero();
  for (int i = 0; i < N; ++i) {
    inertia += omega * omega * mass(i) * std::norm(x(i));
    x6(Tr::tip_index[static_cast<std::size_t>(i)]) = x(i);
  }
  const W spread = f.rounding_along(omega, x6);
  const W slope = abs((x.adjoint() * dP * x)(0, 0).real()) * omega;
  const W r = (spread + inertia) / slope;
  return std::isfinite(static_cast<double>(r)) ? r : W(0);
}
}  // namespace detail

/// How far rounding in the condensation may move a simple root ω, relative, per unit roundoff
/// of the arithmetic (docs/equations.md §26.6): to first order, the entries' rounding E that
/// reaches D_tip, weighted by P's null vector x at ω, over ω |xᴴP′(ω)x|. Zero if it cannot be
/// formed (no null vector). A coarser value without x is returned when it is ≤ `enough`.
template <class W>
W root_rounding(const MassiveFrame<W>& frame, W omega, W gyricity, W enough = 0) {
  return frame.model() == Model::parallel
             ? detail::root_rounding<Model::parallel>(frame, omega, gyricity, enough)
             : detail::root_rounding<Model::perpendicular>(frame, omega, gyricity, enough);
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class MassiveFrame<long double>;
extern template FrameCount<long double> frame_count(const MassiveFrame<long double>&, long double,
                                                     long double);
extern template class MassiveFrame<double>;
extern template FrameCount<double> frame_count(const MassiveFrame<double>&, double, double);
extern template double root_rounding(const MassiveFrame<double>&, double, double, double);
#endif

}  // namespace perpgyro
