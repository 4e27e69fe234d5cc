// The X-beam's junction stiffness K_X: inverse of the flexibility written as a sum of beam and
// spring flexibilities, the textbook cantilever, symmetry and the stiff-plate limit.
#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <perpgyro/model/junction.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;

TEST_CASE("K_X times its flexibility is the identity, every base", "[junction]") {
  std::mt19937_64 g(11);
  for (int n = 0; n < 60; ++n) {
    for (BaseKind base : closed_form_bases) {
      const auto p = perpgyro_test::random_parameters(g, base);
      const Matrix6<double> K = junction_stiffness(p), C = junction_flexibility(p);
      INFO("sample " << n << " base " << to_string(base));
      // scale-free: d⁻¹ (K C) d − I with d = diag(√K_ii)
      const Eigen::Matrix<double, 6, 1> d = K.diagonal().cwiseSqrt();
      const Matrix6<double> E = d.cwiseInverse().asDiagonal() * (K * C) * d.asDiagonal() -
                                Matrix6<double>::Identity();
      REQUIRE(E.cwiseAbs().maxCoeff() < 1e-12);
      REQUIRE((K - K.transpose()).cwiseAbs().maxCoeff() == 0.0);
      REQUIRE(K.llt().info() == Eigen::Success);
    }
  }
}

TEST_CASE("clamped K_X is the cantilever tip stiffness", "[junction]") {
  Parameters<double> p;
  p.H = 1.7;
  p.a_x = 0.03;
  const auto X = p.x_section();
  const double H = p.H;
  const Matrix6<double> K = junction_stiffness(p);
  CHECK(K(dof::u, dof::u) == Approx(X.EA / H).epsilon(1e-15));
  CHECK(K(dof::theta_x, dof::theta_x) == Approx(X.GJ / H).epsilon(1e-15));
  CHECK(K(dof::v, dof::v) == Approx(12 * X.EI / (H * H * H)).epsilon(1e-15));
  CHECK(K(dof::w, dof::w) == Approx(12 * X.EI / (H * H * H)).epsilon(1e-15));
  CHECK(K(dof::theta_y, dof::theta_y) == Approx(4 * X.EI / H).epsilon(1e-15));
  // a tip deflection v with θz = v′ > 0 and a deflection w with θy = −w′: opposite couplings
  CHECK(K(dof::v, dof::theta_z) == Approx(-6 * X.EI / (H * H)).epsilon(1e-15));
  CHECK(K(dof::w, dof::theta_y) == Approx(6 * X.EI / (H * H)).epsilon(1e-15));
  CHECK(K(dof::u, dof::v) == 0.0);
}

TEST_CASE("a very stiff plate gives the clamped K_X", "[junction]") {
  Parameters<double> p;
  const Matrix6<double> Kc = junction_stiffness(p);
  for (BaseKind base : {BaseKind::log_plate, BaseKind::circular_plate}) {
    p.base = base;
    double previous = 100;
    for (double Ep : {70e9, 70e11, 70e13, 70e15}) {
      p.E_p = Ep;
      const Matrix6<double> K = junction_stiffness(p);
      const double gap = ((K - Kc).cwiseAbs().array() / (Kc.cwiseAbs().array() + 1e-300))
                             .matrix().maxCoeff();
      INFO(to_string(base) << " E_p = " << Ep << " gap " << gap);
      CHECK(gap < previous);
      // in the stiff limit the spring flexibilities fall like 1 / E_p
      if (Ep > 1e15) CHECK(gap == Approx(previous / 100).epsilon(0.05));
      previous = gap;
    }
    CHECK(previous < 1e-3);
    p.E_p = 70e9;
    // a plate always softens the base
    const Matrix6<double> K = junction_stiffness(p);
    CHECK(K(dof::u, dof::u) < Kc(dof::u, dof::u));
    CHECK(K(dof::theta_y, dof::theta_y) < Kc(dof::theta_y, dof::theta_y));
  }
}
