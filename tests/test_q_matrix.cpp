// The paper's Q(ω, Ω): against the fully expanded rows of the clamped case written out
// independently, the spinner-at-the-junction limit, reciprocity, the frame model's tip
// stiffness, and the structure of det Q.
#include <catch2/catch.hpp>

#include <complex>

#include <Eigen/Dense>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/model/q_matrix.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using cd = std::complex<double>;
using CVector6 = Eigen::Matrix<cd, 6, 1>;

namespace {

// The six tip balances R1..R6 of the clamped base, each written out term by term in the
// junction unknowns (the expanded form of the paper's eq. 4.9 in a right-handed convention).
CVector6 expanded_rows(const Parameters<double>& p, double om, double Om, const CVector6& r) {
  const auto X = p.x_section();
  const auto Z = p.z_section();
  const double H = p.H, L = p.L, EA_X = X.EA, EI_Xy = X.EI, EI_Xz = X.EI, GJ_X = X.GJ;
  const double EI_x = Z.EI, EI_y = Z.EI, EA_Z = Z.EA, GJ_Z = Z.GJ;
  const cd u0 = r(0), v0 = r(1), w0 = r(2), tx = r(3), ty = r(4), tz = r(5);
  const double w2 = om * om;
  const cd iwO(0, om * Om * p.I1);
  const cd theta_x_tip = tx + GJ_X * L * tx / (EI_y * H) - 3 * EI_Xy * L * L * (H * tz - 2. * v0) /
                                                                (EI_y * H * H * H);
  const cd theta_y_tip = ty - EA_X * L * L * u0 / (2 * EI_x * H) +
                         EI_Xz * L * (4 * H * ty + 6. * w0) / (EI_x * H * H);
  CVector6 R;
  R(0) = EA_X / H * u0 - p.m * w2 *
                             (u0 + L * ty - EA_X * L * L * L * u0 / (6 * EI_x * H) +
                              EI_Xz * L * L * (4 * H * ty + 6. * w0) / (2 * EI_x * H * H));
  R(1) = 12 * EI_Xy * v0 / (H * H * H) - 6 * EI_Xy * tz / (H * H) -
         p.m * w2 *
             (v0 - L * tx - GJ_X * L * L * tx / (2 * EI_y * H) +
              EI_Xy * L * L * L * (H * tz - 2. * v0) / (EI_y * H * H * H));
  R(2) = 12 * EI_Xz * w0 / (H * H * H) + 6 * EI_Xz * ty / (H * H) -
         p.m * w2 * (w0 + 6 * EI_Xz * L * (H * ty + 2. * w0) / (EA_Z * H * H * H));
  R(3) = GJ_X * tx / H + L * (12 * EI_Xy * v0 / (H * H * H) - 6 * EI_Xy * tz / (H * H)) -
         p.I0 * w2 * theta_x_tip + iwO * theta_y_tip;
  R(4) = 6 * EI_Xz * w0 / (H * H) + 4 * EI_Xz * ty / H - L * EA_X * u0 / H -
         p.I0 * w2 * theta_y_tip - iwO * theta_x_tip;
  R(5) = 4 * EI_Xy * tz / H - 6 * EI_Xy * v0 / (H * H) -
         p.Iz() * w2 * (tz + EI_Xy * L * (4 * H * tz - 6. * v0) / (GJ_Z * H * H));
  return R;
}

// Scale-free size of a matrix difference: entries relative to √(|X_ii| |X_jj|).
double relative_gap(const Matrix6<double>& X, const Matrix6<double>& Y) {
  double gap = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      gap = std::max(gap, std::abs(X(i, j) - Y(i, j)) / std::sqrt(std::abs(X(i, i) * X(j, j))));
  return gap;
}

}  // namespace

TEST_CASE("Q equals the expanded clamped rows", "[q_matrix]") {
  std::mt19937_64 g(7);
  std::normal_distribution<double> n01;
  for (int n = 0; n < 50; ++n) {
    auto p = perpgyro_test::random_parameters(g, BaseKind::clamped);
    if (n == 0) p = Parameters<double>{};
    // the expanded rows use one set of X-beam constants for both planes, as the model does
    const QMatrix<double> q = assemble_q(p);
    const double om = perpgyro_test::log_uniform(g, 1, 1e4), Om = n01(g) * 1e3;
    CVector6 r;
    for (int i = 0; i < 6; ++i) r(i) = cd(n01(g), n01(g));
    const CVector6 lhs = q(om, Om) * r;
    const CVector6 rhs = expanded_rows(p, om, Om, r);
    // compare each row against the size of its largest term
    const Matrix6<std::complex<double>> Q = q(om, Om);
    for (int i = 0; i < 6; ++i) {
      const double size = (Q.row(i).cwiseAbs().array() * r.transpose().cwiseAbs().array()).sum();
      INFO("sample " << n << " row " << i + 1 << ": " << lhs(i) << " vs " << rhs(i));
      REQUIRE(std::abs(lhs(i) - rhs(i)) <= 1e-13 * size);
    }
  }
}

TEST_CASE("the Z-beam field meets the junction conditions", "[q_matrix]") {
  std::mt19937_64 g(8);
  std::normal_distribution<double> n01;
  for (BaseKind base : closed_form_bases) {
    const auto p = perpgyro_test::random_parameters(g, base);
    const Matrix6<double> K_X = junction_stiffness(p);
    Vector6<double> r;
    for (int i = 0; i < 6; ++i) r(i) = n01(g);
    const ZBeamField<double> c = z_beam_field(p, K_X, r);
    // kinematics shared at z = 0 (θx = −v′, θy = u′ of the Z-beam), and the Z-beam's resultants
    // there balance the X-beam's junction loads
    REQUIRE((z_beam_kinematics(c, 0.0) - r).cwiseAbs().maxCoeff() < 1e-15 * r.norm());
    const Vector6<double> f = K_X * r;
    REQUIRE((z_beam_resultants(p, c, 0.0) - f).cwiseAbs().maxCoeff() < 1e-12 * f.norm());
  }
}

TEST_CASE("with L = 0 the spinner sits on the junction: Q = K_X - w^2 M + i w Omega G",
          "[q_matrix]") {
  std::mt19937_64 g(9);
  for (BaseKind base : closed_form_bases) {
    auto p = perpgyro_test::random_parameters(g, base);
    p.L = 0;
    const QMatrix<double> q = assemble_q(p);
    const double om = 123.4, Om = -567.8;
    const Matrix6<cd> expect = dynamic_stiffness(junction_stiffness(p), p, om, Om);
    REQUIRE((q(om, Om) - expect).cwiseAbs().maxCoeff() <= 1e-12 * expect.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("tip stiffness from Q is symmetric and equals the frame model's", "[q_matrix]") {
  std::mt19937_64 g(10);
  double worst = 0;
  for (int n = 0; n < 40; ++n) {
    for (BaseKind base : closed_form_bases) {
      const auto p = perpgyro_test::random_parameters(g, base);
      const Matrix6<double> K = assemble_q(p).tip_stiffness();
      INFO("sample " << n << " base " << to_string(base));
      // reciprocity is not built into B A⁻¹: symmetry is a check
      REQUIRE(relative_gap(K, K.transpose()) < 1e-10);
      const double gap = relative_gap(frame_tip_stiffness(p), K);
      worst = std::max(worst, gap);
      REQUIRE(gap < 1e-9);
    }
  }
  WARN("max scale-free gap between the two tip stiffnesses: " << worst);
}

TEST_CASE("det A is the constant factor between det Q and det P", "[q_matrix]") {
  // det A = det(I + C_Z T⁻ᵀ K_X T⁻¹) > 1, quoted for Table 1 with the model's derivation
  Parameters<double> p;
  CHECK(assemble_q(p).A.determinant() == Approx(3755.84135).epsilon(1e-8));
  p.base = BaseKind::log_plate;
  CHECK(assemble_q(p).A.determinant() == Approx(23.7733350).epsilon(1e-8));
}

TEST_CASE("det Q is real for real omega and even in Omega", "[q_matrix]") {
  std::mt19937_64 g(12);
  for (int n = 0; n < 30; ++n) {
    for (BaseKind base : closed_form_bases) {
      const auto p = perpgyro_test::random_parameters(g, base);
      const QMatrix<double> q = assemble_q(p);
      const Equilibration<double> e = equilibrate(q);
      const double om = perpgyro_test::log_uniform(g, 1, 1e3);
      const double Om = perpgyro_test::log_uniform(g, 1, 1e4);
      const cd d = scaled_det_q(q, e, om, Om), dm = scaled_det_q(q, e, om, -Om);
      INFO("sample " << n << ": det Q = " << d);
      REQUIRE(std::abs(d.imag()) <= 1e-9 * std::abs(d));
      REQUIRE(std::abs(d - dm) <= 1e-9 * std::abs(d));
    }
  }
}
