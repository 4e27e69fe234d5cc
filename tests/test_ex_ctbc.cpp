// The Ex-CTBC model: its own assembly of Q_ex from the X-beam polynomial and the six tip
// conditions, checked against the two-beam model (the paper's claim that both give the same
// roots), against det Q_ex at its roots, and against reference roots.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <perpgyro/model/ex_ctbc.hpp>
#include <perpgyro/solve/model_solver.hpp>

#include "random_parameters.hpp"
#include "reference_roots.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using P = Parameters<double>;

namespace {

// Largest |X − Y| in each row, relative to that row's size in Q0 and Q2, over all rows.
double row_relative_gap(const Matrix6<double>& X0, const Matrix6<double>& X2,
                        const Matrix6<double>& Y0, const Matrix6<double>& Y2) {
  double gap = 0;
  for (int i = 0; i < 6; ++i) {
    const double scale =
        std::max(Y0.row(i).cwiseAbs().maxCoeff(), Y2.row(i).cwiseAbs().maxCoeff());
    gap = std::max(gap, std::max((X0 - Y0).row(i).cwiseAbs().maxCoeff(),
                                 (X2 - Y2).row(i).cwiseAbs().maxCoeff()) / scale);
  }
  return gap;
}

}  // namespace

TEST_CASE("Q_ex equals the two-beam Q entry by entry", "[ex_ctbc]") {
  // The unknowns of both are the same six numbers (the X-beam's end = the junction), and the
  // paper's Ex-CTBC rows are the two-beam rows with the Z-beam eliminated: the matrices agree.
  std::mt19937_64 g(51);
  double worst = 0;
  for (int n = 0; n < 40; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = n == 0 ? [&] {
        P q;
        q.base = base;
        return q;
      }()
                         : perpgyro_test::random_parameters(g, base);
      const QMatrix<double> ex = assemble_ex_ctbc(p), q = assemble_q(p);
      INFO("sample " << n << " base " << to_string(base));
      const double gap = row_relative_gap(ex.B, ex.Q2, q.B, q.Q2);
      CHECK(gap < 1e-12);
      worst = std::max(worst, gap);
      // the gyroscopic part is G times the same tip kinematics
      CHECK((ex.Q1 - q.Q1).cwiseAbs().maxCoeff() <= 1e-12 * q.Q1.cwiseAbs().maxCoeff());
    }
  }
  WARN("max row-relative gap between Q_ex and Q: " << worst);
}

TEST_CASE("Q_ex equals Q on a rectangular plate, where the two tilt springs differ",
          "[ex_ctbc]") {
  // Ex-CTBC applies the springs through its own base rows (phi_y, phi_z), Q through
  // junction.hpp: a swapped tilt pairing in either would show here, not on a square.
  for (double side_z : {0.6, 3.0}) {
    P p;
    p.base = BaseKind::rectangular_plate;
    p.side_y = 1.5;
    p.side_z = side_z;
    const QMatrix<double> ex = assemble_ex_ctbc(p), q = assemble_q(p);
    INFO("side_z = " << side_z);
    CHECK(row_relative_gap(ex.B, ex.Q2, q.B, q.Q2) < 1e-12);
  }
}

TEST_CASE("Q_ex at (omega, Omega) is Hermitian up to the constant factor A", "[ex_ctbc]") {
  // Q_ex = (K_tip − ω²M + iωΩG) A with K_tip = B A⁻¹ symmetric: the flexibility A B⁻¹ is.
  std::mt19937_64 g(52);
  for (BaseKind base : closed_form_bases) {
    const P p = perpgyro_test::random_parameters(g, base);
    const QMatrix<long double> ex = assemble_ex_ctbc(detail::cast_parameters<long double>(p));
    const Matrix6<long double> F = ex.tip_flexibility();
    INFO(to_string(base));
    CHECK((F - F.transpose()).cwiseAbs().maxCoeff() <= 1e-15L * F.cwiseAbs().maxCoeff());
    const Matrix6<long double> M = spinner_mass(detail::cast_parameters<long double>(p))
                                       .asDiagonal();
    CHECK((ex.Q2 + M * ex.A).cwiseAbs().maxCoeff() == 0);
  }
}

TEST_CASE("Ex-CTBC roots equal the two-beam roots: every branch, every base", "[ex_ctbc]") {
  std::mt19937_64 g(53);
  double worst = 0;
  int samples = 0;
  for (int n = 0; n < 60; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = perpgyro_test::random_parameters(g, base);
      const Solver<double> two_beam(p);
      const ExCtbcSolver<double> ex(p);
      const double top = std::sqrt(two_beam.spectral().lambda[5]);
      for (double scale : {0.0, 0.02, 0.5, 3.0, 100.0}) {
        const double Om = scale * top * perpgyro_test::log_uniform(g, 0.5, 2);
        const Spectrum<double> a = ex.solve(Om), b = two_beam.solve(Om);
        INFO("sample " << n << " base " << to_string(base) << " Omega " << Om);
        REQUIRE(usable(a.status));
        REQUIRE(a.status == b.status);
        for (int k = 0; k < 6; ++k) {
          const double rel = std::abs(a.roots[k].omega / b.roots[k].omega - 1);
          INFO("branch " << k + 1 << ": " << a.roots[k].omega << " vs " << b.roots[k].omega);
          REQUIRE(rel <= 1e-10);
          CHECK(a.roots[k].multiplicity == b.roots[k].multiplicity);
          worst = std::max(worst, rel);
        }
        ++samples;
      }
    }
  }
  REQUIRE(samples == 900);
  WARN("Ex-CTBC vs two-beam, " << samples << " spectra: max relative difference " << worst);
}

TEST_CASE("det Q_ex vanishes at every Ex-CTBC root", "[ex_ctbc]") {
  std::mt19937_64 g(54);
  for (int n = 0; n < 15; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = perpgyro_test::random_parameters(g, base);
      const QMatrix<long double> q = assemble_ex_ctbc(detail::cast_parameters<long double>(p));
      const Equilibration<long double> e = equilibrate(q);
      const long double Om = perpgyro_test::log_uniform(g, 1, 3e3);
      const Spectrum<double> s = ExCtbcSolver<double>(p).solve(static_cast<double>(Om));
      REQUIRE(s.status == Status::ok);
      for (int k = 0; k < 6; ++k) {
        const long double w = s.roots[k].omega, h = w * 1e-6L;
        const long double d0 = std::abs(scaled_det_q(q, e, w, Om));
        const long double slope =
            std::abs(scaled_det_q(q, e, w + h, Om) - scaled_det_q(q, e, w - h, Om)) / (2 * h);
        INFO("sample " << n << " base " << to_string(base) << " branch " << k + 1);
        REQUIRE(d0 / (slope * w) < 1e-11L);  // the relative distance to a root of det Q_ex
      }
    }
  }
}

TEST_CASE("Ex-CTBC reference roots", "[ex_ctbc]") {
  // tests/reference_roots.hpp: roots of the two-beam det Q from the independent multiprecision
  // evaluation supplied with the model derivation; the Ex-CTBC model must reproduce them.
  for (const perpgyro_test::ReferenceRoots& c : perpgyro_test::reference_roots) {
    P p;
    p.base = c.base;
    p.L = c.L == 0 ? 1e-300 : c.L;  // L must be > 0; 1e-300 is L = 0 to every digit
    const Spectrum<double> s = ExCtbcSolver<double>(p).solve(c.Omega);
    REQUIRE(usable(s.status));
    for (int k = 0; k < 6; ++k) {
      INFO(to_string(c.base) << " L = " << c.L << " Omega = " << c.Omega << " branch " << k + 1);
      CHECK(s.roots[k].omega == Approx(c.w[k]).epsilon(3e-11));  // 12 digits quoted
    }
  }
}

TEST_CASE("ExCtbcSolver interface and input checks", "[ex_ctbc]") {
  STATIC_REQUIRE(ExCtbcSolver<double>::branches == 6);
  STATIC_REQUIRE(std::is_same_v<ExCtbcSolver<double>::spectrum_type, Spectrum<double, 6>>);
  STATIC_REQUIRE(std::is_same_v<ExCtbcSolver<double>::real_type, double>);
  P p;
  p.L = 0.3;
  CHECK(ExCtbcSolver<double>(p).parameters().L == 0.3);
  P bad;
  bad.a_z = 0;
  REQUIRE_THROWS_AS(ExCtbcSolver<double>(bad), ParameterError);
  SolverOptions o;
  o.max_iterations = 0;
  REQUIRE_THROWS_AS(ExCtbcSolver<double>(P{}, o), ParameterError);
  CHECK(ExCtbcSolver<double>(P{}).solve(std::nan("")).status == Status::failed);
  const Spectrum<long double> s = ExCtbcSolver<long double>(Parameters<long double>{}).solve(400.0L);
  CHECK(static_cast<double>(s.roots[2].omega) == Approx(177.914589103).epsilon(3e-11));
}
