// The frame of two beams with mass (docs/equations.md §26.4, §26.5): the members' exact dynamic
// stiffnesses assembled on the layout of the frame route (reference/frame.hpp), condensed onto
// the tip, and the Wittrick–Williams count of the spinner's eigenfrequencies below ω.
#pragma once

#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/model/member.hpp>
#include <perpgyro/model/spinner.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/solve/linalg.hpp>

namespace perpgyro {

/// The frame at one frequency: everything the count and the polish need.
template <class W>
struct MassiveFrameState {
  Matrix6<W> D_tip;      ///< condensed dynamic stiffness at the tip, in the tip frame
  int members = 0;       ///< J₀: clamped–clamped frequencies of both members below ω
  int interior = 0;      ///< negative eigenvalues of the base and junction block (tip held)
  W interior_det = 1;    ///< its determinant (for a determinant continuous between poles)
};

/// The two members of `p` with their densities (p.rho_x, p.rho_z), and the shared assembly
/// layout.
template <class W>
class MassiveFrame {
 public:
  MassiveFrame(const Parameters<W>& p, const BaseSprings<W>& s)
      : p_(p),
        x_(circular_member(p.a_x, p.E_x, p.G_x, p.rho_x, p.H)),
        z_(circular_member(p.a_z, p.E_z, p.G_z, p.rho_z, p.L)),
        layout_(detail::frame_layout(p, s)) {}

  const Member<W>& x_member() const noexcept { return x_; }
  const Member<W>& z_member() const noexcept { return z_; }
  const Parameters<W>& parameters() const noexcept { return p_; }

  const detail::FrameLayout<W>& layout() const noexcept { return layout_; }

  /// The assembled dynamic stiffness at ω, docs/equations.md §26.4: DOFs 0-5 the base node,
  /// 6-11 the junction, 12-17 the tip, each [u, v, w, θx, θy, θz] in global components; a
  /// held base DOF is a decoupled unit equation.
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

  /// Assembly at ω and condensation onto the tip, docs/equations.md §26.4.
  MassiveFrameState<W> state(W omega) const {
    const Eigen::Matrix<W, 18, 18> K = assembled(omega);
    MassiveFrameState<W> st;
    st.members = member_clamped_count(x_, omega) + member_clamped_count(z_, omega);
    // The interior block's eigenvalues give its inertia (Haynsworth: the full count is its
    // count plus the tip's) and the inverse for the condensation.
    using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;  // one eigensolver (linalg)
    const auto es = linalg::self_adjoint<MatX>(K.template topLeftCorner<12, 12>());
    const auto& lam = es.eigenvalues();
    Eigen::Matrix<W, 12, 6> Y = es.eigenvectors().transpose() * K.template block<12, 6>(0, 12);
    for (int i = 0; i < 12; ++i) {
      st.interior += lam(i) < 0 ? 1 : 0;
      st.interior_det *= lam(i);
      Y.row(i) /= lam(i);
    }
    const Matrix6<W> D = K.template bottomRightCorner<6, 6>() -
                         K.template block<12, 6>(0, 12).transpose() * es.eigenvectors() * Y;
    Matrix6<W> Lam = Matrix6<W>::Zero();  // global components to the tip frame's (§23.1)
    Lam.template topLeftCorner<3, 3>() = layout_.turned.transpose();
    Lam.template bottomRightCorner<3, 3>() = layout_.turned.transpose();
    const Matrix6<W> Dt = Lam * D * Lam.transpose();
    st.D_tip = (Dt + Dt.transpose()) / 2;
    return st;
  }

 private:
  Parameters<W> p_;
  Member<W> x_, z_;
  detail::FrameLayout<W> layout_;
};

/// The Wittrick–Williams count at (ω, Ω) and a determinant that changes sign at each simple
/// root between the members' poles (docs/equations.md §26.5).
template <class W>
struct FrameCount {
  int count = 0;  ///< eigenfrequencies in (0, ω)
  W det = 0;      ///< det of the assembled dynamic stiffness with the spinner, up to scaling
};

template <class W>
FrameCount<W> frame_count(const MassiveFrame<W>& frame, W omega, W gyricity) {
  const MassiveFrameState<W> st = frame.state(omega);
  const Matrix6<std::complex<W>> P =
      dynamic_stiffness(st.D_tip, frame.parameters(), omega, gyricity);
  const auto es = linalg::self_adjoint(P, Eigen::EigenvaluesOnly);
  FrameCount<W> r;
  r.count = st.members + st.interior;
  r.det = st.interior_det;
  for (int i = 0; i < 6; ++i) {
    r.count += es.eigenvalues()(i) < 0 ? 1 : 0;
    r.det *= es.eigenvalues()(i);
  }
  return r;
}

}  // namespace perpgyro
