// Edge cases with an exact answer: coincident roots (a branch crossing modes it does not
// couple to), a root at the end of the Ω grid, one-point grids, omax between grid points, Ω = 0
// exactly, and avoided crossings whose gap is far below 1e-6 of the frequency. The small
// systems are built so that their eigenfrequencies have closed forms; the perpendicular
// gyroscope itself is checked against the frame + Hermitian route where it enters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iomanip>
#include <vector>

#include <Eigen/Dense>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/solve/model_solver.hpp>
#include <perpgyro/solve/sweep.hpp>

#include "support/eigen_reference.hpp"
#include "support/small_systems.hpp"

using namespace perpgyro;
using LD = long double;

namespace {

template <int N>
GyroscopicSolver<double, N> system_of(const Eigen::Matrix<LD, N, N>& K,
                                      const Eigen::Matrix<LD, N, 1>& m, LD I1) {
  return GyroscopicSolver<double, N>(
      gyroscopic_spectral_data<double, N, LD>(K.inverse(), m, 0, 1, I1), SolverOptions{});
}

// A spinner pair (DOFs 0, 1: stiffness 4, inertia 1, I1 = 1) and two modes it does not
// reach (stiffness 1 and 16, mass 1). The pair's branches solve ω² ∓ Ωω − 4 = 0:
// ω = (√(Ω² + 16) ± Ω) / 2, so at Ω = 3 they are exactly 4 and 1 and cross the other two.
GyroscopicSolver<double, 4> crossing_system() {
  Eigen::Matrix<LD, 4, 1> k(4, 4, 1, 16);
  return system_of<4>(k.asDiagonal(), Eigen::Matrix<LD, 4, 1>::Ones(), 1);
}

std::array<double, 4> crossing_exact(double Omega) {
  const LD r = std::sqrt(LD(Omega) * Omega + 16), a = std::abs(LD(Omega));
  std::array<double, 4> w = {1.0, 4.0, double((r - a) / 2), double((r + a) / 2)};
  std::sort(w.begin(), w.end());
  return w;
}

// Every root present once, ascending, usable, at the exact value.
template <int N>
void check_exact(const Spectrum<double, N>& s, const std::array<double, N>& exact, double tol) {
  REQUIRE(usable(s.status));
  for (int k = 0; k < N; ++k) {
    INFO(std::setprecision(17) << "Omega = " << s.gyricity << ", branch " << k + 1 << ": " << s.roots[k].omega
                    << " vs exact " << exact[k] << ", status " << to_string(s.roots[k].status));
    REQUIRE(usable(s.roots[k].status));
    CHECK(std::abs(s.roots[k].omega / exact[k] - 1) <= tol);
    if (k) CHECK(s.roots[k].omega >= s.roots[k - 1].omega);
  }
}

bool identical(const Spectrum<double, 6>& a, const Spectrum<double, 6>& b) {
  if (a.status != b.status) return false;
  for (int k = 0; k < 6; ++k)
    if (a.roots[k].omega != b.roots[k].omega || a.roots[k].status != b.roots[k].status)
      return false;
  return true;
}

}  // namespace

TEST_CASE("coincident roots: a branch crossing two modes it does not reach", "[edge]") {
  const auto solver = crossing_system();
  // Ω = 3: the values 1, 1, 4, 4, each double; neither dropped nor duplicated into a wrong one.
  for (double Omega : {3.0, -3.0}) {
    const Spectrum<double, 4> s = solver.solve(Omega);
    check_exact<4>(s, {1, 1, 4, 4}, 1e-12);
  }
  // just beside the crossing the four are distinct and ordered, and still exact
  for (double Omega : {3 - 1e-7, 3 + 1e-7, 2.0, 10.0}) {
    const Spectrum<double, 4> s = solver.solve(Omega);
    check_exact<4>(s, crossing_exact(Omega), 1e-12);
  }
}

TEST_CASE("Omega = 0 exactly", "[edge]") {
  SECTION("the spinner pair is a double root, split linearly by any gyricity") {
    const auto solver = crossing_system();
    const Spectrum<double, 4> s = solver.solve(0.0);
    check_exact<4>(s, {1, 2, 2, 4}, 1e-14);
    CHECK(s.status == Status::multiple);
    CHECK(s.roots[1].multiplicity == 2);
    CHECK(s.roots[1].omega == s.roots[2].omega);
    const Spectrum<double, 4> z = solver.solve(-0.0);
    for (int k = 0; k < 4; ++k) CHECK(z.roots[k].omega == s.roots[k].omega);
    // the smallest positive gyricity: ω = 2 ± Ω/2 to first order, a double root of the
    // characteristic polynomial to double precision; the requested accuracy (1e-12) holds
    const double tiny = 1e-300;
    check_exact<4>(solver.solve(tiny), {1, 2, 2, 4}, 1e-12);
  }
  SECTION("the perpendicular gyroscope at rest: the frame model's non-spinning frequencies") {
    for (BaseKind base : {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate}) {
      Parameters<double> p;
      p.base = base;
      const Solver<double> solver(p);
      const Spectrum<double, 6> s = solver.solve(0.0);
      const std::array<double, 6> w = hermitian_eigenfrequencies(frame_tip_stiffness(p), p, 0.0);
      INFO(to_string(base));
      REQUIRE(s.status == Status::ok);  // docs/equations.md §18.4: six distinct frequencies at rest
      for (int k = 0; k < 6; ++k) CHECK(s.roots[k].omega == Approx(w[k]).epsilon(1e-10));
      CHECK(identical(solver.solve(-0.0), s));
      // continuity into Ω ≠ 0: the branches are even in Ω, so they move by O(Ω²)
      const Spectrum<double, 6> t = solver.solve(1e-200);
      for (int k = 0; k < 6; ++k) CHECK(t.roots[k].omega == Approx(s.roots[k].omega).epsilon(1e-13));
    }
  }
}

TEST_CASE("one-point grids", "[edge][sweep]") {
  const Solver<double> solver(Parameters<double>{});
  for (const Grid<double> g : {Grid<double>{5, 5, 1}, Grid<double>{0, 0.5, 1},
                               Grid<double>{-7, -7, 1e-300}, Grid<double>{1e6, 1e6, 1e6}}) {
    INFO("grid " << g.omin << " .. " << g.omax << " step " << g.step);
    REQUIRE_NOTHROW(g.validate());
    REQUIRE(g.size() == 1);
    const auto s = sweep(solver, g);
    REQUIRE(s.size() == 1);
    CHECK(s[0].gyricity == g.omin);
    CHECK(identical(s[0], solver.solve(g.omin)));
    std::size_t handed = 0;
    sweep_blocks(solver, g, [&](const Spectrum<double, 6>* b, std::size_t n) {
      handed += n;
      CHECK(identical(b[0], s[0]));
    });
    CHECK(handed == 1);
  }
}

TEST_CASE("omax between grid points, and on one", "[edge][sweep]") {
  struct Case {
    Grid<double> g;
    std::size_t points;
  };
  // omin + i·step for every i with omin + i·step <= omax: the decimal points land on omax
  // (0.3 with step 0.1), and a point a hair above omax is left out (issue 17)
  const Case cases[] = {
      {{0, 2.5, 1}, 3},          {{0, 3, 1}, 4},           {{-1, 1, 0.3}, 7},
      {{0, 0.3, 0.1}, 4},        {{0, 3 - 1e-8, 1}, 3},    {{0, 3 - 1e-11, 1}, 3},
      {{-1, 1, 0.5}, 5},         {{0, 1599.5, 1}, 1600},   {{10, 10.999999, 1}, 1},
  };
  for (const Case& c : cases) {
    INFO("grid " << c.g.omin << " .. " << c.g.omax << " step " << c.g.step);
    REQUIRE(c.g.size() == c.points);
    const double last = c.g.at(c.points - 1);
    CHECK(last <= c.g.omax);
    CHECK(c.g.at(c.points) > c.g.omax);
  }
  // Ω = 0 on a grid through zero is exactly zero, and the sweep there is the solve at rest
  const Grid<double> through_zero{-1, 1, 0.5};
  REQUIRE(through_zero.at(2) == 0.0);
  const Solver<double> solver(Parameters<double>{});
  const auto s = sweep(solver, through_zero);
  CHECK(identical(s[2], solver.solve(0.0)));
  // even in Ω: exactly for single solves; in the sweep, whose points continue from the previous
  // ones (Ω = 1 from −0.5 .. 0.5, Ω = −1 cold), to the requested accuracy
  CHECK(identical(solver.solve(-1.0), solver.solve(1.0)));
  for (int k = 0; k < 6; ++k)
    CHECK(std::abs(s[0].roots[k].omega / s[4].roots[k].omega - 1) <= 1e-12);
}

TEST_CASE("a root at the end of the grid", "[edge][sweep]") {
  // The grid 0 .. 3 ends exactly at the crossing of crossing_system(): the last point has the
  // double roots 1 and 4. Blocks of 4 leave the last point alone in its block.
  const auto solver = crossing_system();
  const Grid<double> g{0, 3, 0.25};
  REQUIRE(g.size() == 13);
  REQUIRE(g.at(12) == 3.0);
  const auto all = sweep(solver, g, 2);
  REQUIRE(all.size() == 13);
  for (std::size_t i = 0; i < all.size(); ++i) check_exact<4>(all[i], crossing_exact(g.at(i)), 1e-12);
  check_exact<4>(all.back(), {1, 1, 4, 4}, 1e-12);
  std::size_t at = 0;
  sweep_blocks(
      solver, g,
      [&](const Spectrum<double, 4>* b, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i, ++at)
          for (int k = 0; k < 4; ++k) CHECK(b[i].roots[k].omega == all[at].roots[k].omega);
      },
      1, 4);
  CHECK(at == 13);
}

TEST_CASE("avoided crossings with gaps far below 1e-6: resolved or flagged", "[edge]") {
  // The spinner pair coupled by a spring c: K = [[1, c], [c, 1]], unit inertias, I1 = 1, and a
  // mode at 10 rad/s it does not reach. det = (1 − s)² − c² − sΩ² with s = ω², so
  // s± = (2 + Ω² ± √(Ω⁴ + 4Ω² + 4c²)) / 2 (the smaller as (1 − c²) / s+): at Ω = 0 the two
  // branches are √(1 ± c), a relative gap of c, and it widens as Ω grows (an avoided crossing
  // of the two gyroscopic branches, whose crossing c = 0 would make exact at Ω = 0).
  int resolved = 0, flagged = 0;
  for (double c : {1e-6, 1e-8, 1e-10, 1e-12, 1e-14}) {
    Eigen::Matrix<LD, 3, 3> K = Eigen::Matrix<LD, 3, 3>::Zero();
    K(0, 0) = K(1, 1) = 1;
    K(0, 1) = K(1, 0) = c;
    K(2, 2) = 100;
    const auto solver = system_of<3>(K, Eigen::Matrix<LD, 3, 1>::Ones(), 1);
    for (double Omega : {0.0, 0.1 * c, c, 10 * c, 1e-3}) {
      const LD O2 = LD(Omega) * Omega, b = 2 + O2;
      const LD hi = (b + std::sqrt(O2 * O2 + 4 * O2 + 4 * LD(c) * c)) / 2;
      const LD lo = (1 - LD(c) * c) / hi;
      const double w_lo = double(std::sqrt(lo)), w_hi = double(std::sqrt(hi));
      const Spectrum<double, 3> s = solver.solve(Omega);
      INFO("c = " << c << ", Omega = " << Omega << ": " << s.roots[0].omega << " "
                  << s.roots[1].omega << " vs " << w_lo << " " << w_hi << ", status "
                  << to_string(s.roots[0].status) << " " << to_string(s.roots[1].status));
      REQUIRE(usable(s.status));
      CHECK(s.roots[2].omega == Approx(10).epsilon(1e-14));
      const Root<double>&r0 = s.roots[0], &r1 = s.roots[1];
      if (r0.status == Status::ok && r1.status == Status::ok) {
        // resolved: two roots at the requested accuracy, in order, with one root below their
        // midpoint by an independent inertia count of P(ω)
        ++resolved;
        CHECK(std::abs(r0.omega / w_lo - 1) <= 1e-12);
        CHECK(std::abs(r1.omega / w_hi - 1) <= 1e-12);
        CHECK(r0.omega <= r1.omega);
        if (w_hi > w_lo * (1 + 1e-11)) {
          const LD mid = std::sqrt(LD(r0.omega) * r1.omega);
          Eigen::Matrix<std::complex<LD>, 3, 3> P = (K - mid * mid * Eigen::Matrix<LD, 3, 3>::Identity()).cast<std::complex<LD>>();
          P(0, 1) += std::complex<LD>(0, mid * Omega);
          P(1, 0) -= std::complex<LD>(0, mid * Omega);
          const auto ev = perpgyro_test::hermitian_eigenvalues(P);
          int below = 0;
          for (int i = 0; i < 3; ++i) below += ev(i) < 0;
          CHECK(below == 1);
          CHECK(r0.omega < r1.omega);
        }
      } else {
        // flagged: the status says the pair is not resolved to the request, and the values
        // still hold what the status promises (1e-6)
        ++flagged;
        CHECK((r0.status != Status::ok || r1.status != Status::ok));
        CHECK(std::abs(r0.omega / w_lo - 1) <= 1e-6);
        CHECK(std::abs(r1.omega / w_hi - 1) <= 1e-6);
      }
    }
  }
  WARN("avoided crossings, gaps 1e-6 .. 1e-14: " << resolved << " resolved, " << flagged
                                                 << " flagged");
  CHECK(resolved + flagged == 25);
}

TEST_CASE("a weakly coupled mode crossed by a gyroscopic branch: swept and single solves",
          "[edge][sweep]") {
  // The spinner pair of crossing_system (stiffness 4, I1 = 1) and a mode of stiffness 1 tied to
  // DOF 0 by a spring e. det = (1 − s)((4 − s)² − sΩ²) − e²(4 − s): a cubic in s = ω², solved
  // here in long double from its companion matrix. At Ω = 3 the lower pair branch crosses
  // ω = 1, and the coupling opens an avoided crossing of relative width about e. Its λ and μ
  // differ by about e²/3 relative: e = 5.5e-7 (1e-13) stays in the solver's polynomial, e = 2e-8
  // (1.3e-16, below what rounding to double resolves) is taken out as a decoupled mode whose
  // coupling is checked at every Ω. Every point, swept (continued from its neighbours) and
  // solved alone, must hold what its status promises against the cubic.
  for (const double e : {5.5e-7, 2e-8}) {
    Eigen::Matrix<LD, 3, 3> K = Eigen::Matrix<LD, 3, 3>::Zero();
    K(0, 0) = K(1, 1) = 4;
    K(2, 2) = 1;
    K(0, 2) = K(2, 0) = e;
    const auto solver = system_of<3>(K, Eigen::Matrix<LD, 3, 1>::Ones(), 1);
    const Grid<double> grid{2.9, 3.1, 1e-3};
    const auto swept = sweep(solver, grid, 1);
    int resolved = 0, flagged = 0, far_ok = 0, far = 0;
    for (std::size_t i = 0; i < swept.size(); ++i) {
      const double Omega = grid.at(i);
      const LD O2 = LD(Omega) * Omega, e2 = LD(e) * e;
      Eigen::Matrix<LD, 3, 3> C = Eigen::Matrix<LD, 3, 3>::Zero();  // s³ + a s² + b s + c
      C(1, 0) = C(2, 1) = 1;
      C(0, 2) = 16 - 4 * e2;
      C(1, 2) = -(24 + O2 - e2);
      C(2, 2) = 9 + O2;
      std::array<LD, 3> s;
      const auto ev = perpgyro_test::general_eigenvalues(C);
      for (int k = 0; k < 3; ++k) s[k] = ev(k).real();
      std::sort(s.begin(), s.end());
      for (LD& x : s)  // Newton in long double: the companion's rounding off the close pair
        for (int it = 0; it < 4; ++it) {
          const LD g = ((x - C(2, 2)) * x - C(1, 2)) * x - C(0, 2);
          const LD dg = (3 * x - 2 * C(2, 2)) * x - C(1, 2);
          x -= g / dg;
        }
      for (const Spectrum<double, 3>& sp : {swept[i], solver.solve(Omega)}) {
        INFO("e = " << e << ", Omega = " << std::setprecision(17) << Omega << ": "
                    << sp.roots[0].omega << " " << sp.roots[1].omega << " " << sp.roots[2].omega
                    << " vs " << double(std::sqrt(s[0])) << " " << double(std::sqrt(s[1]))
                    << " " << double(std::sqrt(s[2])) << ", status " << to_string(sp.status));
        REQUIRE(usable(sp.status));
        for (int k = 0; k < 3; ++k) {
          const double err = double(std::abs(LD(sp.roots[k].omega) / std::sqrt(s[k]) - 1));
          CHECK(err <= (sp.roots[k].status == Status::ok ? 1e-12 : 1e-6));
        }
        (sp.status == Status::ok ? resolved : flagged) += 1;
        if (std::abs(Omega - 3) > 0.01) ++far, far_ok += sp.status == Status::ok;
      }
    }
    WARN("weak coupling e = " << e << ": " << resolved << " spectra resolved, " << flagged
                              << " flagged");
    CHECK(far_ok == far);  // away from the crossing nothing is flagged
  }
}
