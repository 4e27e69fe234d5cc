// Base springs: the paper's Table-1 values, the clamped limit, the small-inclusion limit and an
// independent solution of the axisymmetric clamped-annulus problem.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_dec_float.hpp>

#include <perpgyro/analysis/dual.hpp>
#include <perpgyro/model/base.hpp>
#include <perpgyro/model/junction.hpp>
#include <perpgyro/solve/model_solver.hpp>

using namespace perpgyro;
using P = Parameters<double>;

TEST_CASE("clamped base has infinite springs", "[base]") {
  const auto s = base_springs(P{});
  REQUIRE(s.clamped);
  REQUIRE(std::isinf(s.k_axial));
  REQUIRE(std::isinf(s.k_tilt_y));
  REQUIRE(std::isinf(s.k_tilt_z));
}

TEST_CASE("Table-1 plate springs", "[base]") {
  // Values evaluated by hand from eqs. (2.13)-(2.15) and (B5), (B6), (B8) at Table 1.
  P p;
  p.base = BaseKind::log_plate;
  auto s = base_springs(p);
  REQUIRE_FALSE(s.clamped);
  CHECK(s.k_tilt_y == Approx(20591.304722).epsilon(1e-9));
  CHECK(s.k_tilt_z == s.k_tilt_y);
  CHECK(s.k_axial == Approx(322214.631137).epsilon(1e-11));
  p.base = BaseKind::circular_plate;
  s = base_springs(p);
  CHECK(s.k_tilt_y == Approx(27654.84428).epsilon(1e-9));
  CHECK(s.k_tilt_z == s.k_tilt_y);
  CHECK(s.k_axial == Approx(330441.323718).epsilon(1e-11));
}

TEST_CASE("exact and logarithmic springs converge as a_x/R -> 0, like 1/|ln eps|", "[base]") {
  double previous = 1;
  for (double eps : {1e-2, 1e-4, 1e-8, 1e-16, 1e-32}) {
    P p;
    p.R = p.a_x / eps;
    p.base = BaseKind::log_plate;
    const auto lg = base_springs(p);
    p.base = BaseKind::circular_plate;
    const auto ex = base_springs(p);
    const double tilt = std::abs(ex.k_tilt_y / lg.k_tilt_y - 1);
    const double axial = std::abs(ex.k_axial / lg.k_axial - 1);
    INFO("eps = " << eps << " tilt gap " << tilt << " axial gap " << axial);
    CHECK(tilt < previous);
    // the exact tilt stiffness is |ln eps| / (|ln eps| - 1) times the leading-order one
    CHECK(tilt == Approx(1 / (std::abs(std::log(eps)) - 1)).epsilon(1e-3));
    CHECK(axial < 10 * eps * eps * std::log(eps) * std::log(eps) + 1e-15);
    previous = tilt;
  }
}

namespace {
using Big = boost::multiprecision::cpp_dec_float_50;

// The circular plate's springs and their derivatives in a_x, from the formulas of
// docs/equations.md §5.1 as written, in 50 digits (central differences with h = 1e-20 a_x).
struct BigSprings {
  Big k_axial, k_tilt, dk_axial, dk_tilt;
};
BigSprings big_springs(double a_x, double R, double D) {
  const Big pi = boost::math::constants::pi<Big>();
  auto at = [&](const Big& a, Big& ka, Big& kt) {
    const Big e = a / Big(R), e2 = e * e, l = log(e);
    const Big gamma = 1 - e2 + (1 + e2) * l, eta = (1 - e2) * (1 - e2) - 4 * e2 * l * l;
    ka = 16 * pi * D * (1 - e2) / (Big(R) * Big(R) * eta);
    kt = -4 * pi * D * (1 + e2) / gamma;
  };
  BigSprings s;
  at(Big(a_x), s.k_axial, s.k_tilt);
  const Big h = Big(a_x) * Big("1e-20");
  Big ka_p, kt_p, ka_m, kt_m;
  at(Big(a_x) + h, ka_p, kt_p);
  at(Big(a_x) - h, ka_m, kt_m);
  s.dk_axial = (ka_p - ka_m) / (2 * h);
  s.dk_tilt = (kt_p - kt_m) / (2 * h);
  return s;
}
double rel(double x, const Big& ref) { return static_cast<double>(abs(Big(x) / ref - 1)); }
}  // namespace

TEST_CASE("circular-plate springs keep their digits on a thin ring and a tiny inclusion",
          "[base]") {
  // ε = a_x/R from a tiny inclusion to a ring of plate 1e-12 R wide; the reference takes the
  // same double inputs, so the only error measured is the evaluation's.
  std::vector<double> eps{1e-300, 1e-30, 1e-3, 0.1, 0.3, 0.5, 0.6, 0.9};
  for (int k = 2; k <= 12; ++k) eps.push_back(1 - std::pow(10.0, -k));
  for (const double e : eps) {
    P p;
    p.base = BaseKind::circular_plate;
    p.R = 0.75;
    p.a_x = e * p.R;
    const double D = p.plate_rigidity();
    const auto s = base_springs(p);
    const BigSprings ref = big_springs(p.a_x, p.R, D);
    INFO("a_x/R = " << e << ", 1 - a_x/R = " << (p.R - p.a_x) / p.R);
    CHECK(rel(s.k_axial, ref.k_axial) < 1e-14);
    CHECK(rel(s.k_tilt_y, ref.k_tilt) < 1e-14);
    CHECK(s.k_tilt_z == s.k_tilt_y);
    // the derivatives the sensitivities take through the same code (forward-mode duals)
    using Dd = detail::Dual<double>;
    Parameters<Dd> q;
    q.base = BaseKind::circular_plate;
    q.R = Dd(p.R, 0);
    q.a_x = Dd(p.a_x, 1);
    const auto d = base_springs(q);
    // Below 1e-3 the axial spring's derivative, of order ε² ln²ε, moves k_axial by less than
    // the 50-digit differences resolve.
    if (e >= 1e-3) {
      CHECK(rel(d.k_axial.d, ref.dk_axial) < 1e-12);
      CHECK(rel(d.k_tilt_y.d, ref.dk_tilt) < 1e-12);
    }
  }
}

TEST_CASE("the plate rigidity keeps its digits as nu -> -1", "[base]") {
  for (const double gap : {1e-3, 1e-8, 1e-12}) {
    P p;
    p.nu_p = -1 + gap;
    const Big ref = Big(p.E_p) * Big(p.h) * Big(p.h) * Big(p.h) /
                    (12 * (1 - Big(p.nu_p) * Big(p.nu_p)));
    INFO("1 + nu = " << gap);
    CHECK(rel(p.plate_rigidity(), ref) < 1e-15);
  }
}

TEST_CASE("axial spring matches the clamped-annulus solution of the biharmonic equation",
          "[base]") {
  // w(r) = A + B r² + C ln r + E r² ln r; w(R) = w'(R) = 0, w(a) = 1, w'(a) = 0. The transverse
  // shear is Q_r = −D d/dr ∇²w = −4 D E / r, so the load on the inclusion is 8π D |E|.
  for (double eps : {0.005, 0.02, 0.1, 0.3, 0.6}) {
    P p;
    p.base = BaseKind::circular_plate;
    p.a_x = eps * p.R;
    const double a = p.a_x, R = p.R;
    auto row = [](double r) {
      Eigen::RowVector4d w, dw;
      w << 1, r * r, std::log(r), r * r * std::log(r);
      dw << 0, 2 * r, 1 / r, 2 * r * std::log(r) + r;
      return std::make_pair(w, dw);
    };
    Eigen::Matrix4d M;
    M.row(0) = row(R).first;
    M.row(1) = row(R).second;
    M.row(2) = row(a).first;
    M.row(3) = row(a).second;
    const Eigen::Vector4d c = M.fullPivLu().solve(Eigen::Vector4d(0, 0, 1, 0));
    const double k = 8 * M_PI * p.plate_rigidity() * std::abs(c(3));
    INFO("eps = " << eps);
    CHECK(base_springs(p).k_axial == Approx(k).epsilon(1e-9));
  }
}

TEST_CASE("square plate springs lie between the inscribed and circumscribed circles", "[base]") {
  // A field clamped on a smaller outline, extended by zero, is admissible on a larger one, so
  // the larger plate is softer: circle(R) ⊂ square(2R) ⊂ circle(√2 R). The circles' springs are
  // appendix B's closed forms.
  P p;
  p.base = BaseKind::square_plate;  // default side: 2R
  const auto sq = base_springs(p);
  REQUIRE_FALSE(sq.clamped);
  CHECK(sq.status == Status::ok);
  CHECK(sq.k_tilt_y == Approx(sq.k_tilt_z).epsilon(1e-10));
  CHECK(sq.error_axial < 1e-8 * sq.k_axial);
  p.base = BaseKind::circular_plate;
  const auto inner = base_springs(p);
  p.R = std::sqrt(2.0);
  const auto outer = base_springs(p);
  CHECK(sq.k_axial < inner.k_axial);
  CHECK(sq.k_axial > outer.k_axial);
  CHECK(sq.k_tilt_y < inner.k_tilt_y);
  CHECK(sq.k_tilt_y > outer.k_tilt_y);
  // --side follows R when unset
  P q;
  q.base = BaseKind::square_plate;
  q.R = 0.5;
  P r = q;
  r.side_y = 1.0;
  CHECK(base_springs(q).k_axial == base_springs(r).k_axial);
}

TEST_CASE("plate sides: validation names the parameter", "[base]") {
  auto param = [](const P& p) {
    try {
      p.validate();
    } catch (const ParameterError& e) {
      return e.parameter();
    }
    return std::string();
  };
  P p;
  p.base = BaseKind::square_plate;
  p.side_y = 0.04;  // 2 a_x: the inclusion touches the edge
  CHECK(param(p) == "a_x");
  p.side_y = 1.0;
  p.side_z = 0.8;  // a square needs equal sides
  CHECK(param(p) == "side_z");
  p.base = BaseKind::rectangular_plate;
  CHECK(param(p).empty());
  p.side_z = 0.2;  // aspect 5 > 4
  CHECK(param(p) == "side_y");
  p.side_z = -1;
  CHECK(param(p) == "side_z");
  p.side_z.reset();
  p.side_y = 9;  // unset side_z = 2R = 2: aspect 4.5
  CHECK(param(p) == "side_y");
}

TEST_CASE("a plate narrow in z stiffens the beam's (w, θy) plane, not its (v, θz) plane",
          "[base]") {
  // The tilt about y (deflection ∝ z) is the stiff one on a plate narrow in z (see
  // test_plate_stiffness); the base's rotation about y is the beam's θy = −w′, so the junction's
  // (w, θy) block must come out stiffer than its (v, θz) block, and swapping the sides swaps them.
  P p;
  p.base = BaseKind::rectangular_plate;
  p.side_y = 2.0;
  p.side_z = 0.5;
  const auto s = base_springs(p);
  CHECK(s.k_tilt_y > 1.1 * s.k_tilt_z);
  const Matrix6<double> K = junction_stiffness(p);
  CHECK(K(dof::w, dof::w) > K(dof::v, dof::v));
  CHECK(K(dof::theta_y, dof::theta_y) > K(dof::theta_z, dof::theta_z));
  // the two orientations are separate least-squares solves (other edge points, sin against
  // cos): they agree to the springs' accuracy, which status ok puts below 1e-8 (§6.5)
  std::swap(p.side_y, p.side_z);
  const auto ss = base_springs(p);
  REQUIRE(s.status == Status::ok);
  REQUIRE(ss.status == Status::ok);
  CHECK(ss.k_tilt_z == Approx(s.k_tilt_y).epsilon(1e-8));
  CHECK(ss.k_tilt_y == Approx(s.k_tilt_z).epsilon(1e-8));
  const Matrix6<double> Ks = junction_stiffness(p);
  CHECK(Ks(dof::v, dof::v) == Approx(K(dof::w, dof::w)).epsilon(1e-8));
  CHECK(Ks(dof::theta_z, dof::theta_z) == Approx(K(dof::theta_y, dof::theta_y)).epsilon(1e-8));
}

TEST_CASE("paper §6c: plate shape moves only the plate-dominated branch", "[base]") {
  // Figure 7, L = 0.5 m, Ω = 0: the square of side 2R, the circle of radius R and the square of
  // equal area (side √π R). The paper: the lower five branches agree closely whatever the
  // shape and area; the sixth (plate-dominated before the avoided crossing) does not, and the
  // equal-area square and circle differ there, so shape matters, not only area.
  P p;
  p.base = BaseKind::circular_plate;
  const auto circle = Solver<double>(p).solve(0.0);
  p.base = BaseKind::square_plate;
  const auto square = Solver<double>(p).solve(0.0);
  p.side_y = std::sqrt(3.14159265358979323846);
  const auto equal_area = Solver<double>(p).solve(0.0);
  auto rel = [](double a, double b) { return std::abs(a / b - 1); };
  for (int k = 0; k < 5; ++k) {
    INFO("branch " << k + 1 << ": " << circle.roots[k].omega << ", " << square.roots[k].omega
                   << ", " << equal_area.roots[k].omega);
    CHECK(rel(square.roots[k].omega, circle.roots[k].omega) < 0.01);
    CHECK(rel(equal_area.roots[k].omega, circle.roots[k].omega) < 0.01);
  }
  const double c6 = circle.roots[5].omega, s6 = square.roots[5].omega,
               e6 = equal_area.roots[5].omega;
  INFO("branch 6: circle " << c6 << ", square 2R " << s6 << ", square sqrt(pi) R " << e6);
  CHECK(rel(s6, c6) > 0.02);
  CHECK(rel(e6, c6) > 0.02);
  CHECK(rel(e6, s6) > 0.02);
  // the bigger square is the softest plate, the equal-area square the stiffest
  CHECK(s6 < c6);
  CHECK(e6 > c6);
}

TEST_CASE("thickness, Ep and nu only scale the springs: rescaled equals a fresh plate solve",
          "[base]") {
  // docs/equations.md §6.6: at a fixed geometry every base's springs are D times numbers of the
  // geometry. The rescaled springs of one solve must equal each fresh solve (Trefftz series on
  // the polygons, closed forms on the circles) to rounding.
  for (BaseKind base : {BaseKind::log_plate, BaseKind::circular_plate, BaseKind::square_plate,
                        BaseKind::rectangular_plate}) {
    P from;
    from.base = base;
    if (base == BaseKind::rectangular_plate) from.side_y = 2.0, from.side_z = 3.1;
    const BaseSprings<double> s = base_springs(from);
    for (const auto& [h, E, nu] : {std::array<double, 3>{0.003, 70e9, 0.3}, {0.05, 2e11, 0.3},
                                   {0.01, 70e9, -0.9}, {0.02, 1e9, 0.499}}) {
      P to = from;
      to.h = h, to.E_p = E, to.nu_p = nu;
      const BaseSprings<double> fresh = base_springs(to), r = rescaled_springs(s, from, to);
      INFO(to_string(base) << " h " << h << " E " << E << " nu " << nu);
      REQUIRE(r.k_axial == Approx(fresh.k_axial).epsilon(1e-13));
      REQUIRE(r.k_tilt_y == Approx(fresh.k_tilt_y).epsilon(1e-13));
      REQUIRE(r.k_tilt_z == Approx(fresh.k_tilt_z).epsilon(1e-13));
      REQUIRE(r.error_tilt_y == Approx(fresh.error_tilt_y).epsilon(1e-6).margin(1e-300));
      REQUIRE(r.status == fresh.status);
    }
    // anything else changed: refused
    P other = from;
    other.a_x *= 1.1;
    REQUIRE_THROWS_AS(rescaled_springs(s, from, other), ParameterError);
  }
  // a clamped base has no plate to rescale
  P c;
  REQUIRE(rescaled_springs(base_springs(c), c, c).clamped);
}
