// Least squares by Householder QR with column pivoting (docs/equations.md §6.3), for the plate's
// Trefftz fits in long double: each reflector meets the trailing columns two at a time (their
// dot products in one pass, their updates in the next), and b rides along as one more column,
// so Q is never formed nor applied afterwards.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace perpgyro::detail {

/// The basic solution of min ‖A x − b‖ (rows ≥ cols): A = Q R Pᵀ with
/// the column of largest remaining norm pivoted first (Businger–Golub; the norms downdated as
/// LAPACK's xGEQPF does, recomputed when the downdate has lost half the digits). Columns after
/// the numerical rank (remaining norm² below (ε max norm)² (rows − k)/rows) get x = 0.
template <class R>
Eigen::Matrix<R, Eigen::Dynamic, 1> pivoted_least_squares(Eigen::Matrix<R, Eigen::Dynamic, Eigen::Dynamic> A,
                                                          const Eigen::Matrix<R, Eigen::Dynamic, 1>& b) {
  using std::abs;
  using std::sqrt;
  const Eigen::Index m = A.rows(), n = A.cols();
  const R eps = std::numeric_limits<R>::epsilon();
  Eigen::Matrix<R, Eigen::Dynamic, 1> c = b;
  std::vector<R> norm(static_cast<std::size_t>(n)), direct(static_cast<std::size_t>(n));
  std::vector<Eigen::Index> perm(static_cast<std::size_t>(n));
  R largest = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    norm[j] = direct[j] = A.col(j).norm();
    largest = std::max(largest, norm[j]);
    perm[j] = j;
  }
  const R rank_floor = (largest * eps) * (largest * eps) / R(m);
  const R downdate_floor = sqrt(eps);
  const Eigen::Index size = std::min(m, n);
  Eigen::Index rank = size;
  for (Eigen::Index k = 0; k < size; ++k) {
    const Eigen::Index p =
        k + static_cast<Eigen::Index>(std::max_element(norm.begin() + k, norm.end()) - (norm.begin() + k));
    if (rank == size && norm[p] * norm[p] < rank_floor * R(m - k)) rank = k;
    if (p != k) {
      A.col(k).swap(A.col(p));
      std::swap(norm[k], norm[p]);
      std::swap(direct[k], direct[p]);
      std::swap(perm[k], perm[p]);
    }
    // the reflector H = I − τ v vᵀ (v_k = 1, stored below the diagonal) with H a_k = β e_k
    R* const a = A.col(k).data();
    R tail = 0;
    for (Eigen::Index i = k + 1; i < m; ++i) tail += a[i] * a[i];
    R tau = 0;
    if (tail > std::numeric_limits<R>::min()) {
      const R c0 = a[k];
      R beta = sqrt(c0 * c0 + tail);
      if (c0 >= 0) beta = -beta;
      const R scale = 1 / (c0 - beta);
      for (Eigen::Index i = k + 1; i < m; ++i) a[i] *= scale;
      tau = (beta - c0) / beta;
      a[k] = beta;
    }
    // applied to the later columns and to b, two columns a pass: v is loaded once for both,
    // and the two dot products' additions do not wait on each other (long double arithmetic
    // is scalar, and its loads and stores are the slow part)
    const auto reflect2 = [&](R* x, R* y) {
      R tx = x[k], ty = y[k];
      for (Eigen::Index i = k + 1; i < m; ++i) {
        tx += a[i] * x[i];
        ty += a[i] * y[i];
      }
      tx *= tau;
      ty *= tau;
      x[k] -= tx;
      y[k] -= ty;
      for (Eigen::Index i = k + 1; i < m; ++i) {
        x[i] -= tx * a[i];
        y[i] -= ty * a[i];
      }
    };
    if (tau != 0) {
      Eigen::Index j = k + 1;
      for (; j + 1 < n; j += 2) reflect2(A.col(j).data(), A.col(j + 1).data());
      if (j < n) {
        reflect2(A.col(j).data(), c.data());
      } else {  // b alone
        R t = c[k];
        for (Eigen::Index i = k + 1; i < m; ++i) t += a[i] * c[i];
        t *= tau;
        c[k] -= t;
        for (Eigen::Index i = k + 1; i < m; ++i) c[i] -= t * a[i];
      }
    }
    for (Eigen::Index j = k + 1; j < n; ++j) {
      if (norm[j] == 0) continue;
      R t = abs(A(k, j)) / norm[j];
      t = std::max(R(0), (1 + t) * (1 - t));
      const R ratio = norm[j] / direct[j];
      if (t * ratio * ratio <= downdate_floor) {
        direct[j] = norm[j] = A.col(j).tail(m - k - 1).norm();
      } else {
        norm[j] *= sqrt(t);
      }
    }
  }
  // R x = Qᵀ b on the first `rank` pivots, back to the original column order
  Eigen::Matrix<R, Eigen::Dynamic, 1> y = c.head(rank);
  for (Eigen::Index i = rank - 1; i >= 0; --i) {
    R s = y(i);
    for (Eigen::Index j = i + 1; j < rank; ++j) s -= A(i, j) * y(j);
    y(i) = s / A(i, i);
  }
  Eigen::Matrix<R, Eigen::Dynamic, 1> x = Eigen::Matrix<R, Eigen::Dynamic, 1>::Zero(n);
  for (Eigen::Index i = 0; i < rank; ++i) x(perm[i]) = y(i);
  return x;
}

}  // namespace perpgyro::detail
