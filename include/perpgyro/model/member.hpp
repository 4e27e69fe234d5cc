// One uniform Euler–Bernoulli member with distributed mass: its exact dynamic stiffness in local
// axes and the number of its clamped–clamped natural frequencies below ω (docs/equations.md
// §26.1-§26.3). The node DOFs and signs are those of the static frame element
// (docs/equations.md §16.1), to which the dynamic stiffness reduces at ω = 0.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include <perpgyro/model/parameters.hpp>

namespace perpgyro {
namespace detail {
template <class T>
using Matrix12 = Eigen::Matrix<T, 12, 12>;

/// Where a member's local DOFs land in a 12×12 matrix: local DOF r at index[r], times
/// sign[r]. The identity by default; a signed permutation puts the member straight into global
/// components (element_to_global's fast case, without its pass over all 144 entries).
template <class T>
struct Placement {
  int index[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  T sign[12] = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
  void put(Matrix12<T>& k, int r, int c, T v) const {
    k(index[r], index[c]) = sign[r] * sign[c] * v;
  }
};

/// Scatters a bending block b, scaled by EI/ℓ, into both bending planes of a 12×12 element
/// matrix. b is written for x'-y' in the order (deflection, rotation) at node 1, then node 2,
/// where the rotation θz' = +v'; in x'-z' the rotation θy' = −w' turns the rotations' sign.
template <class T>
void scatter_bending(Matrix12<T>& k, const T (&b)[4][4], T EI_l,
                     const Placement<T>& at = Placement<T>{}) {
  const auto plane = [&](int d1, int r1, int d2, int r2, T sign) {
    const int idx[4] = {d1, r1, d2, r2};
    const T sg[4] = {1, sign, 1, sign};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) at.put(k, idx[i], idx[j], EI_l * b[i][j] * sg[i] * sg[j]);
  };
  plane(1, 5, 7, 11, T(1));   // v', θz'
  plane(2, 4, 8, 10, T(-1));  // w', θy' = −w'
}
}  // namespace detail

/// A uniform member: stiffnesses, mass per length ρA (axial and bending) and torsional inertia
/// per length ρJ, length. Zero masses give the massless (static) member.
template <class T>
struct Member {
  Section<T> section;
  T rhoA = 0;  ///< [kg/m]
  T rhoJ = 0;  ///< [kg m]
  T length = 1;
};

/// A solid circular member of radius a, moduli E, G, density ρ.
template <class T>
Member<T> circular_member(T radius, T E, T G, T rho, T length) {
  const T pi = T(3.14159265358979323846264338327950288L);
  const T a2 = radius * radius;
  return {circular_section(radius, E, G), rho * pi * a2, rho * pi * a2 * a2 / 2, length};
}

namespace detail {

/// ⌊x⌋ for 0 ≤ x (not NaN), capped at 2^20, for counting. In long double through double: x87's own
/// conversion to an integer switches the rounding mode twice, which cost the count of the
/// beams with mass more than its arithmetic. Through double the result may be one too large
/// (x just below an integer rounds up to it), so callers check it against what it counts.
template <class T>
int whole_part(T x) {
  if (!(x < T(1 << 20))) return 1 << 20;
  if constexpr (std::is_same_v<T, long double>) return static_cast<int>(static_cast<double>(x));
  return static_cast<int>(x);  // truncation: x ≥ 0
}

/// sin x and cos x. In long double, reduced by π/2 in three parts (Cody–Waite) below 2^30:
/// the library's long double sin and cos reduce every argument above π/4 by the general
/// multi-word route, which costs the count of the beams with mass about four times the
/// functions themselves. Within 1e-19 of the library's values there.
template <class T>
void sin_cos(T x, T& s, T& c) {
  using std::abs;
  using std::cos;
  using std::sin;
  if constexpr (std::is_same_v<T, long double>) {
    if (abs(x) < 0x1p30L) {
      constexpr long double P1 = 0x6487ED51p-30L, P2 = 0x85A308D3p-65L,
                            P3 = 0x98cc51701b839a25p-132L;  // π/2 = P1 + P2 + P3
      constexpr long double two_over_pi = 0.636619772367581343075535053490057448L;
      // round to nearest by a cast through double (nearbyint is a library call here, x87's
      // own cast switches the rounding mode twice); any integer next to x 2/π reduces x to
      // within a hair of [−π/4, π/4], where sin and cos are as accurate
      const long double n = static_cast<long double>(static_cast<long long>(
          static_cast<double>(x * two_over_pi + (x < 0 ? -0.5L : 0.5L))));
      const long double r = ((x - n * P1) - n * P2) - n * P3;
      const long double sr = sin(r), cr = cos(r);
      switch (static_cast<long long>(n) & 3) {
        case 0: s = sr, c = cr; return;
        case 1: s = cr, c = -sr; return;
        case 2: s = -sr, c = -cr; return;
        default: s = -cr, c = sr; return;
      }
    }
  }
  s = sin(x);
  c = cos(x);
}

/// The six dimensionless bending coefficients of docs/equations.md §26.2 at λ = βℓ: at λ = 0
/// they are the static 12, 6, 12, 6, 4, 2.
template <class T>
struct BendingCoefficients {
  T a, b, c, d, e, q;
};

/// The power series of bending_coefficients for λ < 1, in t = λ⁴, as polynomial
/// coefficients (f, ss, g, sp, cm, sm and δ, each reduced by its leading power): term j over
/// t^j.
template <class T>
struct BendingSeries {
  static constexpr int terms = 12;
  T c[7][terms] = {};
  constexpr BendingSeries() {
    T fact = 1, sj = 1;  // (4j)!, (−4)^j
    for (int j = 0; j < terms; ++j) {
      const T f1 = fact * (4 * j + 1), f2 = f1 * (4 * j + 2), f3 = f2 * (4 * j + 3);
      const T f4 = f3 * (4 * j + 4);
      c[0][j] = 2 * sj / f1;
      c[1][j] = 2 * sj / f2;
      c[2][j] = 4 * sj / f3;
      c[3][j] = 2 / f1;
      c[4][j] = 2 / f2;
      c[5][j] = 2 / f3;
      c[6][j] = 4 * sj / f4;  // −(−4)^{j+1} / (4j+4)!
      sj *= -4;
      fact = f4;
    }
  }
};

/// The series' coefficients, formed once per type: at compile time for the built-in floating
/// types, at first use for the multiprecision and dual ones.
template <class T>
const BendingSeries<T>& bending_series() {
  if constexpr (std::is_floating_point_v<T>) {
    static constexpr BendingSeries<T> series{};
    return series;
  } else {
    static const BendingSeries<T> series{};
    return series;
  }
}

/// `delta`, when given, receives sech λ − cos λ for λ ≥ 1 (the sign bending_count reads).
template <class T>
BendingCoefficients<T> bending_coefficients(T lambda, T* delta_out = nullptr) {
  using std::cos;
  using std::exp;
  using std::sin;
  if (lambda < 1) {
    // Power series reduced by their leading powers: no 0/0 and no cancellation for small λ;
    // by Horner's rule, with no division but the last ones.
    const BendingSeries<T>& series = bending_series<T>();
    const T t = lambda * lambda * lambda * lambda;
    T v[7];
    for (int i = 0; i < 7; ++i) v[i] = series.c[i][BendingSeries<T>::terms - 1];
    for (int j = BendingSeries<T>::terms - 2; j >= 0; --j)
      for (int i = 0; i < 7; ++i) v[i] = v[i] * t + series.c[i][j];
    const T delta = v[6];
    return {v[0] / delta, v[1] / delta, v[3] / delta, v[4] / delta, v[2] / delta, v[5] / delta};
  }
  // Everything divided by cosh λ, formed from e^{−λ}: no overflow at large λ.
  const T e = exp(-lambda), e2 = e * e;
  const T sech = 2 * e / (1 + e2), th = (1 - e2) / (1 + e2);
  T s, c;
  sin_cos(lambda, s, c);
  const T delta = sech - c;
  if (delta_out) *delta_out = delta;
  const T l2 = lambda * lambda, l3 = l2 * lambda;
  return {l3 * (s + c * th) / delta, l2 * s * th / delta,      l3 * (th + s * sech) / delta,
          l2 * (1 - c * sech) / delta, lambda * (s - c * th) / delta,
          lambda * (th - s * sech) / delta};
}

/// x cot x and x / sin x (both 1 at x = 0): the axial and torsional coefficients.
template <class T>
void rod_coefficients(T x, T& diagonal, T& off) {
  using std::cos;
  using std::sin;
  if (x == 0) {
    diagonal = off = 1;
    return;
  }
  T s, c;
  sin_cos(x, s, c);
  diagonal = x * c / s;
  off = x / s;
}

/// λ = βℓ, β⁴ = ρA ω² / EI.
template <class T>
T bending_lambda(const Member<T>& m, T omega) {
  using std::sqrt;
  return m.length * sqrt(sqrt(m.rhoA / m.section.EI) * omega);
}

/// n with nπ < x: a rod's clamped–clamped frequencies below x = ωℓ/c (§26.3).
template <class T>
int rod_count(T x) {
  if (!(x > 0)) return 0;  // a massless member has no interior frequency
  const T pi = T(3.14159265358979323846264338327950288L);
  int q = whole_part(x / pi);
  if (q < (1 << 20) && T(q) * pi >= x) --q;  // x/π rounded up to q, or exactly q
  return q;
}

/// Both bending planes' clamped–clamped frequencies below λ, given δ = sech λ − cos λ (§26.3):
/// λ_q lies in (qπ, (q+1)π), where cos λ − sech λ starts with the sign (−1)^q; it has passed
/// λ_q once that sign has flipped.
template <class T>
int bending_count(T lambda, T delta) {
  const T pi = T(3.14159265358979323846264338327950288L);
  if (!(lambda >= 0)) return 0;
  int qi = whole_part(lambda / pi);
  if (qi < (1 << 20) && T(qi) * pi > lambda) --qi;  // λ/π rounded up to qi
  if (qi < 1) return 0;
  const int passed = (qi % 2 == 0 ? -delta : delta) < 0 ? 1 : 0;
  return 2 * (qi - 1 + passed);
}

}  // namespace detail

/// Exact dynamic stiffness (end forces per end displacement at frequency ω) in local axes,
/// node DOFs [u', v', w', θx', θy', θz'] at each end, docs/equations.md §26.1, §26.2. Symmetric
/// and real; infinite entries at the clamped–clamped frequencies (poles of the member).
/// `clamped`, when given, receives member_clamped_count(m, ω, twist) from the same functions;
/// `at` places the entries (detail::Placement).
template <class T>
detail::Matrix12<T> member_dynamic_stiffness(const Member<T>& m, T omega, int* clamped = nullptr,
                                             bool twist = true,
                                             const detail::Placement<T>& at = {}) {
  using std::sqrt;
  const T l = m.length;
  detail::Matrix12<T> k = detail::Matrix12<T>::Zero();
  int count = 0;
  const auto rod = [&](int i, T stiffness, T inertia, bool counted) {
    T diag, off;
    const T x = omega * l * sqrt(inertia / stiffness);
    detail::rod_coefficients(x, diag, off);
    at.put(k, i, i, stiffness / l * diag);
    at.put(k, i + 6, i + 6, stiffness / l * diag);
    at.put(k, i, i + 6, -stiffness / l * off);
    at.put(k, i + 6, i, -stiffness / l * off);
    if constexpr (std::numeric_limits<T>::is_specialized)  // not for the derivatives' duals
      if (clamped && counted && omega > 0) count += detail::rod_count(x);
  };
  rod(0, m.section.EA, m.rhoA, true);
  rod(3, m.section.GJ, m.rhoJ, twist);
  const T lambda = detail::bending_lambda(m, omega);
  T delta = 0;
  const detail::BendingCoefficients<T> c = detail::bending_coefficients(lambda, &delta);
  if constexpr (std::numeric_limits<T>::is_specialized)
    if (clamped)
      *clamped = count + (omega > 0 && lambda >= 1 ? detail::bending_count(lambda, delta) : 0);
  const T EI_l = m.section.EI / l;
  // (deflection 1, rotation 1, deflection 2, rotation 2) with the rotation +v' (§16.1's order)
  const T b[4][4] = {{c.a / (l * l), c.b / l, -c.c / (l * l), c.d / l},
                     {c.b / l, c.e, -c.d / l, c.q},
                     {-c.c / (l * l), -c.d / l, c.a / (l * l), -c.b / l},
                     {c.d / l, c.q, -c.b / l, c.e}};
  detail::scatter_bending(k, b, EI_l, at);
  return k;
}

/// λ_n, the n-th root (n ≥ 1) of cos λ cosh λ = 1, by Newton on cos λ − sech λ from (n + ½)π
/// (docs/equations.md §26.3); λ_1 = 4.73004…
template <class T>
T clamped_bending_root(int n) {
  using std::cos;
  using std::exp;
  using std::sin;
  const T pi = T(3.14159265358979323846264338327950288L);
  T x = (n + T(0.5)) * pi;
  for (int it = 0; it < 20; ++it) {
    const T e = exp(-x), sech = 2 * e / (1 + e * e), th = (1 - e * e) / (1 + e * e);
    const T step = (cos(x) - sech) / (-sin(x) + sech * th);
    x -= step;
    if (!(std::abs(step) > 4 * std::numeric_limits<T>::epsilon() * x)) break;
  }
  return x;
}

/// Number of clamped–clamped natural frequencies of the member strictly below ω (axial,
/// torsion unless `twist` is false, bending in both planes), docs/equations.md §26.3: J₀ of
/// the member.
template <class T>
int member_clamped_count(const Member<T>& m, T omega, bool twist = true) {
  using std::exp;
  using std::sqrt;
  if (!(omega > 0)) return 0;
  const T l = m.length;
  int n = detail::rod_count(omega * l * sqrt(m.rhoA / m.section.EA)) +
          (twist ? detail::rod_count(omega * l * sqrt(m.rhoJ / m.section.GJ)) : 0);
  const T lambda = detail::bending_lambda(m, omega);
  if (lambda >= 1) {
    const T e = exp(-lambda);
    T s, c;
    detail::sin_cos(lambda, s, c);
    n += detail::bending_count(lambda, 2 * e / (1 + e * e) - c);
  }
  return n;
}

}  // namespace perpgyro
