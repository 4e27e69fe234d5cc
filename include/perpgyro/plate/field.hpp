// The deflection of the massless circular plate under a mode (docs/equations.md §22; the paper's
// appendix B): a Kirchhoff annulus a ≤ r ≤ R, clamped at r = R, carrying at r = a the X-beam's
// base as a rigid inclusion of radius a = a_x that translates by U_p and tilts by φ_y, φ_z.
//
// The plate lies in the plane x = −H; its deflection u_p is along x. Polar coordinates in that
// plane: y = r cos θ, z = r sin θ, so θ grows in the right-hand sense about +x and the Z-beam
// points along θ = 90°. Being massless, the plate's field is biharmonic at every frequency:
//   u_p(r, θ) = U_p f₀(r) − (φ_z cos θ + φ_y sin θ) f₁(r),
// f₀ = A + B r² + C ln r + D r² ln r    with f₀(a) = 1, f₀′(a) = 0,
// f₁ = E r + F r³ + G / r + K r ln r   with f₁(a) = a, f₁′(a) = 1,
// and f = f′ = 0 at r = R. At r = a this is the rigid motion of the base: translation U_p and
// rotations θy = −φ_y, θz = φ_z (docs/equations.md §4.1), whose
// x-displacement is U_p − φ_y z − φ_z y.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <Eigen/Core>
#include <Eigen/LU>

#include <perpgyro/analysis/modes.hpp>

namespace perpgyro {

/// The two radial shapes f₀ (axisymmetric, per unit U_p) and f₁ (n = 1, per unit tilt) of the
/// clamped annulus with a rigid inclusion, written in ρ = r/R for conditioning.
template <class T>
struct AnnulusShapes {
  T a = 0, R = 1;            ///< inclusion and plate radius [m]
  std::array<T, 4> axi{};    ///< f₀ = c0 + c1 ρ² + c2 ln ρ + c3 ρ² ln ρ
  std::array<T, 4> tilt{};   ///< f₁ / R = c0 ρ + c1 ρ³ + c2 / ρ + c3 ρ ln ρ

  /// f₀(r) and its r-derivative.
  std::array<T, 2> f0(T r) const {
    using std::log;
    const T q = r / R, l = log(q);
    return {axi[0] + axi[1] * q * q + axi[2] * l + axi[3] * q * q * l,
            (2 * axi[1] * q + axi[2] / q + axi[3] * (2 * q * l + q)) / R};
  }
  /// f₁(r) and its r-derivative.
  std::array<T, 2> f1(T r) const {
    using std::log;
    const T q = r / R, l = log(q);
    return {R * (tilt[0] * q + tilt[1] * q * q * q + tilt[2] / q + tilt[3] * q * l),
            tilt[0] + 3 * tilt[1] * q * q - tilt[2] / (q * q) + tilt[3] * (l + 1)};
  }
};

/// Solves the two 4×4 boundary-value problems. Throws ParameterError unless 0 < a < R.
template <class T>
AnnulusShapes<T> annulus_shapes(T a, T R) {
  using std::log;
  if (!(a > 0) || !(R > a) || !std::isfinite(static_cast<double>(R)))
    throw ParameterError("a_x", "plate field: need 0 < a_x < R");
  AnnulusShapes<T> s;
  s.a = a;
  s.R = R;
  const T e = a / R, le = log(e);
  using M4 = Eigen::Matrix<T, 4, 4>;
  using V4 = Eigen::Matrix<T, 4, 1>;
  // rows: value at ε, slope (d/dρ) at ε, value at 1, slope at 1
  M4 A0;
  A0 << 1, e * e, le, e * e * le,  //
      0, 2 * e, 1 / e, 2 * e * le + e,  //
      1, 1, 0, 0,  //
      0, 2, 1, 1;
  const V4 c0 = A0.fullPivLu().solve(V4(1, 0, 0, 0));
  M4 A1;
  A1 << e, e * e * e, 1 / e, e * le,  //
      1, 3 * e * e, -1 / (e * e), le + 1,  //
      1, 1, 1, 0,  //
      1, 3, -1, 1;
  // f₁/R = ε and d(f₁/R)/dρ = 1 at ρ = ε: the plate follows the rigid tilt of the inclusion
  const V4 c1 = A1.fullPivLu().solve(V4(e, 1, 0, 0));
  for (int i = 0; i < 4; ++i) s.axi[i] = c0(i), s.tilt[i] = c1(i);
  return s;
}

/// The plate's complex deflection amplitude; the motion is Re[u_p e^{iωt}].
template <class T>
struct PlateField {
  using C = std::complex<T>;
  AnnulusShapes<T> shapes;
  C U_p, phi_y, phi_z;  ///< base motion driving the plate (docs/equations.md §4.1 definitions)
  T omega = 0;          ///< [rad/s]

  /// u_p(r, θ), a ≤ r ≤ R.
  C operator()(T r, T theta) const {
    using std::cos;
    using std::sin;
    return U_p * shapes.f0(r)[0] - (phi_z * cos(theta) + phi_y * sin(theta)) * shapes.f1(r)[0];
  }
  /// ∂u_p/∂r.
  C radial_slope(T r, T theta) const {
    using std::cos;
    using std::sin;
    return U_p * shapes.f0(r)[1] - (phi_z * cos(theta) + phi_y * sin(theta)) * shapes.f1(r)[1];
  }
  /// The real deflection at phase ωt.
  T at_phase(T r, T theta, T phase) const {
    return std::real((*this)(r, theta) * std::polar(T(1), phase));
  }
  /// Sense in which the n = 1 part's crest travels round the plate about +x: +1 towards
  /// growing θ, −1 the other way, 0 standing (flat (φ_z, φ_y) orbit). Its crest lies where
  /// −(φ_z cos θ + φ_y sin θ) e^{iωt} is real and largest: the orbit of (−φ_z, −φ_y), and so of
  /// (φ_z, φ_y), taken in the (cos θ, sin θ) plane.
  int travel_sense() const { return orbit(phi_z, phi_y).sense; }
};

/// The plate field of a mode on a plate base. The circular-plate base uses this field's own
/// springs; on the log-plate base the same exact annulus field is driven by the base motion the
/// leading-order springs give (the two differ at order 1/|ln ε|). Throws ParameterError
/// on a base without a circular plate, or for a mode without a vector.
template <class T>
PlateField<T> plate_field(const Parameters<T>& p, const Mode<T>& m) {
  if (p.base != BaseKind::circular_plate && p.base != BaseKind::log_plate)
    throw ParameterError("base", std::string("plate field: the ") + to_string(p.base) +
                                " base has no circular plate");
  if (!std::isfinite(static_cast<double>(std::abs(m.U_p))))
    throw ParameterError("mode", "plate field: the mode has no vector (status " +
                                std::string(to_string(m.status)) + ")");
  PlateField<T> f;
  f.shapes = annulus_shapes(p.a_x, p.R);
  f.U_p = m.U_p;
  f.phi_y = m.phi_y;
  f.phi_z = m.phi_z;
  f.omega = m.omega;
  return f;
}

}  // namespace perpgyro
