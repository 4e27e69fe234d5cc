// The plate-stiffness solver (Trefftz/Michell series): appendix B's exact circle, convergence,
// the published point-load coefficient of a clamped square, the 1/|ln a| tilt asymptote, the
// mirror symmetries, and which tilt is stiffer on an elongated plate; what the springs' error
// does to the roots (docs/equations.md §6.7); and the fits' least-squares solver against
// Eigen's own column-pivoted QR (§6.3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/QR>

#include <perpgyro/plate/least_squares.hpp>
#include <perpgyro/plate/stiffness.hpp>
#include <perpgyro/solve/massive.hpp>
#include <perpgyro/solve/model_solver.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;

namespace {

const double pi = 3.14159265358979323846;
const double D = 70e9 * 0.01 * 0.01 * 0.01 / (12 * (1 - 0.3 * 0.3));  // Table 1

double rel(double a, double b) { return std::abs(a / b - 1); }

// The order at which the automatic plate solve of `p` settled.
int plate_order(const Parameters<double>& p) {
  return rectangular_plate_stiffness(p.plate_side_y(), p.plate_side_z(), p.a_x,
                                     p.plate_rigidity())
      .max_order;
}

}  // namespace

TEST_CASE("plate solver on a clamped circle reproduces appendix B (B5, B8)", "[plate_stiffness]") {
  // B5/B6/B8 written out here: γ = 1 − ε² + (1 + ε²) ln ε, k_φ = 4πD(1 + ε²)/|γ|,
  // k_u = 16πD(1 − ε²) / (R²[(1 − ε²)² − 4ε² ln²ε]).
  for (double R : {0.7, 1.0, 3.0})
    for (double eps : {0.005, 0.02, 0.1, 0.3, 0.6}) {
      const double a = eps * R, e2 = eps * eps, le = std::log(eps);
      const double k_tilt = 4 * pi * D * (1 + e2) / std::abs(1 - e2 + (1 + e2) * le);
      const double k_u = 16 * pi * D * (1 - e2) / (R * R * ((1 - e2) * (1 - e2) - 4 * e2 * le * le));
      const PlateStiffness<double> k = circular_plate_stiffness_trefftz(R, a, D);
      INFO("R = " << R << ", eps = " << eps);
      CHECK(k.status == Status::ok);
      CHECK(rel(k.k_axial, k_u) < 1e-10);
      CHECK(rel(k.k_tilt_y, k_tilt) < 1e-10);
      CHECK(rel(k.k_tilt_z, k_tilt) < 1e-10);
    }
}

TEST_CASE("plate stiffnesses converge: default and finer discretisation agree to 1e-8",
          "[plate_stiffness]") {
  const double a = 0.02, R = 1;
  const double sides[][2] = {{3 * a, 3 * a},   {2 * R, 2 * R}, {std::sqrt(pi) * R, std::sqrt(pi) * R},
                             {10 * R, 10 * R}, {100 * R, 100 * R}, {2 * R, 1 * R},
                             {1 * R, 0.25 * R}};
  for (const auto& s : sides) {
    const PlateStiffness<double> k = rectangular_plate_stiffness(s[0], s[1], a, D);
    PlateStiffnessOptions finer;
    finer.max_order = k.max_order * 3 / 2;
    const PlateStiffness<double> f = rectangular_plate_stiffness(s[0], s[1], a, D, finer);
    INFO("sides " << s[0] << " x " << s[1] << ", orders " << k.max_order << " and "
                  << f.max_order);
    CHECK(k.status == Status::ok);
    CHECK(rel(k.k_axial, f.k_axial) < 1e-8);
    CHECK(rel(k.k_tilt_y, f.k_tilt_y) < 1e-8);
    CHECK(rel(k.k_tilt_z, f.k_tilt_z) < 1e-8);
    // the reported error estimate is honest: it bounds the change seen with the finer solve
    CHECK(std::abs(k.k_axial - f.k_axial) < 10 * k.error_axial + 1e-12 * k.k_axial);
    CHECK(std::abs(k.k_tilt_z - f.k_tilt_z) < 10 * k.error_tilt_z + 1e-12 * k.k_tilt_z);
  }
}

TEST_CASE("small inclusion in a clamped square: the central point-load deflection",
          "[plate_stiffness]") {
  // Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells (2nd ed., 1959), §44 (clamped
  // rectangular plate under a central load), table 35, b/a = 1: w_max = α P a²/D with
  // α = 0.00560. A rigid inclusion of radius a_x → 0 carries that point load, so
  // k_u = P / w → D / (α s²). The table's three digits bound the comparison (0.5 %).
  const double side = 1;
  for (double a : {1e-6, 1e-8}) {
    const PlateStiffness<double> k = rectangular_plate_stiffness(side, side, a, D);
    const double alpha = D / (k.k_axial * side * side);
    INFO("a = " << a << ", alpha = " << alpha);
    CHECK(rel(alpha, 0.00560) < 5e-3);
  }
  // the limit exists: the inclusion's own correction is O(ε² ln² ε), ε = 2a/side, as for the
  // circle (B5): about 3e-9 at a = 1e-6
  const double k6 = rectangular_plate_stiffness(side, side, 1e-6, D).k_axial;
  const double k8 = rectangular_plate_stiffness(side, side, 1e-8, D).k_axial;
  CHECK(rel(k6, k8) < 1e-8);
  // and the inclusion stiffens the plate: a larger one gives a larger k_u
  CHECK(rectangular_plate_stiffness(side, side, 1e-2, D).k_axial > k6);
}

TEST_CASE("small inclusion: the tilt stiffness vanishes like 4πD / |ln a|", "[plate_stiffness]") {
  // 4πD / k_φ = |ln a| + C + O(a²): each factor 100 in a adds exactly ln 100.
  const double side = 2;
  double previous = 0;
  for (double a : {1e-5, 1e-7, 1e-9}) {
    const PlateStiffness<double> k = rectangular_plate_stiffness(side, side, a, D);
    const double f = 4 * pi * D / k.k_tilt_z;
    if (previous != 0) {
      INFO("a = " << a);
      CHECK(f - previous == Approx(std::log(100.0)).epsilon(1e-8));
    }
    previous = f;
  }
}

TEST_CASE("plate mirror symmetries: square tilts equal, rectangle sides swap the tilts",
          "[plate_stiffness]") {
  const double a = 0.02;
  const PlateStiffness<double> sq = rectangular_plate_stiffness(2.0, 2.0, a, D);
  // a square solves one tilt and turns it; the rectangle's route solves both, from different
  // harmonics (sin nθ and cos nθ): equal only by symmetry
  const PlateStiffness<double> both = rectangular_plate_stiffness(2.0, 2.0 * (1 + 1e-15), a, D);
  CHECK(sq.k_tilt_y == sq.k_tilt_z);
  CHECK(rel(both.k_tilt_y, both.k_tilt_z) < 1e-10);
  CHECK(rel(sq.k_tilt_y, both.k_tilt_z) < 1e-10);
  const PlateStiffness<double> yz = rectangular_plate_stiffness(2.0, 1.0, a, D);
  const PlateStiffness<double> zy = rectangular_plate_stiffness(1.0, 2.0, a, D);
  CHECK(rel(yz.k_tilt_y, yz.k_tilt_z) > 0.05);
  CHECK(rel(yz.k_tilt_y, zy.k_tilt_z) < 1e-9);
  CHECK(rel(yz.k_tilt_z, zy.k_tilt_y) < 1e-9);
  CHECK(rel(yz.k_axial, zy.k_axial) < 1e-9);
  // a square cut out of the rectangle family (no n ≡ 0 mod 4 shortcut) gives the same k_u
  const PlateStiffness<double> near = rectangular_plate_stiffness(2.0, 2.0 * (1 + 1e-12), a, D);
  CHECK(rel(near.k_axial, sq.k_axial) < 1e-9);
}

TEST_CASE("a plate narrow in z resists the tilt about y more than the tilt about z",
          "[plate_stiffness]") {
  // Tilting about y moves the inclusion's rim by ±φ a at z = ±a, right where the clamped edges
  // z = ±B/2 are closest: a short, steep deflection, so a stiff spring. Tilting about z moves
  // those rim points not at all. Narrowing the plate in z therefore stiffens the tilt about y
  // much more than the tilt about z, and both more than the circle that fits inside.
  const double a = 0.02, A = 2;
  double previous_ratio = 1;
  for (double B : {2.0, 1.0, 0.5}) {
    const PlateStiffness<double> k = rectangular_plate_stiffness(A, B, a, D);
    const double ratio = k.k_tilt_y / k.k_tilt_z;
    INFO("side_z = " << B << ": k_tilt_y / k_tilt_z = " << ratio);
    if (B < A) CHECK(ratio > previous_ratio);
    previous_ratio = ratio;
  }
  CHECK(previous_ratio > 1.1);
  // bounds by inclusion of outlines (a field clamped on a smaller outline, extended by zero, is
  // admissible on a larger one, so the larger plate is softer): the inscribed circle of radius
  // B/2 is stiffer than the rectangle, the circumscribed one (its half-diagonal) softer
  const double B = 0.5;
  const PlateStiffness<double> rect = rectangular_plate_stiffness(A, B, a, D);
  const PlateStiffness<double> inner = circular_plate_stiffness_trefftz(B / 2, a, D);
  const PlateStiffness<double> outer =
      circular_plate_stiffness_trefftz(std::hypot(A, B) / 2, a, D);
  for (auto get : {&PlateStiffness<double>::k_axial, &PlateStiffness<double>::k_tilt_y,
                   &PlateStiffness<double>::k_tilt_z}) {
    CHECK(rect.*get < inner.*get);
    CHECK(rect.*get > outer.*get);
  }
}

TEST_CASE("plate solver refuses an inclusion that does not fit", "[plate_stiffness]") {
  CHECK_THROWS_AS(rectangular_plate_stiffness(1.0, 0.04, 0.02, D), std::invalid_argument);
  CHECK_THROWS_AS(rectangular_plate_stiffness(1.0, 1.0, 0.0, D), std::invalid_argument);
  CHECK_THROWS_AS(rectangular_plate_stiffness(1.0, 1.0, 0.02, -D), std::invalid_argument);
  CHECK_THROWS_AS(circular_plate_stiffness_trefftz(0.02, 0.02, D), std::invalid_argument);
}

TEST_CASE("an inclusion near the plate's edge: the status degrades, an ok spring stays right",
          "[plate_stiffness]") {
  // the reference: the same series at 1.5 times the order the automatic solve settled on
  // (64 at first, raised while the estimate exceeds 1e-8 and keeps falling), a second
  // discretisation. Where the solve says ok, it agrees to 1e-8; everywhere ten times its error
  // estimate covers the gap to the finer solve (down to 1e-9, where near the edge both solves
  // stall), the margin the roots' statuses assume (docs/equations.md §6.7).
  for (double a : {0.9, 0.95, 0.98, 0.995}) {
    const PlateStiffness<double> k = rectangular_plate_stiffness(2.0, 2.0, a, D);
    PlateStiffnessOptions fine;
    fine.max_order = std::min(400, 3 * k.max_order / 2);
    const PlateStiffness<double> f = rectangular_plate_stiffness(2.0, 2.0, a, D, fine);
    INFO("a = " << a << " of the half-side 1, order " << k.max_order << ", status "
                << to_string(k.status));
    const double pairs[3][3] = {{k.k_axial, k.error_axial, f.k_axial},
                                {k.k_tilt_y, k.error_tilt_y, f.k_tilt_y},
                                {k.k_tilt_z, k.error_tilt_z, f.k_tilt_z}};
    for (const auto& p : pairs) {
      const double gap = std::abs(p[0] - p[2]);
      CHECK(gap <= std::max(10 * p[1], 1e-9 * p[2]));  // below 1e-9 both solves stall
      if (k.status == Status::ok) CHECK(gap <= 1e-8 * p[2]);
    }
    if (a >= 0.95 && a <= 0.98) CHECK(k.max_order > 64);  // the order rose, and reached ok
    if (a <= 0.98) CHECK(k.status == Status::ok);
    if (a > 0.99) CHECK(k.status != Status::ok);
  }
}

namespace {

// The springs of `p`'s plate from a solve at `order`: the reference of the tests below.
BaseSprings<long double> springs_at_order(const Parameters<double>& p, int order) {
  PlateStiffnessOptions fine;
  fine.max_order = order;
  const PlateStiffness<long double> k = rectangular_plate_stiffness<long double>(
      p.plate_side_y(), p.plate_side_z(), p.a_x, p.plate_rigidity(), fine);
  BaseSprings<long double> s;
  s.clamped = false;
  s.k_axial = k.k_axial, s.k_tilt_y = k.k_tilt_y, s.k_tilt_z = k.k_tilt_z;
  return s;
}

}  // namespace

TEST_CASE("roots stand no better than their springs: a flagged plate flags every root",
          "[plate_stiffness]") {
  // Thin plates (h = 0.2 mm), so that the springs dominate the low branches: a square with the
  // inclusion at 0.9 of the half-side (springs ok), the same springs with a tilt estimate set
  // to 5e-8 by hand (ill_conditioned), a 1 x 2.5 rectangle at 0.9 of the short half-side (the
  // centred series stalls near 1e-6 on it: failed) and a square at 0.995 (failed). Reference:
  // the roots on springs solved at 1.5 times the order. An ok root must be within 1e-8 of it,
  // an ill_conditioned one within 1e-6, and none better than the floor.
  struct Case {
    BaseKind base;
    double frac, aspect, estimate;  // estimate: 0, or the tilt's relative estimate to set
    Status floor;
  };
  for (const Case& c : {Case{BaseKind::square_plate, 0.9, 1, 0, Status::ok},
                        Case{BaseKind::square_plate, 0.9, 1, 5e-8, Status::ill_conditioned},
                        Case{BaseKind::rectangular_plate, 0.9, 2.5, 0, Status::failed},
                        Case{BaseKind::square_plate, 0.995, 1, 0, Status::failed}}) {
    Parameters<double> p;
    p.base = c.base;
    p.side_y = 2 * p.a_x / c.frac;
    p.side_z = *p.side_y * c.aspect;
    p.h = 2e-4;
    BaseSprings<long double> springs = base_springs(detail::cast_parameters<long double>(p));
    if (c.estimate > 0) springs.error_tilt_y = c.estimate * springs.k_tilt_y;
    const Solver<double> solver(p, springs);
    const Status floor = root_status_floor(springs);
    INFO(to_string(c.base) << ", inclusion at " << c.frac << " of the half-side, springs "
                           << to_string(springs.status) << ", floor " << to_string(floor));
    CHECK(floor == c.floor);
    const int order = std::min(400, 3 * plate_order(p) / 2);
    const Solver<double> reference(p, springs_at_order(p, order));
    for (double Om : {0.0, 100.0, 1e4}) {
      const auto s = solver.solve(Om), r = reference.solve(Om);
      for (int k = 0; k < 6; ++k) {
        INFO("Omega " << Om << " branch " << k + 1 << " " << to_string(s.roots[k].status));
        CHECK(worst(s.roots[k].status, floor) == s.roots[k].status);
        if (usable(s.roots[k].status))
          CHECK(rel(s.roots[k].omega, r.roots[k].omega) <=
                (s.roots[k].status == Status::ok ? 1e-8 : 1e-6));
      }
      CHECK(worst(s.status, floor) == s.status);
    }
    if (c.estimate > 0) continue;  // the massive solver computes its own springs
    // the massive solver stands on the same springs
    Parameters<double> q = p;
    q.rho_x = q.rho_z = 2700;
    const auto m = MassiveSolver<double>(q).solve(100.0, 8);
    CHECK(worst(m.status, floor) == m.status);
    for (const Root<double>& root : m.roots) CHECK(worst(root.status, floor) == root.status);
  }
}
TEST_CASE("a root moves by at most the springs' largest relative change (first order)",
          "[plate_stiffness]") {
  // docs/equations.md §6.7: |Δω|/ω ≤ r when every spring changes by at most the fraction r.
  // Random sets on the circular plate, each spring scaled by its own factor in [1 − r, 1 + r].
  std::mt19937_64 g(617);
  std::uniform_real_distribution<double> u(-1, 1);
  const double r = 1e-6;
  double worst_ratio = 0;
  for (int n = 0; n < 60; ++n) {
    const Parameters<double> p = perpgyro_test::random_parameters(g, BaseKind::circular_plate);
    const Solver<double> a(p);
    BaseSprings<long double> s = a.springs();
    s.k_axial *= 1 + r * u(g), s.k_tilt_y *= 1 + r * u(g), s.k_tilt_z *= 1 + r * u(g);
    const Solver<double> b(p, s);
    for (double Om : {0.0, 50.0, 5000.0}) {
      const auto x = a.solve(Om), y = b.solve(Om);
      for (int k = 0; k < 6; ++k) {
        REQUIRE(x.roots[k].status == Status::ok);
        REQUIRE(y.roots[k].status == Status::ok);
        const double moved = rel(y.roots[k].omega, x.roots[k].omega);
        worst_ratio = std::max(worst_ratio, moved / r);
        CHECK(moved <= r * (1 + 1e-3) + 1e-11);
      }
    }
  }
  WARN("largest root change over the springs' largest relative change: " << worst_ratio);
  CHECK(worst_ratio > 0.05);  // the springs do reach the roots: the bound is not vacuous
}

TEST_CASE("the fits' pivoted least squares: Eigen's column-pivoted QR's solution, normal equations",
          "[plate_stiffness]") {
  using Matrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40), m = n + static_cast<int>(rng() % 50);
    Matrix A(m, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) A(i, j) = u(rng);
    // every third trial rank-deficient (a column repeated, scaled), every third graded
    if (trial % 3 == 1 && n > 2) A.col(n - 1) = 3 * A.col(0);
    if (trial % 3 == 2)
      for (int j = 0; j < n; ++j) A.col(j) *= std::pow(10.0L, -j / 4.0L);
    Vector b(m);
    for (int i = 0; i < m; ++i) b(i) = u(rng);
    const Vector x = detail::pivoted_least_squares<long double>(A, b);
    const Vector y = A.colPivHouseholderQr().solve(b);
    const long double scale = A.norm() * A.norm() * std::max(x.norm(), 1.0L);
    INFO("trial " << trial << ", " << m << " x " << n);
    // the residual is orthogonal to A's columns, and as short as Eigen's
    CHECK(static_cast<double>((A.transpose() * (A * x - b)).norm() / scale) < 1e-15);
    CHECK(static_cast<double>(std::abs((A * x - b).norm() - (A * y - b).norm())) < 1e-15);
    // the same basic solution: the same pivots, the same columns left at zero
    CHECK(static_cast<double>((x - y).norm() / std::max(y.norm(), 1.0L)) < 1e-12);
  }
}
