// The characteristic function f(s) = Π_i (1 − s/λ_i) − cΩ² s Π_j (1 − s/μ_j) at one gyricity,
// its derivative, its rounding bound and the inertia count (docs/equations.md §12.2–§12.4).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <perpgyro/solve/spectral_data.hpp>

namespace perpgyro {

/// The characteristic function f(s) at one gyricity, its derivative and the inertia count.
template <class T, int N>
class CharacteristicFunction {
 public:
  /// 1/λ and 1/μ of the reduced sets: Ω-independent, so a solver computes them once.
  struct Inverses {
    std::array<T, N> lambda{}, mu{};
    explicit Inverses(const SpectralData<T, N>& d) {
      for (int i = 0; i < N - d.decoupled; ++i) lambda[i] = 1 / d.lambda_r[i];
      for (int j = 0; j < N - 2 - d.decoupled; ++j) mu[j] = 1 / d.mu_r[j];
      for (int j = 1; j < N - 2 - d.decoupled; ++j) poles_ascending &= d.mu_r[j - 1] <= d.mu_r[j];
      for (int j = 1; j < N - 1 - d.decoupled; ++j) poles_ascending &= d.nu_r[j - 1] <= d.nu_r[j];
    }
    bool poles_ascending = true;  ///< μ and ν in order (count_moving merges them with points)
  };

  CharacteristicFunction(const SpectralData<T, N>& d, T gyricity)
      : CharacteristicFunction(d, gyricity, Inverses(d)) {}

  // f keeps a reference to the data: a temporary would dangle.
  CharacteristicFunction(SpectralData<T, N>&&, T) = delete;
  CharacteristicFunction(SpectralData<T, N>&&, T, const Inverses&) = delete;

  /// The same with the inverses of `d` computed beforehand.
  CharacteristicFunction(const SpectralData<T, N>& d, T gyricity, const Inverses& inv)
      : d_(d), c2_(d.c * gyricity * gyricity), nl_(N - d.decoupled), nm_(N - 2 - d.decoupled),
        nn_(N - 1 - d.decoupled), inv_lambda_(inv.lambda), inv_mu_(inv.mu),
        poles_ascending_(inv.poles_ascending) {}

  /// Degree of f in s: the branches that move with Ω.
  int degree() const { return nl_; }

  struct Value {
    T f;      ///< f(s)
    T df;     ///< f'(s)
    /// A first-order bound of the rounding error of f, in units of ε: the size of the terms
    /// that cancel, |Π(1 − s/λ)| + |cΩ² s Π(1 − s/μ)|, and the error carried through the
    /// products, which dominates next to a λ or μ (there the factor 1 − s/λ keeps an absolute
    /// error ε while its value is far smaller).
    T scale;
  };

  Value operator()(T s) const {
    std::array<Value, 1> v;
    values(std::array<T, 1>{s}, v);
    return v[0];
  }

  /// f(s) alone.
  T value(T s) const {
    const std::array<T, 1> x{s};
    std::array<T, 1> p, q, unused;
    chain<0>(inv_lambda_, nl_, x, false, p, unused, unused);
    chain<0>(inv_mu_, nm_, x, true, q, unused, unused);
    return p[0] - c2_ * q[0];
  }

  struct Value2 {
    T f, df, d2f, scale;
  };

  /// f, f′ and f″ (for Laguerre's method), by the product rule over the linear factors.
  Value2 with_curvature(T s) const {
    std::array<Value2, 1> v;
    with_curvature(std::array<T, 1>{s}, v);
    return v[0];
  }

  /// f, f′ and f″ at M points at once: the M product chains are independent, so evaluating
  /// them side by side hides the latency of each (the continuation path's Halley steps).
  template <std::size_t M>
  void with_curvature(const std::array<T, M>& s, std::array<Value2, M>& out) const {
    std::array<T, M> p, dp, d2p, q, dq, d2q;
    chain<2>(inv_lambda_, nl_, s, false, p, dp, d2p);
    chain<2>(inv_mu_, nm_, s, true, q, dq, d2q);
    for (std::size_t k = 0; k < M; ++k)
      out[k] = {p[k] - c2_ * q[k], dp[k] - c2_ * dq[k], d2p[k] - c2_ * d2q[k],
                std::abs(p[k]) + std::abs(c2_ * q[k])};
  }

  /// f and f′ at M points at once, with the bound of f's rounding error.
  template <std::size_t M>
  void values(const std::array<T, M>& s, std::array<Value, M>& out) const {
    std::array<T, M> p, dp, ep, q, dq, eq, unused;
    chain<1, true>(inv_lambda_, nl_, s, false, p, dp, unused, &ep);
    chain<1, true>(inv_mu_, nm_, s, true, q, dq, unused, &eq);
    for (std::size_t k = 0; k < M; ++k) {
      const T f = p[k] - c2_ * q[k];
      // in units of ε/2: the chains', then c2 = c·Ω·Ω, the product c2·q and the difference
      const T bound = ep[k] + std::abs(c2_) * eq[k] + 3 * std::abs(c2_ * q[k]) + std::abs(f);
      out[k] = {f, dp[k] - c2_ * dq[k], bound / 2};
    }
  }

  /// count_moving at M points at once (the certificate of a set of roots).
  template <std::size_t M>
  void count_moving(std::array<T, M> s, std::array<int, M>& out) const {
    std::array<int, M> n_mu, n_nu;
    std::array<T, M> p, q, unused;
    bool ascending = true;
    for (std::size_t k = 1; k < M; ++k) ascending &= s[k - 1] <= s[k];
    if (ascending && poles_ascending_) {
      // one merge of the ascending points with the ascending poles; a point on a pole (rare)
      // is moved off it and counted again by poles_below
      int jm = 0, jn = 0;
      for (std::size_t k = 0; k < M; ++k) {
        while (jm < nm_ && d_.mu_r[jm] < s[k]) ++jm;
        while (jn < nn_ && d_.nu_r[jn] < s[k]) ++jn;
        n_mu[k] = jm, n_nu[k] = jn;
        if ((jm < nm_ && d_.mu_r[jm] == s[k]) || (jn < nn_ && d_.nu_r[jn] == s[k]))
          poles_below(s[k], n_mu[k], n_nu[k]);
      }
    } else {
      for (std::size_t k = 0; k < M; ++k) poles_below(s[k], n_mu[k], n_nu[k]);
    }
    chain<0>(inv_lambda_, nl_, s, false, p, unused, unused);
    chain<0>(inv_mu_, nm_, s, true, q, unused, unused);
    for (std::size_t k = 0; k < M; ++k) out[k] = count_from(n_mu[k], n_nu[k], p[k] - c2_ * q[k]);
  }

  /// A starting point for the lowest root: f ≈ (1 − s/λ_0) − cΩ² s near s = 0.
  T lowest_guess() const { return 1 / (inv_lambda_[0] + c2_); }
  /// Estimates of all the roots at once, into x[0 .. degree), for a cold start: root k lies
  /// between λ_k and μ_{k−1} (0 and λ_0 for the lowest, above λ_{n−1} for the highest). With
  /// every factor of f but (1 − s/λ_k) and (1 − s/μ_{k−1}) frozen (the gyroscopic term's s for
  /// the lowest and the highest, which lack the latter), f is linear in s; the factors are
  /// frozen at the bracket's end, then `passes` − 1 times at the last estimate. The roots'
  /// products are formed side by side (docs/equations.md §12.5).
  void guesses(std::array<T, N>& x, int passes) const {
    const int n = nl_;
    std::array<T, N> lo{}, hi{};
    for (int k = 0; k < N; ++k) {
      if (k >= n) {
        x[k] = 1, lo[k] = hi[k] = 0;  // unused lanes
      } else if (k == n - 1) {
        x[k] = lo[k] = d_.lambda_r[k], hi[k] = std::numeric_limits<T>::infinity();
      } else if (k == 0) {
        x[k] = lo[k] = 0, hi[k] = d_.lambda_r[0];
      } else {
        lo[k] = std::min(d_.lambda_r[k], d_.mu_r[k - 1]);
        hi[k] = std::max(d_.lambda_r[k], d_.mu_r[k - 1]);
        x[k] = lo[k];
      }
    }
    for (int pass = 0; pass < passes; ++pass) {
      std::array<T, N> A, B;
      for (int k = 0; k < N; ++k) {
        A[k] = 1;
        B[k] = k > 0 && k < n - 1 ? c2_ * x[k] : c2_;
      }
      for (int i = 0; i < nl_; ++i)
        for (int k = 0; k < N; ++k) A[k] *= i == k ? T(1) : 1 - x[k] * inv_lambda_[i];
      for (int j = 0; j < nm_; ++j)
        for (int k = 0; k < N; ++k) B[k] *= j == k - 1 ? T(1) : 1 - x[k] * inv_mu_[j];
      for (int k = 0; k < n; ++k) {
        // A (1 − s/λ_k) = B (1 − s/μ_{k−1}), or = B s at the ends
        const T s = k > 0 && k < n - 1
                        ? (B[k] - A[k]) / (B[k] * inv_mu_[k - 1] - A[k] * inv_lambda_[k])
                        : A[k] / (A[k] * inv_lambda_[k] + B[k]);
        if (s > lo[k] && s < hi[k]) x[k] = s;
      }
    }
  }

  /// s, or a point a few ulps above it when s is exactly some μ or ν (where A_r is singular):
  /// the point at which `count_below(s)` counts.
  T off_pole(T s) const {
    for (int pass = 0; pass < 2; ++pass) {
      bool on_pole = false;
      for (int j = 0; j < nm_; ++j) on_pole |= (d_.mu_r[j] == s);
      for (int j = 0; j < nn_; ++j) on_pole |= (d_.nu_r[j] == s);
      if (!on_pole) break;
      s *= 1 + 4 * std::numeric_limits<T>::epsilon();
    }
    return s;
  }

  /// Number of eigenfrequencies ω with ω² < s (the inertia count of P(√s)), s > 0.
  int count_below(T s) const {
    int n = count_moving(s);
    for (int i = 0; i < d_.decoupled; ++i) n += d_.fixed[i] < s;
    return n;
  }

  /// The same count for the roots of f alone (the modes the gyroscopic pair reaches).
  int count_moving(T s) const {
    int n_mu, n_nu;
    poles_below(s, n_mu, n_nu);
    return count_from(n_mu, n_nu, value(s));
  }

  /// count_moving(s) when f's sign there stands clear of its rounding, else −1: next to a root
  /// f is within its error, and the count could be off by one. One evaluation, at the point
  /// the count is taken (off any pole).
  int count_moving_if_clear(T s) const {
    int n_mu, n_nu;
    poles_below(s, n_mu, n_nu);
    std::array<Value, 1> v;
    values(std::array<T, 1>{s}, v);
    if (!(std::abs(v[0].f) > 2 * std::numeric_limits<T>::epsilon() * v[0].scale)) return -1;
    return count_from(n_mu, n_nu, v[0].f);
  }

  T c2() const { return c2_; }

  /// cΩ² s Π(1 − s/μ): the gyroscopic term of f.
  T gyroscopic_term(T s) const {
    const std::array<T, 1> x{s};
    std::array<T, 1> q, unused;
    chain<0>(inv_mu_, nm_, x, true, q, unused, unused);
    return c2_ * q[0];
  }

 private:
  // x Π(1 − s/r_i) over the inverse roots inv[0 .. n), with x = s (times_s) or 1, and its first
  // D derivatives (D ≤ 2), at M points side by side; f is p − cΩ² q with p, q two such chains.
  // With Bound, *bound gets a first-order bound of p's rounding error in units of ε/2: each
  // factor carries 2|s/r| (the product s·(1/r) and the rounded 1/r) and |1 − s/r| (the sum),
  // each product |p| once more.
  template <int D, bool Bound = false, std::size_t M>
  static void chain(const std::array<T, N>& inv, int n, const std::array<T, M>& s, bool times_s,
                    std::array<T, M>& p, std::array<T, M>& dp, std::array<T, M>& d2p,
                    std::array<T, M>* bound = nullptr) {
    for (std::size_t k = 0; k < M; ++k) {
      p[k] = times_s ? s[k] : T(1);
      if constexpr (D >= 1) dp[k] = times_s ? T(1) : T(0);
      if constexpr (D >= 2) d2p[k] = 0;
      if constexpr (Bound) (*bound)[k] = 0;
    }
    const auto factor = [&](int i) {
      const T slope = -inv[i];
      for (std::size_t k = 0; k < M; ++k) {
        const T t = s[k] * slope, fac = 1 + t;
        if constexpr (D >= 2) d2p[k] = d2p[k] * fac + 2 * slope * dp[k];
        if constexpr (D >= 1) dp[k] = dp[k] * fac + slope * p[k];
        if constexpr (Bound)
          (*bound)[k] = (*bound)[k] * std::abs(fac) + 2 * std::abs(p[k]) * (std::abs(t) + std::abs(fac));
        p[k] *= fac;
      }
    };
    // Several points at once (the Halley steps and certificates of a swept point), at the usual
    // sizes (no decoupled mode): a fixed trip count, which the compiler unrolls. One point at a
    // time (Laguerre's steps from a cold start) runs faster rolled.
    if constexpr (M == 1) {
      for (int i = 0; i < n; ++i) factor(i);
    } else if (n == N) {
      for (int i = 0; i < N; ++i) factor(i);
    } else if (n == N - 2) {
      for (int i = 0; i < N - 2; ++i) factor(i);
    } else {
      for (int i = 0; i < n; ++i) factor(i);
    }
  }

  // How many μ and ν lie below s, after moving s off any of them as off_pole does.
  void poles_below(T& s, int& n_mu, int& n_nu) const {
    for (int pass = 0;; ++pass) {
      bool on_pole = false;
      n_mu = n_nu = 0;
      for (int j = 0; j < nm_; ++j) n_mu += d_.mu_r[j] < s, on_pole |= d_.mu_r[j] == s;
      for (int j = 0; j < nn_; ++j) n_nu += d_.nu_r[j] < s, on_pole |= d_.nu_r[j] == s;
      if (!on_pole || pass == 2) return;
      s *= 1 + 4 * std::numeric_limits<T>::epsilon();
    }
  }

  // The inertia count from the pole counts below s and f(s).
  static int count_from(int n_mu, int n_nu, T f) {
    const int sign_det = (f > 0) - (f < 0);
    const int det_c = (n_mu % 2) ? -sign_det : sign_det;
    const bool s_xx_negative = ((n_mu + n_nu) % 2) != 0;
    if (det_c < 0) return n_mu + 1;
    if (det_c > 0) return n_mu + (s_xx_negative ? 2 : 0);
    return n_mu + (s_xx_negative ? 1 : 0);
  }

  const SpectralData<T, N>& d_;
  T c2_;
  int nl_, nm_, nn_;  // sizes of the reduced sets
  std::array<T, N> inv_lambda_;
  std::array<T, N> inv_mu_;
  bool poles_ascending_;
};

}  // namespace perpgyro
