// Base springs: the paper's Table-1 values, the clamped limit, the small-inclusion limit and an
// independent solution of the axisymmetric clamped-annulus problem.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Dense>

#include <perpgyro/base.hpp>

using namespace perpgyro;
using P = Parameters<double>;

TEST_CASE("clamped base has infinite springs", "[base]") {
  const auto s = base_springs(P{});
  REQUIRE(s.clamped);
  REQUIRE(std::isinf(s.k_axial));
  REQUIRE(std::isinf(s.k_tilt));
}

TEST_CASE("Table-1 plate springs", "[base]") {
  // Values evaluated by hand from eqs. (2.13)-(2.15) and (B5), (B6), (B8) at Table 1.
  P p;
  p.base = BaseKind::log_plate;
  auto s = base_springs(p);
  REQUIRE_FALSE(s.clamped);
  CHECK(s.k_tilt == Approx(20591.304722).epsilon(1e-9));
  CHECK(s.k_axial == Approx(322214.631137).epsilon(1e-11));
  p.base = BaseKind::circular_plate;
  s = base_springs(p);
  CHECK(s.k_tilt == Approx(27654.84428).epsilon(1e-9));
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
    const double tilt = std::abs(ex.k_tilt / lg.k_tilt - 1);
    const double axial = std::abs(ex.k_axial / lg.k_axial - 1);
    INFO("eps = " << eps << " tilt gap " << tilt << " axial gap " << axial);
    CHECK(tilt < previous);
    // the exact tilt stiffness is |ln eps| / (|ln eps| - 1) times the leading-order one
    CHECK(tilt == Approx(1 / (std::abs(std::log(eps)) - 1)).epsilon(1e-3));
    CHECK(axial < 10 * eps * eps * std::log(eps) * std::log(eps) + 1e-15);
    previous = tilt;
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
