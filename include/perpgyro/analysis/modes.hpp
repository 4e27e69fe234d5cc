// Mode shapes of the perpendicular gyroscope (docs/equations.md §7-§10, §21): the null
// vector r of Q(ω, Ω) at an eigenfrequency, the polynomial fields of both beams it implies, the
// tip and base motion, and the sense in which the tip, the junction and the spin axis whirl.
// Time convention e^{iωt}: a complex amplitude X stands for the motion Re[X e^{iωt}]. The spin
// axis is +z (the Z-beam), so the orbits are drawn in the x-y plane, and a mode whirls forward
// when its orbit turns about +z in the same sense as the spin (the sign of Ω).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <perpgyro/model/angle.hpp>
#include <perpgyro/solve/linalg.hpp>
#include <perpgyro/solve/model_solver.hpp>

namespace perpgyro {

template <class T>
using CVector6 = Eigen::Matrix<std::complex<T>, 6, 1>;

/// The X-beam's fields for one junction state (docs/equations.md §7), with s = x + H measured from
/// the base: u_x = U_p + U1 s, v_x = φ_z s + V2 s² + V3 s³, w_x = φ_y s + W2 s² + W3 s³,
/// τ_x = T1 s. The base springs are built in (U_p = φ_y = φ_z = 0 on a clamped base).
template <class T>
struct XBeamField {
  using C = std::complex<T>;
  T H = 1;  ///< X-beam length [m]: the fields live on −H ≤ x ≤ 0
  C U1, U_p;
  C V3, V2, phi_z;
  C W3, W2, phi_y;
  C T1;
};

/// X-beam fields for the (complex) junction state r, given the X-beam's junction stiffness
/// and the base springs `s` of `p`.
template <class T>
XBeamField<T> x_beam_field(const Parameters<T>& p, const Matrix6<T>& K_X, const CVector6<T>& r,
                           const BaseSprings<T>& s) {
  using namespace dof;
  using C = std::complex<T>;
  const Section<T> X = p.x_section();
  const CVector6<T> f = K_X.template cast<C>() * r;  // F_x, F_y, F_z, M_x, M_y, M_z at x = 0
  const T H = p.H;
  XBeamField<T> c;
  c.H = H;
  c.U1 = f(u) / X.EA;
  c.V3 = -f(v) / (6 * X.EI);
  c.V2 = (f(theta_z) + H * f(v)) / (2 * X.EI);
  c.W3 = -f(w) / (6 * X.EI);
  c.W2 = (H * f(w) - f(theta_y)) / (2 * X.EI);
  c.T1 = r(theta_x) / H;
  if (s.clamped) {
    c.U_p = c.phi_z = c.phi_y = C(0);
  } else {
    // the base springs carry the base loads: k_a U_p = F_x, k_z φ_z = EI v″(−H), k_y φ_y = EI w″(−H)
    c.U_p = f(u) / s.k_axial;
    c.phi_z = (f(theta_z) + H * f(v)) / s.k_tilt_z;
    c.phi_y = (H * f(w) - f(theta_y)) / s.k_tilt_y;
  }
  return c;
}

/// Kinematics [u, v, w, θx, θy, θz] of the X-beam at x (θx = τ, θy = −w′, θz = v′).
template <class T>
CVector6<T> x_beam_kinematics(const XBeamField<T>& c, T x) {
  const T s = x + c.H;
  CVector6<T> q;
  q << c.U_p + s * c.U1, s * (c.phi_z + s * (c.V2 + s * c.V3)),
      s * (c.phi_y + s * (c.W2 + s * c.W3)), s * c.T1,
      -(c.phi_y + s * (T(2) * c.W2 + T(3) * s * c.W3)),
      c.phi_z + s * (T(2) * c.V2 + T(3) * s * c.V3);
  return q;
}

/// Stress resultants [F_x, F_y, F_z, M_x, M_y, M_z] on the X-beam's +x face at x
/// (F_x = EA u′, F_y = −EI v‴, F_z = −EI w‴, M_x = GJ τ′, M_y = −EI w″, M_z = EI v″).
template <class T>
CVector6<T> x_beam_resultants(const Parameters<T>& p, const XBeamField<T>& c, T x) {
  const Section<T> X = p.x_section();
  const T s = x + c.H;
  CVector6<T> f;
  f << X.EA * c.U1, -X.EI * T(6) * c.V3, -X.EI * T(6) * c.W3, X.GJ * c.T1,
      -X.EI * (T(2) * c.W2 + T(6) * s * c.W3), X.EI * (T(2) * c.V2 + T(6) * s * c.V3);
  return f;
}

/// The Z-beam's fields for a complex junction state. At 90° the real fields of Re r and Im r
/// (the paper's); at other angles cubics in ζ, the distance from the junction along the beam,
/// in the tip frame (docs/equations.md §23.7). Either way kinematics and resultants are in the
/// tip frame, which is the global frame at 90°.
template <class T>
struct ZBeamMode {
  using C = std::complex<T>;
  ZBeamField<T> re, im;
  bool angled = false;
  Eigen::Matrix<C, 6, 4> coefficients = Eigen::Matrix<C, 6, 4>::Zero();  ///< angled: q(ζ)
  CVector6<T> load = CVector6<T>::Zero();  ///< angled: the load at the tip, tip frame

  CVector6<T> kinematics(T z) const {
    if (angled) return coefficients * Eigen::Matrix<C, 4, 1>(C(1), C(z), C(z * z), C(z * z * z));
    return z_beam_kinematics(re, z).template cast<C>() +
           C(0, 1) * z_beam_kinematics(im, z).template cast<C>();
  }
  CVector6<T> resultants(const Parameters<T>& p, T z) const {
    if (angled) {  // the tip load carried back: M(ζ) = M + (L − ζ) e3 × F
      CVector6<T> f = load;
      f(3) -= (p.L - z) * load(1);
      f(4) += (p.L - z) * load(0);
      return f;
    }
    return z_beam_resultants(p, re, z).template cast<C>() +
           C(0, 1) * z_beam_resultants(p, im, z).template cast<C>();
  }
};

/// The beams' motion under a tip motion d (tip frame) at any junction angle, by flexibilities
/// (docs/equations.md §23.7): the tip load f = K d loads the X-beam at the junction through the
/// rigid transport, r = C_X (ΛT)ᵀ f, and the Z-beam as a cantilever on the moving junction.
template <class T>
class AngledBeams {
 public:
  AngledBeams(const Parameters<T>& p, const BaseSprings<T>& s, const Matrix6<T>& K_tip)
      : p_(p), K_(K_tip), R_(tip_frame(p)) {
    const Matrix6<T> LT = tip_frame_6(p) * junction_to_tip(p);
    J_ = junction_flexibility(p, s) * LT.transpose() * K_tip;
  }

  /// The junction's motion r (global components).
  CVector6<T> junction(const CVector6<T>& d) const { return J_.template cast<std::complex<T>>() * d; }

  /// The Z-beam's fields for the junction motion r and the tip motion d.
  ZBeamMode<T> z_beam(const CVector6<T>& r, const CVector6<T>& d) const {
    using C = std::complex<T>;
    using namespace dof;
    const Section<T> Z = p_.z_section();
    const Eigen::Matrix<C, 3, 3> R = R_.template cast<C>();
    const Eigen::Matrix<C, 3, 1> t = R * r.template head<3>(), th = R * r.template tail<3>();
    ZBeamMode<T> z;
    z.angled = true;
    z.load = K_.template cast<C>() * d;
    const CVector6<T>& f = z.load;
    const T L = p_.L, EI = Z.EI;
    auto& c = z.coefficients;
    // rigid: t + θ × ζ e3 and θ; cantilever: F1, M2 bend u (θy = u′), F2, M1 bend v (θx = −v′)
    c(u, 0) = t(0), c(u, 1) = th(1), c(u, 2) = (L * f(u) + f(theta_y)) / (2 * EI),
    c(u, 3) = -f(u) / (6 * EI);
    c(v, 0) = t(1), c(v, 1) = -th(0), c(v, 2) = (L * f(v) - f(theta_x)) / (2 * EI),
    c(v, 3) = -f(v) / (6 * EI);
    c(w, 0) = t(2), c(w, 1) = f(w) / Z.EA;
    c(theta_x, 0) = th(0), c(theta_x, 1) = (f(theta_x) - L * f(v)) / EI,
    c(theta_x, 2) = f(v) / (2 * EI);
    c(theta_y, 0) = th(1), c(theta_y, 1) = (L * f(u) + f(theta_y)) / EI,
    c(theta_y, 2) = -f(u) / (2 * EI);
    c(theta_z, 0) = th(2), c(theta_z, 1) = f(theta_z) / Z.GJ;
    return z;
  }

  /// Tip-frame components of a global vector's translation part.
  Eigen::Matrix<std::complex<T>, 3, 1> to_tip_frame(const CVector6<T>& r) const {
    return R_.template cast<std::complex<T>>() * r.template head<3>();
  }

 private:
  Parameters<T> p_;
  Matrix6<T> K_;
  Eigen::Matrix<T, 3, 3> R_;
  Matrix6<T> J_;  // d -> r
};

/// Below this minor/major axis ratio an orbit counts as flat ("linear"). Rounding leaves
/// about 1e-12 on a real mode; a physical whirl of 1e-6 is far below what any plot shows.
template <class T>
constexpr T linear_orbit_threshold() {
  return T(1e-6);
}

/// The ellipse Re[(a, b) e^{iωt}] traced in a plane with axes (1, 2).
template <class T>
struct Orbit {
  T major = 0;        ///< semi-major axis
  T minor = 0;        ///< semi-minor axis
  T ellipticity = 0;  ///< minor / major: 0 flat, 1 circular
  int sense = 0;      ///< +1 turning from axis 1 towards axis 2, −1 the other way, 0 flat
};

/// Orbit of the complex amplitudes (a, b). Its signed area rate is ω·Im(a b̄): with
/// a = 1, b = −i the point (cos ωt, sin ωt) turns from axis 1 to axis 2 and Im(a b̄) = 1.
template <class T>
Orbit<T> orbit(std::complex<T> a, std::complex<T> b) {
  using std::abs;
  using std::sqrt;
  const T n = std::norm(a) + std::norm(b);
  const T c = abs(a * a + b * b);
  Orbit<T> o;
  o.major = sqrt((n + c) / 2);
  // minor = |Im(a b̄)| / major avoids the cancellation in sqrt((n − c)/2)
  const T area = std::imag(a * std::conj(b));
  o.minor = o.major > 0 ? abs(area) / o.major : T(0);
  o.ellipticity = o.major > 0 ? o.minor / o.major : T(0);
  if (o.ellipticity >= linear_orbit_threshold<T>()) o.sense = area > 0 ? 1 : -1;
  return o;
}

namespace detail {

/// The null vector of the Hermitian pencil value P at a root: y, the eigenvector of the
/// mass-scaled M^-½ P M^-½ whose eigenvalue is nearest zero, turned back to x = M^-½ y
/// (unnormalised); the separation |λ₂| / max|λ| of those eigenvalues (Mode::separation); and
/// ‖P‖₂, for the residual ‖P x‖ / (‖P‖₂ ‖x‖).
template <class T, int N>
struct PencilNullVector {
  Eigen::Matrix<std::complex<T>, N, 1> x;
  T separation;
  T norm;
};

template <class T, int N>
PencilNullVector<T, N> pencil_null_vector(const Eigen::Matrix<std::complex<T>, N, N>& P,
                                          const Eigen::Matrix<T, N, 1>& mass_scale) {
  using Cx = std::complex<T>;
  const Eigen::Matrix<Cx, N, N> S =
      mass_scale.template cast<Cx>().asDiagonal() * P * mass_scale.template cast<Cx>().asDiagonal();
  const auto es = linalg::self_adjoint(S);
  Eigen::Matrix<T, N, 1> ev = es.eigenvalues().cwiseAbs();
  int i0 = 0;
  ev.minCoeff(&i0);
  PencilNullVector<T, N> out;
  out.x = mass_scale.template cast<Cx>().asDiagonal() * es.eigenvectors().col(i0);
  std::sort(ev.data(), ev.data() + N);
  out.separation = ev(1) / ev(N - 1);
  out.norm = linalg::self_adjoint(P, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().maxCoeff();
  return out;
}

}  // namespace detail

/// Whirl relative to the spin.
enum class Whirl {
  forward,      ///< the orbit turns about +z in the sense of the spin
  backward,     ///< against the spin
  linear,       ///< flat orbit (ellipticity below linear_orbit_threshold)
  undetermined  ///< no single mode: a repeated root, or no usable eigenfrequency
};

constexpr const char* to_string(Whirl w) noexcept {
  switch (w) {
    case Whirl::forward: return "forward";
    case Whirl::backward: return "backward";
    case Whirl::linear: return "linear";
    case Whirl::undetermined: return "undetermined";
  }
  return "undetermined";
}

/// Label of an orbit in the x-y plane (sense about +z) for gyricity Ω. At Ω = 0 there is no
/// spin; a non-flat orbit is then labelled as if Ω were positive.
template <class T>
Whirl whirl_of(const Orbit<T>& o, T gyricity) {
  if (o.sense == 0) return Whirl::linear;
  const int spin = gyricity < 0 ? -1 : 1;
  return o.sense == spin ? Whirl::forward : Whirl::backward;
}

/// One mode of the perpendicular gyroscope at one gyricity. Every amplitude is complex, for
/// the motion Re[X e^{iωt}], and scaled so that the largest junction unknown is real and 1.
template <class T>
struct Mode {
  using C = std::complex<T>;
  int branch = 0;  ///< 1-based branch number, 0 when not known
  T omega = std::numeric_limits<T>::quiet_NaN();  ///< [rad/s]
  T gyricity = 0;                                 ///< Ω [rad/s]
  /// the root's, as the solver gives it; multiple or not usable: no vector given (NaN)
  Status status = Status::failed;
  /// ‖Q̂ ŷ‖ / (‖Q̂‖₂ ‖ŷ‖) for the equilibrated Q̂ = D_r Q D_c and ŷ = D_c⁻¹ r.
  T residual = std::numeric_limits<T>::quiet_NaN();
  /// |λ₂| / max|λ| of the mass-scaled Hermitian M^-½ P(ω) M^-½ (P = K − ω²M + iωΩG), λ₂ its
  /// second-smallest eigenvalue in size: the distance to a second mode at ω, relative (tiny for
  /// a repeated root). A Hermitian eigenvector's error is about ε / separation.
  T separation = std::numeric_limits<T>::quiet_NaN();
  CVector6<T> junction;  ///< r = [u0, v0, w0, θx, θy, θz], global components
  CVector6<T> tip;       ///< [u, v, w, θx, θy, θz] at the spinner, tip frame (global at 90°)
  C U_p, phi_y, phi_z;   ///< base motion (docs/equations.md §4.1 definitions); zero when clamped
  XBeamField<T> x_beam;
  ZBeamMode<T> z_beam;
  Orbit<T> tip_orbit;       ///< (u, v) at the tip
  Orbit<T> junction_orbit;  ///< (u0, v0)
  Orbit<T> axis_orbit;      ///< the spin axis' direction (θy, −θx) at the tip
  Whirl whirl = Whirl::undetermined;  ///< of the tip orbit
  Whirl junction_whirl = Whirl::undetermined;
  Whirl axis_whirl = Whirl::undetermined;
};

/// Eigenvectors and fields for one parameter set: Q, its equilibration and K_X are formed
/// once; `mode` is const and may be called from many threads.
template <class T = double>
class ModeShapes {
 public:
  /// `separation` below this: a nearly repeated root, whose vector carries errors of about
  /// ε / separation (a mix of two modes when they coincide); the vector is given, and its
  /// status stays the root's.
  static constexpr T close_threshold = T(1e-8);

  /// Computes the base springs of `p` (once).
  explicit ModeShapes(const Parameters<T>& p)
      : ModeShapes((p.validate(), p), base_springs(p), 0) {}

  /// With the springs of a solver for the same parameters: no second plate solve.
  template <Model M>
  explicit ModeShapes(const ModelSolver<T, M>& solver)
      : ModeShapes(solver.parameters(), detail::cast_springs<T>(solver.springs()), 0) {}

  /// With the base springs `s` of `p` already computed.
  ModeShapes(const Parameters<T>& p, const BaseSprings<T>& s)
      : ModeShapes((p.validate(), p), s, 0) {}

 private:
  ModeShapes(const Parameters<T>& p, const BaseSprings<T>& s, int);

 public:
  const Parameters<T>& parameters() const noexcept { return p_; }
  const BaseSprings<T>& springs() const noexcept { return springs_; }
  const QMatrix<T>& q_matrix() const noexcept { return q_; }
  const Equilibration<T>& equilibration() const noexcept { return e_; }

  /// The mode at eigenfrequency ω [rad/s] (a root of det Q at gyricity Ω). `root_status` is
  /// the solver's: a root not usable or multiple gives no vector.
  Mode<T> mode(T omega, T gyricity, int branch = 0, Status root_status = Status::ok) const;

  /// The modes of every branch of one solved spectrum.
  std::array<Mode<T>, 6> modes(const Spectrum<T, 6>& s) const;

 private:
  T separation(T omega, T gyricity) const;
  void fill_fields(Mode<T>& m) const;
  void angled_mode(Mode<T>& m) const;

  Parameters<T> p_;
  BaseSprings<T> springs_;
  Matrix6<T> K_X_;
  QMatrix<T> q_;
  Equilibration<T> e_;
  Matrix6<T> K_tip_;
  Vector6<T> mass_scale_;  // M^-½
  AngledBeams<T> angled_;  // the fields at other angles than 90°
};

// Out of the class, so that `extern template` (PERPGYRO_EXTERN_TEMPLATES) keeps them out of
// every caller's translation unit.
template <class T>
ModeShapes<T>::ModeShapes(const Parameters<T>& p, const BaseSprings<T>& s, int)
    : p_(p),
      springs_(s),
      K_X_(junction_stiffness(p, s)),
      q_(assemble_q(p, s)),
      e_(equilibrate(q_)),
      K_tip_(right_angle(p) ? q_.tip_stiffness()
                            : ModelTraits<Model::perpendicular>::tip_stiffness(p, s)),
      mass_scale_(spinner_mass(p).cwiseSqrt().cwiseInverse()),
      angled_(p, s, K_tip_) {
  detail::require_massless(p);
}

template <class T>
Mode<T> ModeShapes<T>::mode(T omega, T gyricity, int branch, Status root_status) const {
  using Cx = std::complex<T>;
  Mode<T> m;
  m.branch = branch;
  m.omega = omega;
  m.gyricity = gyricity;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  m.junction.setConstant(Cx(nan, nan));
  m.tip = m.junction;
  m.U_p = m.phi_y = m.phi_z = Cx(nan, nan);
  if (!usable(root_status) || root_status == Status::multiple) {
    m.status = root_status;
    return m;
  }
  if (!std::isfinite(static_cast<double>(omega)) ||
      !std::isfinite(static_cast<double>(gyricity))) {
    m.status = Status::failed;
    return m;
  }
  // The root's status, as a sweep writes it: only the solver (its inertia count) calls a root
  // multiple. The separation, relative to the largest eigenvalue, falls below any threshold on
  // badly scaled sets whose roots are well apart (a_x = 3e-5 m; Ω = 1e12 rad/s).
  m.status = root_status;
  if (!right_angle(p_)) {
    angled_mode(m);
    return m;
  }
  m.separation = separation(omega, gyricity);
  const Matrix6<Cx> Qs = e_.row.template cast<Cx>().asDiagonal() * q_(omega, gyricity) *
                         e_.col.template cast<Cx>().asDiagonal();
  const Eigen::JacobiSVD<Matrix6<Cx>> svd(Qs, Eigen::ComputeFullV);
  const Vector6<T>& sv = svd.singularValues();
  CVector6<T> r = e_.col.template cast<Cx>().asDiagonal() * svd.matrixV().col(5);
  int k = 0;
  r.cwiseAbs().maxCoeff(&k);
  r /= r(k);
  r(k) = Cx(1);
  m.junction = r;
  const CVector6<T> y = e_.col.cwiseInverse().template cast<Cx>().asDiagonal() * r;
  m.residual = (Qs * y).norm() / (sv(0) * y.norm());
  fill_fields(m);
  return m;
}

template <class T>
std::array<Mode<T>, 6> ModeShapes<T>::modes(const Spectrum<T, 6>& s) const {
  std::array<Mode<T>, 6> out;
  for (int k = 0; k < 6; ++k)
    out[k] = mode(s.roots[k].omega, s.gyricity, k + 1, s.roots[k].status);
  return out;
}

template <class T>
T ModeShapes<T>::separation(T omega, T gyricity) const {
  using Cx = std::complex<T>;
  const Matrix6<Cx> P = mass_scale_.template cast<Cx>().asDiagonal() *
                        dynamic_stiffness(K_tip_, p_, omega, gyricity) *
                        mass_scale_.template cast<Cx>().asDiagonal();
  Vector6<T> ev = linalg::self_adjoint(P, Eigen::EigenvaluesOnly)
                      .eigenvalues()
                      .cwiseAbs();
  std::sort(ev.data(), ev.data() + 6);
  return ev(1) / ev(5);
}

template <class T>
void ModeShapes<T>::fill_fields(Mode<T>& m) const {
  const CVector6<T>& r = m.junction;
  m.x_beam = x_beam_field(p_, K_X_, r, springs_);
  m.z_beam.re = z_beam_field(p_, K_X_, r.real().eval());
  m.z_beam.im = z_beam_field(p_, K_X_, r.imag().eval());
  m.tip = m.z_beam.kinematics(p_.L);
  m.U_p = m.x_beam.U_p;
  m.phi_y = m.x_beam.phi_y;
  m.phi_z = m.x_beam.phi_z;
  using namespace dof;
  m.tip_orbit = orbit(m.tip(u), m.tip(v));
  m.junction_orbit = orbit(r(u), r(v));
  m.axis_orbit = orbit(m.tip(theta_y), -m.tip(theta_x));
  m.whirl = whirl_of(m.tip_orbit, m.gyricity);
  m.junction_whirl = whirl_of(m.junction_orbit, m.gyricity);
  m.axis_whirl = whirl_of(m.axis_orbit, m.gyricity);
}

// Other angles than 90° (docs/equations.md §23.7): the tip motion is the null vector of the
// tip pencil, and the beams follow from it by flexibilities.
template <class T>
void ModeShapes<T>::angled_mode(Mode<T>& m) const {
  using Cx = std::complex<T>;
  const Matrix6<Cx> P = dynamic_stiffness(K_tip_, p_, m.omega, m.gyricity);
  const detail::PencilNullVector<T, 6> null = detail::pencil_null_vector(P, mass_scale_);
  m.separation = null.separation;
  CVector6<T> d = null.x;
  CVector6<T> r = angled_.junction(d);
  int k = 0;
  r.cwiseAbs().maxCoeff(&k);  // as at 90°: the largest junction unknown real and 1
  const Cx scale = Cx(1) / r(k);
  r *= scale;
  d *= scale;
  r(k) = Cx(1);
  m.junction = r;
  m.residual = (P * d).norm() / (null.norm * d.norm());
  m.x_beam = x_beam_field(p_, K_X_, r, springs_);
  m.z_beam = angled_.z_beam(r, d);
  m.tip = m.z_beam.kinematics(p_.L);
  m.U_p = m.x_beam.U_p;
  m.phi_y = m.x_beam.phi_y;
  m.phi_z = m.x_beam.phi_z;
  using namespace dof;
  const auto t = angled_.to_tip_frame(r);  // the junction's orbit normal to the spin axis
  m.tip_orbit = orbit(m.tip(u), m.tip(v));
  m.junction_orbit = orbit(t(0), t(1));
  m.axis_orbit = orbit(m.tip(theta_y), -m.tip(theta_x));
  m.whirl = whirl_of(m.tip_orbit, m.gyricity);
  m.junction_whirl = whirl_of(m.junction_orbit, m.gyricity);
  m.axis_whirl = whirl_of(m.axis_orbit, m.gyricity);
}

/// Convenience: the six modes of `p` at gyricity Ω [rad/s].
template <class T>
std::array<Mode<T>, 6> modes(const Parameters<T>& p, T gyricity) {
  const Solver<T> solver(p);
  return ModeShapes<T>(solver).modes(solver.solve(gyricity));
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class ModeShapes<double>;
#endif

}  // namespace perpgyro
