// The base of the X-beam: the springs with which each base kind resists the axial
// translation U_p and the two tilts (docs/equations.md §4-§6; paper eqs. 2.13-2.15 and B5, B6, B8;
// the square and rectangular plates through plate_stiffness.hpp).
#pragma once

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
      const PlateStiffness<T> k =
          rectangular_plate_stiffness(p.plate_side_y(), p.plate_side_z(), p.a_x, D);
      s.k_axial = k.k_axial;
      s.k_tilt_y = k.k_tilt_y;
      s.k_tilt_z = k.k_tilt_z;
      s.error_axial = k.error_axial;
      s.error_tilt_y = k.error_tilt_y;
      s.error_tilt_z = k.error_tilt_z;
      s.status = k.status;
      return s;
    }
  }
  const T eps = p.a_x / p.R;
  const T ln_eps = log(eps);
  if (p.base == BaseKind::log_plate) {
    s.k_axial = 16 * pi * D / (p.R * p.R);
    s.k_tilt_y = s.k_tilt_z = -4 * pi * D / ln_eps;
  } else {
    const T e2 = eps * eps;
    const T gamma = 1 - e2 + (1 + e2) * ln_eps;  // < 0 for 0 < eps < 1
    const T eta = (1 - e2) * (1 - e2) - 4 * e2 * ln_eps * ln_eps;
    s.k_axial = 16 * pi * D * (1 - e2) / (p.R * p.R * eta);
    s.k_tilt_y = s.k_tilt_z = -4 * pi * D * (1 + e2) / gamma;
  }
  return s;
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template BaseSprings<double> base_springs<double>(const Parameters<double>&);
extern template BaseSprings<long double> base_springs<long double>(const Parameters<long double>&);
#endif

}  // namespace perpgyro
