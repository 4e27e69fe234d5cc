// Ω grids and the parallel sweep: grid arithmetic, validation, thread-count independence and
// block streaming.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/solve/extrapolation.hpp>
#include <perpgyro/solve/sweep.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;

TEST_CASE("grid sizes: omax included when it lies on the grid", "[sweep]") {
  CHECK(Grid<double>{0, 1600, 1}.size() == 1601);
  CHECK(Grid<double>{0, 1, 0.1}.size() == 11);  // decimal steps do not lose the last point
  CHECK(Grid<double>{0, 10.5, 1}.size() == 11);  // omax between grid points: not included
  CHECK(Grid<double>{5, 5, 1}.size() == 1);      // a single point
  CHECK(Grid<double>{-3, 3, 3}.size() == 3);
  const Grid<double> g{100, 200, 0.25};
  CHECK(g.at(0) == 100);
  CHECK(g.at(g.size() - 1) == 200);
}

TEST_CASE("grid points are the decimals omin + i step means, never above omax", "[sweep]") {
  // Issue 17: the sums 0.1 + 2 * 0.1 = 0.30000000000000004 and 9 * 0.001 = 0.009000000000000001
  // were solved and written. The expected values are decimal literals, read by strtod.
  auto literal = [](const std::string& s) { return std::strtod(s.c_str(), nullptr); };
  const Grid<double> a{0.1, 0.3, 0.1};
  REQUIRE(a.size() == 3);
  CHECK(a.at(2) == literal("0.3"));
  CHECK(a.at(2) == a.omax);
  const Grid<double> b{0, 1600, 0.001};
  REQUIRE(b.size() == 1600001);
  const GridPoints<double> pb = b.points();
  for (std::size_t i : {std::size_t(9), std::size_t(1599889), std::size_t(1600000)}) {
    // i / 1000 written out by integer arithmetic
    const std::string frac = std::to_string(1000 + i % 1000).substr(1);
    CHECK(pb.at(i) == literal(std::to_string(i / 1000) + "." + frac));
  }
  std::mt19937 rng(17);
  for (int n = 0; n < 2000; ++n) {  // random points: the literal, and at() agrees with points()
    const std::size_t i = rng() % b.size();
    const std::string frac = std::to_string(1000 + i % 1000).substr(1);
    REQUIRE(pb.at(i) == literal(std::to_string(i / 1000) + "." + frac));
    REQUIRE(b.at(i) == pb.at(i));
  }
  CHECK(Grid<double>{-0.3, 0.3, 0.1}.at(3) == 0.0);  // the sum is 5.55e-17
  CHECK(!std::signbit(Grid<double>{-0.3, 0.3, 0.1}.at(3)));
  CHECK(Grid<double>{-1.25, 0, 0.05}.at(7) == literal("-0.9"));
  CHECK(Grid<double>{1e-7, 1, 1e-7}.at(3) == literal("4e-7"));
  // omax a hair below a grid point, within the size tolerance: that point is left out
  const Grid<double> c{0, 0.29999999999, 0.1};
  REQUIRE(c.size() == 3);
  CHECK(c.at(c.size() - 1) == literal("0.2"));
  for (const Grid<double>& g : {a, Grid<double>{0, 1, 0.1}, Grid<double>{0.7, 2.1, 0.7},
                                Grid<double>{-5, 5, 0.3}, c})
    CHECK(g.at(g.size() - 1) <= g.omax);
  // beyond exact decimal arithmetic (a tiny step on a huge omin): the plain sums
  const Grid<double> d{1e6, 1e6 + 1e-6, 1.23456789e-7};
  for (std::size_t i = 0; i < d.size(); ++i)
    CHECK(d.at(i) == 1e6 + static_cast<double>(i) * d.step);
  // the solve gets the same value
  const auto swept = sweep(Solver<double>(Parameters<double>{}), a, 1);
  CHECK(swept[2].gyricity == literal("0.3"));
}

TEST_CASE("grid validation names the bad value", "[sweep]") {
  auto rejected = [](Grid<double> g, const std::string& name) {
    try {
      g.validate();
      return false;
    } catch (const ParameterError& e) {
      INFO(e.what());
      return e.parameter() == name;
    }
  };
  CHECK(rejected({0, 10, 0}, "step"));
  CHECK(rejected({0, 10, -1}, "step"));
  CHECK(rejected({0, 10, std::nan("")}, "step"));
  CHECK(rejected({10, 0, 1}, "omax"));
  CHECK(rejected({std::nan(""), 10, 1}, "omin"));
  CHECK(rejected({0, HUGE_VAL, 1}, "omax"));
  CHECK(rejected({0, 1e9, 1}, "step"));  // more than 1e8 points
  CHECK_NOTHROW(Grid<double>{0, 1e8 - 1, 1}.validate());
}

TEST_CASE("sweep results do not depend on the thread count", "[sweep]") {
  Parameters<double> p;
  p.base = BaseKind::circular_plate;
  const Solver<double> solver(p);
  const Grid<double> grid{0, 3000, 0.5};
  const auto one = sweep(solver, grid, 1), two = sweep(solver, grid, 2);
  REQUIRE(one.size() == grid.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    REQUIRE(one[i].gyricity == grid.at(i));
    REQUIRE(one[i].status == two[i].status);
    for (int k = 0; k < 6; ++k) REQUIRE(one[i].roots[k].omega == two[i].roots[k].omega);
  }
}

TEST_CASE("block streaming hands over every point once, in order", "[sweep]") {
  const Solver<double> solver(Parameters<double>{});
  const Grid<double> grid{0, 1000, 1};
  const auto whole = sweep(solver, grid);
  std::vector<double> seen;
  std::size_t calls = 0;
  sweep_blocks(
      solver, grid,
      [&](const Spectrum<double>* first, std::size_t n) {
        ++calls;
        for (std::size_t i = 0; i < n; ++i) {
          REQUIRE(first[i].roots[2].omega == whole[seen.size()].roots[2].omega);
          seen.push_back(first[i].gyricity);
        }
      },
      2, 64);
  REQUIRE(seen.size() == grid.size());
  REQUIRE(calls == (grid.size() + 63) / 64);
  for (std::size_t i = 0; i < seen.size(); ++i) REQUIRE(seen[i] == grid.at(i));
}

TEST_CASE("branch k is the k-th eigenfrequency in increasing order", "[sweep]") {
  const Solver<double> solver(Parameters<double>{});
  for (const auto& s : sweep(solver, Grid<double>{0, 1600, 10})) {
    REQUIRE(s.status == Status::ok);
    for (int k = 1; k < 6; ++k) REQUIRE(s.roots[k].omega > s.roots[k - 1].omega);
  }
}

// The sweep continues each run of points from the previous ones; every point must still agree
// with an independent cold solve of the same Ω, to the requested accuracy, with the same status.
// Returns how many points took every root at its extrapolated guess, without a Halley step (a
// settled sweep, docs/equations.md §12.5: one evaluation, reported as one iteration).
template <class SolverT>
std::size_t check_continuation(const SolverT& solver, const Grid<double>& grid,
                               const std::string& what) {
  constexpr int N = SolverT::branches;
  const auto swept = sweep(solver, grid, 1);
  REQUIRE(swept.size() == grid.size());
  std::size_t at_guesses = 0;
  for (std::size_t i = 0; i < swept.size(); ++i) {
    bool all = true;
    for (int k = 0; k < N; ++k) all &= swept[i].roots[k].iterations == 1;
    at_guesses += all;
    const auto cold = solver.solve(grid.at(i));
    INFO(what << ", Omega = " << grid.at(i));
    REQUIRE(swept[i].status == cold.status);
    if (!usable(cold.status)) continue;
    for (int k = 0; k < N; ++k) {
      const double tol = cold.roots[k].status == Status::ok ? 4e-12 : 2e-6;
      INFO("branch " << k + 1);
      REQUIRE(swept[i].roots[k].omega == Approx(cold.roots[k].omega).epsilon(tol).margin(0));
    }
  }
  return at_guesses;
}

TEST_CASE("continued sweeps agree with independent solves at every point", "[sweep]") {
  std::mt19937_64 g(20261213);
  const BaseKind bases[] = {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate};
  // fine, coarse, through Ω = 0 from below, and far into the high-spin regime
  const Grid<double> grids[] = {{0, 2000, 0.5}, {0, 1e5, 97}, {-300, 300, 1.5}, {1e5, 1e7, 4.9e4}};
  for (int set = 0; set < 12; ++set) {
    const Parameters<double> p =
        set == 0 ? Parameters<double>{} : perpgyro_test::random_parameters(g, bases[set % 3]);
    for (const Grid<double>& grid : grids) {
      const std::string what = "set " + std::to_string(set) + ", grid from " +
                               std::to_string(grid.omin) + " step " + std::to_string(grid.step);
      check_continuation(Solver<double>(p), grid, what);
    }
    check_continuation(ParallelSolver<double>(p), grids[0], "parallel, set " + std::to_string(set));
    check_continuation(ExCtbcSolver<double>(p), grids[2], "ex-ctbc, set " + std::to_string(set));
  }
}

TEST_CASE("a settled sweep: points taken at their guesses agree with independent solves",
          "[sweep]") {
  // fine steps at high spin, where the branches are smooth on the grid's scale: most points
  // take no Halley step, and each must still agree with a cold solve and carry its status
  std::mt19937_64 g(20261224);
  const Grid<double> grid{3e4, 3.02e4, 0.02};
  std::size_t settled = 0, points = 0;
  for (int set = 0; set < 6; ++set) {
    const Parameters<double> p =
        set == 0 ? Parameters<double>{} : perpgyro_test::random_parameters(g, BaseKind::clamped);
    settled += check_continuation(Solver<double>(p), grid, "set " + std::to_string(set));
    points += grid.size();
  }
  INFO(settled << " of " << points << " points taken at their guesses");
  REQUIRE(settled * 2 > points);
}

TEST_CASE("a point's sweep value depends on its grid index only", "[sweep]") {
  const Solver<double> solver(Parameters<double>{});
  const Grid<double> grid{0, 3000, 1};
  const auto whole = sweep(solver, grid, 2);
  // a range starting inside a run of continued points reproduces the whole sweep exactly
  std::vector<Spectrum<double>> part(700);
  solve_range(solver, grid, 1000, part.size(), part.data(), 1);
  for (std::size_t i = 0; i < part.size(); ++i)
    for (int k = 0; k < 6; ++k) REQUIRE(part[i].roots[k].omega == whole[1000 + i].roots[k].omega);
}

TEST_CASE("solve_points: a grid's points give its sweep, any order its branches", "[sweep]") {
  const Solver<double> solver(Parameters<double>{});
  const Grid<double> grid{0, 3000, 0.5};
  const auto whole = sweep(solver, grid, 2);
  std::vector<double> points(grid.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = grid.at(i);
  std::vector<Spectrum<double>> out(points.size());
  solve_points(solver, points.data(), points.size(), out.data(), 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < 6; ++k) REQUIRE(out[i].roots[k].omega == whole[i].roots[k].omega);
  // shuffled: each point continues from an unrelated one, and must still find its own roots
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937_64(7));
  std::vector<double> shuffled(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) shuffled[i] = points[order[i]];
  solve_points(solver, shuffled.data(), shuffled.size(), out.data(), 2);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int k = 0; k < 6; ++k)
      REQUIRE(out[i].roots[k].omega ==
              Approx(whole[order[i]].roots[k].omega).epsilon(1e-11).margin(0));
  // a non-finite gyricity is one failed point, not a stopped sweep
  const double odd[] = {10, std::nan(""), 20};
  solve_points(solver, odd, 3, out.data());
  CHECK(out[0].status == Status::ok);
  CHECK(out[1].status == Status::failed);
  CHECK(out[2].status == Status::ok);
}

TEST_CASE("continuation weights reproduce every polynomial of degree below their count",
          "[sweep]") {
  // The guesses' weights (docs/equations.md §12.5): exact for polynomials of degree < m, on a
  // uniform grid (the table) and an uneven one (the products); both against Lagrange's
  // products.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int m = 1; m <= 8; ++m)
    for (int uneven = 0; uneven < 2; ++uneven) {
      std::array<double, 8> g{}, w{};
      const double x = 37;
      for (int i = 0; i < m; ++i) g[i] = x - (i + 1) - (uneven ? 0.3 * (i % 3) + 0.1 * i * i : 0);
      REQUIRE(perpgyro::detail::lagrange_weights(g, m, x, w));
      for (int degree = 0; degree < m; ++degree) {
        std::vector<double> c(static_cast<std::size_t>(degree) + 1);
        for (double& ci : c) ci = u(rng);
        const auto poly = [&](double t) {  // in powers of (t − x), so that p(x) = c_0
          double v = 0;
          for (std::size_t k = c.size(); k-- > 0;) v = v * (t - x) + c[k];
          return v;
        };
        double sum = 0, scale = 0;
        for (int i = 0; i < m; ++i) sum += w[i] * poly(g[i]), scale += std::abs(w[i] * poly(g[i]));
        INFO("m " << m << (uneven ? " uneven" : " uniform") << ", degree " << degree);
        CHECK(std::abs(sum - c[0]) <= 1e-13 * std::max(1.0, scale));
      }
      for (int i = 0; i < m; ++i) {  // Lagrange's products, written out here
        double l = 1;
        for (int j = 0; j < m; ++j)
          if (j != i) l *= (x - g[j]) / (g[i] - g[j]);
        CHECK(std::abs(l - w[i]) <= 1e-12 * std::abs(l));
      }
    }
  std::array<double, 8> g{5, 5}, w{};
  CHECK_FALSE(perpgyro::detail::lagrange_weights(g, 2, 6.0, w));  // two points at one Ω
}
