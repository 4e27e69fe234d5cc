// The junction angle (docs/equations.md §23): at 90° the closed-form tip flexibility the model
// takes, agreeing with the paper's Q route, flexibilities and roots; at 180° the straight two-section beam in closed form; at random
// angles on every base the frame route (its own rotated 12×12 element and condensation), the
// Ex-CTBC model, the inertia count, the symmetry Ω → −Ω, the locked-tilt asymptotes and the
// angle's sensitivity against finite differences; and the parameter's validation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/sensitivity.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>

#include "inertia_check.hpp"
#include "random_parameters.hpp"
#include "support/eigen_reference.hpp"

using namespace perpgyro;
using P = Parameters<double>;
using LD = long double;

namespace {

// max_ij |A_ij − B_ij| / sqrt(|B_ii B_jj|): the entries' error on the scale of the diagonal
double flexibility_gap(const Matrix6<double>& A, const Matrix6<double>& B) {
  double g = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      g = std::max(g, std::abs(A(i, j) - B(i, j)) / std::sqrt(std::abs(B(i, i) * B(j, j))));
  return g;
}

// A random angle in (5, 180] that keeps the tip clear of the base (H − L cos α > 0.05 H).
double random_angle(std::mt19937_64& g, const P& p) {
  std::uniform_real_distribution<double> d(5, 180);
  for (;;) {
    const double a = d(g);
    if (p.H - p.L * std::cos(a * 3.14159265358979323846 / 180) > 0.05 * p.H) return a;
  }
}

// The solver for a given flexibility, built in long double as the model solvers are.
GyroscopicSolver<double, 6> solver_for(const Matrix6<LD>& F, const P& p) {
  const Parameters<LD> q = detail::cast_parameters<LD>(p);
  return GyroscopicSolver<double, 6>(
      gyroscopic_spectral_data<double, 6, LD>(F, spinner_mass(q), dof::theta_x, dof::theta_y,
                                              q.I1),
      SolverOptions{});
}

// The positive roots of the straight beam's bending quartics (a − mω²)(c − I0ω² ± I1Ωω) = b²
// (docs/equations.md §14.2), each sign scanned on a log grid and bisected in long double.
std::vector<LD> bending_roots(LD a, LD b, LD c, LD m, LD I0, LD I1, LD Om) {
  std::vector<LD> out;
  for (int sgn : {1, -1}) {
    const auto g = [&](LD w) {
      return (a - m * w * w) * (c - I0 * w * w + sgn * I1 * Om * w) - b * b;
    };
    LD w0 = 1e-4L, g0 = g(w0);
    for (int i = 1; i <= 40000; ++i) {
      const LD w1 = 1e-4L * std::pow(10.0L, i * 10.0L / 40000), g1 = g(w1);
      if ((g0 < 0) != (g1 < 0)) {
        LD lo = w0, hi = w1;
        for (int k = 0; k < 200 && hi - lo > 0; ++k) {
          const LD mid = (lo + hi) / 2;
          ((g(mid) < 0) == (g0 < 0) ? lo : hi) = mid;
        }
        out.push_back((lo + hi) / 2);
      }
      w0 = w1, g0 = g1;
    }
  }
  return out;
}

// Closed form at 180°: one straight beam, the X-beam (with its base springs) and the Z-beam
// in series, the spinner on its axis. Bending in either plane from the two sections'
// flexibilities carried to the tip; axial and torsional stiffnesses in series.
std::vector<double> straight_beam_roots(const P& p, double Om) {
  const BaseSprings<LD> s = base_springs(detail::cast_parameters<LD>(p));
  const LD H = p.H, L = p.L;
  const Section<LD> X = circular_section<LD>(p.a_x, p.E_x, p.G_x);
  const Section<LD> Z = circular_section<LD>(p.a_z, p.E_z, p.G_z);
  const LD kr = s.clamped ? 0 : 1 / s.k_tilt_y, ka = s.clamped ? 0 : 1 / s.k_axial;
  // the X-beam's top, (deflection, slope) per (shear, moment): cantilever plus the base spring
  Eigen::Matrix<LD, 2, 2> C1, C2, T;
  C1 << H * H * H / (3 * X.EI) + kr * H * H, H * H / (2 * X.EI) + kr * H,
      H * H / (2 * X.EI) + kr * H, H / X.EI + kr;
  C2 << L * L * L / (3 * Z.EI), L * L / (2 * Z.EI), L * L / (2 * Z.EI), L / Z.EI;
  T << 1, L, 0, 1;
  const Eigen::Matrix<LD, 2, 2> K = (T * C1 * T.transpose() + C2).inverse();
  std::vector<LD> w = bending_roots(K(0, 0), K(0, 1), K(1, 1), p.m, p.I0, p.I1, Om);
  const LD k_axial = 1 / (H / X.EA + ka + L / Z.EA);
  const LD k_twist = 1 / (H / X.GJ + L / Z.GJ);
  w.push_back(std::sqrt(k_axial / p.m));
  w.push_back(std::sqrt(k_twist / LD(p.Iz())));
  std::sort(w.begin(), w.end());
  return std::vector<double>(w.begin(), w.end());
}

}  // namespace

TEST_CASE("junction angle 90: the model takes the closed form, the Ex-CTBC model its own "
          "assembly", "[angle]") {
  for (BaseKind base : perpgyro_test::closed_form_bases) {
    P p;
    p.base = base;
    const auto s = base_springs(p);
    const Matrix6<double> F = ModelTraits<Model::perpendicular>::tip_flexibility(p, s);
    REQUIRE((F.array() == angled_tip_flexibility(p, s).array()).all());
    const Matrix6<double> Fe = ModelTraits<Model::ex_ctbc>::tip_flexibility(p, s);
    REQUIRE((Fe.array() == assemble_ex_ctbc(p, s).tip_flexibility().array()).all());
  }
}

TEST_CASE("junction angle 90: the angled route agrees with the Q route", "[angle]") {
  std::mt19937_64 g(9001);
  double worst_F = 0, worst_root = 0;
  for (int n = 0; n < 12; ++n) {
    for (BaseKind base : perpgyro_test::closed_form_bases) {
      const P p = n == 0 ? [&] { P q; q.base = base; return q; }()
                         : perpgyro_test::random_parameters(g, base);
      const Parameters<LD> q = detail::cast_parameters<LD>(p);
      const BaseSprings<LD> s = base_springs(q);
      const Matrix6<LD> Fa = angled_tip_flexibility(q, s);
      const Matrix6<LD> Fq = assemble_q(q, s).tip_flexibility();
      worst_F = std::max(worst_F, flexibility_gap(Fa.cast<double>(), Fq.cast<double>()));
      const Solver<double> model(p);  // the closed form (§23.2)
      const auto q_route = solver_for(Fq, p);
      for (double Om : {0.0, 65.0, 400.0, 1600.0}) {
        const auto a = q_route.solve(Om), b = model.solve(Om);
        REQUIRE(a.status == Status::ok);
        REQUIRE(b.status == Status::ok);
        for (int k = 0; k < 6; ++k)
          worst_root = std::max(worst_root, std::abs(b.roots[k].omega / a.roots[k].omega - 1));
      }
    }
  }
  WARN("90 deg, angled vs Q route: flexibility gap " << worst_F << ", root gap " << worst_root);
  REQUIRE(worst_F <= 1e-15);
  REQUIRE(worst_root <= 1e-13);
}

TEST_CASE("junction angle 180: the straight two-section beam in closed form", "[angle]") {
  std::mt19937_64 g(1800);
  double worst = 0;
  for (int n = 0; n < 6; ++n) {
    for (BaseKind base : perpgyro_test::closed_form_bases) {
      P p = n == 0 ? [&] { P q; q.base = base; return q; }()
                   : perpgyro_test::random_parameters(g, base);
      p.junction_angle = 180;
      const Solver<double> perpendicular(p);
      const ExCtbcSolver<double> ex(p);
      for (double Om : {0.0, 37.0, 400.0, 3000.0}) {
        INFO("set " << n << " base " << to_string(base) << " Omega " << Om);
        const std::vector<double> w = straight_beam_roots(p, Om);
        REQUIRE(w.size() == 6);
        const auto a = perpendicular.solve(Om), e = ex.solve(Om);
        for (int k = 0; k < 6; ++k) {
          REQUIRE(usable(a.roots[k].status));
          const double gap = std::abs(a.roots[k].omega / w[k] - 1);
          worst = std::max(worst, gap);
          REQUIRE(gap <= 1e-11);
          REQUIRE(e.roots[k].omega == Approx(w[k]).epsilon(1e-11));
        }
      }
    }
  }
  WARN("180 deg vs closed form: worst relative gap " << worst);
}

TEST_CASE("junction angle: random angles on every base against the frame route", "[angle]") {
  std::mt19937_64 g(4242);
  double worst_F = 0, worst_h = 0, worst_ex = 0;
  const BaseKind bases[] = {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate,
                            BaseKind::square_plate, BaseKind::rectangular_plate};
  for (int n = 0; n < 20; ++n) {
    for (BaseKind base : bases) {
      if (is_polygon_plate(base) && n % 4 != 0) continue;  // a plate solve each
      P p = perpgyro_test::random_parameters(g, base);
      if (base == BaseKind::rectangular_plate) {
        p.side_y = 2 * p.R;
        p.side_z = 2 * p.R * perpgyro_test::log_uniform(g, 0.4, 2.5);
      }
      p.junction_angle = random_angle(g, p);
      INFO("set " << n << " base " << to_string(base) << " angle " << p.junction_angle);
      const Solver<double> solver(p);
      const auto sys = solver.system();
      const Matrix6<double> F = sys.F.cast<double>();
      const Matrix6<double> Ff = frame_tip_flexibility(p);
      const double gap = flexibility_gap(F, Ff);
      worst_F = std::max(worst_F, gap);
      REQUIRE(gap <= 1e-11);
      const Matrix6<double> Kf = frame_tip_stiffness(p);
      const ExCtbcSolver<double> ex(p);
      const double Om = perpgyro_test::log_uniform(g, 1, 3e3);
      const auto s = solver.solve(Om), se = ex.solve(Om);
      REQUIRE(s.status == Status::ok);
      const std::array<double, 6> h = hermitian_eigenfrequencies(Kf, p, Om);
      for (int k = 0; k < 6; ++k) {
        const double w = s.roots[k].omega;
        // the frame's Hermitian linearisation: absolute accuracy about ε ω_max
        worst_h = std::max(worst_h, std::abs(h[k] - w) / s.roots[5].omega);
        REQUIRE(std::abs(h[k] - w) <= 1e-10 * s.roots[5].omega);
        // the frame's inertia count puts exactly k roots below and k + 1 below just above
        if (k == 0 || s.roots[k - 1].omega < w * (1 - 1e-8))
          REQUIRE(inertia_count(dynamic_stiffness(Kf, p, w * (1 - 1e-9), Om)) == k);
        if (k == 5 || s.roots[k + 1].omega > w * (1 + 1e-8))
          REQUIRE(inertia_count(dynamic_stiffness(Kf, p, w * (1 + 1e-9), Om)) == k + 1);
        worst_ex = std::max(worst_ex, std::abs(se.roots[k].omega / w - 1));
      }
    }
  }
  WARN("random angles: flexibility vs frame " << worst_F << ", roots vs frame (of omega_max) "
                                              << worst_h << ", Ex-CTBC vs perpendicular "
                                              << worst_ex);
  REQUIRE(worst_ex <= 1e-10);
}

TEST_CASE("junction angle: inertia count, Omega -> -Omega, and the locked-tilt asymptotes",
          "[angle]") {
  std::mt19937_64 g(77);
  for (int n = 0; n < 12; ++n) {
    for (BaseKind base : perpgyro_test::closed_form_bases) {
      P p = n == 0 ? [&] { P q; q.base = base; return q; }()
                   : perpgyro_test::random_parameters(g, base);
      p.junction_angle = n == 0 ? 45 + 30 * static_cast<int>(base) : random_angle(g, p);
      INFO("set " << n << " base " << to_string(base) << " angle " << p.junction_angle);
      const Solver<double> solver(p);
      const Matrix6<double> K = ModelTraits<Model::perpendicular>::tip_stiffness(
          detail::cast_parameters<LD>(p), solver.springs()).cast<double>();
      const double Om = perpgyro_test::log_uniform(g, 1, 1e4);
      const auto s = solver.solve(Om), r = solver.solve(-Om);
      REQUIRE(s.status == Status::ok);
      for (int k = 0; k < 6; ++k) REQUIRE(r.roots[k].omega == s.roots[k].omega);
      perpgyro_test::check_inertia_brackets(K, p, s, Om, g);
      // locked tilts: the frame's stiffness with θx, θy held, against the asymptotes and the
      // middle branches at Ω = 1e7
      const Matrix6<double> Kf = frame_tip_stiffness(p);
      const int keep[4] = {dof::u, dof::v, dof::w, dof::theta_z};
      Eigen::Matrix4d Kr, Mr = Eigen::Matrix4d::Zero();
      const Vector6<double> mass = spinner_mass(p);
      for (int i = 0; i < 4; ++i) {
        Mr(i, i) = mass(keep[i]);
        for (int j = 0; j < 4; ++j) Kr(i, j) = Kf(keep[i], keep[j]);
      }
      const auto locked = perpgyro_test::pencil_eigenvalues(Kr.cast<long double>(),
                                                            Mr.cast<long double>());
      const auto a = asymptotes(solver);
      const auto high = solver.solve(1e7);
      for (int j = 0; j < 4; ++j) {
        const double mu = double(std::sqrt(locked(j)));
        REQUIRE(a.locked[j] == Approx(mu).epsilon(1e-9));
        // ω = √μ (1 + correction/Ω² + O(Ω⁻⁴)) at Ω = 1e7, where that is already asymptotic
        // (where two μ nearly coincide, as near 180°, the expansion needs a larger Ω)
        const double e = high.roots[j + 1].omega / mu - 1, c = a.correction[j + 1] * 1e-14;
        INFO("branch " << j + 2 << " sqrt(mu) " << mu << " correction/Omega^2 " << c
                       << " error " << e);
        if (std::abs(c) < 1e-8) REQUIRE(std::abs(e - c) <= 1e-2 * std::abs(c) + 1e-10);
      }
      // precession P = 1 / (I1 √det F_ab) from the frame's tilt flexibility
      const Matrix6<double> Ff = frame_tip_flexibility(p);
      const double det_ab = Ff(dof::theta_x, dof::theta_x) * Ff(dof::theta_y, dof::theta_y) -
                            Ff(dof::theta_x, dof::theta_y) * Ff(dof::theta_y, dof::theta_x);
      REQUIRE(a.precession == Approx(1 / (p.I1 * std::sqrt(det_ab))).epsilon(1e-9));
    }
  }
}

TEST_CASE("junction angle: sensitivity per degree against central differences", "[angle]") {
  std::mt19937_64 g(31);
  for (BaseKind base : perpgyro_test::closed_form_bases) {
    P p = perpgyro_test::random_parameters(g, base);
    p.junction_angle = random_angle(g, p);
    if (p.junction_angle > 179) p.junction_angle = 150;
    const double Om = 120;
    const Solver<double> solver(p);
    const auto spectrum = solver.solve(Om);
    const auto d = SensitivitySolver<Solver<double>>(solver).at(spectrum);
    const auto angle = Sensitivity::junction_angle;
    const double h = 1e-3;  // degrees
    P lo = p, hi = p;
    lo.junction_angle -= h;
    hi.junction_angle += h;
    const auto a = Solver<double>(lo).solve(Om), b = Solver<double>(hi).solve(Om);
    for (int k = 0; k < 6; ++k) {
      INFO("base " << to_string(base) << " angle " << p.junction_angle << " branch " << k + 1);
      const double fd = (b.roots[k].omega - a.roots[k].omega) / (2 * h);
      REQUIRE(d[k][angle] == Approx(fd).epsilon(1e-5).margin(1e-9 * spectrum.roots[k].omega));
    }
  }
}

TEST_CASE("junction angle: validation names the parameter and its range", "[angle]") {
  const auto message = [](P p) -> std::string {
    try {
      p.validate();
    } catch (const ParameterError& e) {
      CHECK(e.parameter() == "junction_angle");
      return e.what();
    }
    return "";
  };
  P p;
  for (double bad : {0.0, -10.0, 200.0, 180.0000001, std::numeric_limits<double>::quiet_NaN()}) {
    p.junction_angle = bad;
    REQUIRE(message(p).find("must be in (0, 180]") != std::string::npos);
  }
  p.junction_angle = 180;
  REQUIRE(message(p).empty());
  p.junction_angle = 1e-9;
  REQUIRE(message(p).empty());  // L < H: the tip is above the base at every angle
  p.L = 2;                      // L cos α must stay below H = 1: α > 60°
  p.junction_angle = 60;
  const std::string m = message(p);
  REQUIRE(m.find("> acos({H}/{L}) = 60") == std::string::npos);  // members are rendered
  REQUIRE(m.find("junction_angle") == 0);
  REQUIRE(m.find("must be > acos(H/L) = 60, so that the tip stays above the base") !=
          std::string::npos);
  REQUIRE(m.find("H - L cos(angle) > 0") != std::string::npos);
  p.junction_angle = 60.001;
  REQUIRE(message(p).empty());
}
