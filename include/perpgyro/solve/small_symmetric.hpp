// Eigenvalues and the Cholesky inverse of small fixed-size symmetric matrices (N ≤ 6), for the
// once-per-parameter-set spectral data (docs/equations.md §12.2). Householder reduction to
// tridiagonal form, then the implicit QL iteration: the same backward-stable steps as a
// general symmetric eigensolver, written for fixed N in plain loops, with no allocation and no
// blocking. At N ≤ 6 the general solvers spend most of their time on their own machinery.
// A matrix that splits into independent blocks (exact zeros between them) is solved block by
// block.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace perpgyro::detail {

// √(x² + y²): std::hypot only where the squares could over- or underflow (it is several times
// slower, and the QL iteration below is bound by these square roots)
template <class W>
W plain_hypot(W x, W y) {
  const W r = std::sqrt(x * x + y * y);
  return r > W(1e-140) && r < W(1e140) ? r : std::hypot(x, y);
}

// The eigenvalues of [[p, b], [b, q]] into lo ≤ hi, in closed form: the one of larger
// magnitude from the sum, the other as the determinant divided by it, so that neither cancels;
// false if they are not finite.
template <class W>
bool two_by_two_eigenvalues(W p, W q, W b, W& lo, W& hi) {
  using std::abs;
  const W sum = p + q, half_gap = plain_hypot((p - q) / 2, b);
  const W big = sum >= 0 ? sum / 2 + half_gap : sum / 2 - half_gap;
  const W far = abs(p) > abs(q) ? p : q, near = abs(p) > abs(q) ? q : p;
  const W other = big != 0 ? (far / big) * near - (b / big) * b : W(0);  // det / big
  lo = std::min(big, other);
  hi = std::max(big, other);
  return std::isfinite(big) && std::isfinite(other);
}

// The eigenvalues of the symmetric matrix a (its lower triangle is read), ascending, as one
// dense block. NaN everywhere if the QL iteration does not converge (it does in a few steps per
// eigenvalue).
template <int N, class W>
std::array<W, N> dense_symmetric_eigenvalues(Eigen::Matrix<W, N, N> a) {
  using std::abs;
  using std::sqrt;
  std::array<W, N> d{}, e{};
  if constexpr (N == 1) {
    d[0] = a(0, 0);
    return d;
  } else if constexpr (N == 2) {
    if (!two_by_two_eigenvalues(a(0, 0), a(1, 1), a(1, 0), d[0], d[1]))
      d.fill(std::numeric_limits<W>::quiet_NaN());
    return d;
  }
  // Householder: row i's part left of the diagonal is reflected onto its last entry
  for (int i = N - 1; i > 0; --i) {
    const int l = i - 1;
    W scale = 0;
    for (int k = 0; k <= l; ++k) scale += abs(a(i, k));
    if (l == 0 || scale == 0) {
      e[i] = a(i, l);
      continue;
    }
    W h = 0;
    for (int k = 0; k <= l; ++k) {
      a(i, k) /= scale;
      h += a(i, k) * a(i, k);
    }
    W f = a(i, l);
    W g = f >= 0 ? -sqrt(h) : sqrt(h);
    e[i] = scale * g;
    h -= f * g;
    a(i, l) = f - g;
    f = 0;
    for (int j = 0; j <= l; ++j) {  // p = A u / h, and uᵀp
      g = 0;
      for (int k = 0; k <= j; ++k) g += a(j, k) * a(i, k);
      for (int k = j + 1; k <= l; ++k) g += a(k, j) * a(i, k);
      e[j] = g / h;
      f += e[j] * a(i, j);
    }
    const W hh = f / (h + h);
    for (int j = 0; j <= l; ++j) {  // A − u qᵀ − q uᵀ, q = p − (uᵀp / 2h) u
      f = a(i, j);
      e[j] = g = e[j] - hh * f;
      for (int k = 0; k <= j; ++k) a(j, k) -= f * e[k] + g * a(i, k);
    }
  }
  for (int i = 0; i < N; ++i) d[i] = a(i, i);
  // implicit QL with Wilkinson's shift on the tridiagonal (d, e)
  for (int i = 1; i < N; ++i) e[i - 1] = e[i];
  e[N - 1] = 0;
  const W eps = std::numeric_limits<W>::epsilon();
  for (int l = 0; l < N; ++l) {
    for (int iter = 0;; ++iter) {
      int m = l;
      for (; m < N - 1; ++m)
        if (abs(e[m]) <= eps * (abs(d[m]) + abs(d[m + 1]))) break;
      if (m == l) break;
      if (m == l + 1) {  // an isolated 2×2 block: in closed form, as LAPACK's steqr does
        if (!two_by_two_eigenvalues(d[l], d[l + 1], e[l], d[l], d[l + 1])) {
          d.fill(std::numeric_limits<W>::quiet_NaN());
          return d;
        }
        e[l] = 0;
        break;
      }
      if (iter == 60) {
        d.fill(std::numeric_limits<W>::quiet_NaN());
        return d;
      }
      W g = (d[l + 1] - d[l]) / (2 * e[l]);
      W r = plain_hypot(g, W(1));
      g = d[m] - d[l] + e[l] / (g + (g >= 0 ? r : -r));
      W s = 1, c = 1, p = 0;
      int i = m - 1;
      for (; i >= l; --i) {
        const W f = s * e[i], b = c * e[i];
        e[i + 1] = r = plain_hypot(f, g);
        if (r == 0) {  // underflow: deflate and start again
          d[i + 1] -= p;
          e[m] = 0;
          break;
        }
        s = f / r;
        c = g / r;
        g = d[i + 1] - p;
        r = (d[i] - g) * s + 2 * c * b;
        p = s * r;
        d[i + 1] = g + p;
        g = c * r - b;
      }
      if (r == 0 && i >= l) continue;
      d[l] -= p;
      e[l] = g;
      e[m] = 0;
    }
  }
  std::sort(d.begin(), d.end());
  return d;
}

// The inverse of the symmetric positive definite matrix a (its lower triangle is read), by
// a = L Lᵀ, as one dense block; NaN where a pivot is not positive.
template <int N, class W>
Eigen::Matrix<W, N, N> dense_cholesky_inverse(const Eigen::Matrix<W, N, N>& a) {
  using std::sqrt;
  Eigen::Matrix<W, N, N> L = Eigen::Matrix<W, N, N>::Zero(), X;
  for (int j = 0; j < N; ++j) {
    W s = a(j, j);
    for (int k = 0; k < j; ++k) s -= L(j, k) * L(j, k);
    if (!(s > 0)) return Eigen::Matrix<W, N, N>::Constant(std::numeric_limits<W>::quiet_NaN());
    L(j, j) = sqrt(s);
    for (int i = j + 1; i < N; ++i) {
      W t = a(i, j);
      for (int k = 0; k < j; ++k) t -= L(i, k) * L(j, k);
      L(i, j) = t / L(j, j);
    }
  }
  // X = L⁻¹ (lower triangular), then a⁻¹ = Xᵀ X
  X.setZero();
  for (int j = 0; j < N; ++j) {
    X(j, j) = 1 / L(j, j);
    for (int i = j + 1; i < N; ++i) {
      W t = 0;
      for (int k = j; k < i; ++k) t -= L(i, k) * X(k, j);
      X(i, j) = t / L(i, i);
    }
  }
  Eigen::Matrix<W, N, N> out;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j <= i; ++j) {
      W t = 0;
      for (int k = i; k < N; ++k) t += X(k, i) * X(k, j);
      out(i, j) = out(j, i) = t;
    }
  return out;
}

/// The blocks of a symmetric matrix: the connected components of the graph of its nonzero
/// off-diagonal entries (lower triangle), block[i] the one of row i, numbered by first row.
/// Returns how many there are. A NaN entry connects, as any nonzero one.
template <int N, class W>
int symmetric_blocks(const Eigen::Matrix<W, N, N>& a, std::array<int, N>& block) {
  std::array<int, N> parent{};
  for (int i = 0; i < N; ++i) parent[i] = i;
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (int i = 1; i < N; ++i)
    for (int j = 0; j < i; ++j)
      if (a(i, j) != W(0)) {
        const int ri = root(i), rj = root(j);
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
      }
  std::array<int, N> label;
  label.fill(-1);
  int count = 0;
  for (int i = 0; i < N; ++i) {
    const int r = root(i);
    if (label[r] < 0) label[r] = count++;
    block[i] = label[r];
  }
  return count;
}

// Calls op(std::integral_constant<int, M>{}) with M = m, for 1 ≤ m ≤ N: each block size keeps
// its fixed-size code.
template <int N, int M = 1, class Op>
void with_block_size(int m, Op&& op) {
  if constexpr (M <= N) {
    if (m == M) return op(std::integral_constant<int, M>{});
    with_block_size<N, M + 1>(m, op);
  }
}

/// Rows and columns rows[0 .. B) of a, as a fixed-size matrix.
template <int B, int N, class W>
Eigen::Matrix<W, B, B> gather(const Eigen::Matrix<W, N, N>& a, const std::array<int, N>& rows) {
  Eigen::Matrix<W, B, B> s;
  for (int i = 0; i < B; ++i)
    for (int j = 0; j < B; ++j) s(i, j) = a(rows[i], rows[j]);
  return s;
}

/// Calls visit(rows, m) for each block of the symmetric matrix a (symmetric_blocks), its rows
/// rows[0 .. m) in ascending order.
template <int N, class W, class Visit>
void for_each_block(const Eigen::Matrix<W, N, N>& a, Visit&& visit) {
  std::array<int, N> block{};
  const int count = symmetric_blocks<N, W>(a, block);
  for (int b = 0; b < count; ++b) {
    std::array<int, N> rows{};
    int m = 0;
    for (int i = 0; i < N; ++i)
      if (block[i] == b) rows[m++] = i;
    visit(rows, m);
  }
}

/// The eigenvalues of the symmetric matrix a (its lower triangle is read), ascending: block by
/// block where a splits into independent blocks (docs/equations.md §12.2), exactly the union
/// of theirs, at a fraction of the cost of the whole. NaN where the QL iteration does not
/// converge (it does in a few steps per eigenvalue).
template <int N, class W>
std::array<W, N> small_symmetric_eigenvalues(const Eigen::Matrix<W, N, N>& a) {
  std::array<W, N> out{};
  int filled = 0;
  for_each_block<N, W>(a, [&](const std::array<int, N>& rows, int m) {
    with_block_size<N>(m, [&](auto size) {
      constexpr int B = decltype(size)::value;
      const std::array<W, B> e = dense_symmetric_eigenvalues<B, W>(gather<B, N, W>(a, rows));
      std::copy(e.begin(), e.end(), out.begin() + filled);
    });
    filled += m;
  });
  std::sort(out.begin(), out.end());
  return out;
}

/// The inverse of the symmetric positive definite matrix a (its lower triangle is read), by
/// a = L Lᵀ, block by block where a splits (the same values as the whole: the other blocks
/// only add exact zeros); NaN where a pivot is not positive.
template <int N, class W>
Eigen::Matrix<W, N, N> small_cholesky_inverse(const Eigen::Matrix<W, N, N>& a) {
  Eigen::Matrix<W, N, N> out = Eigen::Matrix<W, N, N>::Zero();
  bool definite = true;
  for_each_block<N, W>(a, [&](const std::array<int, N>& rows, int m) {
    with_block_size<N>(m, [&](auto size) {
      constexpr int B = decltype(size)::value;
      const Eigen::Matrix<W, B, B> x = dense_cholesky_inverse<B, W>(gather<B, N, W>(a, rows));
      definite &= !std::isnan(x(0, 0));
      for (int i = 0; i < B; ++i)
        for (int j = 0; j < B; ++j) out(rows[i], rows[j]) = x(i, j);
    });
  });
  return definite ? out : Eigen::Matrix<W, N, N>::Constant(std::numeric_limits<W>::quiet_NaN());
}

}  // namespace perpgyro::detail
