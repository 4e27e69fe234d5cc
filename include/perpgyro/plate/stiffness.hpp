// The static stiffness of a massless Kirchhoff plate at a rigid circular inclusion, for plates
// that appendix B's closed forms do not cover (docs/equations.md §6): a rectangle (or square)
// clamped along its four edges, the inclusion of radius a at its centre,
// its sides parallel to y and z.
//
// Method (Trefftz, in the spirit of appendix B): around the inclusion the deflection is a Michell
// series of biharmonic functions f_n(r) cos nθ or f_n(r) sin nθ (θ from the y axis, y = r cos θ,
// z = r sin θ). For each harmonic the two inclusion conditions (w and ∂w/∂r equal the rigid
// motion at r = a) are met exactly, which leaves two free coefficients per harmonic; the clamped
// edge (w = 0, ∂w/∂n = 0) is met by weighted least squares on points along the edges. The series
// is exact away from the corners, so the fit converges fast, and the stiffness is read off one
// coefficient with no differentiation:
//  - axial (the inclusion moved by U): the load through any contour around the inclusion is
//    8πD times the coefficient of r² ln r, the only n = 0 term with a net shear;
//  - tilt (the inclusion turned by φ): the moment is 4πD times the coefficient of r ln r cos θ
//    (or sin θ), the point-couple term of the n = 1 harmonic.
// The plate's two mirror planes keep only the harmonics of one parity in each problem: the
// axial problem uses cos nθ with n even (n ≡ 0 mod 4 on a square), the tilt about z (w ∝ y)
// cos nθ with n odd, the tilt about y (w ∝ z) sin nθ with n odd; the three do not couple.
// Without edge loads on the inclusion's rim the result does not depend on ν: both boundaries
// prescribe w and its slope, and the Gaussian-curvature part of the energy is then fixed.
#pragma once

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <perpgyro/plate/least_squares.hpp>
#include <perpgyro/solve/status.hpp>

namespace perpgyro {

/// Stiffnesses of a plate at its inclusion, with estimated absolute errors.
template <class T>
struct PlateStiffness {
  T k_axial = 0;   ///< on the axial translation [N/m]
  T k_tilt_y = 0;  ///< on the tilt about y, deflection ∝ z [N m/rad]
  T k_tilt_z = 0;  ///< on the tilt about z, deflection ∝ y [N m/rad]
  T error_axial = 0, error_tilt_y = 0, error_tilt_z = 0;  ///< |fine − coarse solve|, same units
  Status status = Status::ok;  ///< estimates: ill_conditioned beyond 1e-8 relative, failed beyond 1e-3
  int max_order = 0;           ///< highest harmonic order of the (finer) solve
};

/// The discretisation: the highest harmonic order of the Michell series (0: automatic, 64 for a
/// square, more for an elongated rectangle, 64 + 16 per unit of aspect ratio above 1, raised by
/// half until the estimate is within 1e-8, up to 400). The coarser solve that gives the error
/// estimate uses three quarters of it.
struct PlateStiffnessOptions {
  int max_order = 0;
};

namespace detail {

using plate_real = long double;

/// A point on the clamped edge with its outward normal and its quadrature weight (arc length).
struct EdgePoint {
  plate_real y, z, ny, nz, weight;
};

/// Points along the part of the edge in the quadrant y ≥ 0, z ≥ 0 (the mirror planes give the
/// rest). Chebyshev spacing along each straight edge puts many points near the corners, where
/// the solution is least smooth.
inline std::vector<EdgePoint> rectangle_edge(plate_real half_y, plate_real half_z, int per_edge) {
  const plate_real pi = 3.14159265358979323846264338327950288L;
  std::vector<EdgePoint> pts;
  pts.reserve(2 * static_cast<std::size_t>(per_edge));
  for (int j = 0; j < per_edge; ++j) {
    const plate_real t = (j + plate_real(0.5)) / per_edge;
    const plate_real s = (1 - std::cos(pi * t)) / 2;
    const plate_real ds = pi / 2 * std::sin(pi * t) / per_edge;
    pts.push_back({half_y, s * half_z, 1, 0, ds * half_z});  // edge y = +A/2
    pts.push_back({s * half_y, half_z, 0, 1, ds * half_y});  // edge z = +B/2
  }
  return pts;
}

/// Points on a clamped circle of radius R (quadrant), for checking against appendix B.
inline std::vector<EdgePoint> circle_edge(plate_real R, int count) {
  const plate_real pi = 3.14159265358979323846264338327950288L;
  std::vector<EdgePoint> pts;
  for (int j = 0; j < count; ++j) {
    const plate_real t = (j + plate_real(0.5)) / count * pi / 2;
    pts.push_back({R * std::cos(t), R * std::sin(t), std::cos(t), std::sin(t), R * pi / 2 / count});
  }
  return pts;
}

/// x^n for n ≥ 0 by squaring (exact integer powers; much cheaper than pow in long double).
inline plate_real ipow(plate_real x, int n) {
  plate_real result = 1;
  while (n > 0) {
    if (n & 1) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

enum class PlateProblem { axial, tilt_about_z, tilt_about_y };

/// One inclusion problem solved by least squares. Returns the stiffness (load per unit rigid
/// motion). `step` is 4 when the outline has the square's diagonal mirrors, else 2 (axial only).
/// A template only so that the QR is instantiated where a plate is solved, not in every file
/// that includes this header.
template <class R = plate_real>
R trefftz_stiffness(const std::vector<EdgePoint>& edge, R a, R D, PlateProblem problem,
                    int max_order, int axial_step) {
  using Matrix = Eigen::Matrix<R, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<R, Eigen::Dynamic, 1>;
  const plate_real pi = 3.14159265358979323846264338327950288L;
  const bool axial = problem == PlateProblem::axial;
  const bool sine = problem == PlateProblem::tilt_about_y;
  const int first = axial ? 0 : 1;
  const int step = axial ? axial_step : 2;
  std::vector<int> orders;
  for (int n = first; n <= max_order; n += step) orders.push_back(n);
  const int cols = 2 * static_cast<int>(orders.size());
  const int rows = 2 * static_cast<int>(edge.size());
  if (rows < cols) throw ParameterError("points", "trefftz_stiffness: fewer edge points than unknowns");

  // growing terms are scaled by the farthest edge point, so every basis function is O(1) there
  plate_real Rc = 0;
  for (const EdgePoint& e : edge) Rc = std::max(Rc, std::hypot(e.y, e.z));
  const plate_real slope_scale = Rc / (max_order + 1);  // makes ∂w/∂n rows O(1) for high n

  Matrix A(rows, cols);
  Vector b(rows);
  std::vector<plate_real> cos_n(static_cast<std::size_t>(max_order) + 2),
      sin_n(static_cast<std::size_t>(max_order) + 2);
  for (std::size_t i = 0; i < edge.size(); ++i) {
    const EdgePoint& e = edge[i];
    const auto row = static_cast<Eigen::Index>(2 * i);  // its value row; row + 1: its slope
    const plate_real r = std::hypot(e.y, e.z), th = std::atan2(e.z, e.y);
    const plate_real er_n = (e.y * e.ny + e.z * e.nz) / r;   // e_r · n
    const plate_real et_n = (-e.z * e.ny + e.y * e.nz) / r;  // e_θ · n
    const plate_real wt = std::sqrt(e.weight);
    const plate_real rho = r / a, lr = std::log(rho);
    // cos nθ and sin nθ of the orders used (and 1, the rigid tilt), once per point rather than
    // twice for each of an order's two basis functions
    // by the angle-addition recurrence in steps of `step`·θ, started afresh from sin and cos
    // every 8 steps: the recurrence's rounding grows by about ε a step, and sinl and cosl
    // cost more than the rest of the row
    const plate_real s_step = std::sin(step * th), c_step = std::cos(step * th);
    for (std::size_t k = 0; k < orders.size(); ++k) {
      const int n = orders[k];
      if (k % 8 == 0) {
        sin_n[n] = std::sin(n * th), cos_n[n] = std::cos(n * th);
      } else {
        const int m = orders[k - 1];
        sin_n[n] = sin_n[m] * c_step + cos_n[m] * s_step;
        cos_n[n] = cos_n[m] * c_step - sin_n[m] * s_step;
      }
    }
    sin_n[1] = std::sin(th), cos_n[1] = std::cos(th);
    // w = f(r) T(nθ): value and normal derivative f' T e_r·n + f T'/r e_θ·n
    auto put = [&](int col, int n, plate_real f, plate_real df, plate_real* w, plate_real* dn) {
      const plate_real T = sine ? sin_n[n] : cos_n[n];
      const plate_real dT = sine ? n * cos_n[n] : -n * sin_n[n];
      *w = f * T;
      *dn = df * T * er_n + f / r * dT * et_n;
      if (col >= 0) {
        A(row, col) = wt * *w;
        A(row + 1, col) = wt * slope_scale * *dn;
      }
    };
    plate_real w0, d0, w1, d1;
    for (std::size_t k = 0; k < orders.size(); ++k) {
      const int n = orders[k];
      const int c = 2 * static_cast<int>(k);
      if (n == 0) {
        // g1 = ρ² ln ρ − (ρ² − 1)/2, g2 = ρ² − 1 − 2 ln ρ: both vanish with their slope at ρ = 1
        put(c, 0, rho * rho * lr - (rho * rho - 1) / 2, 2 * rho * lr / a, &w0, &d0);
        put(c + 1, 0, rho * rho - 1 - 2 * lr, (2 * rho - 2 / rho) / a, &w0, &d0);
      } else if (n == 1) {
        // h1 = ρ ln ρ − (ρ − 1/ρ)/2, h2 = ρ³ − 2ρ + 1/ρ
        put(c, 1, rho * lr - (rho - 1 / rho) / 2, (lr + 1 - (1 + 1 / (rho * rho)) / 2) / a, &w0,
            &d0);
        put(c + 1, 1, rho * rho * rho - 2 * rho + 1 / rho,
            (3 * rho * rho - 2 - 1 / (rho * rho)) / a, &w0, &d0);
      } else {
        // (r/Rc)^m + A (a/r)^n + B (a/r)^(n−2), m = n or n + 2, with A and B fixed by the
        // inclusion: A = (m + n − 2) q / 2, B = −(m + n) q / 2, q = (a/Rc)^m
        const plate_real sn2 = ipow(a / r, n - 2), sn = sn2 * (a / r) * (a / r);
        for (int j = 0; j < 2; ++j) {
          const int m = n + 2 * j;
          const plate_real q = ipow(a / Rc, m);
          const plate_real Ac = (m + n - 2) * q / 2, Bc = -(m + n) * q / 2;
          const plate_real g = ipow(r / Rc, m);
          const plate_real f = g + Ac * sn + Bc * sn2;
          const plate_real df = (m * g - n * Ac * sn - (n - 2) * Bc * sn2) / r;
          put(c + j, n, f, df, &w0, &d0);
        }
      }
    }
    // the rigid motion of the inclusion continued outwards goes to the right-hand side
    if (axial) {
      w1 = 1;
      d1 = 0;
    } else {
      put(-1, 1, r, 1, &w1, &d1);
    }
    b(row) = -wt * w1;
    b(row + 1) = -wt * slope_scale * d1;
  }
  // column scaling, then a rank-revealing QR: the basis is near-dependent at high order
  Vector scale(cols);
  for (int j = 0; j < cols; ++j) {
    const plate_real nrm = A.col(j).norm();
    scale(j) = nrm > 0 ? 1 / nrm : 1;
    A.col(j) *= scale(j);
  }
  const Vector x = pivoted_least_squares<R>(std::move(A), b);
  // x(0) multiplies g1 (axial: r² ln r coefficient x/a²) or h1 (tilt: r ln r coefficient x/a)
  const plate_real c1 = x(0) * scale(0);
  return axial ? 8 * pi * D * std::abs(c1) / (a * a) : 4 * pi * D * std::abs(c1) / a;
}

// The status of a spring from its relative error estimate (docs/equations.md §6.5).
inline Status spring_status(plate_real value, plate_real error) {
  if (!(std::isfinite(static_cast<double>(value)) && value > 0 && error >= 0)) return Status::failed;
  const plate_real rel = error / value;
  return rel < 1e-8L ? Status::ok : rel < 1e-3L ? Status::ill_conditioned : Status::failed;
}

template <class T>
PlateStiffness<T> plate_stiffness_from(const std::vector<EdgePoint>& fine_edge,
                                       const std::vector<EdgePoint>& coarse_edge, T a, T D,
                                       int axial_step, int max_order) {
  const int coarse_order = std::max(4, 3 * max_order / 4);
  PlateStiffness<T> out;
  out.max_order = max_order;
  const PlateProblem problems[3] = {PlateProblem::axial, PlateProblem::tilt_about_y,
                                    PlateProblem::tilt_about_z};
  T* value[3] = {&out.k_axial, &out.k_tilt_y, &out.k_tilt_z};
  T* error[3] = {&out.error_axial, &out.error_tilt_y, &out.error_tilt_z};
  // an outline with the diagonal mirrors (axial_step 4: a square, a circle) turns the tilt
  // about y into the tilt about z: one problem, solved once
  const bool mirrored = axial_step == 4;
  const int count = mirrored ? 2 : 3;
  // the fine and the coarse solve of each problem: independent least-squares problems, solved
  // side by side where OpenMP is enabled (inside a parallel region, one thread runs them all);
  // the fine ones, the larger, first: task t < count is problem t's fine solve, t ≥ count its
  // coarse one
  plate_real solved[6] = {};
  std::exception_ptr thrown[6];
#if defined(_OPENMP)
#pragma omp parallel for schedule(dynamic)
#endif
  for (int t = 0; t < 2 * count; ++t) {
    try {
      const bool fine = t < count;
      solved[t] = trefftz_stiffness<plate_real>(fine ? fine_edge : coarse_edge, a, D,
                                                problems[t % count],
                                                fine ? max_order : coarse_order, axial_step);
    } catch (...) {
      thrown[t] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : thrown)
    if (e) std::rethrow_exception(e);
  for (int i = 0; i < count; ++i) {
    const plate_real fine = solved[i], coarse = solved[count + i];
    *value[i] = T(fine);
    *error[i] = T(std::abs(fine - coarse));
    out.status = worst(out.status, spring_status(fine, std::abs(fine - coarse)));
  }
  if (mirrored) out.k_tilt_z = out.k_tilt_y, out.error_tilt_z = out.error_tilt_y;
  return out;
}

inline int edge_points_for(int max_order) { return max_order + 24; }

// `k` with each spring's estimate raised to at least its change from `other`, another order's.
template <class T>
PlateStiffness<T> widened(PlateStiffness<T> k, const PlateStiffness<T>& other) {
  T* value[3] = {&k.k_axial, &k.k_tilt_y, &k.k_tilt_z};
  T* error[3] = {&k.error_axial, &k.error_tilt_y, &k.error_tilt_z};
  const T theirs[3] = {other.k_axial, other.k_tilt_y, other.k_tilt_z};
  k.status = Status::ok;
  for (int i = 0; i < 3; ++i) {
    *error[i] = std::max(*error[i], T(std::abs(*value[i] - theirs[i])));
    k.status = worst(k.status, spring_status(*value[i], *error[i]));
  }
  return k;
}

// The largest estimated relative error of the three springs of `k`, a PlateStiffness or the
// base's springs built from one (NaN when one is not positive).
template <class Springs>
plate_real worst_relative_error(const Springs& k) {
  const plate_real r[] = {plate_real(k.error_axial) / plate_real(k.k_axial),
                          plate_real(k.error_tilt_y) / plate_real(k.k_tilt_y),
                          plate_real(k.error_tilt_z) / plate_real(k.k_tilt_z)};
  plate_real w = 0;
  for (const plate_real x : r) {
    if (!(x >= 0) || !(k.k_axial > 0)) return std::numeric_limits<plate_real>::quiet_NaN();
    w = std::max(w, x);
  }
  return w;
}

}  // namespace detail

/// Stiffnesses at a rigid inclusion of radius `a` [m] at the centre of a massless plate of
/// flexural rigidity `D` [Pa m³], clamped along a rectangle of sides `side_y` × `side_z` [m]
/// (parallel to y and z). Needs 2a < min(side_y, side_z) (ParameterError otherwise).
/// Costs a few least-squares solves in long double: compute it once per geometry.
template <class T>
PlateStiffness<T> rectangular_plate_stiffness(T side_y, T side_z, T a, T D,
                                              PlateStiffnessOptions options = {}) {
  using detail::plate_real;
  if (!(a > 0) || !(D > 0) || !std::isfinite(static_cast<double>(D)))
    throw ParameterError("a", "rectangular_plate_stiffness: a and D must be finite and > 0");
  if (!(2 * a < std::min(side_y, side_z)) || !std::isfinite(static_cast<double>(side_y)) ||
      !std::isfinite(static_cast<double>(side_z)))
    throw ParameterError("a", 
        "rectangular_plate_stiffness: the inclusion must fit, 2a < min(side_y, side_z)");
  if (options.max_order != 0 && (options.max_order < 8 || options.max_order > 400))
    throw ParameterError("max_order", "rectangular_plate_stiffness: max_order must be 0 or in [8, 400]");
  const plate_real hy = plate_real(side_y) / 2, hz = plate_real(side_z) / 2;
  const plate_real aspect = std::max(hy, hz) / std::min(hy, hz);
  int order = options.max_order != 0
                  ? options.max_order
                  : std::min(400, 64 + 16 * static_cast<int>(std::ceil(aspect - 1 - 1e-9L)));
  const int step = side_y == side_z ? 4 : 2;
  // The automatic order rises by half while the estimate exceeds 1e-8 and each rise cuts it
  // tenfold: near the edge the series converges slowly, but it does converge on squares. A
  // result still flagged takes the larger of its estimate and its change from the other order
  // tried, since there the solves stall in rounding (docs/equations.md §6.5).
  PlateStiffness<T> previous;
  for (plate_real before = std::numeric_limits<plate_real>::infinity();;) {
    const int coarse = std::max(4, 3 * order / 4);
    const PlateStiffness<T> k = detail::plate_stiffness_from<T>(
        detail::rectangle_edge(hy, hz, detail::edge_points_for(order)),
        detail::rectangle_edge(hy, hz, detail::edge_points_for(coarse)), a, D, step, order);
    if (options.max_order != 0 || k.status == Status::ok) return k;
    const plate_real now = detail::worst_relative_error(k);
    const bool first = std::isinf(before);
    if (!first && !(now * 10 <= before))  // no longer converging: the better of the two
      return before < now ? detail::widened(previous, k) : detail::widened(k, previous);
    if (order >= 400 || !std::isfinite(static_cast<double>(now)))
      return first ? k : detail::widened(k, previous);
    previous = k, before = now;
    order = std::min(400, order * 3 / 2);
  }
}

/// The same solver on a plate clamped along a circle of radius `R` (appendix B's case, where
/// B5 and B8 give the exact answer): the check of the method.
template <class T>
PlateStiffness<T> circular_plate_stiffness_trefftz(T R, T a, T D,
                                                   PlateStiffnessOptions options = {}) {
  if (!(a > 0) || !(a < R) || !(D > 0))
    throw ParameterError("a", "circular_plate_stiffness_trefftz: needs 0 < a < R and D > 0");
  const int order = options.max_order != 0 ? options.max_order : 64;
  const int coarse = std::max(4, 3 * order / 4);
  return detail::plate_stiffness_from<T>(
      detail::circle_edge(R, detail::edge_points_for(order)),
      detail::circle_edge(R, detail::edge_points_for(coarse)), a, D, 4, order);
}

}  // namespace perpgyro
