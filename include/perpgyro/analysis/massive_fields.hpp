// Mode shapes along beams with mass (docs/equations.md §26.9): at a root, the tip's null vector
// (analysis/massive_modes.hpp) carried into the frame's base and junction by the assembled
// dynamic stiffness, and each member's exact harmonic field between its end displacements. The
// same quantities as the massless modes (analysis/modes.hpp): junction, base, tip, orbits and
// whirl, kinematics and stress resultants along both beams.
#pragma once

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <perpgyro/analysis/massive_modes.hpp>
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/member.hpp>
#include <perpgyro/plate/field.hpp>
#include <perpgyro/solve/massive.hpp>

namespace perpgyro {

/// One member's harmonic field at ω between given end displacements, in its local axes
/// (docs/equations.md §26.9): s runs from node 1 (s = 0) to node 2 (s = ℓ); the end DOFs are
/// the member's [u', v', w', θx', θy', θz'] at node 1, then node 2 (model/member.hpp).
template <class T>
class MemberField {
 public:
  using C = std::complex<T>;
  using Ends = Eigen::Matrix<C, 12, 1>;

  MemberField() = default;
  // x'-y': rotation θz' = +v'; x'-z': rotation θy' = −w' (model/member.hpp)
  MemberField(const Member<T>& m, T omega, const Ends& ends)
      : m_(m),
        axial_{omega * root(m.rhoA / m.section.EA), m.length, ends(0), ends(6)},
        torsion_{omega * root(m.rhoJ / m.section.GJ), m.length, ends(3), ends(9)},
        bend_y_(detail::bending_lambda(m, omega), m.length, ends(1), ends(5), ends(7), ends(11)),
        bend_z_(detail::bending_lambda(m, omega), m.length, ends(2), -ends(4), ends(8),
                -ends(10)) {}

  const Member<T>& member() const noexcept { return m_; }

  /// [u', v', w', θx', θy', θz'] at s (local axes).
  CVector6<T> kinematics(T s) const {
    CVector6<T> q;
    q << axial_.value(s), bend_y_.derivative(s, 0), bend_z_.derivative(s, 0), torsion_.value(s),
        -bend_z_.derivative(s, 1), bend_y_.derivative(s, 1);
    return q;
  }

  /// Force and moment on the +s face, [N, V_y, V_z, T, M_y, M_z] (local axes): N = EA u′,
  /// V_y = −EI v‴, V_z = −EI w‴, T = GJ θx′, M_y = −EI w″, M_z = EI v″ (docs/equations.md §26.9).
  CVector6<T> resultants(T s) const {
    const Section<T>& X = m_.section;
    CVector6<T> f;
    f << X.EA * axial_.slope(s), -X.EI * bend_y_.derivative(s, 3),
        -X.EI * bend_z_.derivative(s, 3), X.GJ * torsion_.slope(s),
        -X.EI * bend_z_.derivative(s, 2), X.EI * bend_y_.derivative(s, 2);
    return f;
  }

 private:
  // u = [a sin k(ℓ − s) + b sin ks] / sin kℓ: the rod between end values a and b
  struct Rod {
    T k = 0, l = 1;
    C a, b;
    C value(T s) const {
      using std::sin;
      const T x = k * l;
      if (x == 0) return a + (b - a) * (s / l);
      return (a * sin(k * (l - s)) + b * sin(k * s)) / sin(x);
    }
    C slope(T s) const {
      using std::cos;
      using std::sin;
      const T x = k * l;
      if (x == 0) return (b - a) / l;
      return k * (b * cos(k * s) - a * cos(k * (l - s))) / sin(x);
    }
  };

  // One bending plane: d(s) = Σ c_j φ_j(s/ℓ) with the rotation r = d′ given at the ends.
  // λ < 2: the series (Krylov) basis, the static cubic at λ = 0; λ ≥ 2: cos, sin and the two
  // decaying exponentials, bounded on the member at any λ (docs/equations.md §26.9).
  class Bending {
   public:
    Bending() = default;
    Bending(T lambda, T l, C d1, C r1, C d2, C r2) : lambda_(lambda), l_(l) {
      using M4 = Eigen::Matrix<C, 4, 4>;
      M4 A;
      for (int j = 0; j < 4; ++j) {
        A(0, j) = basis(0, 0)(j);
        A(1, j) = basis(0, 1)(j);
        A(2, j) = basis(1, 0)(j);
        A(3, j) = basis(1, 1)(j);
      }
      const Eigen::Matrix<C, 4, 1> rhs(d1, r1 * l, d2, r2 * l);
      c_ = A.partialPivLu().solve(rhs);
    }
    /// d^(m)(s), m = 0..3
    C derivative(T s, int m) const {
      using std::pow;
      return basis(s / l_, m).template cast<C>().dot(c_) / pow(l_, m);
    }

   private:
    static constexpr T switch_lambda = 2;
    // the m-th σ-derivative of the four basis functions at σ = s/ℓ
    Eigen::Matrix<T, 4, 1> basis(T sigma, int m) const {
      using std::cos;
      using std::exp;
      using std::pow;
      using std::sin;
      Eigen::Matrix<T, 4, 1> b;
      const T x = lambda_ * sigma;
      if (lambda_ < switch_lambda) {
        // g_n(σ) = Σ_j λ^{4j} σ^{4j+n} / (4j+n)!, g_n′ = g_{n−1}, g_0′ = λ⁴ g_3
        T g[4];
        const T t = x * x * x * x;
        for (int n = 0; n < 4; ++n) {
          T term = 1, sum = 0;
          for (int k = 1; k <= n; ++k) term *= sigma / T(k);
          for (int j = 0; j < 16; ++j) {
            sum += term;
            term *= t / (T(4 * j + n + 1) * T(4 * j + n + 2) * T(4 * j + n + 3) * T(4 * j + n + 4));
          }
          g[n] = sum;
        }
        const T l4 = lambda_ * lambda_ * lambda_ * lambda_;
        for (int n = 0; n < 4; ++n) b(n) = n >= m ? g[n - m] : l4 * g[n - m + 4];
        return b;
      }
      const T lm = pow(lambda_, m);
      const T c = cos(x), s = sin(x);
      const T cm[4] = {c, -s, -c, s}, sm[4] = {s, c, -s, -c};  // m-th derivatives of cos, sin
      b << lm * cm[m], lm * sm[m], lm * (m % 2 ? -1 : 1) * exp(-x), lm * exp(-(lambda_ - x));
      return b;
    }

    T lambda_ = 0, l_ = 1;
    Eigen::Matrix<C, 4, 1> c_ = Eigen::Matrix<C, 4, 1>::Zero();
  };

  static T root(T x) {
    using std::sqrt;
    return sqrt(x);
  }

  Member<T> m_;
  Rod axial_, torsion_;
  Bending bend_y_, bend_z_;
};

/// One mode on beams with mass: the members of Mode (analysis/modes.hpp) that exist here, with
/// the same conventions (junction global, tip in the tip frame, the largest junction unknown
/// real and 1), and the members' fields.
template <class T>
struct MassiveMode {
  using C = std::complex<T>;
  /// the fields' precision: a stiff member's forces are small differences of its end motions
  using W = typename detail::work_precision<T>::type;
  int branch = 0;
  T omega = std::numeric_limits<T>::quiet_NaN();  ///< [rad/s]
  T gyricity = 0;                                 ///< Ω [rad/s]
  Status status = Status::failed;
  T residual = std::numeric_limits<T>::quiet_NaN();    ///< the tip pencil's (TipMode)
  T separation = std::numeric_limits<T>::quiet_NaN();  ///< the tip pencil's (TipMode)
  /// the 18 nodal DOFs of the frame (base, junction, tip), global components
  Eigen::Matrix<C, 18, 1> nodes;
  CVector6<T> junction;  ///< global components
  CVector6<T> tip;       ///< tip frame
  C U_p, phi_y, phi_z;   ///< base motion (docs/equations.md §4.1); zero when clamped
  Orbit<T> tip_orbit, junction_orbit, axis_orbit;
  Whirl whirl = Whirl::undetermined;
  Whirl junction_whirl = Whirl::undetermined;
  Whirl axis_whirl = Whirl::undetermined;
  MemberField<W> x_field, z_field;  ///< local axes of each member
  Eigen::Matrix<T, 3, 3> R_x = Eigen::Matrix<T, 3, 3>::Identity();  ///< rows: local axes
  Eigen::Matrix<T, 3, 3> R_z = Eigen::Matrix<T, 3, 3>::Identity();
  Eigen::Matrix<T, 3, 3> turned = Eigen::Matrix<T, 3, 3>::Identity();  ///< cols: tip frame
  T H = 1, L = 1;

  bool has_vector() const { return std::isfinite(static_cast<double>(std::abs(junction(0)))); }

  /// X-beam at −H ≤ x ≤ 0: [u, v, w, θx, θy, θz] and the resultants on the +x face, global.
  CVector6<T> x_kinematics(T x) const {
    return turn(R_x.transpose(), x_field.kinematics(W(x) + W(H)));
  }
  CVector6<T> x_resultants(T x) const {
    return turn(R_x.transpose(), x_field.resultants(W(x) + W(H)));
  }
  /// Z-beam at distance 0 ≤ ζ ≤ L from the junction, in the tip frame (as ZBeamMode).
  CVector6<T> z_kinematics(T z) const {
    return turn(turned.transpose() * R_z.transpose(), z_field.kinematics(W(z)));
  }
  CVector6<T> z_resultants(T z) const {
    return turn(turned.transpose() * R_z.transpose(), z_field.resultants(W(z)));
  }

 private:
  static CVector6<T> turn(const Eigen::Matrix<T, 3, 3>& R, const CVector6<W>& q) {
    using CW = std::complex<W>;
    const Eigen::Matrix<CW, 3, 3> Rc = R.template cast<W>().template cast<CW>();
    CVector6<W> out;
    out << Rc * q.template head<3>(), Rc * q.template tail<3>();
    return out.template cast<C>();
  }
};

/// The mode at the root ω of gyricity Ω with its fields (docs/equations.md §26.9). A root not
/// usable or multiple, or a tip without a vector, gives NaN amplitudes as Mode does. The
/// perpendicular gyroscope's frame only (ParameterError for the parallel one's).
template <class T>
MassiveMode<T> massive_mode(const MassiveSolver<T>& solver, T omega, T gyricity, int branch = 0,
                            Status root_status = Status::ok) {
  using W = typename MassiveSolver<T>::work_type;
  using CW = std::complex<W>;
  using C = std::complex<T>;
  const MassiveFrame<W>& frame = solver.frame();
  if (frame.model() != Model::perpendicular)
    throw ParameterError("model", "mode shapes with mass: the perpendicular gyroscope only");
  const TipMode<T, 6> t = massive_tip_mode(solver, omega, gyricity, branch, root_status);
  const detail::FrameLayout<W>& lay = frame.layout();
  MassiveMode<T> m;
  m.branch = branch;
  m.omega = omega;
  m.gyricity = gyricity;
  m.status = t.status;
  m.residual = t.residual;
  m.separation = t.separation;
  m.R_x = lay.R_x.template cast<T>();
  m.R_z = lay.R_z.template cast<T>();
  m.turned = lay.turned.template cast<T>();
  m.H = T(frame.parameters().H);
  m.L = T(frame.parameters().L);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  m.nodes.setConstant(C(nan, nan));
  m.junction.setConstant(C(nan, nan));
  m.tip = m.junction;
  m.U_p = m.phi_y = m.phi_z = C(nan, nan);
  if (!std::isfinite(static_cast<double>(std::abs(t.tip(0))))) return m;

  const W w = W(omega);
  Eigen::Matrix<CW, 6, 1> d = t.tip.template cast<CW>();
  {
    // One step of inverse iteration on P(ω) in the work precision: the double null vector's
    // rounding, relative to ‖P‖, is large against the loads of a slow mode
    // (docs/equations.md §26.9).
    const Matrix6<CW> P =
        dynamic_stiffness(frame.state(w).D_tip, frame.parameters(), w, W(gyricity));
    // (partial pivoting: a full-pivoting LU would drop the near-null pivot as rank loss)
    Eigen::Matrix<CW, 6, 1> y = P.partialPivLu().solve(d);
    int j = 0;
    y.cwiseAbs().maxCoeff(&j);
    if (y.allFinite() && std::abs(y(j)) > 0) d = y * (d(j) / y(j));
  }
  // The tip in global components, then the interior: D_ii x_i = −D_it x_t
  // (docs/equations.md §26.9), the real matrix applied to the real and imaginary parts, with
  // one refinement step.
  const Eigen::Matrix<W, 18, 18> K = frame.assembled(w);
  const Eigen::Matrix<CW, 3, 3> Tn = lay.turned.template cast<CW>();
  Eigen::Matrix<CW, 18, 1> x;
  x.template segment<3>(12) = Tn * d.template head<3>();
  x.template segment<3>(15) = Tn * d.template tail<3>();
  const Eigen::Matrix<W, 12, 12> Kii = K.template topLeftCorner<12, 12>();
  const Eigen::PartialPivLU<Eigen::Matrix<W, 12, 12>> lu(Kii);
  const Eigen::Matrix<CW, 12, 1> rhs =
      -K.template block<12, 6>(0, 12).template cast<CW>() * x.template tail<6>();
  Eigen::Matrix<W, 12, 2> b, xi;
  b << rhs.real(), rhs.imag();
  xi = lu.solve(b);
  xi += lu.solve(b - Kii * xi);
  for (int i = 0; i < 12; ++i) x(i) = CW(xi(i, 0), xi(i, 1));
  if (!x.allFinite()) return m;  // the interior exactly at one of its own frequencies

  int k = 0;  // the largest junction unknown real and 1, as the massless modes
  x.template segment<6>(6).cwiseAbs().maxCoeff(&k);
  const CW scale = CW(1) / x(6 + k);
  x *= scale;
  d *= scale;
  x(6 + k) = CW(1);
  m.nodes = x.template cast<C>();
  m.junction = m.nodes.template segment<6>(6);
  m.tip = d.template cast<C>();
  m.U_p = m.nodes(dof::u);
  m.phi_y = -m.nodes(dof::theta_y);  // θy = −φ_y, θz = φ_z at the base (§4.1)
  m.phi_z = m.nodes(dof::theta_z);

  // the fields from the work-precision nodes: a stiff member's deformation is a small
  // difference of its end motions
  const auto local = [&](const Eigen::Matrix<W, 3, 3>& R, int first) {
    const Eigen::Matrix<CW, 3, 3> Rc = R.template cast<CW>();
    typename MemberField<W>::Ends e;
    for (int node = 0; node < 2; ++node)
      for (int part = 0; part < 2; ++part)
        e.template segment<3>(6 * node + 3 * part) =
            Rc * x.template segment<3>(first + 6 * node + 3 * part);
    return e;
  };
  m.x_field = MemberField<W>(frame.x_member(), w, local(lay.R_x, 0));
  m.z_field = MemberField<W>(frame.z_member(), w, local(lay.R_z, 6));

  using namespace dof;
  // the junction's orbit normal to the spin axis, in the tip frame (as the massless modes)
  const Eigen::Matrix<C, 3, 1> jt = m.turned.transpose().template cast<C>() *
                                    m.junction.template head<3>();
  m.tip_orbit = orbit(m.tip(u), m.tip(v));
  m.junction_orbit = orbit(jt(0), jt(1));
  m.axis_orbit = orbit(m.tip(theta_y), -m.tip(theta_x));
  m.whirl = whirl_of(m.tip_orbit, gyricity);
  m.junction_whirl = whirl_of(m.junction_orbit, gyricity);
  m.axis_whirl = whirl_of(m.axis_orbit, gyricity);
  return m;
}

/// The modes of the roots of one solved spectrum, branch k + 1 for root k.
template <class T>
std::vector<MassiveMode<T>> massive_modes(const MassiveSolver<T>& solver,
                                          const MassiveSpectrum<T>& sp) {
  std::vector<MassiveMode<T>> out;
  for (std::size_t k = 0; k < sp.roots.size(); ++k)
    out.push_back(massive_mode(solver, sp.roots[k].omega, sp.gyricity, static_cast<int>(k) + 1,
                               sp.roots[k].status));
  return out;
}

/// The massless plate under a mode on beams with mass: the plate field of docs/equations.md §22
/// driven by the base node's motion (the plate has no mass, §26). ParameterError as
/// plate_field(p, Mode).
template <class T>
PlateField<T> plate_field(const Parameters<T>& p, const MassiveMode<T>& m) {
  Mode<T> base;
  base.status = m.status;
  base.omega = m.omega;
  base.U_p = m.U_p;
  base.phi_y = m.phi_y;
  base.phi_z = m.phi_z;
  return plate_field(p, base);
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template MassiveMode<double> massive_mode(const MassiveSolver<double>&, double, double, int,
                                                 Status);
extern template std::vector<MassiveMode<double>> massive_modes(const MassiveSolver<double>&,
                                                               const MassiveSpectrum<double>&);
#endif

}  // namespace perpgyro
