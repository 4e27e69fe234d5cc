// The base of the X-beam: the springs with which each base kind resists the axial
// translation U_p and the two tilts (docs/equations.md §4-§6; paper eqs. 2.13-2.15 and B5, B6, B8;
// the square and rectangular plates through plate_stiffness.hpp).
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include <perpgyro/model/parameters.hpp>
#include <perpgyro/plate/stiffness.hpp>
#include <perpgyro/solve/status.hpp>

namespace perpgyro {

/// Springs at the X-beam's base. The lateral translations and the twist are always held.
/// The tilt about y (φ_y, the plate's deflection ∝ z) acts in the beam's (w, θy) plane, the tilt
/// about z (φ_z, deflection ∝ y) in its (v, θz) plane (docs/equations.md §4.1, §7.2).
template <class T>
struct BaseSprings {
  bool clamped = true;  ///< true: U_p and both tilts held (the springs below are infinite)
  T k_axial = std::numeric_limits<T>::infinity();   ///< on U_p [N/m]
  T k_tilt_y = std::numeric_limits<T>::infinity();  ///< on the tilt about y [N m/rad]
  T k_tilt_z = std::numeric_limits<T>::infinity();  ///< on the tilt about z [N m/rad]
  /// Estimated absolute errors (zero for the closed forms), and the numerical solve's status.
  T error_axial = 0, error_tilt_y = 0, error_tilt_z = 0;
  Status status = Status::ok;
};

namespace detail {
template <class W, class T>
BaseSprings<W> cast_springs(const BaseSprings<T>& s) {
  BaseSprings<W> w;
  w.clamped = s.clamped;
  w.k_axial = W(s.k_axial), w.k_tilt_y = W(s.k_tilt_y), w.k_tilt_z = W(s.k_tilt_z);
  w.error_axial = W(s.error_axial), w.error_tilt_y = W(s.error_tilt_y);
  w.error_tilt_z = W(s.error_tilt_z);
  w.status = s.status;
  return w;
}
}  // namespace detail

/// The base springs of a plate solve: its three springs, their estimated errors and status.
template <class T>
BaseSprings<T> springs_from(const PlateStiffness<T>& k) {
  BaseSprings<T> s;
  s.clamped = false;
  s.k_axial = k.k_axial, s.k_tilt_y = k.k_tilt_y, s.k_tilt_z = k.k_tilt_z;
  s.error_axial = k.error_axial, s.error_tilt_y = k.error_tilt_y;
  s.error_tilt_z = k.error_tilt_z;
  s.status = k.status;
  return s;
}

/// The best status a root computed from springs `s` can carry (docs/equations.md §6.7): to
/// first order a root moves by at most the springs' largest relative error. So springs
/// estimated within 1e-8 (the plate solver's `ok`) leave the roots' statuses as they are,
/// within 1e-7 make them at best ill_conditioned (ten times the estimate within its 1e-6, as
/// a flagged estimate can fall short by a few times), and anything less (or a failed plate
/// solve) failed. The closed-form springs are exact to
/// rounding: ok.
template <class T>
Status root_status_floor(const BaseSprings<T>& s) {
  if (s.clamped) return Status::ok;
  if (s.status == Status::failed) return Status::failed;
  const auto worst_r = detail::worst_relative_error(s);
  if (!(worst_r >= 0)) return Status::failed;  // NaN: no estimate
  if (worst_r < 1e-8L) return Status::ok;
  return worst_r <= 1e-7L ? Status::ill_conditioned : Status::failed;
}

namespace detail {
/// u = ln(R / a_x) > 0 to full relative accuracy (docs/equations.md §5.4): near a_x = R through
/// the exact difference a_x − R, elsewhere through the ratio, whose logarithm is at least ln 2.
template <class T>
T log_radius_ratio(const T& a_x, const T& R) {
  using std::log;
  using std::log1p;
  return a_x > R / 2 ? -log1p((a_x - R) / R) : log(R / a_x);
}

/// g = sinh u − u and f = u cosh u − sinh u for 0 < u < 2 by their series (docs/equations.md
/// §5.4): the k-th terms are u^(2k+1)/(2k+1)! and 2k times that, all positive; 16 terms reach
/// 1e-22 of the sum at u = 2.
template <class T>
std::array<T, 2> sinh_minus_series(const T& u) {
  const T u2 = u * u;
  T term = u * u2 / 6, g = 0, f = 0;
  for (int k = 1; k <= 16; ++k) {
    g += term;
    f += 2 * k * term;
    term *= u2 / T((2 * k + 2) * (2 * k + 3));
  }
  return {g, f};
}

/// The exact circular plate's springs of docs/equations.md §5.1, in the forms of §5.4 that do not
/// cancel as u → 0 (a thin ring of plate) and do not overflow as u → ∞. pi_D = π D.
template <class T>
void circular_plate_springs(const T& pi_D, const T& R, const T& u, T& k_axial, T& k_tilt) {
  using std::cosh;
  using std::exp;
  using std::expm1;
  using std::sinh;
  using std::tanh;
  if (u < 2) {
    const std::array<T, 2> gf = sinh_minus_series(u);
    const T &g = gf[0], &f = gf[1];
    const T sh = sinh(u);
    k_axial = 8 * pi_D * exp(u) * sh / (R * R * g * (sh + u));
    k_tilt = 4 * pi_D * cosh(u) / f;
  } else {
    const T r = u / sinh(u);  // → 0 without overflow: sinh(u) = inf gives r = 0
    k_axial = 16 * pi_D / (R * R * -expm1(-2 * u) * (1 - r * r));
    k_tilt = 4 * pi_D / (u - tanh(u));
  }
}
}  // namespace detail

/// The base springs for `p.base`. Expects validated parameters. For the square and rectangular
/// plates this runs the plate solver (tens of milliseconds): compute once per geometry.
template <class T>
BaseSprings<T> base_springs(const Parameters<T>& p) {
  using std::log;
  BaseSprings<T> s;
  if (!is_plate(p.base)) return s;
  const T pi = T(3.14159265358979323846264338327950288L);
  const T D = p.plate_rigidity();
  s.clamped = false;
  if (is_polygon_plate(p.base)) {
    if constexpr (!std::is_floating_point_v<T>) {
      // the plate solver is not differentiable through (sensitivities refuse these bases)
      throw ParameterError("base", "square and rectangular plates need a floating-point scalar");
    } else {
      return springs_from(
          rectangular_plate_stiffness(p.plate_side_y(), p.plate_side_z(), p.a_x, D));
    }
  }
  const T u = detail::log_radius_ratio(p.a_x, p.R);
  if (p.base == BaseKind::log_plate) {
    s.k_axial = 16 * pi * D / (p.R * p.R);
    s.k_tilt_y = s.k_tilt_z = 4 * pi * D / u;
  } else {
    detail::circular_plate_springs(pi * D, p.R, u, s.k_axial, s.k_tilt_y);
    s.k_tilt_z = s.k_tilt_y;
  }
  return s;
}

/// The springs of `to` from `s`, the springs of `from`, when the two differ at most in the plate
/// constants that enter through D alone (thickness, Ep, nu: ParameterSpec::plate_rigidity): the
/// massless plate's springs are D times a function of its geometry (docs/equations.md §6.6), so
/// one plate solve serves every such value. Throws ParameterError when anything else differs.
template <class T>
BaseSprings<T> rescaled_springs(const BaseSprings<T>& s, const Parameters<T>& from,
                                const Parameters<T>& to) {
  bool same = from.base == to.base;
  for (const ParameterSpec<T>& row : parameter_table<T>)
    if (!row.plate_rigidity) same = same && row.value(from) == row.value(to);
  if (!same)
    throw ParameterError("base", "rescaled_springs: the parameter sets differ in more than the "
                                 "plate's thickness, Ep and nu");
  if (s.clamped) return s;
  const T r = to.plate_rigidity() / from.plate_rigidity();
  BaseSprings<T> out = s;
  out.k_axial *= r, out.k_tilt_y *= r, out.k_tilt_z *= r;
  out.error_axial *= r, out.error_tilt_y *= r, out.error_tilt_z *= r;
  return out;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template BaseSprings<double> base_springs<double>(const Parameters<double>&);
extern template BaseSprings<long double> base_springs<long double>(const Parameters<long double>&);
#endif

}  // namespace perpgyro
