// High-spin asymptotes with beams of mass (docs/equations.md §26.10), each number against an
// independent route: the massless asymptotes (§18) as the densities vanish, the solver's
// branches at large Ω (the order of the error fitted from two Ω, before and after the
// correction), the frame with the tip's tilts held by consistent-mass finite elements refined
// and extrapolated, and the member derivative and consistent mass against the dynamic
// stiffness itself; for the perpendicular gyroscope and the parallel one (§26.11).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "massive_tolerance.hpp"
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/massive_asymptotes.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/solve/model_solver.hpp>

using namespace perpgyro;
using LD = long double;
using MatrixL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;

namespace {

Parameters<double> with_mass(Parameters<double> p, double rho_x, double rho_z) {
  p.rho_x = rho_x;
  p.rho_z = rho_z;
  return p;
}

// The parameter sets of the cases below: Table 1, a plate base at another angle, a heavy
// Z-beam on a log-plate.
std::vector<Parameters<double>> sets() {
  Parameters<double> a;
  Parameters<double> b;
  b.base = BaseKind::circular_plate;
  b.junction_angle = 120;
  b.L = 0.3;
  Parameters<double> c;
  c.base = BaseKind::log_plate;
  c.I0 = 2.5;
  return {a, b, c};
}

// ---- finite elements of the frame with the tip's tilts held (shares only the layout and
// ---- the static element with the library)

// The textbook consistent mass of a frame element (linear axial and torsion, cubic bending),
// with the static element's DOF order and rotation signs.
detail::Matrix12<LD> textbook_mass(const Member<LD>& m) {
  const LD l = m.length;
  detail::Matrix12<LD> M = detail::Matrix12<LD>::Zero();
  for (int i : {0, 3}) {
    const LD mu = i == 0 ? m.rhoA : m.rhoJ;
    M(i, i) = M(i + 6, i + 6) = mu * l / 3;
    M(i, i + 6) = M(i + 6, i) = mu * l / 6;
  }
  const LD b[4][4] = {{156, 22 * l, 54, -13 * l},
                      {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                      {54, 13 * l, 156, -22 * l},
                      {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  const LD c = m.rhoA * l / 420;
  const int planes[2][4] = {{1, 5, 7, 11}, {2, 4, 8, 10}};
  for (int q = 0; q < 2; ++q) {
    const LD sg[4] = {1, q == 0 ? LD(1) : LD(-1), 1, q == 0 ? LD(1) : LD(-1)};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) M(planes[q][i], planes[q][j]) = c * b[i][j] * sg[i] * sg[j];
  }
  return M;
}

struct Fe {
  int size = 0;
  static constexpr int band = 11;
  MatrixL K, M;
};

// Each beam cut into n elements; the tip node's DOFs in the tip frame, its two tilts held (a
// unit row: a positive pivot at every ω), the spinner's m, m, m, Iz on the others. The parallel
// gyroscope (§26.11): the X-beam alone, its twist held at every node, the top's θy, θz held and
// m, m, m on its translations.
Fe locked_fe(const Parameters<double>& p, int n, Model model = Model::perpendicular) {
  const bool parallel = model == Model::parallel;
  const Parameters<LD> pl = detail::cast_parameters<LD>(p);
  const detail::FrameLayout<LD> lay = detail::frame_layout(pl, base_springs(pl));
  Fe f;
  f.size = 6 * ((parallel ? 1 : 2) * n + 1);
  f.K = MatrixL::Zero(f.size, f.size);
  f.M = MatrixL::Zero(f.size, f.size);
  const auto beam = [&](const Member<LD>& whole, const detail::Matrix3<LD>& R, int first) {
    Member<LD> e = whole;
    e.length = whole.length / n;
    const auto k = detail::element_to_global(detail::frame_element_stiffness(e.section, e.length), R);
    const auto m = detail::element_to_global(textbook_mass(e), R);
    for (int i = 0; i < n; ++i) {
      f.K.block(6 * (first + i), 6 * (first + i), 12, 12) += k;
      f.M.block(6 * (first + i), 6 * (first + i), 12, 12) += m;
    }
  };
  beam(circular_member<LD>(pl.a_x, pl.E_x, pl.G_x, pl.rho_x, pl.H), lay.R_x, 0);
  if (!parallel) beam(circular_member<LD>(pl.a_z, pl.E_z, pl.G_z, pl.rho_z, pl.L), lay.R_z, n);
  const auto hold = [&](int i) {
    f.K.row(i).setZero(), f.K.col(i).setZero(), f.M.row(i).setZero(), f.M.col(i).setZero();
    f.K(i, i) = 1;
  };
  for (int i = 0; i < 6; ++i) {
    f.K(i, i) += lay.spring(i);
    if (lay.held[i]) hold(i);
  }
  const int t = f.size - 6;
  if (parallel) {  // the top's global components are the model's; the twist left out
    for (int i = 0; i <= n; ++i) hold(6 * i + dof::theta_x);
    for (int i = 0; i < 3; ++i) f.M(t + i, t + i) += pl.m;
    hold(t + dof::theta_y);
    hold(t + dof::theta_z);
    return f;
  }
  MatrixL Tr = MatrixL::Identity(f.size, f.size);  // tip-frame DOFs: d_global = Λᵀ d_tip
  Tr.block<3, 3>(t, t) = lay.turned;
  Tr.block<3, 3>(t + 3, t + 3) = lay.turned;
  f.K = Tr.transpose() * f.K * Tr;
  f.M = Tr.transpose() * f.M * Tr;
  const Vector6<LD> mass = spinner_mass(pl);
  for (int i = 0; i < 6; ++i) f.M(t + i, t + i) += mass(i);
  hold(t + dof::theta_x);
  hold(t + dof::theta_y);
  return f;
}

// Negative pivots of the banded LDLᵀ of K − ω²M: the finite system's frequencies below ω.
int fe_count(const Fe& f, LD omega) {
  const int N = f.size, bw = Fe::band;
  MatrixL L = MatrixL::Zero(N, bw + 1);  // L(i, i − j)
  std::vector<LD> d(N);
  int neg = 0;
  for (int j = 0; j < N; ++j) {
    LD dj = f.K(j, j) - omega * omega * f.M(j, j);
    for (int k = std::max(0, j - bw); k < j; ++k) dj -= L(j, j - k) * L(j, j - k) * d[k];
    d[j] = dj;
    neg += dj < 0 ? 1 : 0;
    for (int i = j + 1; i <= std::min(N - 1, j + bw); ++i) {
      LD s = f.K(i, j) - omega * omega * f.M(i, j);
      for (int k = std::max(0, i - bw); k < j; ++k) s -= L(i, i - k) * L(j, j - k) * d[k];
      L(i, i - j) = s / dj;
    }
  }
  return neg;
}

LD fe_root(const Fe& f, int k, LD guess) {
  LD lo = guess * 0.8L, hi = guess * 1.25L;
  while (fe_count(f, lo) >= k) lo /= 1.5L;
  while (fe_count(f, hi) < k) hi *= 1.5L;
  for (int it = 0; it < 80 && hi - lo > 1e-18L * hi; ++it) {
    const LD mid = (lo + hi) / 2;
    (fe_count(f, mid) >= k ? hi : lo) = mid;
  }
  return (lo + hi) / 2;
}

// Richardson on values at n, 2n, 4n, ...: errors in h², h⁴, h⁶ removed in turn.
LD richardson(std::vector<LD> r) {
  LD f = 4;
  for (std::size_t level = 1; level < r.size(); ++level, f *= 4)
    for (std::size_t i = 0; i + level < r.size(); ++i) r[i] = (f * r[i + 1] - r[i]) / (f - 1);
  return r[0];
}

// The order q of e(Ω) ~ Ω^−q from two gyricities.
double order(double e1, double e2, double Om1, double Om2) {
  return std::log(std::abs(e1 / e2)) / std::log(Om2 / Om1);
}

}  // namespace

TEST_CASE("densities -> 0: the massless asymptotes and their corrections", "[massive_asymptotes]") {
  for (const Parameters<double>& p : sets()) {
    INFO(to_string(p.base) << ", angle " << p.junction_angle);
    const auto m = asymptotes(Solver<double>(p));
    // ρ = 0 on this route: all six branches, the nutation's correction among them
    const MassiveAsymptotes<double> z = massive_asymptotes(MassiveSolver<double>(p), 6);
    REQUIRE(z.nutation_branch == 5);
    REQUIRE(z.locked.size() == 4);
    CHECK(z.nutation_slope == m.nutation_slope);
    // measured: values to 7e-16, corrections to 4e-14
    CHECK(z.precession == Approx(m.precession).epsilon(1e-13));
    for (int j = 0; j < 4; ++j) CHECK(z.locked[j] == Approx(m.locked[j]).epsilon(1e-13));
    for (int k = 0; k < 6; ++k) {
      INFO("branch " << k + 1);
      CHECK(z.status[k] == Status::ok);
      CHECK(z.error_order[k] == 2);
      CHECK(z.correction[k] == Approx(m.correction[k]).epsilon(1e-12));
    }
    // ρ = 1e-6: the locked frame gains beam modes, far above (the fifth locked frequency);
    // the beams' mass moves the others by up to 7e-10, their corrections by 1.5e-8
    const MassiveAsymptotes<double> t =
        massive_asymptotes(MassiveSolver<double>(with_mass(p, 1e-6, 1e-6)), 6);
    REQUIRE(t.nutation_branch == -1);
    REQUIRE(t.locked.size() == 5);
    CHECK(t.locked[4] > 1e6);
    CHECK(std::isnan(t.nutation_correction));
    CHECK(t.precession == Approx(m.precession).epsilon(1e-11));
    for (int j = 0; j < 4; ++j) CHECK(t.locked[j] == Approx(m.locked[j]).epsilon(1e-9));
    for (int k = 0; k < 5; ++k) {
      INFO("branch " << k + 1 << ": " << t.correction[k] << " vs " << m.correction[k]);
      CHECK(t.correction[k] == Approx(m.correction[k]).epsilon(1e-7));
    }
  }
}

TEST_CASE("member derivative and consistent mass against the dynamic stiffness",
          "[massive_asymptotes]") {
  const Member<LD> m = circular_member<LD>(0.02L, 70e9L, 26e9L, 2700, 0.7L);
  // dD/dω by dual numbers against central differences, on both sides of βℓ = 1 and past a pole
  for (LD w : {30.0L, 400.0L, 3000.0L, 20000.0L}) {
    const LD h = w * 1e-6L;
    const detail::Matrix12<LD> fd =
        (member_dynamic_stiffness(m, w + h) - member_dynamic_stiffness(m, w - h)) / (2 * h);
    const detail::Matrix12<LD> dd = detail::member_stiffness_derivative(m, w);
    const LD scale = fd.cwiseAbs().maxCoeff();
    INFO("omega " << double(w) << ": " << double((dd - fd).cwiseAbs().maxCoeff() / scale));
    CHECK((dd - fd).cwiseAbs().maxCoeff() <= 1e-8L * scale);
  }
  // M_c = lim (K − D(ω))/ω²: Richardson on ω and ω/2 removes the ω² term
  const detail::Matrix12<LD> K = member_dynamic_stiffness(m, 0.0L);
  const LD w = 1.0L;
  const auto g = [&](LD x) -> detail::Matrix12<LD> {
    return (K - member_dynamic_stiffness(m, x)) / (x * x);
  };
  const detail::Matrix12<LD> lim = (4 * g(w / 2) - g(w)) / 3;
  const detail::Matrix12<LD> Mc = detail::member_consistent_mass(m);
  INFO(double((lim - Mc).cwiseAbs().maxCoeff() / Mc.cwiseAbs().maxCoeff()));
  CHECK((lim - Mc).cwiseAbs().maxCoeff() <= 1e-9L * Mc.cwiseAbs().maxCoeff());
  CHECK(detail::member_stiffness_derivative(circular_member<LD>(0.02L, 70e9L, 26e9L, 0, 1), 5.0L)
            .cwiseAbs()
            .maxCoeff() == 0);
}

TEST_CASE("locked frequencies: the frame with its tip's tilts held, by finite elements",
          "[massive_asymptotes]") {
  const double rhos[][2] = {{2700, 2700}, {7800, 2700}, {2700, 7800}};
  int c = 0;
  for (const Parameters<double>& base : sets()) {
    const Parameters<double> p = with_mass(base, rhos[c][0], rhos[c][1]);
    ++c;
    const int n_roots = 7;
    const MassiveAsymptotes<double> a = massive_asymptotes(MassiveSolver<double>(p), n_roots + 1);
    REQUIRE(a.locked.size() == std::size_t(n_roots));
    std::vector<std::vector<LD>> fe(n_roots);
    for (int n : {8, 16, 32, 64}) {
      const Fe f = locked_fe(p, n);
      for (int k = 0; k < n_roots; ++k) {
        const LD r = fe_root(f, k + 1, a.locked[k]);
        // Rayleigh–Ritz: each refinement stays above the exact frequency
        if (!fe[k].empty()) CHECK(r <= fe[k].back() * (1 + 1e-15L));
        INFO("n " << n << ", root " << k + 1 << ": FE / exact - 1 = " << double(r / LD(a.locked[k]) - 1));
        CHECK(r >= LD(a.locked[k]) * (1 - 1e-10L));  // FE rounding: 3e-11 at n = 64
        fe[k].push_back(r);
      }
    }
    for (int k = 0; k < n_roots; ++k) {
      const double err = double(std::abs(LD(a.locked[k]) / richardson(fe[k]) - 1));
      INFO(to_string(p.base) << ": locked " << k + 1 << " " << a.locked[k] << ", FE "
                             << double(richardson(fe[k])) << ", relative " << err);
      CHECK(a.status[k + 1] == Status::ok);
      CHECK(err < 1e-9);
    }
  }
}

TEST_CASE("large Omega: the solver's branches approach the asymptotes as Omega^-2, then faster",
          "[massive_asymptotes]") {
  SolverOptions tight;
  tight.rel_tol = 1e-15;
  const double rhos[][2] = {{2700, 2700}, {2700, 7800}, {7800, 2700}};
  int c = 0;
  for (const Parameters<double>& base : sets()) {
    const Parameters<double> p = with_mass(base, rhos[c][0], rhos[c][1]);
    ++c;
    const MassiveSolver<double> solver(p, tight);
    const int N = 6;
    const MassiveAsymptotes<double> a = massive_asymptotes(solver, N);
    for (int k = 0; k < N; ++k) {
      // Ω far above the branch's own frequency (the nutation, at (I1/I0)Ω, far above it)
      const double Om1 = k == 0 ? 1e4 : 40 * a.locked[k - 1] / a.nutation_slope;
      const double Om2 = 2 * Om1;
      const auto err = [&](double Om, bool corrected) {
        const MassiveSpectrum<double> s = solver.solve(Om, N);
        REQUIRE(perpgyro_test::resolved(s.roots[k], 1e-13));
        const double lead = a.leading(k, Om) * (corrected ? 1 + a.correction[k] / (Om * Om) : 1);
        return s.roots[k].omega / lead - 1;
      };
      const double e1 = err(Om1, false), e2 = err(Om2, false);
      const double c1 = err(Om1, true), c2 = err(Om2, true);
      INFO(to_string(p.base) << ": branch " << k + 1 << ", Omega " << Om1 << ", errors " << e1
                             << ", " << e2 << ", corrected " << c1 << ", " << c2
                             << ", correction " << a.correction[k]);
      CHECK(order(e1, e2, Om1, Om2) == Approx(2).margin(0.005));  // measured 1.998..2.001
      CHECK(e2 * Om2 * Om2 == Approx(a.correction[k]).epsilon(1e-3));  // measured 5e-4
      CHECK(order(c1, c2, Om1, Om2) > 3.9);  // measured 3.99..4.00
      CHECK(std::abs(c2) < 1e-3 * std::abs(e2));  // measured 5e-4
    }
  }
}

TEST_CASE("precession: P against the solver's lowest root times Omega", "[massive_asymptotes]") {
  SolverOptions tight;
  tight.rel_tol = 1e-15;
  for (const Parameters<double>& base : sets()) {
    const Parameters<double> p = with_mass(base, 2700, 7800);
    const MassiveSolver<double> solver(p, tight);
    const MassiveAsymptotes<double> a = massive_asymptotes(solver, 2);
    for (double Om : {1e6, 1e7}) {
      const double w = solver.solve(Om, 1).roots[0].omega;
      INFO(to_string(p.base) << ": Omega " << Om << ", omega_1 Omega " << w * Om << ", P "
                             << a.precession << ", correction " << a.correction[0]);
      // the next term is correction/Ω², below 1e-8 here
      CHECK(w * Om == Approx(a.precession).epsilon(2 * std::abs(a.correction[0]) / (Om * Om)));
      CHECK(w * Om == Approx(a.precession * (1 + a.correction[0] / (Om * Om))).epsilon(1e-13));
    }
  }
}

TEST_CASE("nutation with mass: near slope Omega at the position the locked frequencies give",
          "[massive_asymptotes]") {
  const Parameters<double> p = with_mass(Parameters<double>{}, 2700, 2700);
  const MassiveSolver<double> solver(p);
  const MassiveAsymptotes<double> a = massive_asymptotes(solver, 30);
  for (double Om : {4e3, 2e4}) {
    const int k = a.nutation_position(Om);
    const MassiveSpectrum<double> s = solver.solve(Om, k + 2);
    // the branch nearest slope Ω is the one the position names, and the locked ones around it
    // are near their limits
    const double lead = a.nutation_slope * Om;
    int nearest = 0;
    for (int j = 0; j < k + 2; ++j)
      if (std::abs(s.roots[j].omega - lead) < std::abs(s.roots[nearest].omega - lead)) nearest = j;
    INFO("Omega " << Om << ": position " << k << ", nearest " << nearest << ", omega "
                  << s.roots[nearest].omega << " vs " << lead);
    CHECK(nearest == k);
    CHECK(s.roots[k].omega == Approx(lead).epsilon(0.02));
  }
  // branch counts outside 1..200 are refused, as the solver refuses them
  CHECK_THROWS_AS(massive_asymptotes(solver, 0), ParameterError);
  CHECK_THROWS_AS(massive_asymptotes(solver, 201), ParameterError);
}

// ---- the parallel gyroscope (§26.10, §26.11): the same routes, its tip the X-beam's top

TEST_CASE("the parallel model: rho -> 0 gives the massless parallel asymptotes",
          "[massive_asymptotes]") {
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate, BaseKind::log_plate}) {
    Parameters<double> p;
    p.base = base;
    INFO(to_string(base));
    const auto m = asymptotes(ParallelSolver<double>(p));
    const MassiveAsymptotes<double> z =
        massive_asymptotes(MassiveSolver<double>(p, Model::parallel), 5);
    // measured: values to 4.4e-16, corrections to rounding
    REQUIRE(z.nutation_branch == 4);
    REQUIRE(z.locked.size() == 3);
    CHECK(z.nutation_slope == m.nutation_slope);
    CHECK(z.precession == Approx(m.precession).epsilon(1e-13));
    for (int j = 0; j < 3; ++j) CHECK(z.locked[j] == Approx(m.locked[j]).epsilon(1e-13));
    for (int k = 0; k < 5; ++k) {
      INFO("branch " << k + 1 << ": " << z.correction[k] << " vs " << m.correction[k]);
      CHECK(z.error_order[k] == m.error_order[k]);
      if (m.error_order[k] == 2)
        CHECK(z.correction[k] == Approx(m.correction[k]).epsilon(1e-12).margin(1e-12));
      else
        CHECK(std::isnan(z.correction[k]));
    }
    // ρ = 1e-6: one locked frequency more, the beam's own, far above; the others move by up to
    // 6.3e-10, their corrections by 3e-11
    const MassiveAsymptotes<double> t =
        massive_asymptotes(MassiveSolver<double>(with_mass(p, 1e-6, 0), Model::parallel), 5);
    REQUIRE(t.nutation_branch == -1);
    REQUIRE(t.locked.size() == 4);
    CHECK(t.locked[3] > 1e6);
    CHECK(t.precession == Approx(m.precession).epsilon(1e-11));
    for (int j = 0; j < 3; ++j) CHECK(t.locked[j] == Approx(m.locked[j]).epsilon(1e-9));
    for (int k = 0; k < 4; ++k) {
      INFO("rho 1e-6, branch " << k + 1 << ": " << t.correction[k] << " vs " << m.correction[k]);
      CHECK(t.error_order[k] == m.error_order[k]);
      if (m.error_order[k] == 2)
        CHECK(t.correction[k] == Approx(m.correction[k]).epsilon(1e-7).margin(1e-7));
    }
  }
}

TEST_CASE("the parallel model: locked frequencies by finite elements of its locked frame",
          "[massive_asymptotes]") {
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate}) {
    Parameters<double> p;
    p.base = base;
    p.rho_x = 2700;
    const int n_roots = 7;
    const MassiveAsymptotes<double> a =
        massive_asymptotes(MassiveSolver<double>(p, Model::parallel), n_roots + 1);
    REQUIRE(a.locked.size() == std::size_t(n_roots));
    std::vector<std::vector<LD>> fe(n_roots);
    for (int n : {8, 16, 32, 64}) {
      const Fe f = locked_fe(p, n, Model::parallel);
      // the count's k-th root, from below: a double root is found once for k and k + 1
      for (int k = 0; k < n_roots; ++k) fe[k].push_back(fe_root(f, k + 1, a.locked[k]));
    }
    for (int k = 0; k < n_roots; ++k) {
      const double err = double(std::abs(LD(a.locked[k]) / richardson(fe[k]) - 1));
      // measured: 1.5e-11 at worst
      INFO(to_string(p.base) << ": locked " << k + 1 << " " << a.locked[k] << " ("
                             << to_string(a.status[k + 1]) << "), FE "
                             << double(richardson(fe[k])) << ", relative " << err);
      CHECK(usable(a.status[k + 1]));
      CHECK(err < 1e-9);
    }
  }
}

TEST_CASE("the parallel model: its branches at large Omega approach the asymptotes",
          "[massive_asymptotes]") {
  SolverOptions tight;
  tight.rel_tol = 1e-15;
  for (BaseKind base : {BaseKind::clamped, BaseKind::log_plate}) {
    Parameters<double> p;
    p.base = base;
    p.rho_x = 2700;
    const MassiveSolver<double> solver(p, tight, Model::parallel);
    const int N = 7;
    const MassiveAsymptotes<double> a = massive_asymptotes(solver, N);
    int simple = 0, split = 0;
    for (int k = 0; k < N; ++k) {
      const double Om1 = k == 0 ? 1e4 : 40 * a.locked[k - 1] / a.nutation_slope;
      const double Om2 = 2 * Om1;
      const auto err = [&](double Om, bool corrected) {
        const MassiveSpectrum<double> s = solver.solve(Om, N);
        REQUIRE(usable(s.roots[k].status));
        const double lead = a.leading(k, Om) * (corrected ? 1 + a.correction[k] / (Om * Om) : 1);
        return s.roots[k].omega / lead - 1;
      };
      const double e1 = err(Om1, false), e2 = err(Om2, false);
      INFO(to_string(p.base) << ": branch " << k + 1 << ", Omega " << Om1 << ", errors " << e1
                             << ", " << e2 << ", correction " << a.correction[k] << ", order "
                             << a.error_order[k]);
      if (a.error_order[k] == 1) {  // a double locked frequency: the pair splits by O(1/Ω)
        if (k + 1 == N) continue;     // its partner is not among the N
        REQUIRE(a.error_order[k + 1] == 1);
        REQUIRE(a.locked[k] == a.locked[k - 1]);
        const auto partner = [&](double Om) {
          return solver.solve(Om, N).roots[k + 1].omega / a.locked[k] - 1;
        };
        const double f1 = partner(Om1), f2 = partner(Om2);
        INFO("partner's errors " << f1 << ", " << f2);
        ++split;
        // half their difference O(1/Ω), their mean O(Ω⁻²)
        CHECK(order(f1 - e1, f2 - e2, Om1, Om2) == Approx(1).margin(0.002));
        CHECK(order(f1 + e1, f2 + e2, Om1, Om2) == Approx(2).margin(0.05));
        ++k;
        continue;
      }
      REQUIRE(a.error_order[k] == 2);
      if (a.correction[k] == 0) {  // an axial mode: the spinner's tilts never see it
        ++simple;
        CHECK(std::abs(e1) < 1e-13);
        CHECK(std::abs(e2) < 1e-13);
        continue;
      }
      ++simple;
      const double c1 = err(Om1, true), c2 = err(Om2, true);
      INFO("corrected " << c1 << ", " << c2);
      CHECK(order(e1, e2, Om1, Om2) == Approx(2).margin(0.005));
      CHECK(e2 * Om2 * Om2 == Approx(a.correction[k]).epsilon(1e-3));
      CHECK(order(c1, c2, Om1, Om2) > 3.9);
      CHECK(std::abs(c2) < 1e-3 * std::abs(e2));
    }
    CHECK(simple > 0);
    CHECK(split > 0);
    // the precession: P against the lowest root times Ω
    for (double Om : {1e6, 1e7}) {
      const double w = solver.solve(Om, 1).roots[0].omega;
      CHECK(w * Om == Approx(a.precession * (1 + a.correction[0] / (Om * Om))).epsilon(1e-13));
    }
  }
}
