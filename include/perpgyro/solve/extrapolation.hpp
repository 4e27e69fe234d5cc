// Lagrange extrapolation weights for a sweep's continuation (docs/equations.md §12.5, §26.6):
// the guesses for the next Ω point from the roots at the last few points.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace perpgyro::detail {

// (−1)^i C(m, i + 1) for m ≤ D: the weights of one uniform step ahead
template <std::size_t D>
struct UniformWeights {
  std::array<std::array<double, D>, D + 1> w{};
  constexpr UniformWeights() {
    for (std::size_t m = 1; m <= D; ++m) {
      double c = double(m);  // C(m, 1)
      for (std::size_t i = 0; i < m; ++i) {
        w[m][i] = i % 2 == 0 ? c : -c;
        c = c * double(m - i - 1) / double(i + 2);  // C(m, i + 2), an integer: exact
      }
    }
  }
};

/// Weights w (Σ_i w_i y_i is the polynomial through (g_i, y_i), i < m ≤ D, at x), for points g
/// newest first; false when two g_i coincide. On a uniform grid continued by one step
/// (x − g_0 = g_i − g_{i+1} for every i, to a few roundings of the g) they are
/// (−1)^i C(m, i + 1), from a table; otherwise w_i = Π_{j≠i} (x − g_j)/(g_i − g_j), one
/// division each.
template <class T, std::size_t D>
bool lagrange_weights(const std::array<T, D>& g, int m, T x, std::array<T, D>& w) {
  static constexpr UniformWeights<D> uniform_weights{};
  using std::abs;
  if (m < 1) return true;
  const auto n = static_cast<std::size_t>(m);
  const T h = x - g[0];
  // uniform to the rounding of the grid's own values (Ω_i = Ω_0 + i h, each rounded): the
  // table's weights then move a guess by at most 255 such roundings times the branch's slope
  const T slack = 4 * std::numeric_limits<T>::epsilon() * (abs(x) + abs(g[n - 1]));
  bool uniform = h != 0;
  for (std::size_t i = 0; i + 1 < n && uniform; ++i) uniform = abs(g[i] - g[i + 1] - h) <= slack;
  if (uniform) {
    for (std::size_t i = 0; i < n; ++i) w[i] = T(uniform_weights.w[n][i]);
    return true;
  }
  for (std::size_t i = 0; i < n; ++i) {
    T num = 1, den = 1;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) {
        num *= x - g[j];
        den *= g[i] - g[j];
      }
    if (den == 0) return false;
    w[i] = num / den;
  }
  return true;
}

}  // namespace perpgyro::detail
