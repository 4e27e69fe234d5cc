// The base of the X-beam: the springs with which each base kind resists the axial
// translation U_p and the two tilts (MODEL.md §3; paper eqs. 2.13-2.15 and B5, B6, B8).
#pragma once

#include <cmath>
#include <limits>

#include "parameters.hpp"

namespace perpgyro {

/// Springs at the X-beam's base. The lateral translations and the twist are always held.
template <class T>
struct BaseSprings {
  bool clamped = true;  ///< true: U_p and both tilts held (the springs below are infinite)
  T k_axial = std::numeric_limits<T>::infinity();  ///< on U_p [N/m]
  T k_tilt = std::numeric_limits<T>::infinity();   ///< on each tilt [N m/rad]
};

/// The base springs for `p.base`. Expects validated parameters.
template <class T>
BaseSprings<T> base_springs(const Parameters<T>& p) {
  using std::log;
  BaseSprings<T> s;
  if (!is_plate(p.base)) return s;
  const T pi = T(3.14159265358979323846264338327950288L);
  const T D = p.plate_rigidity();
  const T eps = p.a_x / p.R;
  const T ln_eps = log(eps);
  s.clamped = false;
  if (p.base == BaseKind::log_plate) {
    s.k_axial = 16 * pi * D / (p.R * p.R);
    s.k_tilt = -4 * pi * D / ln_eps;
  } else {
    const T e2 = eps * eps;
    const T gamma = 1 - e2 + (1 + e2) * ln_eps;  // < 0 for 0 < eps < 1
    const T eta = (1 - e2) * (1 - e2) - 4 * e2 * ln_eps * ln_eps;
    s.k_axial = 16 * pi * D * (1 - e2) / (p.R * p.R * eta);
    s.k_tilt = -4 * pi * D * (1 + e2) / gamma;
  }
  return s;
}

}  // namespace perpgyro
