// Critical speeds from the Hermitian pencil (K, M − (i/k)G), checked against the determinant
// solver (an independent route): every crossing lies on its branch, and a fine Ω scan of
// ω_b(Ω) − kΩ finds the same crossings and no others; the disc-like spinner loses exactly the
// nutation branch's crossing at k = 1.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <perpgyro/analysis/critical.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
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
