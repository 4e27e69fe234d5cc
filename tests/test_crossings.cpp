// Avoided crossings: the locator on a 2×2 Hermitian family whose avoided crossing is known in
// closed form, the closed-form branch slopes against central differences of the solver, and the
// located minima of the real model against finite differences and the paper's figure 3.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <perpgyro/analysis/crossings.hpp>
#include <perpgyro/model/parallel.hpp>

using namespace perpgyro;

namespace synthetic {

// The eigenvalues of [[a + β(Ω − Ω0), γ], [γ, a − β(Ω − Ω0)]]: a ∓ √(β²(Ω − Ω0)² + γ²). Their
// gap 2√(β²(Ω − Ω0)² + γ²) has its minimum 2γ at Ω0; γ = 0 makes an exact crossing.
struct TwoLevel {
  static constexpr int branches = 2;
  using spectrum_type = Spectrum<double, 2>;
  using real_type = double;
  double a, beta, gamma, omega0;
  SolverOptions opt{};

  const SolverOptions& options() const { return opt; }
  double half_gap(double x) const { return std::hypot(beta * (x - omega0), gamma); }
  spectrum_type solve(double x) const {
    spectrum_type s;
    s.gyricity = x;
    s.roots[0].omega = a - half_gap(x);
    s.roots[1].omega = a + half_gap(x);
    for (auto& r : s.roots) r.status = Status::ok;
    s.status = Status::ok;
    return s;
  }
};

// Found by argument-dependent lookup from the locator: the Hellmann–Feynman slopes.
std::array<double, 2> branch_slopes(const TwoLevel& t, const TwoLevel::spectrum_type& s) {
  const double d = t.beta * t.beta * (s.gyricity - t.omega0) / t.half_gap(s.gyricity);
  return {-d, d};
}

}  // namespace synthetic

namespace {

template <class S>
double gap(const S& solver, int lower, double x) {
  const auto s = solver.solve(x);
  return s.roots[lower].omega - s.roots[lower - 1].omega;
}

template <class T>
const GapMinimum<T>* find(const std::vector<GapMinimum<T>>& v, int lower) {
  for (const auto& m : v)
    if (m.lower == lower) return &m;
  return nullptr;
}

}  // namespace

TEST_CASE("2x2 Hermitian family: the avoided crossing in closed form", "[crossings]") {
  // Ω0 off the grid, an irrational-looking position inside a cell
  const synthetic::TwoLevel t{100, 0.37, 0.8, 41.2345678912345};
  const Grid<double> grid{0, 100, 1};
  const auto found = gap_minima(t, grid);
  REQUIRE(found.size() == 1);
  const auto& m = found.front();
  INFO("Omega* = " << m.gyricity << ", gap = " << m.gap);
  CHECK(m.lower == 1);
  CHECK(m.kind == CrossingKind::avoided);
  CHECK(std::abs(m.gyricity - t.omega0) <= 1e-9);
  CHECK(m.gyricity_error <= 1e-9);
  CHECK(m.gap == Approx(2 * t.gamma).epsilon(1e-14));
  CHECK(m.status == Status::ok);

  SECTION("a coarse grid whose cell holds the minimum near its edge") {
    const auto coarse = gap_minima(t, Grid<double>{0, 100, 7});
    REQUIRE(coarse.size() == 1);
    CHECK(std::abs(coarse.front().gyricity - t.omega0) <= 1e-9);
  }
  SECTION("a minimum beyond the grid: reported at its end, not located") {
    const auto end = gap_minima(t, Grid<double>{0, 30, 0.5});
    REQUIRE(end.size() == 1);
    CHECK(end.front().kind == CrossingKind::at_end);
    CHECK(end.front().gyricity == 30);
    CHECK(end.front().gap == Approx(2 * t.half_gap(30)).epsilon(1e-15));
  }
  SECTION("a wider tolerance stops earlier") {
    CrossingOptions o;
    o.tolerance = 1e-3;
    const auto loose = gap_minima(t, grid, o);
    REQUIRE(loose.size() == 1);
    CHECK(std::abs(loose.front().gyricity - t.omega0) <= 1e-3);
    CHECK(loose.front().evaluations <= m.evaluations);
  }
}

TEST_CASE("2x2 Hermitian family: an exact crossing has gap 0", "[crossings]") {
  const synthetic::TwoLevel t{100, 0.37, 0.0, 58.7654321098765};
  const auto found = gap_minima(t, Grid<double>{0, 100, 1});
  REQUIRE(found.size() == 1);
  const auto& m = found.front();
  INFO("Omega* = " << m.gyricity << ", gap = " << m.gap);
  CHECK(m.kind == CrossingKind::crossing);
  CHECK(std::abs(m.gyricity - t.omega0) <= 1e-9);
  CHECK(m.gap <= 2 * t.beta * 1e-9);  // |gap| = 2β|Ω − Ω0|
}

TEST_CASE("branch slopes: closed form against central differences of the solver",
          "[crossings]") {
  Parameters<double> p;
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate}) {
    p.base = base;
    const Solver<double> solver(p);
    for (double x : {-120.0, 7.5, 53.0, 400.0, 1330.0, 20000.0}) {
      const auto slopes = branch_slopes(solver, solver.solve(x));
      // h balances the truncation (∝ h²) and the rounding of the roots (∝ 1/h)
      const double h = 1e-3 * std::max(1.0, std::abs(x) / 100);
      const auto up = solver.solve(x + h), down = solver.solve(x - h);
      for (int k = 0; k < 6; ++k) {
        const double cd = (up.roots[k].omega - down.roots[k].omega) / (2 * h);
        INFO("base " << to_string(base) << ", Omega = " << x << ", branch " << k + 1);
        CHECK(slopes[k] == Approx(cd).epsilon(1e-6).margin(1e-9));
      }
    }
    const auto at_rest = branch_slopes(solver, solver.solve(0.0));
    for (double s : at_rest) CHECK(s == 0);  // every branch is even in Ω
  }
}

TEST_CASE("figure 3 (clamped, L = 0.5 m): avoided crossings, located", "[crossings]") {
  const Solver<double> solver(Parameters<double>{});
  const auto found = gap_minima(solver, Grid<double>{0, 1600, 1});
  // The paper: none of the six branches cross; branches 1-2 nearly meet at Ω = 0 and 2-3 at
  // small Ω, both avoided crossings.
  for (const auto& m : found) {
    INFO("pair " << m.lower << "-" << m.lower + 1 << " at " << m.gyricity);
    CHECK(m.kind != CrossingKind::crossing);
    CHECK(m.kind != CrossingKind::not_located);
    CHECK(m.gap > 0.01 * m.omega_upper);
  }
  const auto* one_two = find(found, 1);
  REQUIRE(one_two);
  CHECK(one_two->gyricity == 0);
  CHECK(one_two->kind == CrossingKind::avoided);
  const auto* two_three = find(found, 2);
  REQUIRE(two_three);
  REQUIRE(two_three->kind == CrossingKind::avoided);
  const double x = two_three->gyricity;
  INFO("2-3: Omega* = " << x << ", gap = " << two_three->gap);
  CHECK(x > 0);
  CHECK(x < 100);
  CHECK(two_three->gyricity_error <= 1e-9);

  // Independent of the closed-form slopes: the gap from the solver's values alone. Its central
  // difference at Ω* vanishes (to the truncation, ~1e-9, and rounding, ~1e-10) ...
  const double h = 1e-4;
  const double slope = (gap(solver, 2, x + h) - gap(solver, 2, x - h)) / (2 * h);
  CHECK(std::abs(slope) < 1e-7);
  // ... it changes sign across Ω* ± 1e-5 ...
  for (double d : {-1e-5, 1e-5}) {
    const double s = (gap(solver, 2, x + d + h) - gap(solver, 2, x + d - h)) / (2 * h);
    CHECK(s * d > 0);
  }
  // ... and the gap is larger on both sides.
  for (double d : {-1e-2, 1e-2, -1.0, 1.0}) CHECK(gap(solver, 2, x + d) > two_three->gap);
  // every located interior minimum is one of the grid's: below its neighbours on the grid
  for (const auto& m : found)
    if (m.kind == CrossingKind::avoided && m.gyricity > 0) {
      const double at = std::round(m.gyricity);
      CHECK(m.gap <= gap(solver, m.lower, at));
      CHECK(gap(solver, m.lower, at - 2) > m.gap);
      CHECK(gap(solver, m.lower, at + 2) > m.gap);
    }
}

TEST_CASE("paper §6c: on a circular plate the upper avoided crossing moves lower in omega "
          "and Omega", "[crossings]") {
  Parameters<double> p;
  const auto clamped = gap_minima(Solver<double>(p), Grid<double>{0, 1600, 2});
  p.base = BaseKind::circular_plate;
  const auto plate = gap_minima(Solver<double>(p), Grid<double>{0, 1600, 2});
  const auto* c = find(clamped, 5);
  const auto* q = find(plate, 5);
  REQUIRE(c);
  REQUIRE(q);
  REQUIRE(c->kind == CrossingKind::avoided);
  REQUIRE(q->kind == CrossingKind::avoided);
  INFO("clamped " << c->gyricity << " rad/s, plate " << q->gyricity << " rad/s");
  CHECK(q->gyricity < c->gyricity);
  CHECK(q->omega_upper < c->omega_upper);
}

TEST_CASE("parallel gyroscope: the nutation branch crosses the axial mode exactly",
          "[crossings]") {
  // The axial mode does not feel the gyroscope: ω_a = √(E_x A_x / (H m)) on a clamped base.
  const Parameters<double> p;
  const double axial = std::sqrt(p.E_x * M_PI * p.a_x * p.a_x / (p.H * p.m));
  const ParallelSolver<double> solver(p);
  const auto found = gap_minima(solver, Grid<double>{0, 30000, 10});
  const auto* m = find(found, 4);
  REQUIRE(m);
  INFO("Omega* = " << m->gyricity << ", gap = " << m->gap);
  CHECK(m->kind == CrossingKind::crossing);
  CHECK(m->gap < 1e-12 * axial * 1e3);
  CHECK(m->omega_lower == Approx(axial).epsilon(1e-12));
  // a kink: the gap grows linearly away from Ω*, as |ω_nutation − ω_a|
  const double g1 = gap(solver, 4, m->gyricity + 1e-2), g2 = gap(solver, 4, m->gyricity + 2e-2);
  CHECK(g2 / g1 == Approx(2).epsilon(1e-4));
  // at Ω = 0 the two bending planes are alike: double roots, gap 0 (docs/equations.md §14)
  const auto* rest = find(found, 1);
  REQUIRE(rest);
  CHECK(rest->gyricity == 0);
  CHECK(rest->kind == CrossingKind::crossing);
}

TEST_CASE("rounding makes no minima where the gaps are flat", "[crossings]") {
  // Far above the last avoided crossing the branches level off: the gaps change by less than
  // 1e-9 relative over the grid, which must not be read as minima.
  const Solver<double> solver(Parameters<double>{});
  const auto found = gap_minima(solver, Grid<double>{50000, 50002, 1e-4});
  for (const auto& m : found) {
    INFO("pair " << m.lower << " at " << m.gyricity);
    CHECK(m.kind == CrossingKind::at_end);
  }
}

TEST_CASE("crossings: bad arguments throw", "[crossings]") {
  const synthetic::TwoLevel t{100, 0.37, 0.8, 41.2};
  const Grid<double> grid{0, 100, 1};
  GapScanner<double, 2>::Candidate c{1, 41, 1.6, false};
  CrossingOptions o;
  o.tolerance = 0;
  CHECK_THROWS_AS(locate_gap_minimum(t, grid, c, o), std::invalid_argument);
  c.lower = 2;
  CHECK_THROWS_AS(locate_gap_minimum(t, grid, c), std::invalid_argument);
  CHECK_THROWS_AS(gap_minima(t, Grid<double>{0, 10, 0}), ParameterError);
}
