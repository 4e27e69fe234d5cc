// Parameters: Table-1 defaults, derived constants, and validation of every input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include <perpgyro/model/parameters.hpp>

using perpgyro::BaseKind;
using perpgyro::ParameterError;
using P = perpgyro::Parameters<double>;

namespace {
// Expects validate() to throw a ParameterError naming `name`.
void require_rejected(const P& p, const std::string& name) {
  try {
    p.validate();
    FAIL("accepted an invalid " << name);
  } catch (const ParameterError& e) {
    INFO(e.what());
    REQUIRE(e.parameter() == name);
    REQUIRE(std::string(e.what()).find(name) == 0);
  }
}
}  // namespace

TEST_CASE("defaults are the paper's Table 1 with L = 0.5 m", "[parameters]") {
  const P p;
  REQUIRE(p.H == 1.0);
  REQUIRE(p.L == 0.5);
  REQUIRE(p.a_x == 0.02);
  REQUIRE(p.a_z == 0.02);
  REQUIRE(p.E_x == 70e9);
  REQUIRE(p.G_z == 26e9);
  REQUIRE(p.m == 1.0);
  REQUIRE(p.I0 == 4.0);
  REQUIRE(p.I1 == 2.0);
  REQUIRE(p.Iz() == 2.0);  // defaults to I1
  REQUIRE(p.R == 1.0);
  REQUIRE(p.h == 0.01);
  REQUIRE(p.nu_p == 0.3);
  REQUIRE(p.base == BaseKind::clamped);
  REQUIRE_NOTHROW(p.validate());
}

TEST_CASE("derived constants match the hand-computed Table-1 values", "[parameters]") {
  // EI = 70e9 π 0.02⁴ / 4, EA = 70e9 π 0.02², GJ = 26e9 π 0.02⁴ / 2, D = 70e9 0.01³ / (12 · 0.91)
  const P p;
  const auto X = p.x_section();
  CHECK(X.EI == Approx(8796.45943005).epsilon(1e-11));
  CHECK(X.EA == Approx(87964594.3005).epsilon(1e-11));
  CHECK(X.GJ == Approx(6534.51271947).epsilon(1e-11));
  CHECK(p.plate_rigidity() == Approx(6410.25641026).epsilon(1e-11));
  P q;
  q.a_z = 0.01;
  q.E_z = 200e9;
  const auto Z = q.z_section();
  CHECK(Z.EI == Approx(200e9 * M_PI * 1e-8 / 4).epsilon(1e-14));
  CHECK(q.x_section().EI == X.EI);  // the two beams are kept apart
}

TEST_CASE("validate rejects every non-physical value, naming it", "[parameters]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Field {
    const char* name;
    double P::*member;
  };
  const Field fields[] = {{"H", &P::H},     {"a_x", &P::a_x}, {"E_x", &P::E_x}, {"G_x", &P::G_x},
                          {"L", &P::L},     {"a_z", &P::a_z}, {"E_z", &P::E_z}, {"G_z", &P::G_z},
                          {"m", &P::m},     {"I0", &P::I0},   {"I1", &P::I1},   {"R", &P::R},
                          {"h", &P::h},     {"E_p", &P::E_p}};
  for (const Field& f : fields) {
    for (double bad : {0.0, -1.0, nan, inf, -inf}) {
      P p;
      p.base = BaseKind::circular_plate;
      p.*(f.member) = bad;
      INFO(f.name << " = " << bad);
      require_rejected(p, f.name);
    }
  }
  for (double bad : {0.0, -2.0, nan, inf}) {
    P p;
    p.I_z = bad;
    require_rejected(p, "I_z");
  }
}

TEST_CASE("Poisson ratio must lie in (-1, 0.5) on a plate base", "[parameters]") {
  for (double nu : {-1.0, 0.5, 0.7, -3.0, std::nan("")}) {
    P p;
    p.base = BaseKind::log_plate;
    p.nu_p = nu;
    INFO("nu_p = " << nu);
    require_rejected(p, "nu_p");
  }
  for (double nu : {-0.99, 0.0, 0.49}) {
    P p;
    p.base = BaseKind::log_plate;
    p.nu_p = nu;
    REQUIRE_NOTHROW(p.validate());
  }
}

TEST_CASE("the X-beam must fit inside the plate, on plate bases only", "[parameters]") {
  P p;
  p.a_x = 1.0;  // = R
  p.base = BaseKind::circular_plate;
  require_rejected(p, "a_x");
  p.base = BaseKind::log_plate;
  require_rejected(p, "a_x");
  p.base = BaseKind::clamped;  // the plate is not used
  REQUIRE_NOTHROW(p.validate());
  p.R = -1;
  p.nu_p = 2;
  REQUIRE_NOTHROW(p.validate());
}

TEST_CASE("cast_parameters keeps the plate sides, set or unset", "[parameters]") {
  perpgyro::Parameters<double> p;
  p.base = BaseKind::rectangular_plate;
  p.side_y = 1.25;
  const auto q = perpgyro::detail::cast_parameters<long double>(p);
  REQUIRE(q.side_y);
  CHECK(*q.side_y == 1.25L);
  CHECK_FALSE(q.side_z);
  CHECK(q.plate_side_z() == 2 * q.R);  // unset: 2R
  CHECK(q.base == BaseKind::rectangular_plate);
  CHECK(perpgyro::parse_base("square-plate") == BaseKind::square_plate);
  CHECK(std::string(perpgyro::to_string(BaseKind::rectangular_plate)) == "rectangular-plate");
}
