// High-spin asymptotes: the determinant solver's branches at Ω = 1e5 and 1e6 against the
// expansion (leading terms and their O(Ω⁻²) coefficients), the locked-tilt frequencies and the
// precession coefficient against the frame model's tip stiffness (an independent assembly),
// the O(Ω⁻¹) splitting where the parallel gyroscope's locked frequencies are double, and the
// O(Ω⁻²) coefficients against their closed forms in 50 digits at extreme parameters.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "support/mp50_linalg.hpp"

#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/reference/frame.hpp>

#include "random_parameters.hpp"
#include "support/eigen_reference.hpp"

using namespace perpgyro;
using perpgyro_test::MatrixX50;
using perpgyro_test::inverse50;
using perpgyro_test::symmetric_eigenvalues50;
using P = Parameters<double>;
using LD = long double;

namespace {

// ω_k/leading_k − 1 at Ω
template <class SolverT, class A>
double rel_error(const SolverT& solver, const A& a, int k, double gyricity) {
  const auto s = solver.solve(gyricity);
  REQUIRE(usable(s.roots[k].status));
  return s.roots[k].omega / a.leading(k, gyricity) - 1;
}

template <class SolverT>
void check_expansion(const SolverT& solver) {
  constexpr int N = SolverT::branches;
  const auto a = asymptotes(solver);
  for (int k = 0; k < N; ++k) {
    INFO("branch " << k + 1 << " (0-based " << k << "), correction " << a.correction[k]);
    const double e5 = rel_error(solver, a, k, 1e5), e6 = rel_error(solver, a, k, 1e6);
    INFO("relative errors at 1e5: " << e5 << ", at 1e6: " << e6);
    if (a.error_order[k] == 2) {
      // At 1e6 the error is the predicted correction/Ω²: the next term is O(Ω⁻⁴), of relative
      // size about (correction/Ω²)² (bounded here with a factor 100), and the solver's
      // rounding, 1e-12 relative, is 1 in these units.
      const double c = a.correction[k], next6 = 100 * c * c / 1e12;
      REQUIRE(std::abs(e6 * 1e12 - c) <= 1e-3 * std::abs(c) + next6 + 2);
      // Where 1e5 is already asymptotic, its error is 100 times the error at 1e6.
      if (std::abs(c) / 1e10 < 1e-5) REQUIRE(std::abs(e5 * 1e10 - c) <= 0.02 * std::abs(c) + 0.02);
    } else {
      // a double locked frequency: the two branches split from it by O(1/Ω)
      REQUIRE(std::abs(e5) > 1e-9);
      REQUIRE(e5 / e6 == Approx(10).epsilon(0.02));
    }
  }
}

}  // namespace

TEST_CASE("branches at high spin follow the asymptotes to the predicted order", "[asymptotes]") {
  for (BaseKind base : perpgyro_test::closed_form_bases) {
    P p;
    p.base = base;
    INFO(to_string(base));
    check_expansion(Solver<double>(p));
    check_expansion(ParallelSolver<double>(p));
  }
  std::mt19937_64 g(7031);
  for (int n = 0; n < 12; ++n) {
    const P p = perpgyro_test::random_parameters(g, perpgyro_test::closed_form_bases[n % 3]);
    INFO("random set " << n);
    check_expansion(Solver<double>(p));
    check_expansion(ParallelSolver<double>(p));
  }
}

TEST_CASE("asymptote constants from the frame model's tip stiffness", "[asymptotes]") {
  std::mt19937_64 g(99);
  for (int n = 0; n < 9; ++n) {
    const BaseKind base = perpgyro_test::closed_form_bases[n % 3];
    const P p = n < 3 ? P{} : perpgyro_test::random_parameters(g, base);
    P q = p;
    q.base = base;
    INFO("set " << n << " " << to_string(q.base));
    const Solver<double> solver(q);
    const auto a = asymptotes(solver);
    const Matrix6<LD> K = frame_tip_stiffness(detail::cast_parameters<LD>(q));
    const Matrix6<LD> F = frame_tip_flexibility(detail::cast_parameters<LD>(q));
    REQUIRE(a.nutation_slope == Approx(q.I1 / q.I0).epsilon(1e-15));
    REQUIRE(a.nutation_offset ==
            Approx(double((K(dof::theta_x, dof::theta_x) + K(dof::theta_y, dof::theta_y)) / LD(q.I0)))
                .epsilon(1e-9));
    const LD det_ab = F(3, 3) * F(4, 4) - F(3, 4) * F(4, 3);
    REQUIRE(a.precession == Approx(double(1 / (LD(q.I1) * std::sqrt(det_ab)))).epsilon(1e-9));
    // the tip with its two tilts held: pencil (K_r, M_r) on [u, v, w, θz]
    const int keep[4] = {dof::u, dof::v, dof::w, dof::theta_z};
    Eigen::Matrix<LD, 4, 4> Kr, Mr = Eigen::Matrix<LD, 4, 4>::Zero();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) Kr(i, j) = K(keep[i], keep[j]);
    Mr.diagonal() << q.m, q.m, q.m, q.Iz();
    const auto locked = perpgyro_test::pencil_eigenvalues(Kr, Mr);
    for (int j = 0; j < 4; ++j)
      REQUIRE(a.locked[j] == Approx(double(std::sqrt(locked(j)))).epsilon(1e-9));
  }
}

TEST_CASE("nutation offset: omega_N^2 - (I1 Omega / I0)^2 tends to it", "[asymptotes]") {
  const Solver<double> solver(P{});
  const auto a = asymptotes(solver);
  // (ω − lead)(ω + lead), free of the cancellation in ω² − lead²; its error is O(Ω⁻²): about
  // 1 % at 1e4 at Table 1, so below 1e-3 at 1e5
  const double gyricity = 1e5;
  const double w = solver.solve(gyricity).roots[5].omega;
  const double lead = a.nutation_slope * gyricity;
  REQUIRE((w - lead) * (w + lead) == Approx(a.nutation_offset).epsilon(1e-3));
}

TEST_CASE("precession correction keeps its digits when a mode the tilts hardly move dominates",
          "[asymptotes]") {
  // docs/equations.md §18.2: Σ1/λ − Σ1/μ as a sum of positive terms. The reference forms the
  // two traces tr(F M) and tr(K_rr⁻¹ M_r) from the same F in 50 digits, inverting K and its
  // block, and subtracts them there. Softening both beams' torsion makes the torsional mode
  // dominate both traces: subtracting them in extended precision lost 1.7e-7 at 1e-12.
  using mp = mp50;
  for (double g : {1.0, 1e-4, 1e-8, 1e-12}) {
    P p;
    p.G_x *= g, p.G_z *= g;
    const Solver<double> solver(p);
    const auto sys = solver.system();
    MatrixX50 F(6, 6);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) F(i, j) = (mp(sys.F(i, j)) + mp(sys.F(j, i))) / 2;
    const MatrixX50 K = inverse50(F);
    std::vector<int> rest;
    for (int i = 0; i < 6; ++i)
      if (i != sys.a && i != sys.b) rest.push_back(i);
    MatrixX50 K_rr(4, 4);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) K_rr(i, j) = K(rest[i], rest[j]);
    const MatrixX50 S = inverse50(K_rr);
    mp trace_lambda = 0, trace_mu = 0;
    for (int i = 0; i < 6; ++i) trace_lambda += F(i, i) * mp(sys.mass(i));
    for (int i = 0; i < 4; ++i) trace_mu += S(i, i) * mp(sys.mass(rest[i]));
    const mp det = F(sys.a, sys.a) * F(sys.b, sys.b) - F(sys.a, sys.b) * F(sys.b, sys.a);
    const mp P2 = 1 / (mp(sys.I1) * mp(sys.I1) * det);
    const double want = static_cast<double>(P2 * (trace_mu - trace_lambda) / 2);
    INFO("G scaled by " << g);
    REQUIRE(asymptotes(solver).correction[0] == Approx(want).epsilon(1e-14));
  }
}

namespace {

using MX50 = MatrixX50;

// Ascending eigenvalues of (K, M) on the DOFs `keep`, in 50 digits.
Eigen::Matrix<mp50, Eigen::Dynamic, 1> eigenvalues50(const MX50& K, const MX50& mass,
                                                     const std::vector<int>& keep) {
  const int n = static_cast<int>(keep.size());
  MX50 Kt(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      Kt(i, j) = K(keep[i], keep[j]) / boost::multiprecision::sqrt(mass(keep[i]) * mass(keep[j]));
  return symmetric_eigenvalues50(MX50((Kt + Kt.transpose()) / 2));
}

// The locked-tilt coefficients as the product formula of docs/equations.md §18.3, evaluated in
// 50 digits from the solver's own flexibility: λ and μ from K = F⁻¹ in 50 digits, so that the
// factors 1 − μ_j/λ_i keep their digits however close λ_i comes to μ_j.
template <class SolverT>
std::vector<double> locked_corrections50(const SolverT& solver) {
  constexpr int N = SolverT::branches;
  const auto sys = solver.system();
  MX50 F(N, N), mass = MX50::Zero(N, 1);
  for (int i = 0; i < N; ++i) {
    mass(i) = mp50(sys.mass(i));
    for (int j = 0; j < N; ++j) F(i, j) = (mp50(sys.F(i, j)) + mp50(sys.F(j, i))) / 2;
  }
  const MX50 K = inverse50(F);
  std::vector<int> all, rest;
  for (int i = 0; i < N; ++i) {
    all.push_back(i);
    if (i != sys.a && i != sys.b) rest.push_back(i);
  }
  const auto lambda = eigenvalues50(K, mass, all), mu = eigenvalues50(K, mass, rest);
  const mp50 c = mp50(sys.I1) * mp50(sys.I1) *
                 (F(sys.a, sys.a) * F(sys.b, sys.b) - F(sys.a, sys.b) * F(sys.b, sys.a));
  std::vector<double> out;
  for (int j = 0; j < N - 2; ++j) {
    mp50 num = 1, den = 2 * c * mu(j);
    for (int i = 0; i < N; ++i) num *= 1 - mu(j) / lambda(i);
    for (int l = 0; l < N - 2; ++l)
      if (l != j) den *= 1 - mu(j) / mu(l);
    out.push_back(static_cast<double>(-num / den));
  }
  return out;
}

}  // namespace

TEST_CASE("locked-tilt corrections keep their digits where the tilts hardly move a mode",
          "[asymptotes]") {
  // docs/equations.md §18.3: the residue from the locked modes against the product formula in
  // 50 digits. Each set brings one λ_i close to a μ_j (min |1 − μ_j/λ_i| in brackets); the
  // product of the double-rounded λ and μ lost: soft torsion 6.3e-4 (2e-14), tilts 2.5e11
  // times heavier 3e-4 (2e-14), a short Z-beam 2.2e-4 (5e-14), a light mass 1.4e-5, and a
  // heavy twist 1 (4e-23 and 2e-22: a correction returned as 0), a soft circular plate 1.4e-9
  // (1e-7). The residue keeps them to 2.2e-14; on the soft plate the stiff modes carry
  // 1.9e-12 from K = F⁻¹ itself (the data's conditioning, shared by every route), hence its
  // wider tolerance.
  const auto with = [](auto change) {
    P p;
    change(p);
    return p;
  };
  struct Set {
    const char* name;
    P p;
    double tol;
  };
  const std::vector<Set> sets = {
      {"torsion 1e6 times softer", with([](P& p) { p.G_x *= 1e-6, p.G_z *= 1e-6; }), 1e-12},
      {"I0 = 1e12", with([](P& p) { p.I0 = 1e12, p.I1 = 1; }), 1e-12},
      {"L = 1e-6", with([](P& p) { p.L = 1e-6; }), 1e-12},
      {"m = 1e-10", with([](P& p) { p.m = 1e-10; }), 1e-12},
      {"Iz = 1e10", with([](P& p) { p.I_z = 1e10; }), 1e-12},
      {"circular plate, E_p 1e6 times softer",
       with([](P& p) { p.base = BaseKind::circular_plate, p.E_p *= 1e-6; }), 1e-10}};
  for (const Set& set : sets) {
    INFO(set.name);
    const Solver<double> solver(set.p);
    const auto a = asymptotes(solver);
    const std::vector<double> want = locked_corrections50(solver);
    for (int j = 0; j < 4; ++j) {
      INFO("locked frequency " << j << ": " << a.correction[j + 1] << " against " << want[j]);
      REQUIRE(a.error_order[j + 1] == 2);
      REQUIRE(std::abs(a.correction[j + 1] / want[j] - 1) <= set.tol);
    }
  }
}

TEST_CASE("locked-tilt corrections next to two nearly equal locked frequencies",
          "[asymptotes]") {
  // Near the straight junction the two bending planes' μ nearly coincide (1.9e-9 apart at
  // 179.99°), and the coefficients grow as 1/(μ_l − μ_j): a gap formed from double-rounded μ
  // lost 5e-9 of them, from the extended-precision ones 1.2e-10 (about ε μ/(μ_l − μ_j), the
  // data's own conditioning; docs/equations.md §18.3).
  P p;
  p.junction_angle = 179.99;
  const Solver<double> solver(p);
  const auto a = asymptotes(solver);
  const std::vector<double> want = locked_corrections50(solver);
  for (int j = 0; j < 4; ++j) {
    INFO("locked frequency " << j << ": " << a.correction[j + 1] << " against " << want[j]);
    REQUIRE(a.error_order[j + 1] == 2);
    REQUIRE(std::abs(a.correction[j + 1] / want[j] - 1) <= 1e-9);
  }
  // 1e-9 apart or closer they count as coincident: error order 1, no coefficient
  p.junction_angle = 179.996;
  const auto b = asymptotes(Solver<double>(p));
  REQUIRE(b.error_order[2] == 1);
  REQUIRE(std::isnan(b.correction[2]));
}

TEST_CASE("nutation offset and precession coefficient at extreme parameters, in 50 digits",
          "[asymptotes]") {
  // Neither cancels (docs/equations.md §18.1, §18.2): the frame's mirror symmetry makes
  // F_ab = 0, so det F_ab = F_aa F_bb, and the offset K_aa/M_aa + K_bb/M_bb adds two positive
  // terms of K = F⁻¹. What K = F⁻¹ loses is F's own conditioning: on plates 1e6 to 1e10 times
  // softer the offset moves by 1e-14 to 1e-10 when F's entries move by ε (the reference's
  // exact inverse of the same F is no nearer the truth), so they are left out here.
  const auto with = [](auto change) {
    P p;
    change(p);
    return p;
  };
  const std::vector<std::pair<const char*, P>> sets = {
      {"Table 1", P{}},
      {"I0 = 1e12", with([](P& p) { p.I0 = 1e12, p.I1 = 1; })},
      {"L = 1e-6", with([](P& p) { p.L = 1e-6; })},
      {"H = 1e-4", with([](P& p) { p.H = 1e-4; })},
      {"E_x 1e8 times stiffer", with([](P& p) { p.E_x *= 1e8; })},
      {"E_z 1e8 times softer", with([](P& p) { p.E_z *= 1e-8; })},
      {"junction angle 135", with([](P& p) { p.junction_angle = 135; })}};
  for (const auto& [name, p] : sets) {
    INFO(name);
    const auto check = [](const auto& solver) {
      const auto sys = solver.system();
      const int n = static_cast<int>(sys.F.rows());
      MX50 F(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) F(i, j) = (mp50(sys.F(i, j)) + mp50(sys.F(j, i))) / 2;
      const MX50 K = inverse50(F);
      const int a = sys.a, b = sys.b;
      const double offset = static_cast<double>(K(a, a) / mp50(sys.mass(a)) +
                                                K(b, b) / mp50(sys.mass(b)));
      const double precession = static_cast<double>(
          1 / (mp50(sys.I1) * boost::multiprecision::sqrt(F(a, a) * F(b, b) - F(a, b) * F(b, a))));
      const auto asy = asymptotes(solver);
      REQUIRE(std::abs(asy.nutation_offset / offset - 1) <= 1e-15);
      REQUIRE(std::abs(asy.precession / precession - 1) <= 1e-15);
    };
    check(Solver<double>(p));
    check(ParallelSolver<double>(p));
  }
}
