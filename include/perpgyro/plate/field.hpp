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
// and f = f′ = 0 at r = R, evaluated in ln r without cancellation (docs/equations.md §22.1).
// At r = a this is the rigid motion of the base: translation U_p and rotations θy = −φ_y,
// θz = φ_z (docs/equations.md §4.1), whose x-displacement is U_p − φ_y z − φ_z y.
#pragma once

#include <array>
#include <cmath>
#include <complex>
#include <stdexcept>

#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/base.hpp>

namespace perpgyro {

namespace detail {
/// Two shape functions ψ₃, ψ₄ of a radial problem at s = ln(r / a) (either sign) and their
/// s-derivatives (docs/equations.md §22.1).
template <class T>
struct ShapePair {
  T v3, v4, d3, d4;
};

/// The axisymmetric pair, (e^{2s} − 1 − 2s)/4 and ((s − 1) e^{2s} + s + 1)/4: both vanish with
/// their slopes at s = 0. Summed in (2s)^k / k! for |s| < 1, where the closed forms cancel.
template <class T>
ShapePair<T> axi_pair(const T& s) {
  using std::abs;
  using std::exp;
  using std::expm1;
  ShapePair<T> b;
  b.d3 = expm1(2 * s) / 2;
  if (abs(s) < 1) {
    T p = 2 * s * s, v3 = 0, v4 = 0, d4 = 0;  // p = (2s)^k / k! from k = 2
    for (int k = 2; k <= 30; ++k) {
      v3 += p;
      v4 += (k - 2) * p;
      d4 += (k - 1) * p;
      p *= 2 * s / (k + 1);
    }
    b.v3 = v3 / 4, b.v4 = v4 / 8, b.d4 = d4 / 4;
  } else {
    // |s| ≥ 1: the exponential and the polynomial part add, or one dominates
    const T e = exp(2 * s);
    b.v3 = (e - 1 - 2 * s) / 4;
    b.v4 = ((s - 1) * e + s + 1) / 4;
    b.d4 = ((2 * s - 1) * e + 1) / 4;
  }
  return b;
}

/// The n = 1 pair (in f₁ / r), sinh²s / 2 and (sinh 2s − 2s)/8; the second summed for |s| < 2.
template <class T>
ShapePair<T> tilt_pair(const T& s) {
  using std::abs;
  using std::cosh;
  using std::sinh;
  ShapePair<T> b;
  const T sh = sinh(s);
  b.v3 = sh * sh / 2;
  b.d3 = sh * cosh(s);
  b.d4 = b.v3;
  if (abs(s) < 2) {
    const T x2 = 4 * s * s;
    T term = 2 * s * x2 / 6, v4 = 0;  // (2s)^{2k+1} / (2k+1)! from k = 1
    for (int k = 1; k <= 22; ++k) {
      v4 += term;
      term *= x2 / T((2 * k + 2) * (2 * k + 3));
    }
    b.v4 = v4 / 8;
  } else {
    b.v4 = (sinh(2 * s) - 2 * s) / 8;
  }
  return b;
}

}  // namespace detail

/// The two radial shapes f₀ (axisymmetric, per unit U_p) and f₁ (n = 1, per unit tilt) of the
/// clamped annulus with a rigid inclusion, in s = ln(r/a) and s̄ = ln(r/R) = s − u, u = ln(R/a)
/// (docs/equations.md §22.1): no digits lost as a/R → 1 or a/R → 0.
template <class T>
struct AnnulusShapes {
  T a = 0, R = 1;  ///< inclusion and plate radius [m]
  T u = 0;         ///< ln(R / a)
  /// Thin ring (u < 2): f₀ = 1 + c₃ψ₃(s) + c₄ψ₄(s) for s ≤ u/2 and d₃ψ₃(s̄) + d₄ψ₄(s̄) beyond,
  /// stored {c₃, c₄, d₃, d₄}; f₁ / r likewise. Otherwise (u ≥ 2), in bounded bases, axi holds
  /// {α, β, γ, κ} of f₀ = α + β s + e^{2s̄}(γ + κ s̄) and tilt {γ, e^{−2u}, 0, 0} of
  /// f₁ / r = α + β s + γ (e^{−2s} − e^{2s̄}).
  std::array<T, 4> axi{}, tilt{};

  bool thin() const { return u < 2; }

  /// f₀(r) and its r-derivative.
  std::array<T, 2> f0(T r) const {
    using std::exp;
    using std::expm1;
    T s, sb;
    coordinates(r, s, sb);
    T g, dg;  // f₀ and df₀/ds
    if (thin()) {
      const bool near = s <= -sb;
      const detail::ShapePair<T> b = detail::axi_pair(near ? s : sb);
      const T* c = axi.data() + (near ? 0 : 2);
      g = (near ? T(1) : T(0)) + c[0] * b.v3 + c[1] * b.v4;
      dg = c[0] * b.d3 + c[1] * b.d4;
    } else {
      const T e = exp(2 * sb);
      if (s <= -sb) {
        g = axi[0] + axi[1] * s + e * (axi[2] + axi[3] * sb);
      } else {  // the rim's conditions taken out: a double zero at s̄ = 0
        g = -axi[1] * sb * expm1(2 * sb) - 4 * axi[2] * detail::axi_pair(sb).d4;
      }
      dg = axi[1] * -expm1(2 * sb) + 2 * axi[3] * sb * e;
    }
    return {g, dg / r};
  }
  /// f₁(r) and its r-derivative.
  std::array<T, 2> f1(T r) const {
    using std::exp;
    using std::expm1;
    T s, sb;
    coordinates(r, s, sb);
    T g, dg;  // f₁ / r and its s-derivative; f₁′ = g + dg/ds
    if (thin()) {
      const bool near = s <= -sb;
      const detail::ShapePair<T> b = detail::tilt_pair(near ? s : sb);
      const T* c = tilt.data() + (near ? 0 : 2);
      g = (near ? T(1) : T(0)) + c[0] * b.v3 + c[1] * b.v4;
      dg = c[0] * b.d3 + c[1] * b.d4;
    } else {
      // f₁/r = α + β s + γ (e^{−2s} − e^{2s̄}) with both ends' conditions taken out, in
      // b(y) = (e^{2y} − 1 − 2y)/4: differences of like-signed terms a factor E apart
      const T gam = tilt[0], E = tilt[1];
      // E b(y) with e^{2y} E = e^{2(y − y_end)} formed first: no overflow however small a/R
      auto Eb = [&](const T& y, const T& shifted) {
        return y < 1 ? E * detail::axi_pair(y).v3 : (exp(2 * shifted) - E * (1 + 2 * y)) / 4;
      };
      if (s <= -sb) {
        g = 1 + 4 * gam * (detail::axi_pair(-s).v3 - Eb(s, sb));
      } else {
        g = -4 * gam * (detail::axi_pair(sb).v3 - Eb(-sb, -s));
      }
      dg = -2 * gam * (expm1(2 * sb) + E * expm1(-2 * sb));
    }
    return {r * g, g + dg};
  }

 private:
  // s = ln(r/a) and s̄ = ln(r/R), each through the exact difference from its own end
  void coordinates(const T& r, T& s, T& sb) const {
    s = detail::log_radius_ratio(a, r);
    sb = -detail::log_radius_ratio(r, R);
  }
};

/// Solves the two boundary-value problems (docs/equations.md §22.1). Throws ParameterError
/// unless 0 < a < R.
template <class T>
AnnulusShapes<T> annulus_shapes(T a, T R) {
  using std::exp;
  using std::sinh;
  if (!(a > 0) || !(R > a) || !std::isfinite(static_cast<double>(R)))
    throw ParameterError("a_x", "plate field: need 0 < a_x < R");
  AnnulusShapes<T> s;
  s.a = a;
  s.R = R;
  const T u = detail::log_radius_ratio(a, R);
  s.u = u;
  if (s.thin()) {
    // Cramer on the far end's two conditions; the Wronskians W± of §22.1 in forms that do not
    // cancel: sinh²u − u² = (sinh u − u)(sinh u + u) and u cosh u − sinh u by series
    const std::array<T, 2> gf = detail::sinh_minus_series(u);
    const T sh = sinh(u), S = gf[0] * (sh + u);
    const T Wp = exp(2 * u) * S / 4, Wm = exp(-2 * u) * S / 4;
    const detail::ShapePair<T> ap = detail::axi_pair(u), am = detail::axi_pair(-u);
    s.axi = {-ap.d4 / Wp, ap.d3 / Wp, am.d4 / Wm, -am.d3 / Wm};
    const T Wt = sh * gf[1] / 4;
    const detail::ShapePair<T> tp = detail::tilt_pair(u), tm = detail::tilt_pair(-u);
    s.tilt = {-tp.d4 / Wt, tp.d3 / Wt, tm.d4 / Wt, -tm.d3 / Wt};
    return s;
  }
  // u ≥ 2: every basis function is bounded by max(1, u); the inclusion's two conditions give α
  // and β, the rim's then γ and κ, in closed forms that add terms of one sign
  const T E = exp(-2 * u), det = (1 - E) * (1 - E) - 4 * u * u * E;
  const T ga = -(1 - E + 2 * u * E) / det;
  s.axi = {1 + E * (1 + 2 * u - E) / det, 4 * u * E / det, ga, 2 * (1 - E) / det};
  const T gt = -1 / (2 * (u - 1 + E * (1 + u)));
  s.tilt = {gt, E, 0, 0};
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
