// Tip-level modes of the Ex-CTBC model and the parallel gyroscope: the residual, the Ex-CTBC
// mode against the two-beam model's null vector of Q, the Ω = 0 and spin-reversal symmetries,
// and the parallel gyroscope's circular whirl against its closed form (docs/equations.md §14.2).
#include <catch2/catch.hpp>

#include <complex>
#include <random>

#include <perpgyro/analysis/tip_modes.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using perpgyro_test::parameter_sets;
using cd = std::complex<double>;

namespace {

}  // namespace

TEST_CASE("tip modes: the null vector's residual is at rounding level", "[tip_modes]") {
  for (const Parameters<double>& p : parameter_sets(61, 2)) {
    const auto ex = ex_ctbc_tip_modes(p);
    const auto par = parallel_tip_modes(p);
    const ExCtbcSolver<double> ex_solver(p);
    const ParallelSolver<double> par_solver(p);
    for (double Om : {0.0, 65.0, 400.0, 1600.0}) {
      for (const auto& m : ex.modes(ex_solver.solve(Om))) {
        INFO("ex-ctbc " << to_string(p.base) << " Omega " << Om << " branch " << m.branch
                        << " separation " << m.separation << " omega " << m.omega);
        // flagged only for a near-coincident pair (the two symmetry groups at Ω = 0 may be
        // arbitrarily close on a random set): the vector is then a mix, still a null vector
        REQUIRE((m.status == Status::ok ||
                 (m.status == Status::ill_conditioned &&
                  m.separation < TipModes<double, 6>::close_threshold)));
        REQUIRE(m.residual < 1e-13);
        // the largest amplitude is real and 1
        int k = 0;
        REQUIRE(m.tip.cwiseAbs().maxCoeff(&k) == Approx(1.0).epsilon(1e-15));
        REQUIRE(m.tip(k).imag() == 0.0);
      }
      for (const auto& m : par.modes(par_solver.solve(Om))) {
        INFO("parallel " << to_string(p.base) << " Omega " << Om << " branch " << m.branch
                         << " status " << to_string(m.status));
        if (Om == 0 && m.status == Status::multiple) continue;  // the double bending roots
        REQUIRE(m.status == Status::ok);
        REQUIRE(m.residual < 1e-13);
      }
    }
  }
}

TEST_CASE("tip modes: the Ex-CTBC mode is the two-beam model's tip motion", "[tip_modes]") {
  // Two assemblies of the same physics (docs/equations.md §13): the Ex-CTBC tip stiffness and its
  // Hermitian eigenvector against the null vector of the paper's junction Q carried to the tip
  // along the Z-beam's fields. Same frequencies, so the same modes up to a complex factor.
  for (const Parameters<double>& p : parameter_sets(62, 2)) {
    const auto ex = ex_ctbc_tip_modes(p);
    const ModeShapes<double> shapes(p);
    const ExCtbcSolver<double> ex_solver(p);
    const Solver<double> solver(p);
    const Vector6<double> w = spinner_mass(p).cwiseSqrt();
    for (double Om : {0.0, 65.0, 400.0, 1600.0, -400.0}) {
      const auto a = ex.modes(ex_solver.solve(Om));
      const auto b = shapes.modes(solver.solve(Om));
      for (int k = 0; k < 6; ++k) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << k + 1);
        REQUIRE(a[k].omega == Approx(b[k].omega).epsilon(1e-10));
        const CVector6<double> x = w.cast<cd>().asDiagonal() * a[k].tip;
        const CVector6<double> y = w.cast<cd>().asDiagonal() * b[k].tip;
        const double cosine = std::abs(x.dot(y)) / (x.norm() * y.norm());
        REQUIRE(1 - cosine < 1e-9);
        REQUIRE(a[k].whirl == b[k].whirl);
        REQUIRE(a[k].axis_whirl == b[k].axis_whirl);
        REQUIRE(a[k].tip_orbit.ellipticity ==
                Approx(b[k].tip_orbit.ellipticity).epsilon(1e-6).margin(1e-9));
      }
    }
  }
}

TEST_CASE("tip modes: Omega = 0 is linear, reversing the spin keeps the labels", "[tip_modes]") {
  for (const Parameters<double>& p : parameter_sets(63, 2)) {
    const auto ex = ex_ctbc_tip_modes(p);
    const auto par = parallel_tip_modes(p);
    const ExCtbcSolver<double> ex_solver(p);
    const ParallelSolver<double> par_solver(p);
    for (const auto& m : ex.modes(ex_solver.solve(0.0))) {
      INFO("ex-ctbc " << to_string(p.base) << " branch " << m.branch);
      REQUIRE(m.whirl == Whirl::linear);
      REQUIRE(m.axis_whirl == Whirl::linear);
    }
    for (const auto& m : par.modes(par_solver.solve(0.0))) {
      INFO("parallel " << to_string(p.base) << " branch " << m.branch);
      // a double root has no single mode; a single one is flat
      if (m.status == Status::multiple) {
        REQUIRE(m.whirl == Whirl::undetermined);
        continue;
      }
      REQUIRE(m.whirl == Whirl::linear);
    }
    for (double Om : {65.0, 400.0, 1600.0}) {
      const auto a = ex.modes(ex_solver.solve(Om)), b = ex.modes(ex_solver.solve(-Om));
      for (int k = 0; k < 6; ++k) {
        INFO("ex-ctbc " << to_string(p.base) << " Omega " << Om << " branch " << k + 1);
        REQUIRE(a[k].whirl == b[k].whirl);
        REQUIRE(a[k].tip_orbit.sense == -b[k].tip_orbit.sense);
      }
      const auto c = par.modes(par_solver.solve(Om)), d = par.modes(par_solver.solve(-Om));
      for (int k = 0; k < 5; ++k) {
        INFO("parallel " << to_string(p.base) << " Omega " << Om << " branch " << k + 1);
        REQUIRE(c[k].whirl == d[k].whirl);
        REQUIRE(c[k].axis_whirl == d[k].axis_whirl);
        REQUIRE(c[k].tip_orbit.sense == -d[k].tip_orbit.sense);
      }
    }
  }
}

TEST_CASE("tip modes: the parallel gyroscope whirls in circles, as its closed form says",
          "[tip_modes]") {
  // Identical bending planes (docs/equations.md §14.2): with w = −i v
  // (an orbit turning from y to z, about the spin axis +x) rows P2-P5 reduce to
  // (a − mω²)(c − I0ω² + I1Ωω) = b²; the other sense gives the same with −I1Ωω. So every bending
  // mode is a circle, and a root of the "+" quartic whirls forward (for Ω > 0), of the "−" quartic
  // backward. The axial mode stays on the axis: linear.
  for (const Parameters<double>& p : parameter_sets(64, 2)) {
    const Matrix5<double> K = parallel_stiffness(p);
    using namespace parallel_dof;
    const double a = K(v, v), b = K(v, theta_z), c = K(theta_z, theta_z);
    if (std::abs(K(w, w) - a) > 1e-12 * a || std::abs(K(theta_y, theta_y) - c) > 1e-12 * c)
      continue;  // a rectangular plate: two different bending planes
    const auto par = parallel_tip_modes(p);
    const ParallelSolver<double> solver(p);
    for (double Om : {65.0, 400.0, 1600.0, -400.0}) {
      for (const auto& m : par.modes(solver.solve(Om))) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch << " omega "
                               << m.omega);
        REQUIRE(m.status == Status::ok);
        if (std::abs(m.tip(u)) > 0.5) {  // the axial mode
          REQUIRE(m.whirl == Whirl::linear);
          continue;
        }
        REQUIRE(m.tip_orbit.ellipticity == Approx(1.0).epsilon(1e-9));
        REQUIRE(m.axis_orbit.ellipticity == Approx(1.0).epsilon(1e-9));
        const double s = Om > 0 ? 1 : -1, x = m.omega;
        auto quartic = [&](double sign) {  // relative to its largest term
          const double A = a - p.m * x * x, C = c - p.I0 * x * x + sign * p.I1 * Om * x;
          return std::abs(A * C - b * b) /
                 (std::abs(a) + p.m * x * x) /
                 (std::abs(c) + p.I0 * x * x + std::abs(p.I1 * Om * x));
        };
        const bool forward = quartic(s) < 1e-9;
        const bool backward = quartic(-s) < 1e-9;
        INFO("forward quartic " << quartic(s) << ", backward quartic " << quartic(-s));
        REQUIRE(forward != backward);
        REQUIRE(m.whirl == (forward ? Whirl::forward : Whirl::backward));
        REQUIRE(m.axis_whirl == m.whirl);
      }
    }
  }
}

TEST_CASE("tip modes: wrong arguments throw on entry", "[tip_modes]") {
  const Matrix5<double> K = Matrix5<double>::Identity();
  const Vector5<double> mass = Vector5<double>::Ones();
  const OrbitPlane plane{1, 2, 4, 3, -1};
  REQUIRE_NOTHROW((TipModes<double, 5>(K, mass, 3, 4, 1.0, plane)));
  REQUIRE_THROWS_AS((TipModes<double, 5>(K, mass, 3, 5, 1.0, plane)), std::invalid_argument);
  REQUIRE_THROWS_AS((TipModes<double, 5>(K, mass, 3, 3, 1.0, plane)), std::invalid_argument);
  REQUIRE_THROWS_AS((TipModes<double, 5>(K, mass, 3, 4, 1.0, OrbitPlane{1, 2, 4, -1, -1})),
                    std::invalid_argument);
  Vector5<double> bad = mass;
  bad(2) = 0;
  REQUIRE_THROWS_AS((TipModes<double, 5>(K, bad, 3, 4, 1.0, plane)), std::invalid_argument);
  // a root that is not usable gives no vector
  const auto m = TipModes<double, 5>(K, mass, 3, 4, 1.0, plane).mode(1.0, 0.0, 1, Status::failed);
  REQUIRE(m.status == Status::failed);
  REQUIRE(std::isnan(m.tip(0).real()));
  REQUIRE(m.whirl == Whirl::undetermined);
}
