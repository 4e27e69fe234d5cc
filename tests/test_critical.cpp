// Critical speeds from the Hermitian pencil (K, M − (i/k)G), checked against the determinant
// solver (an independent route): every crossing lies on its branch, and a fine Ω scan of
// ω_b(Ω) − kΩ finds the same crossings and no others; the disc-like spinner loses exactly the
// nutation branch's crossing at k = 1; and the crossings against the pencil in 50 digits next
// to k = I1/I0, at extreme k and at extreme stiffness and inertia contrasts.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>


#include "support/mp50_linalg.hpp"

#include <Eigen/Eigenvalues>
#include <perpgyro/analysis/critical.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using perpgyro_test::MatrixX50;
using perpgyro_test::VectorX50;
using perpgyro_test::cholesky50;
using perpgyro_test::multiply50;
using perpgyro_test::symmetric_eigenvalues50;
using P = Parameters<double>;

namespace {

template <class SolverT>
void check_on_branches(const SolverT& solver, double k, int expected_count) {
  constexpr int N = SolverT::branches;
  const auto cs = critical_speeds(solver, k);
  INFO("order k = " << k);
  REQUIRE(cs.count == expected_count);
  REQUIRE(cs.status == Status::ok);
  for (int i = 0; i < cs.count; ++i) {
    const auto& c = cs.crossings[i];
    INFO("crossing " << i << " Omega = " << c.gyricity << " omega = " << c.omega);
    REQUIRE(c.status == Status::ok);
    REQUIRE(c.branch == i + 1);  // ascending ω, crossing i is on branch i (critical.hpp)
    REQUIRE(c.omega == Approx(k * c.gyricity).epsilon(1e-15));
    const auto s = solver.solve(c.gyricity);
    REQUIRE(usable(s.roots[i].status));
    const double rel = std::abs(s.roots[i].omega / (k * c.gyricity) - 1);
    INFO("relative distance of the branch from the line: " << rel);
    REQUIRE(rel < 1e-12);
    if (i > 0) REQUIRE(c.gyricity > cs.crossings[i - 1].gyricity);
  }
  if (expected_count < N) REQUIRE(cs.missing_branch == N);
  else REQUIRE(cs.missing_branch == 0);
}

// Sign changes of ω_b(Ω) − kΩ on a fine grid up to 3× the last crossing (or Omega_max):
// per branch, the brackets found. The grid is geometric near zero and fine everywhere.
template <class SolverT>
std::vector<std::vector<double>> scan(const SolverT& solver, double k, double omega_max,
                                      int points) {
  constexpr int N = SolverT::branches;
  std::vector<std::vector<double>> found(N);
  std::array<double, N> prev{};
  double prev_gyricity = 0;
  for (int i = 0; i <= points; ++i) {
    const double gyricity = omega_max * i / points;
    const auto s = solver.solve(gyricity);
    for (int b = 0; b < N; ++b) {
      REQUIRE(usable(s.roots[b].status));
      const double d = s.roots[b].omega - k * gyricity;
      if (i > 0 && (d > 0) != (prev[b] > 0)) found[b].push_back((prev_gyricity + gyricity) / 2);
      prev[b] = d;
    }
    prev_gyricity = gyricity;
  }
  return found;
}

template <class SolverT>
void check_scan(const SolverT& solver, double k, int points) {
  constexpr int N = SolverT::branches;
  const auto cs = critical_speeds(solver, k);
  double last = 0;
  for (int i = 0; i < cs.count; ++i) last = std::max(last, cs.crossings[i].gyricity);
  const double range = 3 * last;
  const auto found = scan(solver, k, range, points);
  const double h = range / points;
  for (int b = 0; b < N; ++b) {
    INFO("branch " << b + 1 << ", k = " << k);
    const bool crosses = b < cs.count;
    REQUIRE(found[b].size() == (crosses ? 1u : 0u));
    if (crosses) REQUIRE(std::abs(found[b][0] - cs.crossings[b].gyricity) <= h);
  }
}

}  // namespace

TEST_CASE("critical speeds at Table 1 lie on their branches", "[critical]") {
  for (BaseKind base : perpgyro_test::closed_form_bases) {
    P p;
    p.base = base;
    INFO(to_string(base));
    const Solver<double> solver(p);
    // (not k = 0.5: there I1/k = I0, the edge case tested below)
    for (double k : {1.0, 3.0, 0.6, 7.0}) check_on_branches(solver, k, 6);
    check_on_branches(ExCtbcSolver<double>(p), 1.0, 6);
    check_on_branches(ParallelSolver<double>(p), 1.0, 5);
    check_on_branches(ParallelSolver<double>(p), 3.0, 5);
  }
}

TEST_CASE("a fine Omega scan finds exactly the same crossings", "[critical]") {
  P p;
  for (double k : {1.0, 3.0}) check_scan(Solver<double>(p), k, 20000);
  p.base = BaseKind::circular_plate;
  check_scan(Solver<double>(p), 1.0, 20000);
  check_scan(ParallelSolver<double>(p), 1.0, 20000);
}

TEST_CASE("disc-like spinner: the nutation branch never meets omega = Omega", "[critical]") {
  P p;
  p.I1 = 6;  // I1 > I0 = 4 (and < 2 I0, a rigid body)
  const Solver<double> solver(p);
  const auto cs = critical_speeds(solver, 1.0);
  REQUIRE(cs.count == 5);
  REQUIRE(cs.missing_branch == 6);
  REQUIRE(cs.missing == NoCrossing::nutation_above);
  check_on_branches(solver, 1.0, 5);
  check_scan(solver, 1.0, 20000);
  // far out the nutation branch is still above the line, its slope near I1/I0 = 1.5
  const auto far = solver.solve(1e6);
  REQUIRE(far.roots[5].omega > 1e6);
  REQUIRE(far.roots[5].omega / 1e6 == Approx(1.5).epsilon(1e-4));
  // at k = 3 the line is steeper than the nutation slope: all six cross it
  check_on_branches(solver, 3.0, 6);
  check_scan(solver, 3.0, 20000);
  // with I1 < I0 all six cross the line at k = 1
  p.I1 = 3.9;
  check_on_branches(Solver<double>(p), 1.0, 6);
  // exactly on I1/k = I0 the nutation branch meets the line only at infinity
  p.I1 = 4;
  const auto edge = critical_speeds(Solver<double>(p), 1.0);
  REQUIRE(edge.count == 5);
  REQUIRE(edge.missing == NoCrossing::nutation_parallel);
  // and the parallel model alike
  P q;
  q.I1 = 6;
  check_on_branches(ParallelSolver<double>(q), 1.0, 4);
  check_scan(ParallelSolver<double>(q), 1.0, 20000);
}

TEST_CASE("critical speeds on random parameter sets", "[critical]") {
  std::mt19937_64 g(20260913);
  for (int n = 0; n < 40; ++n) {
    const BaseKind base = perpgyro_test::closed_form_bases[n % 3];
    const P p = perpgyro_test::random_parameters(g, base);
    const double k = std::array<double, 4>{0.5, 1, 2, 3}[n % 4];
    INFO("set " << n << " I1/I0 = " << p.I1 / p.I0 << " k = " << k);
    const int expected = p.I1 / p.I0 < k ? 6 : 5;
    check_on_branches(Solver<double>(p), k, expected);
    check_on_branches(ParallelSolver<double>(p), k, expected - 1);
  }
}

TEST_CASE("critical_speeds rejects a non-positive order", "[critical]") {
  const Solver<double> solver(P{});
  REQUIRE_THROWS_AS(critical_speeds(solver, 0.0), std::invalid_argument);
  REQUIRE_THROWS_AS(critical_speeds(solver, -1.0), std::invalid_argument);
  REQUIRE_THROWS_AS(critical_speeds(solver, std::nan("")), std::invalid_argument);
}

namespace {

// The crossings ω = 1/√σ, ascending, σ > 0 the eigenvalues of Rᵀ (M − (i/k) G) R with F = R Rᵀ,
// in 50 digits from the solver's own flexibility (docs/equations.md §17.1): the Hermitian
// matrix A + iB as the real symmetric [[A, −B], [B, A]], whose eigenvalues come in pairs.
template <class SolverT>
std::vector<double> crossings50(const SolverT& solver, double k) {
  constexpr int N = SolverT::branches;
  using MX = MatrixX50;
  const auto sys = solver.system();
  MX F(N, N), M = MX::Zero(N, N), G = MX::Zero(N, N);
  for (int i = 0; i < N; ++i) {
    M(i, i) = mp50(sys.mass(i));
    for (int j = 0; j < N; ++j) F(i, j) = (mp50(sys.F(i, j)) + mp50(sys.F(j, i))) / 2;
  }
  G(sys.a, sys.b) = mp50(sys.I1);
  G(sys.b, sys.a) = -mp50(sys.I1);
  MX R;
  REQUIRE(cholesky50(F, R));
  const MX Rt = R.transpose();
  const MX A = multiply50(multiply50(Rt, M), R), B = -multiply50(multiply50(Rt, G), R) / mp50(k);
  MX E(2 * N, 2 * N);
  E << A, -B, B, A;
  const VectorX50 ev = symmetric_eigenvalues50(E);
  std::vector<double> omega;
  for (int i = 2 * N - 1; i >= 0; i -= 2)
    if (ev(i) > 0) omega.push_back(static_cast<double>(1 / boost::multiprecision::sqrt(ev(i))));
  return omega;
}

// Every crossing's ω against the 50-digit pencil, to `tol` relative; `count` of them.
template <class SolverT>
void check_against_50_digits(const SolverT& solver, double k, int count, double tol) {
  const auto cs = critical_speeds(solver, k);
  const std::vector<double> want = crossings50(solver, k);
  INFO("order k = " << k);
  REQUIRE(cs.count == count);
  REQUIRE(static_cast<int>(want.size()) >= count);
  for (int i = 0; i < count; ++i) {
    INFO("crossing " << i << ": " << cs.crossings[i].omega << " against " << want[i]);
    REQUIRE(std::abs(cs.crossings[i].omega / want[i] - 1) <= tol);
  }
}

}  // namespace

TEST_CASE("crossings next to k = I1/I0 keep their digits and their count", "[critical]") {
  // docs/equations.md §17.3: the nutation crossing's s grows as 1/(1 − g), g = I1/(k I0), and
  // 1 − g formed from the rounded g (through √I0 · √I0) lost 1.8e-11 of ω at 1 − g = 1e-9,
  // 1.2e-4 at I0 = I1 = 3 and k one ulp above 1, and 3.9e-4 at I0 = 0.1, I1 = 0.3, k = 3
  // (I1/I0 is 9e-17 below 3 in the doubles given); from one fused k I0 − I1 they keep 1e-16.
  P p;
  check_against_50_digits(Solver<double>(p), 0.5 * (1 + 1e-9), 6, 1e-15);
  check_against_50_digits(ParallelSolver<double>(p), 0.5 * (1 + 1e-12), 5, 1e-15);
  p.I0 = 3, p.I1 = 3;
  check_against_50_digits(Solver<double>(p), std::nextafter(1.0, 2.0), 6, 1e-15);
  // exactly on the edge: √3 · √3 rounded made g ≠ 1, and the old count 6 (a sixth crossing
  // from rounding) with no missing branch
  const auto edge = critical_speeds(Solver<double>(p), 1.0);
  REQUIRE(edge.count == 5);
  REQUIRE(edge.missing == NoCrossing::nutation_parallel);
  check_against_50_digits(Solver<double>(p), std::nextafter(1.0, 0.0), 5, 1e-15);
  p.I0 = 0.1, p.I1 = 0.3;
  check_against_50_digits(Solver<double>(p), 3.0, 6, 1e-15);
  // one ulp below 3 the line is below the nutation slope: no sixth crossing
  const auto below = critical_speeds(Solver<double>(p), std::nextafter(3.0, 0.0));
  REQUIRE(below.count == 5);
  REQUIRE(below.missing == NoCrossing::nutation_above);
}

TEST_CASE("crossings at extreme orders and contrasts against the pencil in 50 digits",
          "[critical]") {
  // k → 0 and k → ∞ and a disc-like spinner (I1 > I0) cancel nothing: 2e-18 in extended
  // precision. A wide spectrum did: the high form's K̃^{1/2}, built from F̃'s eigenvectors, lost
  // 5.6e-8 with both beams' G 1e12 times smaller, 8.8e-8 at I0 = 1e12, 2.1e-9 at m = 1e-10; with
  // K̃ = R⁻* R⁻¹ (a triangular solve) 3.9e-13, 4e-19 and 5e-19 (docs/equations.md §17.3).
  P p;
  const Solver<double> table1(p);
  for (double k : {1e-10, 1e-3, 1e3, 1e15})
    check_against_50_digits(table1, k, k < 0.5 ? 5 : 6, 1e-15);
  P disc;
  disc.I1 = 7.9;
  check_against_50_digits(Solver<double>(disc), 0.01, 5, 1e-15);
  check_against_50_digits(Solver<double>(disc), 1.0, 5, 1e-15);
  P soft = p;
  soft.G_x *= 1e-12, soft.G_z *= 1e-12;
  check_against_50_digits(Solver<double>(soft), 1.0, 6, 2e-12);
  P heavy = p;
  heavy.I0 = 1e12, heavy.I1 = 1;
  check_against_50_digits(Solver<double>(heavy), 1.0, 6, 1e-15);
  P light = p;
  light.m = 1e-10;
  check_against_50_digits(Solver<double>(light), 1.0, 6, 1e-15);
}
