// The generic gyroscopic solver on synthetic systems of several sizes, against a direct
// Hermitian eigensolve written here, with and without coincident frequencies.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include <perpgyro/solve/gyroscopic.hpp>

#include "support/eigen_reference.hpp"
#include "support/small_systems.hpp"

using namespace perpgyro;

namespace {

// Positive eigenfrequencies of K − ω²M + iωΩG with G(a, b) = I1: the 2N×2N Hermitian matrix
// [[0, S], [S, iΩ M^-1/2 G M^-1/2]], S = (M^-1/2 K M^-1/2)^1/2, has eigenvalues ±ω.
// Dynamic sizes: one instantiation of the eigensolvers serves every N (compile time).
std::vector<double> direct(const Eigen::MatrixXd& K, const Eigen::VectorXd& m, int a, int b,
                           double I1, double Omega) {
  using C = std::complex<double>;
  const Eigen::Index N = K.rows();
  const Eigen::VectorXd d = m.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd Kt = d.asDiagonal() * K * d.asDiagonal();
  const Eigen::MatrixXd S = perpgyro::linalg::self_adjoint(Kt).operatorSqrt();
  Eigen::MatrixXcd H = Eigen::MatrixXcd::Zero(2 * N, 2 * N);
  H.topRightCorner(N, N) = S.cast<C>();
  H.bottomLeftCorner(N, N) = S.cast<C>();
  H(N + a, N + b) = C(0, Omega * I1 * d(a) * d(b));
  H(N + b, N + a) = C(0, -Omega * I1 * d(a) * d(b));
  const auto ev = perpgyro_test::hermitian_eigenvalues(H.cast<std::complex<long double>>());
  std::vector<double> w(static_cast<std::size_t>(N));
  for (Eigen::Index i = 0; i < N; ++i) w[static_cast<std::size_t>(i)] = double(ev(N + i));
  return w;
}

// Random systems from one seed: sample n has K = XXᵀ + 0.1 I, masses in [0.2, 5] and a
// symmetric spinner (equal transverse inertias) at DOFs a, b.
template <int N>
struct RandomSystem {
  Eigen::Matrix<double, N, N> K;
  Eigen::Matrix<double, N, 1> m;
  int a = 0, b = 0;
  double I1 = 0;
  GyroscopicSolver<double, N> solver() const {
    return GyroscopicSolver<double, N>(
        gyroscopic_spectral_data<double, N, long double>(
            K.template cast<long double>().inverse(), m.template cast<long double>(), a, b, I1),
        SolverOptions{});
  }
  std::vector<double> direct(double Omega) const { return ::direct(K, m, a, b, I1, Omega); }
};

template <int N>
class RandomSystems {
 public:
  explicit RandomSystems(unsigned seed) : g_(seed) {}
  RandomSystem<N> next(int n) {
    RandomSystem<N> s;
    Eigen::Matrix<double, N, N> X;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) X(i, j) = n01_(g_);
    s.K = X * X.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity();
    for (int i = 0; i < N; ++i) s.m(i) = u_(g_);
    s.a = n % N;
    const int b = (n + 1 + n % (N - 1)) % N;
    s.b = b == s.a ? (s.a + 1) % N : b;
    s.m(s.b) = s.m(s.a);
    s.I1 = s.m(s.a) * u_(g_) / 2;
    return s;
  }

 private:
  std::mt19937_64 g_;
  std::normal_distribution<double> n01_;
  std::uniform_real_distribution<double> u_{0.2, 5};
};

template <int N>
void check_random_systems(unsigned seed) {
  RandomSystems<N> systems(seed);
  for (int n = 0; n < 30; ++n) {
    const RandomSystem<N> sys = systems.next(n);
    const GyroscopicSolver<double, N> solver = sys.solver();
    for (double Omega : {0.0, 0.3, 3.0, 30.0, 300.0}) {
      const auto s = solver.solve(Omega);
      const auto w = sys.direct(Omega);
      INFO("N = " << N << " sample " << n << " Omega " << Omega);
      REQUIRE(usable(s.status));
      for (int k = 0; k < N; ++k)
        REQUIRE(s.roots[k].omega == Approx(w[k]).epsilon(1e-13 * w[N - 1] / w[k] + 1e-12));
    }
  }
}

}  // namespace

// The count at many points at once (merged with the ascending poles when the points ascend,
// point by point otherwise) against the count at one point at a time, points on poles included.
template <int N>
void check_counts_side_by_side(unsigned seed) {
  RandomSystems<N> systems(seed);
  std::mt19937_64 g(seed + 100);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 30; ++n) {
    const RandomSystem<N> sys = systems.next(n);
    const GyroscopicSolver<double, N> solver = sys.solver();
    const SpectralData<double, N>& d = solver.spectral();
    REQUIRE(d.decoupled == 0);  // random systems: every mode reached
    for (double Omega : {0.3, 3.0, 30.0}) {
      const CharacteristicFunction<double, N> f(d, Omega);
      const double top = 2 * d.lambda[N - 1];
      std::array<double, 9> s;
      for (double& x : s) x = top * u(g);
      s[0] = d.mu_r[n % (N - 2)];  // exactly on a pole
      s[1] = d.nu_r[n % (N - 1)];
      for (int order = 0; order < 2; ++order) {
        if (order == 0) std::sort(s.begin(), s.end());
        else std::shuffle(s.begin(), s.end(), g);
        std::array<int, 9> together;
        f.count_moving(s, together);
        for (std::size_t k = 0; k < s.size(); ++k) {
          INFO("N = " << N << " sample " << n << " Omega " << Omega << " s " << s[k]);
          REQUIRE(together[k] == f.count_moving(s[k]));
        }
      }
    }
  }
}

TEST_CASE("counts at many points at once agree with one point at a time", "[gyroscopic]") {
  check_counts_side_by_side<3>(11);
  check_counts_side_by_side<4>(12);
  check_counts_side_by_side<5>(13);
  check_counts_side_by_side<6>(14);
}

TEST_CASE("generic solver matches a direct Hermitian eigensolve", "[gyroscopic]") {
  check_random_systems<3>(1);
  check_random_systems<4>(2);
  check_random_systems<5>(3);
  check_random_systems<6>(4);
}

namespace perpgyro {
// Each cold-start route on its own: 0 all roots at once (Aberth), 1 Laguerre one root after
// the other, 2 bisection on the count. False when the route gives up (bisection never does).
template <class T, int N>
struct ColdRoutes<GyroscopicSolver<T, N>> {
  static bool run(const GyroscopicSolver<T, N>& s, T Omega, int route, Spectrum<T, N>& out) {
    const CharacteristicFunction<T, N> f(s.d_, Omega, s.inv_);
    if (route == 0) return s.guessed(f, out);
    if (route == 1) return s.laguerre(f, out);
    s.bisection(f, out, Omega);
    return true;
  }
};
}  // namespace perpgyro

namespace {

template <int N>
void check_cold_routes(unsigned seed, std::array<int, 3>& accepted, int& points) {
  RandomSystems<N> systems(seed);
  for (int n = 0; n < 30; ++n) {
    const RandomSystem<N> sys = systems.next(n);
    const GyroscopicSolver<double, N> solver = sys.solver();
    for (double Omega : {0.03, 0.3, 3.0, 30.0, 300.0}) {
      const auto w = sys.direct(Omega);
      ++points;
      for (int route = 0; route < 3; ++route) {
        Spectrum<double, N> s;
        if (!ColdRoutes<GyroscopicSolver<double, N>>::run(solver, Omega, route, s)) continue;
        ++accepted[static_cast<std::size_t>(route)];
        INFO("N = " << N << " sample " << n << " Omega " << Omega << " route " << route);
        for (int k = 0; k < N; ++k) {
          REQUIRE(usable(s.roots[k].status));
          REQUIRE(s.roots[k].omega == Approx(w[k]).epsilon(1e-13 * w[N - 1] / w[k] + 1e-12));
        }
      }
    }
  }
}

}  // namespace

TEST_CASE("each cold-start route alone matches a direct Hermitian eigensolve", "[gyroscopic]") {
  // solve() takes the first route that the count accepts, so the fallbacks are rarely reached
  // through it: each is run here on its own (docs/equations.md §12.5).
  std::array<int, 3> accepted{};
  int points = 0;
  check_cold_routes<3>(11, accepted, points);
  check_cold_routes<4>(12, accepted, points);
  check_cold_routes<5>(13, accepted, points);
  check_cold_routes<6>(14, accepted, points);
  WARN("of " << points << " points, all at once accepted " << accepted[0] << ", Laguerre "
             << accepted[1] << ", bisection " << accepted[2]);
  CHECK(accepted[2] == points);
  CHECK(accepted[0] * 10 >= points * 9);  // the first route serves nearly every point
  CHECK(accepted[1] * 10 >= points * 9);
}

TEST_CASE("repeated frequencies of a symmetric system", "[gyroscopic]") {
  // Two identical uncoupled 2-DOF oscillators (DOFs 0, 2 and 1, 3), spinner pair (2, 3): at
  // Ω = 0 every frequency is double; any Ω splits the pairs.
  Eigen::Matrix4d K;
  K << 5, 0, -1, 0, 0, 5, 0, -1, -1, 0, 2, 0, 0, -1, 0, 2;
  const Eigen::Vector4d m(1, 1, 0.5, 0.5);
  const GyroscopicSolver<double, 4> solver(
      gyroscopic_spectral_data<double, 4, long double>(K.cast<long double>().inverse(),
                                                       m.cast<long double>(), 2, 3, 0.4),
      SolverOptions{});
  const auto at_rest = solver.solve(0.0);
  const auto w0 = direct(K, m, 2, 3, 0.4, 0.0);
  REQUIRE(at_rest.status == Status::multiple);
  for (int k = 0; k < 4; ++k) {
    CHECK(at_rest.roots[k].multiplicity == 2);
    CHECK(at_rest.roots[k].omega == Approx(w0[k]).epsilon(1e-14));
  }
  CHECK(at_rest.roots[0].omega == at_rest.roots[1].omega);
  CHECK(at_rest.roots[2].omega == at_rest.roots[3].omega);
  const auto spun = solver.solve(0.7);
  const auto w = direct(K, m, 2, 3, 0.4, 0.7);
  REQUIRE(spun.status == Status::ok);
  for (int k = 0; k < 4; ++k) CHECK(spun.roots[k].omega == Approx(w[k]).epsilon(1e-13));
  CHECK(spun.roots[1].omega > spun.roots[0].omega * (1 + 1e-3));
}

namespace {

// λ, μ and ν of systems whose stiffness splits into blocks (DOFs grouped at random, no coupling
// between groups, as the perpendicular gyroscope's {u, w, θy} and {v, θx, θz}): the spectral
// data solves each block once, and a block shared by two pencils once for both (§12.2). Each
// pencil must match Eigen's generalized eigensolver on the whole pencil.
template <int N>
void check_split_pencils(unsigned seed) {
  using MatX = perpgyro_test::MatrixXld;
  std::mt19937_64 g(seed);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u(0.2, 5);
  std::uniform_int_distribution<int> group_of(0, 1);
  double worst = 0;
  for (int n = 0; n < 200; ++n) {
    std::array<int, N> group{};
    for (int& x : group) x = group_of(g);
    Eigen::Matrix<double, N, N> X;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) X(i, j) = n01(g);
    Eigen::Matrix<double, N, N> K = X * X.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity();
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        if (group[i] != group[j]) K(i, j) = 0;
    Eigen::Matrix<double, N, 1> m;
    for (int i = 0; i < N; ++i) m(i) = u(g);
    const int a = n % N, b = (a + 1 + n % (N - 1)) % N;
    const Eigen::Matrix<long double, N, N> F = K.template cast<long double>().inverse();
    const auto d = gyroscopic_spectral_data<double, N, long double>(
        F, m.template cast<long double>(), a, b, 0.5L);
    // the reference pencils: all DOFs, a and b locked, b locked
    const auto reference = [&](auto keep) {
      const Eigen::Index k = static_cast<Eigen::Index>(keep.size());
      MatX Ks(k, k), Ms = MatX::Zero(k, k);
      for (Eigen::Index i = 0; i < k; ++i) {
        for (Eigen::Index j = 0; j < k; ++j) Ks(i, j) = K(keep[i], keep[j]);
        Ms(i, i) = m(keep[i]);
      }
      return perpgyro_test::pencil_eigenvalues(Ks, Ms);
    };
    std::vector<int> all, locked, b_locked;
    for (int i = 0; i < N; ++i) {
      all.push_back(i);
      if (i != a && i != b) locked.push_back(i);
      if (i != b) b_locked.push_back(i);
    }
    const auto l = reference(all), mu = reference(locked), nu = reference(b_locked);
    INFO("N = " << N << " sample " << n);
    REQUIRE(d.valid);
    const auto gap = [&](double mine, long double ref) {
      const double e = std::abs(mine / double(ref) - 1);
      worst = std::max(worst, e);
      return e;
    };
    for (int i = 0; i < N; ++i) CHECK(gap(d.lambda[i], l(i)) <= 1e-13);
    for (int i = 0; i < N - 2; ++i) CHECK(gap(d.mu[i], mu(i)) <= 1e-13);
    for (int i = 0; i < N - 1; ++i) CHECK(gap(d.nu[i], nu(i)) <= 1e-13);
  }
  WARN("split pencils, N = " << N << ": worst relative gap to the whole-pencil reference "
                             << worst);
}

}  // namespace

TEST_CASE("spectral data of split systems against each whole pencil", "[gyroscopic]") {
  check_split_pencils<6>(5);
  check_split_pencils<5>(6);
}
