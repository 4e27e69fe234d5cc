// The determinant solver: agreement with the independent frame + Hermitian route, the inertia
// count, det Q at the roots, symmetries, asymptotes, limits and the paper's statements.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/solve/model_solver.hpp>

#include "random_parameters.hpp"
#include "inertia_check.hpp"
#include "reference_roots.hpp"
#include "support/eigen_reference.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using P = Parameters<double>;

namespace {

// The Hermitian route's eigenvalues carry absolute errors of about ε·ω_max, so its lowest
// branches lose relative accuracy by ω_max/ω_k; the comparison allows for that.
double route_tolerance(const std::array<double, 6>& w, int k) {
  return std::max(1e-10, 200 * 2.2e-16 * w[5] / w[k]);
}

}  // namespace

TEST_CASE("reference roots of det Q", "[roots]") {
  // tests/reference_roots.hpp: multiprecision roots of det Q computed independently with the
  // model's derivation (the frame model agrees with them to 4e-12).
  for (const perpgyro_test::ReferenceRoots& c : perpgyro_test::reference_roots) {
    if (c.L == 0) continue;  // L > 0 is required; test_ex_ctbc takes these rows at L = 1e-300
    P p;
    p.base = c.base;
    p.L = c.L;
    const Spectrum<double> s = Solver<double>(p).solve(c.Omega);
    REQUIRE(s.status == Status::ok);
    for (int k = 0; k < 6; ++k) {
      INFO(to_string(c.base) << " L = " << c.L << " Omega = " << c.Omega << " branch " << k + 1);
      CHECK(s.roots[k].omega == Approx(c.w[k]).epsilon(3e-11));  // 12 digits quoted
      CHECK(s.roots[k].multiplicity == 1);
    }
  }
}

TEST_CASE("det solver and the frame + Hermitian route agree, random parameter sets",
          "[roots]") {
  std::mt19937_64 g(2024);
  double worst = 0;
  int samples = 0;
  for (int n = 0; n < 80; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = perpgyro_test::random_parameters(g, base);
      const Solver<double> solver(p);
      const Matrix6<double> K = frame_tip_stiffness(p);
      const double top = std::sqrt(solver.spectral().lambda[5]);
      for (double scale : {0.0, 0.05, 1.0, 20.0}) {
        const double Om = scale * top * perpgyro_test::log_uniform(g, 0.5, 2);
        const Spectrum<double> s = solver.solve(Om);
        const std::array<double, 6> h = hermitian_eigenfrequencies(K, p, Om);
        INFO("sample " << n << " base " << to_string(base) << " Omega " << Om);
        REQUIRE(usable(s.status));
        for (int k = 0; k < 6; ++k) {
          const double rel = std::abs(s.roots[k].omega / h[k] - 1);
          INFO("branch " << k + 1 << ": " << s.roots[k].omega << " vs " << h[k]);
          REQUIRE(rel <= route_tolerance(h, k));
          if (route_tolerance(h, k) == 1e-10) worst = std::max(worst, rel);
        }
        ++samples;
      }
    }
  }
  REQUIRE(samples >= 200);
  WARN("samples " << samples << ", max relative gap where the Hermitian route is at full "
                     "accuracy: " << worst);
}

TEST_CASE("inertia count brackets every root", "[roots]") {
  std::mt19937_64 g(99);
  for (int n = 0; n < 40; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = perpgyro_test::random_parameters(g, base);
      const Solver<double> solver(p);
      const Matrix6<double> K = assemble_q(p).tip_stiffness();
      const double Om = perpgyro_test::log_uniform(g, 1, 1e4) * (n % 2 ? 1 : -1);
      const Spectrum<double> s = solver.solve(Om);
      REQUIRE(s.status == Status::ok);
      const CharacteristicFunction<double, 6> f(solver.spectral(), std::abs(Om));
      INFO("sample " << n << " base " << to_string(base) << " Omega " << Om);
      // 0 just above zero, 6 above the top root, and the solver's own fast count agrees
      perpgyro_test::check_inertia_brackets(K, p, s, Om, g, [&](double om, int below) {
        REQUIRE(f.count_below(om * om) == below);
      });
    }
  }
}

TEST_CASE("det Q vanishes at every root", "[roots]") {
  std::mt19937_64 g(5);
  for (int n = 0; n < 20; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = perpgyro_test::random_parameters(g, base);
      const QMatrix<long double> q = assemble_q(detail::cast_parameters<long double>(p));
      const Equilibration<long double> e = equilibrate(q);
      const double Om = perpgyro_test::log_uniform(g, 1, 3e3);
      const Spectrum<double> s = Solver<double>(p).solve(Om);
      for (int k = 0; k < 6; ++k) {
        const long double w = s.roots[k].omega, h = w * 1e-6L;
        const long double d0 = std::abs(scaled_det_q(q, e, w, (long double)Om));
        const long double slope =
            std::abs(scaled_det_q(q, e, w + h, (long double)Om) -
                     scaled_det_q(q, e, w - h, (long double)Om)) / (2 * h);
        INFO("sample " << n << " base " << to_string(base) << " branch " << k + 1);
        // |det Q| / |ω d det Q/dω| is the relative distance to the root
        REQUIRE(d0 / (slope * w) < 1e-11L);
        REQUIRE(s.roots[k].residual < 1e-12);
      }
    }
  }
}

TEST_CASE("branches are even in Omega", "[roots]") {
  std::mt19937_64 g(3);
  for (BaseKind base : closed_form_bases) {
    const Solver<double> solver(perpgyro_test::random_parameters(g, base));
    for (double Om : {1e-3, 17.0, 650.0, 1e5}) {
      const Spectrum<double> a = solver.solve(Om), b = solver.solve(-Om);
      for (int k = 0; k < 6; ++k) REQUIRE(a.roots[k].omega == b.roots[k].omega);
    }
  }
}

TEST_CASE("high-gyricity asymptotes", "[roots]") {
  // Computed here from the frame model: the four middle branches tend to the frequencies with
  // the tip's θx, θy locked; ω_min Ω → √det K_c / I1 with K_c the tip stiffness condensed onto
  // (θx, θy); ω_max / Ω → I1 / I0.
  std::mt19937_64 g(4);
  for (BaseKind base : closed_form_bases) {
    for (int n = 0; n < 3; ++n) {
      const P p = n ? perpgyro_test::random_parameters(g, base) : [&] {
        P q;
        q.base = base;
        return q;
      }();
      const Matrix6<double> K = frame_tip_stiffness(p);
      const int r[4] = {dof::u, dof::v, dof::w, dof::theta_z}, t[2] = {dof::theta_x, dof::theta_y};
      Eigen::Matrix4d Kr, Mr = Eigen::Matrix4d::Zero();
      Eigen::Matrix<double, 4, 2> Krt;
      Eigen::Matrix2d Ktt;
      const Vector6<double> mass = spinner_mass(p);
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) Kr(i, j) = K(r[i], r[j]);
        for (int j = 0; j < 2; ++j) Krt(i, j) = K(r[i], t[j]);
        Mr(i, i) = mass(r[i]);
      }
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) Ktt(i, j) = K(t[i], t[j]);
      const Eigen::Matrix2d Kc = Ktt - Krt.transpose() * Kr.ldlt().solve(Krt);
      const auto locked = perpgyro_test::pencil_eigenvalues(Kr.cast<long double>(),
                                                            Mr.cast<long double>());
      const Solver<double> solver(p);
      const double top0 = std::sqrt(solver.spectral().lambda[5]);
      const double Om = 1e5 * top0;
      const Spectrum<double> s = solver.solve(Om);
      INFO(to_string(base) << " sample " << n);
      REQUIRE(s.status == Status::ok);
      CHECK(s.roots[5].omega / Om == Approx(p.I1 / p.I0).epsilon(1e-6));
      CHECK(s.roots[0].omega * Om == Approx(std::sqrt(Kc.determinant()) / p.I1).epsilon(1e-6));
      for (int j = 0; j < 4; ++j)
        CHECK(s.roots[j + 1].omega == Approx(double(std::sqrt(locked(j)))).epsilon(1e-6));
    }
  }
}

TEST_CASE("a very stiff plate approaches the clamped base", "[roots]") {
  const Spectrum<double> c = Solver<double>(P{}).solve(300.0);
  for (BaseKind base : {BaseKind::log_plate, BaseKind::circular_plate}) {
    double previous = 1;
    for (double Ep : {70e9, 70e11, 70e13, 70e15}) {
      P p;
      p.base = base;
      p.E_p = Ep;
      const Spectrum<double> s = Solver<double>(p).solve(300.0);
      double gap = 0;
      for (int k = 0; k < 6; ++k) gap = std::max(gap, std::abs(s.roots[k].omega / c.roots[k].omega - 1));
      INFO(to_string(base) << " E_p " << Ep << " gap " << gap);
      CHECK(gap < previous);
      previous = gap;
    }
    CHECK(previous < 1e-5);
  }
}

TEST_CASE("circular-plate and log-plate bases converge as a_x/R -> 0", "[roots]") {
  double previous = 1;
  for (double R : {1.0, 1e2, 1e5, 1e10}) {
    P p;
    p.R = R;
    p.h = 0.01 * std::pow(R, 2.0 / 3);  // keeps the plate springs of the same order as R grows
    p.base = BaseKind::log_plate;
    const Spectrum<double> a = Solver<double>(p).solve(400.0);
    p.base = BaseKind::circular_plate;
    const Spectrum<double> b = Solver<double>(p).solve(400.0);
    double gap = 0;
    for (int k = 0; k < 6; ++k) gap = std::max(gap, std::abs(a.roots[k].omega / b.roots[k].omega - 1));
    INFO("R = " << R << " gap " << gap);
    CHECK(gap < previous);
    previous = gap;
  }
  CHECK(previous < 0.02);  // the gap closes only like 1/|ln(a_x/R)|
}

TEST_CASE("long double solver agrees with double", "[roots]") {
  std::mt19937_64 g(77);
  for (BaseKind base : closed_form_bases) {
    const P p = perpgyro_test::random_parameters(g, base);
    const Solver<double> sd(p);
    const Solver<long double> sl(detail::cast_parameters<long double>(p));
    for (double Om : {0.0, 50.0, 5e3}) {
      const Spectrum<double> a = sd.solve(Om);
      const Spectrum<long double> b = sl.solve(Om);
      REQUIRE(b.status == Status::ok);
      for (int k = 0; k < 6; ++k)
        CHECK(a.roots[k].omega == Approx(static_cast<double>(b.roots[k].omega)).epsilon(1e-12));
    }
  }
  Parameters<long double> p;
  const Spectrum<long double> s = Solver<long double>(p).solve(400.0L);
  CHECK(static_cast<double>(s.roots[2].omega) == Approx(177.914589103).epsilon(3e-11));
}

TEST_CASE("coincident roots are reported with their multiplicity", "[roots]") {
  // With L -> 0 the spinner sits on the junction; with I_z = I0 the two bending planes of the
  // X-beam then carry the same inertias and their frequencies coincide at Omega = 0. Their
  // value follows from the 2x2 cantilever pencil [[12EI/H³, 6EI/H²], [6EI/H², 4EI/H]], (m, I0).
  P p;
  p.L = 1e-300;
  p.I_z = p.I0;
  const Spectrum<double> s = Solver<double>(p).solve(0.0);
  const double EI = p.x_section().EI, H = p.H;
  Eigen::Matrix2d K, M = Eigen::Vector2d(p.m, p.I0).asDiagonal();
  K << 12 * EI / (H * H * H), 6 * EI / (H * H), 6 * EI / (H * H), 4 * EI / H;
  const auto pencil = perpgyro_test::pencil_eigenvalues(K.cast<long double>(), M.cast<long double>());
  int pairs = 0;
  for (int k = 0; k + 1 < 6; ++k) {
    if (s.roots[k].multiplicity != 2) continue;
    ++pairs;
    CHECK(s.roots[k].omega == s.roots[k + 1].omega);
    CHECK(s.roots[k].status == Status::multiple);
    const double expect = double(std::sqrt(pencil(pairs - 1)));
    CHECK(s.roots[k].omega == Approx(expect).epsilon(1e-12));
    ++k;
  }
  CHECK(pairs == 2);
  CHECK(s.status == Status::multiple);
}

TEST_CASE("the paper's statements for the clamped base, L = 0.5 m", "[roots][paper]") {
  const Solver<double> clamped(P{});
  std::vector<Spectrum<double>> sweep;
  for (int i = 0; i <= 1600; ++i) sweep.push_back(clamped.solve(i));
  // six distinct branches at Omega = 0
  for (int k = 0; k + 1 < 6; ++k) CHECK(sweep[0].roots[k + 1].omega > sweep[0].roots[k].omega * 1.05);
  // the fourth branch starts near the 210 rad/s line and stays within 6 % of it
  for (const auto& s : sweep) CHECK(std::abs(s.roots[3].omega / 210 - 1) < 0.06);
  // the top branch grows with Omega, the lowest keeps falling
  CHECK(sweep[1600].roots[5].omega > sweep[0].roots[5].omega);
  CHECK(sweep[1600].roots[0].omega < sweep[800].roots[0].omega);
  // avoided crossings: the 1-2 gap is smallest at Omega = 0, the 2-3 gap has a positive local
  // minimum at small Omega (the inset of the paper's figure 3 puts it near 65 rad/s)
  auto gap = [&](int i, int k) { return sweep[i].roots[k].omega - sweep[i].roots[k - 1].omega; };
  for (int i = 1; i <= 200; ++i) CHECK(gap(i, 1) > gap(0, 1));
  int arg = 0;
  for (int i = 0; i <= 300; ++i)
    if (gap(i, 2) < gap(arg, 2)) arg = i;
  CHECK(gap(arg, 2) > 0);
  CHECK(arg > 30);
  CHECK(arg < 120);
  // a plate base lowers the upper branches
  P plate;
  plate.base = BaseKind::circular_plate;
  const Solver<double> on_plate(plate);
  for (double Om : {0.0, 400.0, 1600.0}) {
    const Spectrum<double> a = clamped.solve(Om), b = on_plate.solve(Om);
    for (int k = 3; k < 6; ++k) CHECK(b.roots[k].omega < a.roots[k].omega);
  }
}

TEST_CASE("solver rejects bad options and survives non-finite gyricity", "[roots]") {
  SolverOptions o;
  o.rel_tol = 0;
  REQUIRE_THROWS_AS(Solver<double>(P{}, o), ParameterError);
  P bad;
  bad.m = -1;
  REQUIRE_THROWS_AS(Solver<double>(bad), ParameterError);
  const Spectrum<double> s = Solver<double>(P{}).solve(std::nan(""));
  REQUIRE(s.status == Status::failed);
  o.rel_tol = 1e-6;
  const Spectrum<double> loose = Solver<double>(P{}, o).solve(400.0);
  const Spectrum<double> tight = Solver<double>(P{}).solve(400.0);
  for (int k = 0; k < 6; ++k) {
    CHECK(loose.roots[k].omega == Approx(tight.roots[k].omega).epsilon(1e-6));
    CHECK(loose.roots[k].iterations <= tight.roots[k].iterations);
  }
}
