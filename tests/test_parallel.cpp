// The parallel gyroscope: the solver against two routes that share none of its code (the
// closed form of the two identical bending planes, and a 10x10 Hermitian linearisation), both
// built on a top stiffness of their own (one 3-D frame element condensed here); double roots
// at Omega = 0, their splitting, the asymptotes, reference roots, and the paper's comparison
// with the perpendicular gyroscope (§6e).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/model/parallel.hpp>
#include <perpgyro/solve/model_solver.hpp>

#include "random_parameters.hpp"
#include "support/eigen_reference.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using P = Parameters<double>;
using LD = long double;

namespace {

// The top stiffness of the upright beam on its base, from one frame element (frame.hpp's
// element matrix, not junction.hpp's closed forms): base v, w and twist held, base u and the
// two tilts on the base springs (or held when clamped), then the base condensed out. Returned on
// the five DOFs [u, v, w, θy, θz]; the twist is decoupled and dropped.
Matrix5<LD> own_top_stiffness(const P& p) {
  const Parameters<LD> q = detail::cast_parameters<LD>(p);
  const auto R = detail::frame_rotation<LD>(detail::Vector3<LD>::UnitX(),
                                            detail::Vector3<LD>::UnitY());
  const detail::Matrix12<LD> k = detail::frame_element_global(q.x_section(), q.H, R);
  const BaseSprings<LD> s = base_springs(q);
  const int top = 6;
  Matrix6<LD> K = k.block<6, 6>(top, top);
  if (!s.clamped) {
    const int free_base[3] = {dof::u, dof::theta_y, dof::theta_z};
    Eigen::Matrix<LD, 3, 3> Kbb;
    Eigen::Matrix<LD, 3, 6> Kbt;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) Kbb(i, j) = k(free_base[i], free_base[j]);
      for (int j = 0; j < 6; ++j) Kbt(i, j) = k(free_base[i], top + j);
    }
    Kbb(0, 0) += s.k_axial;
    Kbb(1, 1) += s.k_tilt_y;  // free_base[1] is the base rotation about y
    Kbb(2, 2) += s.k_tilt_z;
    K -= Kbt.transpose() * Kbb.ldlt().solve(Kbt);
  }
  Matrix5<LD> out;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      out(i, j) = K(parallel_dof::junction_index[i], parallel_dof::junction_index[j]);
  return (out + out.transpose()) / 2;
}

// Route 1, the closed form: circular combinations of the two identical bending planes turn
// rows P2-P5 into (a − mω²)(c − I0ω² ± I1Ωω) = b², a quartic for each sign; their positive roots
// are the four bending frequencies. The axial one is √(k_u/m).
std::array<double, 5> closed_form(const P& p, double gyricity) {
  const Matrix5<LD> K = own_top_stiffness(p);
  const LD ku = K(0, 0), a = K(1, 1), b = K(2, 3), c = K(3, 3);  // b = K(w, θy)
  const LD m = p.m, I0 = p.I0, g = LD(p.I1) * gyricity;
  std::vector<LD> roots;
  for (int sign : {1, -1}) {
    // m I0 ω⁴ − σ m g ω³ − (a I0 + c m) ω² + σ a g ω + (ac − b²), divided by m I0
    Eigen::Matrix<LD, 4, 4> companion = Eigen::Matrix<LD, 4, 4>::Zero();
    const LD coef[4] = {(a * c - b * b) / (m * I0), sign * a * g / (m * I0),
                        -(a * I0 + c * m) / (m * I0), -sign * g / I0};
    for (int i = 1; i < 4; ++i) companion(i, i - 1) = 1;
    for (int i = 0; i < 4; ++i) companion(i, 3) = -coef[i];
    const auto ev = perpgyro_test::general_eigenvalues(companion);
    for (int i = 0; i < 4; ++i) {
      LD w = ev(i).real();
      if (!(w > 0)) continue;
      // Newton on the factored form, which has no large cancelling terms
      for (int it = 0; it < 50; ++it) {
        const LD f1 = a - m * w * w, f2 = c - I0 * w * w + sign * g * w;
        const LD f = f1 * f2 - b * b, df = -2 * m * w * f2 + f1 * (-2 * I0 * w + sign * g);
        const LD step = f / df;
        w -= step;
        if (std::abs(step) <= 1e-18L * w) break;
      }
      roots.push_back(w);
    }
  }
  REQUIRE(roots.size() == 4);
  roots.push_back(std::sqrt(ku / m));
  std::sort(roots.begin(), roots.end());
  std::array<double, 5> out;
  for (int i = 0; i < 5; ++i) out[i] = static_cast<double>(roots[i]);
  return out;
}

// Route 2, a Hermitian linearisation: with K̃ = M^{-1/2} K M^{-1/2}, S = K̃^{1/2} and
// G̃ = M^{-1/2} G M^{-1/2}, H = [[0, S], [S, iΩG̃]] has the eigenvalues ±ω.
std::array<double, 5> hermitian(const P& p, double gyricity) {
  using C = std::complex<LD>;
  const Matrix5<LD> K = own_top_stiffness(p);
  const LD mass[5] = {p.m, p.m, p.m, p.I0, p.I0};
  Matrix5<LD> Kt, Gt = Matrix5<LD>::Zero();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) Kt(i, j) = K(i, j) / std::sqrt(mass[i] * mass[j]);
  Gt(3, 4) = LD(p.I1) / p.I0;  // row P4: + iωΩ I1 θz
  Gt(4, 3) = -Gt(3, 4);
  const Matrix5<LD> S = linalg::self_adjoint(Kt).operatorSqrt();
  Eigen::Matrix<C, 10, 10> H = Eigen::Matrix<C, 10, 10>::Zero();
  H.topRightCorner<5, 5>() = S.cast<C>();
  H.bottomLeftCorner<5, 5>() = S.cast<C>();
  H.bottomRightCorner<5, 5>() = C(0, gyricity) * Gt.cast<C>();
  const auto ev = perpgyro_test::hermitian_eigenvalues(H);
  std::array<double, 5> out;
  for (int i = 0; i < 5; ++i) out[i] = static_cast<double>(ev(5 + i));
  return out;
}

P with_base(BaseKind base, double L = 0.5) {
  P p;
  p.base = base;
  p.L = L;
  return p;
}

}  // namespace

TEST_CASE("the frame element's top stiffness is the restricted junction stiffness", "[parallel]") {
  std::mt19937_64 g(61);
  for (int n = 0; n < 10; ++n)
    for (BaseKind base : closed_form_bases) {
      const P p = n ? perpgyro_test::random_parameters(g, base) : with_base(base);
      const Matrix5<LD> own = own_top_stiffness(p);
      const Matrix5<double> K = parallel_stiffness(p);
      INFO("sample " << n << " base " << to_string(base));
      for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
          CHECK(std::abs(K(i, j) - static_cast<double>(own(i, j))) <=
                1e-12 * std::sqrt(std::abs(K(i, i) * K(j, j))));
      // and the flexibility is its inverse
      const Matrix5<double> F = parallel_flexibility(p);
      CHECK((F * K - Matrix5<double>::Identity()).cwiseAbs().maxCoeff() < 1e-9);
    }
}

TEST_CASE("parallel on a rectangular plate: the two tilt springs go to their own planes",
          "[parallel]") {
  // own_top_stiffness puts k_tilt_y on the base rotation about y, k_tilt_z on that about z;
  // junction.hpp pairs them with the (w, θy) and (v, θz) blocks. Unequal springs split the two
  // bending planes, so at Ω = 0 the double roots of the square become four single ones.
  P p;
  p.base = BaseKind::rectangular_plate;
  p.side_y = 2.0;
  p.side_z = 0.8;
  const Matrix5<LD> own = own_top_stiffness(p);
  const Matrix5<double> K = parallel_stiffness(p);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      CHECK(std::abs(K(i, j) - static_cast<double>(own(i, j))) <=
            1e-12 * std::sqrt(std::abs(K(i, i) * K(j, j))));
  const auto s = ParallelSolver<double>(p).solve(0.0);
  CHECK(s.status == Status::ok);
  for (int k = 0; k + 1 < 5; ++k) CHECK(s.roots[k + 1].omega > s.roots[k].omega * (1 + 1e-4));
}

TEST_CASE("parallel solver against the closed form and the Hermitian route", "[parallel]") {
  std::mt19937_64 g(62);
  double worst_closed = 0, worst_hermitian = 0;
  int samples = 0;
  for (int n = 0; n < 60; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = n ? perpgyro_test::random_parameters(g, base) : with_base(base);
      const ParallelSolver<double> solver(p);
      const double top = std::sqrt(solver.spectral().lambda[4]);
      for (double scale : {0.0, 1e-3, 0.05, 1.0, 30.0}) {
        const double Om = scale * top * perpgyro_test::log_uniform(g, 0.5, 2);
        const Spectrum<double, 5> s = solver.solve(Om);
        const std::array<double, 5> cf = closed_form(p, Om), h = hermitian(p, Om);
        INFO("sample " << n << " base " << to_string(base) << " Omega " << Om);
        REQUIRE(usable(s.status));
        for (int k = 0; k < 5; ++k) {
          INFO("branch " << k + 1 << ": " << s.roots[k].omega << " vs " << cf[k] << ", " << h[k]);
          const double rc = std::abs(s.roots[k].omega / cf[k] - 1);
          const double rh = std::abs(s.roots[k].omega / h[k] - 1);
          REQUIRE(rc <= 1e-10);
          REQUIRE(rh <= 1e-10);
          worst_closed = std::max(worst_closed, rc);
          worst_hermitian = std::max(worst_hermitian, rh);
        }
        ++samples;
      }
    }
  }
  REQUIRE(samples == 900);
  WARN("parallel solver, " << samples << " spectra: max relative difference " << worst_closed
                           << " from the closed form, " << worst_hermitian
                           << " from the Hermitian route");
}

TEST_CASE("parallel reference roots", "[parallel]") {
  // From the independent multiprecision evaluation supplied with the model derivation (checked
  // there three ways to 3e-11), 12 digits quoted.
  struct Case {
    BaseKind base;
    double Omega;
    std::array<double, 5> w;
  };
  const BaseKind C = BaseKind::clamped, LP = BaseKind::log_plate, EP = BaseKind::circular_plate;
  const Case cases[] = {
      {C, 0, {45.4678559365, 45.4678559365, 335.091997319, 335.091997319, 9378.94419967}},
      {C, 400, {10.4188541000, 192.804980207, 331.244903213, 348.858777106, 9378.94419967}},
      {LP, 0, {37.2880345862, 37.2880345862, 248.263481287, 248.263481287, 566.602740313}},
      {LP, 400, {7.40149548689, 170.979686659, 242.651317710, 279.073126538, 566.602740313}},
      {EP, 0, {38.9675246040, 38.9675246040, 259.376650084, 259.376650084, 573.763590444}},
      {EP, 400, {7.99196747308, 175.498576105, 254.121476596, 286.614867965, 573.763590444}},
  };
  for (const Case& c : cases) {
    for (double L : {0.5, 0.1}) {  // L belongs to the Z-beam, which this model does not have
      const Spectrum<double, 5> s = ParallelSolver<double>(with_base(c.base, L)).solve(c.Omega);
      REQUIRE(usable(s.status));
      for (int k = 0; k < 5; ++k) {
        INFO(to_string(c.base) << " Omega = " << c.Omega << " branch " << k + 1);
        CHECK(s.roots[k].omega == Approx(c.w[k]).epsilon(1e-10));
      }
    }
  }
}

TEST_CASE("parallel: double roots at Omega = 0, split for Omega != 0", "[parallel]") {
  std::mt19937_64 g(63);
  int exact = 0, pairs = 0;
  for (int n = 0; n < 30; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = n ? perpgyro_test::random_parameters(g, base) : with_base(base);
      const ParallelSolver<double> solver(p);
      const Spectrum<double, 5> s = solver.solve(0.0);
      const std::array<double, 5> cf = closed_form(p, 0.0);
      INFO("sample " << n << " base " << to_string(base));
      REQUIRE(s.status == Status::multiple);
      // the two bending pairs (the axial root may lie anywhere among them)
      std::vector<int> bending;
      for (int k = 0; k < 5; ++k)
        if (s.roots[k].multiplicity == 2) bending.push_back(k);
      REQUIRE(bending.size() == 4);
      for (int j = 0; j < 4; j += 2) {
        const Root<double>&r1 = s.roots[bending[j]], &r2 = s.roots[bending[j + 1]];
        CHECK(bending[j + 1] == bending[j] + 1);
        CHECK(r1.status == Status::multiple);
        CHECK(r2.status == Status::multiple);
        CHECK(std::abs(r2.omega / r1.omega - 1) <= 1e-12);
        CHECK(r1.omega == Approx(cf[bending[j]]).epsilon(1e-10));
        CHECK(cf[bending[j + 1]] == Approx(cf[bending[j]]).epsilon(1e-12));
        exact += r1.omega == r2.omega;
        ++pairs;
      }
      // any Ω ≠ 0 splits each pair, to first order in Ω
      const double w1 = s.roots[bending[0]].omega;
      const double Om = 1e-4 * w1 * p.I0 / p.I1;
      const Spectrum<double, 5> a = solver.solve(Om), b = solver.solve(2 * Om);
      REQUIRE(a.status == Status::ok);
      REQUIRE(b.status == Status::ok);
      for (int j = 0; j < 4; j += 2) {
        const int lo = bending[j], hi = bending[j + 1];
        const double gap_a = a.roots[hi].omega - a.roots[lo].omega;
        const double gap_b = b.roots[hi].omega - b.roots[lo].omega;
        CHECK(a.roots[lo].multiplicity == 1);
        CHECK(gap_a > 1e-10 * a.roots[lo].omega);
        CHECK(gap_b / gap_a == Approx(2).epsilon(1e-3));
      }
    }
  }
  WARN(exact << " of " << pairs << " double roots at Omega = 0 came out bit-identical");
  CHECK(exact == pairs);
}

TEST_CASE("parallel: the axial branch is constant, the nutation branch tends to I1 Omega / I0",
          "[parallel]") {
  std::mt19937_64 g(64);
  for (int n = 0; n < 10; ++n) {
    for (BaseKind base : closed_form_bases) {
      const P p = n ? perpgyro_test::random_parameters(g, base) : with_base(base);
      const ParallelSolver<double> solver(p);
      const Matrix5<LD> K = own_top_stiffness(p);
      const double axial = static_cast<double>(std::sqrt(K(0, 0) / p.m));
      INFO("sample " << n << " base " << to_string(base));
      const auto has_axial = [&](const Spectrum<double, 5>& s) {
        int hits = 0;
        for (const Root<double>& r : s.roots) hits += std::abs(r.omega / axial - 1) <= 1e-12;
        return hits == 1;
      };
      // the gyricity at which the nutation asymptote I1 Ω / I0 reaches the top Ω = 0 frequency
      const double cross = std::sqrt(solver.spectral().lambda[4]) * p.I0 / p.I1;
      for (double f : {0.0, 0.01, 0.3, 3.0}) CHECK(has_axial(solver.solve(f * cross)));
      // far above it the nutation branch is on top; its distance from the asymptote falls as Ω⁻²
      for (double f : {1e2, 1e4}) {
        const double Om = f * cross;
        const Spectrum<double, 5> s = solver.solve(Om);
        REQUIRE(s.status == Status::ok);
        CHECK(has_axial(s));
        CHECK(s.roots[4].omega / (p.I1 * Om / p.I0) == Approx(1).epsilon(std::pow(10 / f, 2)));
      }
    }
  }
  // Table 1, clamped: at Ω = 1600 the nutation branch is branch 4 (I1 Ω / I0 = 800 rad/s, below
  // the axial 9379 rad/s); at Ω = 10⁵ it is the top one.
  const ParallelSolver<double> clamped(P{});
  CHECK(clamped.solve(1600.0).roots[3].omega == Approx(800).epsilon(0.02));
  CHECK(clamped.solve(1e5).roots[4].omega == Approx(5e4).epsilon(1e-5));
}

TEST_CASE("paper §6e: perpendicular (L = 0.1 m) and parallel gyroscopes on the same base",
          "[parallel][paper]") {
  STATIC_REQUIRE(Solver<double>::branches == ParallelSolver<double>::branches + 1);
  // Measured over Ω = 0..1600 rad/s, the largest relative gap between the two lowest branches:
  // clamped 0.207, log-plate 0.039, circular-plate 0.079, each at Ω = 1600. The lowest branch
  // is the precession mode: at high gyricity ω_min Ω → √det K_c / I1 with K_c the top stiffness
  // condensed onto the two rotations the spinner's axis can tilt about. In the parallel model
  // both are the X-beam's bending rotations; in the perpendicular one, one of them is the
  // X-beam's twist (GJ/H, held at the base). On a plate the soft tilt springs bring the bending
  // rotation stiffness down close to GJ/H, so the branches nearly agree; on a clamped base they
  // differ by the ratio GJ/EI, and the gap is largest. The tolerances carry a margin of ~20 %.
  struct Case {
    BaseKind base;
    double tolerance;
  };
  for (const Case& c : {Case{BaseKind::clamped, 0.25}, Case{BaseKind::log_plate, 0.05},
                        Case{BaseKind::circular_plate, 0.1}}) {
    const P p = with_base(c.base, 0.1);
    const Solver<double> perpendicular(p);
    const ParallelSolver<double> parallel(p);
    double gap = 0;
    for (int i = 0; i <= 1600; ++i) {
      const double a = perpendicular.solve(i).roots[0].omega, b = parallel.solve(i).roots[0].omega;
      gap = std::max(gap, std::abs(a / b - 1));
    }
    INFO(to_string(c.base) << ": largest relative gap of the lowest branches " << gap);
    CHECK(gap < c.tolerance);
    WARN(to_string(c.base) << ", L = 0.1 m: lowest branches within " << gap
                           << " relative over Omega = 0..1600");
    // the reason: the high-gyricity ratio of the lowest branches is √(det K_c ratio)
    const auto condensed_det = [](const auto& K, int r1, int r2, int n) {
      Eigen::MatrixXd Kd(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) Kd(i, j) = K(i, j);
      std::vector<int> rest;
      for (int i = 0; i < n; ++i)
        if (i != r1 && i != r2) rest.push_back(i);
      const int m = static_cast<int>(rest.size());
      Eigen::MatrixXd Krr(m, m), Krt(m, 2);
      Eigen::Matrix2d Ktt;
      const int t[2] = {r1, r2};
      for (int i = 0; i < m; ++i) {
        for (int j = 0; j < m; ++j) Krr(i, j) = Kd(rest[i], rest[j]);
        for (int j = 0; j < 2; ++j) Krt(i, j) = Kd(rest[i], t[j]);
      }
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) Ktt(i, j) = Kd(t[i], t[j]);
      return (Ktt - Krt.transpose() * Krr.ldlt().solve(Krt)).determinant();
    };
    const double det_perp = condensed_det(frame_tip_stiffness(p), dof::theta_x, dof::theta_y, 6);
    const double det_par =
        condensed_det(parallel_stiffness(p), parallel_dof::theta_y, parallel_dof::theta_z, 5);
    const double Om = 1e6;
    CHECK(perpendicular.solve(Om).roots[0].omega / parallel.solve(Om).roots[0].omega ==
          Approx(std::sqrt(det_perp / det_par)).epsilon(1e-4));
  }
}

TEST_CASE("ParallelSolver interface and input checks", "[parallel]") {
  STATIC_REQUIRE(ParallelSolver<double>::branches == 5);
  STATIC_REQUIRE(std::is_same_v<ParallelSolver<double>::spectrum_type, Spectrum<double, 5>>);
  STATIC_REQUIRE(std::is_same_v<ParallelSolver<double>::real_type, double>);
  P p;
  p.H = 0.7;
  CHECK(ParallelSolver<double>(p).parameters().H == 0.7);
  P bad;
  bad.I0 = -1;
  REQUIRE_THROWS_AS(ParallelSolver<double>(bad), ParameterError);
  SolverOptions o;
  o.rel_tol = std::nan("");
  REQUIRE_THROWS_AS(ParallelSolver<double>(P{}, o), ParameterError);
  CHECK(ParallelSolver<double>(P{}).solve(INFINITY).status == Status::failed);
  // branches are even in Ω
  const ParallelSolver<double> s(with_base(BaseKind::log_plate));
  for (double Om : {3.0, 700.0}) {
    const Spectrum<double, 5> a = s.solve(Om), b = s.solve(-Om);
    for (int k = 0; k < 5; ++k) CHECK(a.roots[k].omega == b.roots[k].omega);
  }
}
