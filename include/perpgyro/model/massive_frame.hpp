// The frame of the beams with mass (docs/equations.md §26.4, §26.5, §26.11): the members' exact
// dynamic stiffnesses assembled on the layout of the frame route (reference/frame.hpp),
// condensed onto the tip, and the Wittrick–Williams count of the spinner's eigenfrequencies
// below ω. The perpendicular gyroscope has both beams; the parallel one the X-beam alone, the
// spinner on its top and its twist left out, as in §14.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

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
  MassiveFrame(const Parameters<W>& p, const BaseSprings<W>& s,
               Model model = Model::perpendicular)
      : p_(p),
        model_(checked(model, p)),
        x_(circular_member(p.a_x, p.E_x, p.G_x, p.rho_x, p.H)),
        z_(circular_member(p.a_z, p.E_z, p.G_z, p.rho_z, p.L)),
        layout_(detail::frame_layout(p, s)),
        all_base_held_(std::all_of(layout_.held, layout_.held + 6, [](bool h) { return h; })) {}

  Model model() const noexcept { return model_; }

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
  MassiveFrameState<W> state(W omega) const;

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
  Model model_;
  Member<W> x_, z_;
  detail::FrameLayout<W> layout_;
  bool all_base_held_;  // a clamped base: nothing to eliminate there
};

// Out of the class, for `extern template` (solve/model_solver.hpp): compiled once.
template <class W>
MassiveFrameState<W> MassiveFrame<W>::state(W omega) const {
  using Block = Matrix6<W>;
  const bool parallel = model_ == Model::parallel;
  detail::Matrix12<W> kx =
      detail::element_to_global(member_dynamic_stiffness(x_, omega), layout_.R_x);
  MassiveFrameState<W> st;
  st.members = member_clamped_count(x_, omega, !parallel);
  if (parallel) {  // the twist left out (§26.11): unit equations at both ends
    for (int i : {int(dof::theta_x), 6 + dof::theta_x}) {
      kx.row(i).setZero();
      kx.col(i).setZero();
      kx(i, i) = 1;
    }
  }
  // the X-beam's top: the junction, or the parallel gyroscope's tip
  Block S2 = kx.template bottomRightCorner<6, 6>();
  detail::Matrix12<W> kz;
  if (!parallel) {
    kz = detail::element_to_global(member_dynamic_stiffness(z_, omega), layout_.R_z);
    st.members += member_clamped_count(z_, omega);
    S2 += kz.template topLeftCorner<6, 6>();
  }
  if (!all_base_held_) {  // held DOFs are unit equations, decoupled from the junction
    Block A1 = kx.template topLeftCorner<6, 6>();
    Block B1 = kx.template topRightCorner<6, 6>();
    for (int i = 0; i < 6; ++i) A1(i, i) += layout_.spring(i);
    for (int i = 0; i < 6; ++i) {
      if (!layout_.held[i]) continue;
      A1.row(i).setZero();
      A1.col(i).setZero();
      A1(i, i) = 1;
      B1.row(i).setZero();
    }
    const detail::HermitianLdl<W, 6> base(A1);
    S2 -= B1.transpose() * base.solve(B1);
    st.interior = base.negatives();
    st.interior_det = base.determinant();
  }
  if (parallel) {  // the top is the tip, in global components = the parallel model's (§14)
    st.D_tip = (S2 + S2.transpose()) / 2;
    return st;
  }
  const detail::HermitianLdl<W, 6> junction((S2 + S2.transpose()) / 2);
  const Block B2 = kz.template topRightCorner<6, 6>();
  const Block D = kz.template bottomRightCorner<6, 6>() - B2.transpose() * junction.solve(B2);
  st.interior += junction.negatives();
  st.interior_det *= junction.determinant();
  // global components to the tip frame's (§23.1)
  const Eigen::Matrix<W, 3, 3> T = layout_.turned.transpose();
  Block Dt;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c)
      Dt.template block<3, 3>(3 * r, 3 * c) =
          T * D.template block<3, 3>(3 * r, 3 * c) * T.transpose();
  st.D_tip = (Dt + Dt.transpose()) / 2;
  return st;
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
template <Model M, class W>
void add_tip_count(const Matrix6<W>& D_tip, const Parameters<W>& p, W omega, W gyricity,
                   FrameCount<W>& r) {
  using Tr = ModelTraits<M>;
  constexpr int N = Tr::dofs;
  Eigen::Matrix<std::complex<W>, N, N> P;
  const Eigen::Matrix<W, N, 1> mass = Tr::mass(p);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) P(i, j) = D_tip(Tr::tip_index[i], Tr::tip_index[j]);
  for (int i = 0; i < N; ++i) P(i, i) -= omega * omega * mass(i);
  const std::complex<W> g(0, omega * gyricity * p.I1);
  P(Tr::gyro_a, Tr::gyro_b) += g;
  P(Tr::gyro_b, Tr::gyro_a) -= g;
  const HermitianLdl<std::complex<W>, N> tip(P);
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
    detail::add_tip_count<Model::parallel>(st.D_tip, frame.parameters(), omega, gyricity, r);
  else
    detail::add_tip_count<Model::perpendicular>(st.D_tip, frame.parameters(), omega, gyricity, r);
  return r;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class MassiveFrame<long double>;
extern template FrameCount<long double> frame_count(const MassiveFrame<long double>&, long double,
                                                     long double);
#endif

}  // namespace perpgyro
