// A forward-mode dual number x + x' ε (ε² = 0), so that the templated assembly of the tip
// flexibility (q_matrix.hpp, angle.hpp, junction.hpp, base.hpp, parallel.hpp) yields its exact
// derivative with respect to one parameter alongside its value. Internal to the sensitivities.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace perpgyro {
namespace detail {

template <class W>
struct Dual {
  W v = 0;  ///< value
  W d = 0;  ///< derivative

  Dual() = default;
  Dual(W value, W derivative) : v(value), d(derivative) {}
  template <class A, class = std::enable_if_t<std::is_arithmetic_v<A>>>
  Dual(A value) : v(W(value)) {}  // NOLINT: constants enter the arithmetic implicitly

  Dual operator-() const { return {-v, -d}; }
  Dual& operator+=(const Dual& o) { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) {
    d = (d * o.v - v * o.d) / (o.v * o.v);
    v /= o.v;
    return *this;
  }
  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator*(Dual a, const Dual& b) { return a *= b; }
  friend Dual operator/(Dual a, const Dual& b) { return a /= b; }
  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator!=(const Dual& a, const Dual& b) { return a.v != b.v; }

  friend Dual abs(const Dual& a) { return a.v < 0 ? -a : a; }
  friend Dual sqrt(const Dual& a) {
    using std::sqrt;
    const W r = sqrt(a.v);
    return {r, a.d / (2 * r)};
  }
  friend Dual log(const Dual& a) {
    using std::log;
    return {log(a.v), a.d / a.v};
  }
  friend Dual log1p(const Dual& a) {
    using std::log1p;
    return {log1p(a.v), a.d / (1 + a.v)};
  }
  friend Dual exp(const Dual& a) {
    using std::exp;
    const W e = exp(a.v);
    return {e, a.d * e};
  }
  friend Dual expm1(const Dual& a) {
    using std::exp;
    using std::expm1;
    return {expm1(a.v), a.d * exp(a.v)};
  }
  friend Dual sinh(const Dual& a) {
    using std::cosh;
    using std::sinh;
    return {sinh(a.v), a.d * cosh(a.v)};
  }
  friend Dual cosh(const Dual& a) {
    using std::cosh;
    using std::sinh;
    return {cosh(a.v), a.d * sinh(a.v)};
  }
  friend Dual tanh(const Dual& a) {
    using std::tanh;
    const W t = tanh(a.v);
    return {t, a.d * (1 - t * t)};
  }
  friend Dual sin(const Dual& a) {
    using std::cos;
    using std::sin;
    return {sin(a.v), a.d * cos(a.v)};
  }
  friend Dual cos(const Dual& a) {
    using std::cos;
    using std::sin;
    return {cos(a.v), -a.d * sin(a.v)};
  }
  friend bool isfinite(const Dual& a) {
    using std::isfinite;
    return isfinite(a.v) && isfinite(a.d);
  }
  explicit operator double() const { return static_cast<double>(v); }
};

}  // namespace detail
}  // namespace perpgyro

namespace Eigen {
template <class W>
struct NumTraits<perpgyro::detail::Dual<W>> : GenericNumTraits<perpgyro::detail::Dual<W>> {
  using D = perpgyro::detail::Dual<W>;
  using Real = D;
  using NonInteger = D;
  using Nested = D;
  using Literal = D;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 3
  };
  static D epsilon() { return D(std::numeric_limits<W>::epsilon()); }
  static D dummy_precision() { return D(NumTraits<W>::dummy_precision()); }
  static D highest() { return D(std::numeric_limits<W>::max()); }
  static D lowest() { return D(std::numeric_limits<W>::lowest()); }
  static int digits10() { return std::numeric_limits<W>::digits10; }
};
}  // namespace Eigen
