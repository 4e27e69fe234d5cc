// The Bunch–Kaufman factorisation P A Pᵀ = L D Lᴴ of a small Hermitian matrix (real or complex),
// D block diagonal with 1×1 and 2×2 blocks (docs/equations.md §26.5): the inertia of A is D's
// (Sylvester), its determinant D's, and it solves A x = b. Backward stable for indefinite
// matrices, with no eigensolver: what the count of the beams with mass evaluates at every ω.
// The algorithm is LAPACK's ?hetf2/?hetrs (lower), written out for fixed sizes.
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace perpgyro::detail {

template <class S>
typename Eigen::NumTraits<S>::Real real_part(const S& x) {
  if constexpr (!Eigen::NumTraits<S>::IsComplex) {
    return x;
  } else {
    return x.real();
  }
}

template <class S>
S conjugate(const S& x) {
  if constexpr (!Eigen::NumTraits<S>::IsComplex) {
    return x;
  } else {
    return std::conj(x);
  }
}

// |re| + |im|: LAPACK's cabs1, a norm good enough for pivoting and cheaper than |x|.
template <class S>
typename Eigen::NumTraits<S>::Real abs1(const S& x) {
  using std::abs;
  if constexpr (!Eigen::NumTraits<S>::IsComplex) {
    return abs(x);
  } else {
    return abs(x.real()) + abs(x.imag());
  }
}

template <class S>
typename Eigen::NumTraits<S>::Real abs2(const S& x) {
  if constexpr (!Eigen::NumTraits<S>::IsComplex) {
    return x * x;
  } else {
    return x.real() * x.real() + x.imag() * x.imag();
  }
}

template <class S, int N>
class HermitianLdl {
 public:
  using Real = typename Eigen::NumTraits<S>::Real;
  using Matrix = Eigen::Matrix<S, N, N>;

  /// Reads the whole of a, which must be Hermitian (its diagonal's imaginary part is ignored).
  explicit HermitianLdl(const Matrix& a) : f_(a) { factor(); }

  /// Eigenvalues of A below zero, and exactly zero (a zero pivot), by Sylvester's law.
  int negatives() const noexcept { return negatives_; }
  int zeros() const noexcept { return zeros_; }
  /// det A, real.
  Real determinant() const noexcept { return det_; }

  /// A⁻¹ b for any number of columns; meaningless when zeros() > 0.
  template <int M>
  Eigen::Matrix<S, N, M> solve(Eigen::Matrix<S, N, M> b) const {
    // L D y = P b, block by block in the order of the factorisation
    for (int k = 0; k < N;) {
      if (size_[k] == 1) {
        b.row(k).swap(b.row(perm_[k]));
        for (int i = k + 1; i < N; ++i) b.row(i) -= f_(i, k) * b.row(k);
        b.row(k) /= real_part(f_(k, k));
        ++k;
      } else {
        b.row(k + 1).swap(b.row(perm_[k]));
        for (int i = k + 2; i < N; ++i) b.row(i) -= f_(i, k) * b.row(k) + f_(i, k + 1) * b.row(k + 1);
        const Real d11 = real_part(f_(k, k)), d22 = real_part(f_(k + 1, k + 1));
        const S d21 = f_(k + 1, k);
        const Real det = d11 * d22 - abs2(d21);
        for (int c = 0; c < b.cols(); ++c) {
          const S y1 = b(k, c), y2 = b(k + 1, c);
          b(k, c) = (d22 * y1 - conjugate(d21) * y2) / det;
          b(k + 1, c) = (d11 * y2 - d21 * y1) / det;
        }
        k += 2;
      }
    }
    // Lᴴ x = y, the blocks backwards, each interchange undone after its block
    for (int k = N - 1; k >= 0;) {
      const int first = start_[k];
      for (int j = first; j <= k; ++j)
        for (int i = k + 1; i < N; ++i) b.row(j) -= conjugate(f_(i, j)) * b.row(i);
      b.row(k).swap(b.row(perm_[first]));
      k = first - 1;
    }
    return b;
  }

 private:
  void factor();  // out of the class, for `extern template` (solve/model_solver.hpp)

  Matrix f_;
  int perm_[N] = {};   // at a block's first index: the row interchanged with its last
  int size_[N] = {};   // at a block's first index: 1 or 2
  int start_[N] = {};  // at every index: the first index of its block
  int negatives_ = 0, zeros_ = 0;
  Real det_ = 1;
};

template <class S, int N>
void HermitianLdl<S, N>::factor() {
  using std::abs;
  using std::sqrt;
  const Real alpha = (1 + sqrt(Real(17))) / 8;
  for (int k = 0; k < N;) {
    const Real absakk = abs(real_part(f_(k, k)));
    int imax = k;
    Real colmax = 0;
    for (int i = k + 1; i < N; ++i)
      if (abs1(f_(i, k)) > colmax) colmax = abs1(f_(i, k)), imax = i;
    int kp = k, step = 1;
    if (absakk == 0 && colmax == 0) {  // a zero column: a zero eigenvalue, nothing to do
      f_(k, k) = 0;
      start_[k] = k, size_[k] = 1, perm_[k] = k;
      ++zeros_;
      det_ = 0;
      ++k;
      continue;
    }
    if (absakk < alpha * colmax) {
      Real rowmax = 0;
      for (int j = k; j < N; ++j)
        if (j != imax) rowmax = std::max(rowmax, abs1(f_(imax, j)));
      if (absakk * rowmax >= alpha * colmax * colmax) {
        kp = k;
      } else if (abs(real_part(f_(imax, imax))) >= alpha * rowmax) {
        kp = imax;
      } else {
        kp = imax;
        step = 2;
      }
    }
    const int kk = k + step - 1;
    if (kp != kk) {  // the trailing part only: L's earlier columns keep their rows (?hetrs)
      for (int j = k; j < N; ++j) std::swap(f_(kk, j), f_(kp, j));
      for (int i = k; i < N; ++i) std::swap(f_(i, kk), f_(i, kp));
    }
    if (step == 1) {
      const Real d = real_part(f_(k, k));
      for (int i = k + 1; i < N; ++i) {
        const S li = f_(i, k) / d;
        for (int j = k + 1; j <= i; ++j) f_(i, j) -= li * conjugate(f_(j, k));
      }
      for (int i = k + 1; i < N; ++i) f_(i, k) /= d;
      negatives_ += d < 0 ? 1 : 0;
      det_ *= d;
    } else {
      const Real d11 = real_part(f_(k, k)), d22 = real_part(f_(k + 1, k + 1));
      const S d21 = f_(k + 1, k);
      const Real det = d11 * d22 - abs2(d21);
      // rows of L: (w1, w2) D⁻¹ for the column pair (w1, w2)
      S l1[N]{}, l2[N]{};  // zeroed: cppcheck cannot see that only rows k + 2.. are read
      for (int i = k + 2; i < N; ++i) {
        const S w1 = f_(i, k), w2 = f_(i, k + 1);
        l1[i] = (w1 * d22 - w2 * d21) / det;
        l2[i] = (w2 * d11 - w1 * conjugate(d21)) / det;
      }
      for (int i = k + 2; i < N; ++i)
        for (int j = k + 2; j <= i; ++j)
          f_(i, j) -= l1[i] * conjugate(f_(j, k)) + l2[i] * conjugate(f_(j, k + 1));
      for (int i = k + 2; i < N; ++i) f_(i, k) = l1[i], f_(i, k + 1) = l2[i];
      // a 2×2 Hermitian block: det < 0 is one negative eigenvalue, det > 0 two of d11's sign
      negatives_ += det < 0 ? 1 : det > 0 ? (d11 < 0 ? 2 : 0) : (d11 + d22 < 0 ? 1 : 0);
      zeros_ += det == 0 ? 1 : 0;
      det_ *= det;
      start_[k + 1] = k;
    }
    // the lower triangle is the factor; keep the upper one Hermitian for the next steps
    for (int i = k + step; i < N; ++i)
      for (int j = k + step; j < i; ++j) f_(j, i) = conjugate(f_(i, j));
    start_[k] = k, size_[k] = step, perm_[k] = kp;
    k += step;
  }
}

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template class HermitianLdl<std::complex<long double>, 6>;
extern template class HermitianLdl<std::complex<long double>, 5>;
extern template class HermitianLdl<long double, 6>;
#endif

}  // namespace perpgyro::detail
