// The Bunch–Kaufman factorisation of small Hermitian matrices (solve/hermitian_ldl.hpp,
// docs/equations.md §26.5) against Eigen's eigensolver: the inertia is the count of negative
// eigenvalues, the determinant their product, and solve() inverts. Matrices with a zero
// diagonal force the 2×2 pivots, graded ones the interchanges, a zero column the zero pivot.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>

#include <Eigen/Core>

#include <perpgyro/solve/hermitian_ldl.hpp>
#include <perpgyro/solve/linalg.hpp>
#include <perpgyro/solve/small_symmetric.hpp>

using namespace perpgyro;
using LD = long double;
using CLD = std::complex<LD>;

namespace {

template <class S>
S random_entry(std::mt19937_64& g) {
  std::normal_distribution<double> d;
  if constexpr (std::is_same_v<S, LD>) {
    return LD(d(g));
  } else {
    return S(LD(d(g)), LD(d(g)));
  }
}

// A Hermitian matrix of the given kind: 0 plain, 1 zero diagonal (2×2 pivots), 2 a plain one
// graded over twelve decades, S a S (interchanges), 3 a plain one with a zero row and column.
// `reference` is the matrix whose eigenvalues give the expected inertia and determinant: the
// graded one's are a's (Sylvester), its determinant a's times det(S)², both free of the
// eigensolver's absolute error on the small eigenvalues of the graded matrix.
template <class S>
Eigen::Matrix<S, 6, 6> random_hermitian(std::mt19937_64& g, int kind,
                                        Eigen::Matrix<S, 6, 6>& reference, LD& det_factor) {
  Eigen::Matrix<S, 6, 6> a;
  for (int i = 0; i < 6; ++i) {
    a(i, i) = kind == 1 ? S(0) : S(detail::real_part(random_entry<S>(g)));
    for (int j = 0; j < i; ++j) {
      a(i, j) = random_entry<S>(g);
      a(j, i) = detail::conjugate(a(i, j));
    }
  }
  if (kind == 3) {
    const int k = std::uniform_int_distribution<int>(0, 5)(g);
    a.row(k).setZero();
    a.col(k).setZero();
  }
  reference = a;
  det_factor = 1;
  if (kind == 2) {
    Eigen::Matrix<LD, 6, 1> s;
    for (int i = 0; i < 6; ++i)
      s(i) = std::pow(LD(10), LD(std::uniform_int_distribution<int>(-6, 6)(g)));
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) a(i, j) *= s(i) * s(j);
    for (int i = 0; i < 6; ++i) det_factor *= s(i) * s(i);
  }
  return a;
}

template <class S>
void check_against_eigen(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  for (int trial = 0; trial < 400; ++trial) {
    const int kind = trial % 4;
    Eigen::Matrix<S, 6, 6> reference;
    LD det_factor = 1;
    const Eigen::Matrix<S, 6, 6> a = random_hermitian<S>(g, kind, reference, det_factor);
    const detail::HermitianLdl<S, 6> f(a);
    const auto es = linalg::self_adjoint(reference, Eigen::EigenvaluesOnly);
    const LD scale = es.eigenvalues().cwiseAbs().maxCoeff();
    int negatives = 0;
    LD det = det_factor;
    for (int i = 0; i < 6; ++i) {
      const LD lam = es.eigenvalues()(i);
      negatives += lam < -1e-15L * scale ? 1 : 0;
      det *= lam;
    }
    INFO("trial " << trial << " kind " << kind);
    CHECK(f.negatives() == negatives);
    if (kind == 3) {
      CHECK(f.zeros() == 1);
      CHECK(f.determinant() == 0);
      continue;
    }
    CHECK(f.zeros() == 0);
    CHECK(std::abs(f.determinant() - det) <= 1e-14L * std::abs(det));
    if (kind == 2) continue;  // a graded matrix's normwise residual says little
    Eigen::Matrix<S, 6, 2> b;
    for (int i = 0; i < 6; ++i) b(i, 0) = random_entry<S>(g), b(i, 1) = random_entry<S>(g);
    const Eigen::Matrix<S, 6, 2> x = f.solve(b);
    const LD residual = (a * x - b).norm() / (a.norm() * x.norm() + b.norm());
    CHECK(residual < 1e-16L);
  }
}

}  // namespace

TEST_CASE("Bunch-Kaufman LDL: real symmetric inertia, determinant and solve against eigenvalues",
          "[ldl]") {
  check_against_eigen<LD>(3);
}

TEST_CASE("Bunch-Kaufman LDL: complex Hermitian inertia, determinant and solve against "
          "eigenvalues", "[ldl]") {
  check_against_eigen<CLD>(5);
}

TEST_CASE("Bunch-Kaufman LDL: the 2x2 pivots of a zero diagonal", "[ldl]") {
  // [[0, 1], [1, 0]] twice over and a 2x2 block of each sign: eigenvalues ±1, ±2, 1 ± √2 ...
  Eigen::Matrix<LD, 6, 6> a = Eigen::Matrix<LD, 6, 6>::Zero();
  a(1, 0) = a(0, 1) = 1;  // ±1
  a(3, 2) = a(2, 3) = 2;  // ±2
  a(4, 4) = -3;
  a(5, 5) = 5;
  const detail::HermitianLdl<LD, 6> f(a);
  CHECK(f.negatives() == 3);
  CHECK(f.zeros() == 0);
  CHECK(f.determinant() == Approx(-1.0 * -4.0 * -3.0 * 5.0).epsilon(1e-15));
}

// The fixed-size eigenvalues and Cholesky inverse of the spectral data (solve/small_symmetric.hpp,
// docs/equations.md §12.2): the second-difference matrix's eigenvalues are known exactly,
// 2 − 2cos(kπ/(N + 1)); on random graded positive definite matrices they must match Eigen's
// eigensolver to a few ε of the largest eigenvalue (both are backward stable), and the inverse
// must invert.
template <int N, class W>
void check_small_symmetric(int seed) {
  using Mat = Eigen::Matrix<W, N, N>;
  const W eps = std::numeric_limits<W>::epsilon();
  Mat t = Mat::Zero();
  for (int i = 0; i < N; ++i) {
    t(i, i) = 2;
    if (i > 0) t(i, i - 1) = t(i - 1, i) = -1;
  }
  const std::array<W, N> exact = detail::small_symmetric_eigenvalues<N, W>(t);
  for (int k = 1; k <= N; ++k)
    CHECK(std::abs(exact[k - 1] - (2 - 2 * std::cos(W(k) * std::acos(W(-1)) / (N + 1)))) <= 8 * eps);
  // where the squares of the entries over- or underflow (the rotations fall back on
  // std::hypot there): the eigenvalues still scale with the matrix
  const int top_exponent = std::numeric_limits<W>::max_exponent / 2 + 8;
  for (int ex : {top_exponent, -top_exponent}) {
    const Mat scaled = t * std::ldexp(W(1), ex);
    const std::array<W, N> big = detail::small_symmetric_eigenvalues<N, W>(scaled);
    for (int k = 0; k < N; ++k)
      CHECK(std::abs(std::ldexp(big[k], -ex) - exact[k]) <= 8 * eps * exact[N - 1]);
  }
  // a zero off-diagonal splits the matrix: each block's eigenvalues, exactly for 1×1 blocks
  Mat split = Mat::Zero();
  for (int i = 0; i < N; ++i) split(i, i) = W(i + 1);
  split(1, 0) = split(0, 1) = 1;  // the block [[1, 1], [1, 2]]: (3 ± √5) / 2
  const std::array<W, N> blocks = detail::small_symmetric_eigenvalues<N, W>(split);
  CHECK(std::abs(blocks[0] - (3 - std::sqrt(W(5))) / 2) <= 4 * eps);
  for (int k = 3; k <= N; ++k) CHECK(std::find(blocks.begin(), blocks.end(), W(k)) != blocks.end());
  CHECK(detail::small_symmetric_eigenvalues<N, W>(Mat::Zero().eval())[N - 1] == 0);
  std::mt19937_64 g(static_cast<unsigned>(seed));
  std::normal_distribution<double> d;
  std::uniform_real_distribution<double> decade(-6, 6);
  W worst_eig = 0, worst_inv = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Mat b;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) b(i, j) = W(d(g));
    Eigen::Matrix<W, N, 1> scale;
    for (int i = 0; i < N; ++i) scale(i) = W(std::pow(10.0, decade(g)));
    const Mat a = scale.asDiagonal() * (b * b.transpose() + Mat::Identity() / 10) *
                  scale.asDiagonal();
    const std::array<W, N> mine = detail::small_symmetric_eigenvalues<N, W>(a);
    using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
    const auto es = linalg::self_adjoint(MatX(a), Eigen::EigenvaluesOnly);
    const W top = es.eigenvalues()(N - 1);
    for (int i = 0; i < N; ++i)
      worst_eig = std::max(worst_eig, std::abs(mine[i] - es.eigenvalues()(i)) / (top * eps));
    // a a⁻¹ = I, measured where it is well posed: in the scaled matrix's own terms
    const Mat inv = detail::small_cholesky_inverse<N, W>(a);
    const Mat unscaled = scale.asDiagonal() * inv * scale.asDiagonal();
    const Mat r = (b * b.transpose() + Mat::Identity() / 10) * unscaled - Mat::Identity();
    const Mat core = b * b.transpose() + Mat::Identity() / 10;
    const W cond = core.norm() * linalg::cholesky_inverse(MatX(core)).norm();
    worst_inv = std::max(worst_inv, r.norm() / (cond * eps));
  }
  WARN("N = " << N << ": worst eigenvalue gap " << double(worst_eig) << " eps of the largest; worst inverse "
                               << double(worst_inv) << " eps x cond");
  CHECK(worst_eig < 64);
  CHECK(worst_inv < 64);
  // not positive definite: NaN, never a finite wrong inverse
  Mat indefinite = Mat::Identity();
  indefinite(N - 1, N - 1) = -1;
  CHECK(std::isnan(detail::small_cholesky_inverse<N, W>(indefinite)(0, 0)));
}

// Matrices that split into independent blocks (rows grouped at random, zero between groups)
// take the block-by-block route: the eigenvalues must match Eigen's eigensolver run on the
// whole matrix, the blocks found must be the groups, and the inverse must match Eigen's.
template <int N, class W>
void check_small_blocks(int seed) {
  using Mat = Eigen::Matrix<W, N, N>;
  using MatX = Eigen::Matrix<W, Eigen::Dynamic, Eigen::Dynamic>;
  const W eps = std::numeric_limits<W>::epsilon();
  std::mt19937_64 g(static_cast<unsigned>(seed));
  std::normal_distribution<double> d;
  std::uniform_real_distribution<double> decade(-4, 4);
  std::uniform_int_distribution<int> group_of(0, 2);
  W worst_eig = 0, worst_inv = 0;
  int split = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::array<int, N> group{};
    for (int& x : group) x = group_of(g);
    Mat b;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) b(i, j) = W(d(g));
    Mat a = b * b.transpose() + Mat::Identity() / 10;
    for (int i = 0; i < N; ++i) {
      const W si = W(std::pow(10.0, decade(g)));
      a.row(i) *= si;
      a.col(i) *= si;
    }
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        if (group[i] != group[j]) a(i, j) = 0;
    std::array<int, N> block{};
    const int blocks = detail::symmetric_blocks<N, W>(a, block);
    std::array<bool, 3> used{};
    for (int x : group) used[x] = true;
    CHECK(blocks == used[0] + used[1] + used[2]);
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) CHECK((block[i] == block[j]) == (group[i] == group[j]));
    split += blocks > 1;
    const std::array<W, N> mine = detail::small_symmetric_eigenvalues<N, W>(a);
    const auto es = linalg::self_adjoint(MatX(a), Eigen::EigenvaluesOnly);
    const W top = es.eigenvalues()(N - 1);
    for (int i = 0; i < N; ++i)
      worst_eig = std::max(worst_eig, std::abs(mine[i] - es.eigenvalues()(i)) / (top * eps));
    const Mat inv = detail::small_cholesky_inverse<N, W>(a);
    const Mat ref = linalg::cholesky_inverse(MatX(a));
    const W cond = a.norm() * ref.norm();
    worst_inv = std::max(worst_inv, (inv - ref).norm() / (ref.norm() * cond * eps));
  }
  WARN("N = " << N << ", split matrices: worst eigenvalue gap " << double(worst_eig)
              << " eps of the largest; worst inverse gap " << double(worst_inv) << " eps x cond");
  CHECK(split > 1500);
  CHECK(worst_eig < 64);
  CHECK(worst_inv < 64);
}

TEST_CASE("Small symmetric eigenvalues and Cholesky inverse against exact values and Eigen",
          "[small]") {
  check_small_blocks<6, LD>(15);
  check_small_blocks<5, LD>(16);
  check_small_blocks<6, double>(17);
  check_small_symmetric<6, LD>(11);
  check_small_symmetric<5, LD>(12);
  check_small_symmetric<4, LD>(13);
  check_small_symmetric<6, double>(14);
}
