// Beams with mass (docs/equations.md §26): the member's exact dynamic stiffness and clamped
// count, the frame's tip dynamic stiffness and Wittrick–Williams count, against independent
// routes: the static element and the consistent mass matrix (the ω → 0 expansion), finite
// elements with consistent mass refined and extrapolated, textbook beam roots, the massless
// frame route and its inertia count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <perpgyro/analysis/massive_critical.hpp>
#include <perpgyro/analysis/massive_modes.hpp>
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/massive_frame.hpp>
#include <perpgyro/model/member.hpp>
#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/solve/massive.hpp>
#include <perpgyro/solve/model_solver.hpp>
#include <perpgyro/solve/sweep.hpp>

#include "massive_tolerance.hpp"
#include "support/mp_massive.hpp"
#include "random_parameters.hpp"

using namespace perpgyro;
using LD = long double;
using MatrixL = Eigen::Matrix<LD, Eigen::Dynamic, Eigen::Dynamic>;
using perpgyro_test::log_uniform;

namespace {

const LD kPi = 3.14159265358979323846264338327950288L;

// Beam densities, as a pair the cases below vary.
struct Densities {
  double rho_x = 0, rho_z = 0;
};
Parameters<double> massive(Parameters<double> p, const Densities& d) {
  p.rho_x = d.rho_x;
  p.rho_z = d.rho_z;
  return p;
}

// The consistent mass matrix of a frame element in local axes (linear axial and torsional
// shape functions, cubic Hermite bending), written from the textbook, with the same DOF order
// and rotation signs as the stiffness.
detail::Matrix12<LD> consistent_mass(const Member<LD>& m) {
  const LD l = m.length;
  detail::Matrix12<LD> M = detail::Matrix12<LD>::Zero();
  const auto rod = [&](int i, LD mu) {
    M(i, i) = M(i + 6, i + 6) = mu * l / 3;
    M(i, i + 6) = M(i + 6, i) = mu * l / 6;
  };
  rod(0, m.rhoA);
  rod(3, m.rhoJ);
  const LD b[4][4] = {{156, 22 * l, 54, -13 * l},
                      {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                      {54, 13 * l, 156, -22 * l},
                      {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  const LD c = m.rhoA * l / 420;
  const auto plane = [&](int d1, int r1, int d2, int r2, LD sign) {
    const int idx[4] = {d1, r1, d2, r2};
    const LD sg[4] = {1, sign, 1, sign};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) M(idx[i], idx[j]) = c * b[i][j] * sg[i] * sg[j];
  };
  plane(1, 5, 7, 11, 1);
  plane(2, 4, 8, 10, -1);
  return M;
}

Member<LD> aluminium_member(LD length) {
  return circular_member<LD>(0.02L, 70e9L, 26e9L, 2700, length);
}

// A member cut into n consistent-mass elements, its interior nodes condensed out at ω: the
// finite-element estimate of the member's dynamic stiffness, errors O(h²) and O(h⁴).
detail::Matrix12<LD> fe_member_dynamic_stiffness(const Member<LD>& m, int n, LD omega) {
  Member<LD> e = m;
  e.length = m.length / n;
  const detail::Matrix12<LD> k =
      detail::frame_element_stiffness(e.section, e.length) - omega * omega * consistent_mass(e);
  const int N = 6 * (n + 1);
  MatrixL A = MatrixL::Zero(N, N);
  for (int i = 0; i < n; ++i) A.block(6 * i, 6 * i, 12, 12) += k;
  // order: end DOFs (first node, last node), then the interior
  std::vector<int> order;
  for (int j = 0; j < 6; ++j) order.push_back(j);
  for (int j = 0; j < 6; ++j) order.push_back(6 * n + j);
  for (int j = 6; j < 6 * n; ++j) order.push_back(j);
  MatrixL B(N, N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) B(i, j) = A(order[i], order[j]);
  const int ni = N - 12;
  const MatrixL X = B.bottomRightCorner(ni, ni).partialPivLu().solve(B.bottomLeftCorner(ni, 12));
  const MatrixL S = B.topLeftCorner(12, 12) - B.topRightCorner(12, ni) * X;
  return S;
}

// Richardson steps on values at n, 2n, 4n, ...: the errors in h², h⁴, h⁶, ... removed in turn.
template <class V>
V richardson(const std::vector<V>& v) {
  std::vector<V> r = v;
  LD f = 4;
  for (int level = 1; level < static_cast<int>(v.size()); ++level, f *= 4)
    for (int i = 0; i + level < static_cast<int>(v.size()); ++i)
      r[i] = (f * r[i + 1] - r[i]) / (f - 1);
  return r[0];
}

// Largest |A_ij − B_ij| / sqrt(|B_ii B_jj|), the error on each entry's own scale.
template <class MA, class MB>
LD scaled_difference(const MA& A, const MB& B) {
  LD worst = 0;
  for (int i = 0; i < A.rows(); ++i)
    for (int j = 0; j < A.cols(); ++j) {
      const LD s = std::sqrt(std::abs(LD(B(i, i)) * LD(B(j, j))));
      if (s > 0) worst = std::max(worst, std::abs(LD(A(i, j)) - LD(B(i, j))) / s);
    }
  return worst;
}

}  // namespace

TEST_CASE("member dynamic stiffness: the static element at ω = 0, consistent mass next",
          "[massive]") {
  const Member<LD> m = aluminium_member(0.8L);
  const detail::Matrix12<LD> K = detail::frame_element_stiffness(m.section, m.length);
  CHECK(scaled_difference(member_dynamic_stiffness(m, LD(0)), K) < 1e-18L);
  // D(ω) = K − ω² M_consistent + O(ω⁴): the consistent mass is the first Taylor coefficient.
  const LD omega = 0.2L;  // βℓ ≈ 0.05: the ω⁴ term is ~1e-8 of the ω² term
  const detail::Matrix12<LD> M = consistent_mass(m);
  const detail::Matrix12<LD> slope = (K - member_dynamic_stiffness(m, omega)) / (omega * omega);
  LD worst = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      worst = std::max(worst, std::abs(slope(i, j) - M(i, j)) / std::sqrt(M(i, i) * M(j, j)));
  INFO("consistent-mass slope error " << double(worst));
  CHECK(worst < 1e-7L);
}

TEST_CASE("member dynamic stiffness: symmetric; series and closed forms meet at βℓ = 1",
          "[massive]") {
  const Member<LD> m = aluminium_member(1);
  for (LD omega : {LD(10), LD(500), LD(3000), LD(2e4), LD(1e6)}) {
    const detail::Matrix12<LD> D = member_dynamic_stiffness(m, omega);
    CHECK((D - D.transpose()).cwiseAbs().maxCoeff() == 0);
  }
  // The two branches of the bending coefficients either side of λ = 1.
  const auto lo = detail::bending_coefficients(LD(1) - 1e-17L);
  const auto hi = detail::bending_coefficients(LD(1));
  const LD a[6] = {lo.a, lo.b, lo.c, lo.d, lo.e, lo.q};
  const LD b[6] = {hi.a, hi.b, hi.c, hi.d, hi.e, hi.q};
  for (int i = 0; i < 6; ++i) CHECK(std::abs(a[i] / b[i] - 1) < 1e-14L);
  // The unscaled textbook forms at λ = 0.7 and 3 (moderate, so that they are accurate here).
  for (LD l : {LD(0.7), LD(3)}) {
    const LD s = std::sin(l), c = std::cos(l), sh = std::sinh(l), ch = std::cosh(l);
    const LD d = 1 - c * ch;
    const auto k = detail::bending_coefficients(l);
    CHECK(std::abs(k.a / (l * l * l * (s * ch + c * sh) / d) - 1) < 1e-14L);
    CHECK(std::abs(k.b / (l * l * s * sh / d) - 1) < 1e-14L);
    CHECK(std::abs(k.c / (l * l * l * (s + sh) / d) - 1) < 1e-14L);
    CHECK(std::abs(k.d / (l * l * (ch - c) / d) - 1) < 1e-14L);
    CHECK(std::abs(k.e / (l * (s * ch - c * sh) / d) - 1) < 1e-14L);
    CHECK(std::abs(k.q / (l * (sh - s) / d) - 1) < 1e-14L);
  }
}

TEST_CASE("member dynamic stiffness against condensed consistent-mass finite elements",
          "[massive]") {
  const Member<LD> m = aluminium_member(1);
  // below the first clamped frequency, then past two, then past three bending poles and the
  // first torsional one (each well away from a pole, where the FE poles, shifted, would dominate)
  for (LD omega : {LD(300), LD(2000), LD(4000), LD(9000)}) {
    std::vector<detail::Matrix12<LD>> v;
    for (int n : {8, 16, 32, 64, 128}) v.push_back(fe_member_dynamic_stiffness(m, n, omega));
    const detail::Matrix12<LD> D = member_dynamic_stiffness(m, omega);
    const LD err = scaled_difference(richardson(v), D);
    INFO("omega " << double(omega) << ": extrapolated FE error " << double(err));
    CHECK(err < 1e-8L);
  }
}

TEST_CASE("member clamped count: jumps exactly at the closed-form frequencies", "[massive]") {
  // textbook roots of cos λ cosh λ = 1
  CHECK(std::abs(clamped_bending_root<LD>(1) - 4.730040744862704L) < 1e-14L);
  CHECK(std::abs(clamped_bending_root<LD>(2) - 7.853204624095838L) < 1e-14L);
  CHECK(std::abs(clamped_bending_root<LD>(3) - 10.99560783800167L) < 1e-13L);
  const Member<LD> m = aluminium_member(1.3L);
  const LD c_a = std::sqrt(m.section.EA / m.rhoA), c_t = std::sqrt(m.section.GJ / m.rhoJ);
  const LD bend = std::sqrt(m.section.EI / m.rhoA) / (m.length * m.length);
  struct Jump {
    LD omega;
    int size;
  };
  std::vector<Jump> jumps;
  for (int n = 1; n <= 200; ++n) {
    jumps.push_back({n * kPi * c_a / m.length, 1});
    jumps.push_back({n * kPi * c_t / m.length, 1});
    const LD l = clamped_bending_root<LD>(n);
    jumps.push_back({l * l * bend, 2});
  }
  std::sort(jumps.begin(), jumps.end(),
            [](const Jump& a, const Jump& b) { return a.omega < b.omega; });
  int below = 0;
  for (std::size_t i = 0; i + 1 < jumps.size() && jumps[i].omega < 1e6L; ++i) {
    const LD w = jumps[i].omega;
    INFO("jump " << i << " at " << double(w));
    CHECK(member_clamped_count(m, w * (1 - 1e-12L)) == below);
    below += jumps[i].size;
    CHECK(member_clamped_count(m, w * (1 + 1e-12L)) == below);
    // the count the dynamic stiffness returns with its entries, with and without the twist
    int with = -1, without = -1;
    member_dynamic_stiffness(m, w * (1 + 1e-12L), &with);
    member_dynamic_stiffness(m, w * (1 + 1e-12L), &without, false);
    CHECK(with == below);
    CHECK(without == member_clamped_count(m, w * (1 + 1e-12L), false));
  }
  // The poles: the member's entries change sign through infinity there (bending, then torsion).
  const LD w1 = clamped_bending_root<LD>(1) * clamped_bending_root<LD>(1) * bend;
  const LD K11 = member_dynamic_stiffness(m, LD(0))(1, 1);
  const LD dm = member_dynamic_stiffness(m, w1 * (1 - 1e-9L))(1, 1);
  const LD dp = member_dynamic_stiffness(m, w1 * (1 + 1e-9L))(1, 1);
  CHECK(std::abs(dm) > 1e6L * K11);
  CHECK(dm * dp < 0);
  const LD wt = kPi * c_t / m.length;
  const LD tm = member_dynamic_stiffness(m, wt * (1 - 1e-9L))(3, 3);
  const LD tp = member_dynamic_stiffness(m, wt * (1 + 1e-9L))(3, 3);
  CHECK(tm * tp < 0);
}

TEST_CASE("member clamped frequencies against clamped consistent-mass finite elements",
          "[massive]") {
  // The lowest bending frequency of the member clamped at both ends, from its interior nodes:
  // FE with consistent mass converges from above as h⁴; extrapolated it gives λ₁.
  const Member<LD> m = aluminium_member(1);
  std::vector<LD> est;
  for (int n : {8, 16, 32, 64}) {
    Member<LD> e = m;
    e.length = m.length / n;
    const detail::Matrix12<LD> k = detail::frame_element_stiffness(e.section, e.length);
    const detail::Matrix12<LD> mm = consistent_mass(e);
    const int N = 6 * (n + 1);
    MatrixL K = MatrixL::Zero(N, N), M = MatrixL::Zero(N, N);
    for (int i = 0; i < n; ++i) {
      K.block(6 * i, 6 * i, 12, 12) += k;
      M.block(6 * i, 6 * i, 12, 12) += mm;
    }
    // bending in x'-y' (v, θz) at the interior nodes only
    std::vector<int> idx;
    for (int node = 1; node < n; ++node) idx.insert(idx.end(), {6 * node + 1, 6 * node + 5});
    const int r = static_cast<int>(idx.size());
    MatrixL Kr(r, r), Mr(r, r);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < r; ++j) Kr(i, j) = K(idx[i], idx[j]), Mr(i, j) = M(idx[i], idx[j]);
    const Eigen::LLT<MatrixL> llt = linalg::cholesky(Mr);
    const MatrixL Li = llt.matrixL().solve(MatrixL::Identity(r, r));
    const MatrixL A = Li * Kr * Li.transpose();
    const auto es = linalg::self_adjoint(A, Eigen::EigenvaluesOnly);
    est.push_back(std::sqrt(es.eigenvalues()(0)));
  }
  const LD l1 = clamped_bending_root<LD>(1);
  const LD exact = l1 * l1 * std::sqrt(m.section.EI / m.rhoA) / (m.length * m.length);
  const LD extrapolated = richardson(est);
  INFO("FE " << double(est.back()) << ", extrapolated " << double(extrapolated) << ", exact "
             << double(exact));
  CHECK(std::abs(extrapolated / exact - 1) < 1e-10L);
  // The count of the member jumps there.
  CHECK(member_clamped_count(m, extrapolated * (1 - 1e-8L)) == 0);
  CHECK(member_clamped_count(m, extrapolated * (1 + 1e-8L)) == 2);
}

TEST_CASE("massless frame: tip dynamic stiffness is the frame route's K, the count its inertia",
          "[massive]") {
  std::mt19937_64 g(2612);
  for (const Parameters<double>& p : perpgyro_test::parameter_sets(2612, 3)) {
    const Parameters<LD> pl = detail::cast_parameters<LD>(p);
    const MassiveFrame<LD> frame(pl, base_springs(pl));
    const Matrix6<double> K = frame_tip_stiffness(p);
    const Matrix6<LD> D = frame.state(LD(123)).D_tip;
    const LD err = scaled_difference(D, K);
    INFO("base " << to_string(p.base) << ": scaled difference " << double(err));
    CHECK(err < 1e-10L);
    for (int t = 0; t < 20; ++t) {
      const double Om = log_uniform(g, 1, 3000);
      const std::array<double, 6> roots = hermitian_eigenfrequencies(K, p, Om);
      const double om = roots[5] * log_uniform(g, 1e-3, 1.5);
      bool near = false;
      for (double r : roots) near |= std::abs(r / om - 1) < 1e-6;
      if (near) continue;
      CHECK(frame_count(frame, LD(om), LD(Om)).count ==
            inertia_count(dynamic_stiffness(K, p, om, Om)));
    }
  }
}

TEST_CASE(
    "massive solver: ok roots within rel_tol of a 50-digit solve, flagged ones within "
    "their residual",
    "[massive]") {
  // The long double count certifies a root only to the rounding of its own condensation, which
  // can exceed 1e-12 when a stiff member sits in series with a soft one (docs/equations.md
  // §26.4); the solver then flags it ill_conditioned with that rounding as its residual
  // (§26.6). Both checked against the same count in 50-digit arithmetic on random sets, cold
  // and swept, both models.
  std::mt19937_64 g(2616);
  int ok = 0, flagged = 0;
  double worst_ok = 0;
  for (int trial = 0; trial < 150; ++trial) {
    Parameters<double> p =
        perpgyro_test::random_parameters(g, perpgyro_test::closed_form_bases[trial % 3]);
    const bool parallel = trial % 7 == 3;
    p.rho_x = log_uniform(g, 1, 2e4);
    p.rho_z = parallel ? 0 : log_uniform(g, 1, 2e4);
    if (trial % 5 == 0) p.junction_angle = 80 + 20 * std::uniform_real_distribution<double>()(g);
    if (trial < 3)
      p = massive(Parameters<double>{}, Densities{2700, 2700}),
      p.base = perpgyro_test::closed_form_bases[trial];
    const Model model = parallel ? Model::parallel : Model::perpendicular;
    const double Om = log_uniform(g, 1, 3000);
    const MassiveBranches<double> b(p, 10, SolverOptions{}, model);
    Grid<double> grid;
    grid.omin = Om, grid.omax = 1.1 * Om, grid.step = 0.01 * Om;
    const std::vector<MassiveSpectrum<double>> swept = sweep(b, grid, 1);
    const std::vector<double> ref = perpgyro_test::massive_roots50(p, model, grid.at(10), 10);
    const MassiveSpectrum<double> one = b.solve(grid.at(10));
    for (const MassiveSpectrum<double>* t : {&swept[10], &one})
      for (std::size_t k = 0; k < 10; ++k) {
        const Root<double>& r = t->roots[k];
        const double err = std::abs(r.omega / ref[k] - 1);
        INFO("trial " << trial << ", branch " << k + 1 << ", status " << to_string(r.status)
                      << ", residual " << r.residual << ", error " << err);
        REQUIRE(std::isfinite(ref[k]));
        if (r.status == Status::ok) {
          CHECK(err <= 1e-12);
          worst_ok = std::max(worst_ok, err);
          ++ok;
        } else {
          REQUIRE(r.status == Status::ill_conditioned);
          CHECK(err <= r.residual);
          ++flagged;
        }
      }
  }
  WARN("ok roots " << ok << ", worst error " << worst_ok << "; flagged " << flagged);
  CHECK(flagged * 20 < ok);  // the flag is the exception on these deliberately wide ranges
}

TEST_CASE("split frames: the two real halves give the complex count and determinant", "[massive]") {
  // Both beams lie in the x-z plane and the base springs are diagonal, so D_tip never couples
  // {u, w, θy} with {v, θx, θz}; the spinner's iωΩI₁ then enters only through a real Schur
  // complement (docs/equations.md §26.5). Checked against the complex factorisation of the
  // whole P at random ω and Ω, at several junction angles, for both models.
  std::mt19937_64 g(2615);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Parameters<double> p =
        perpgyro_test::random_parameters(g, perpgyro_test::closed_form_bases[trial % 3]);
    p.rho_x = log_uniform(g, 1, 2e4);
    const bool parallel = trial % 4 == 3;
    p.rho_z = parallel ? 0 : log_uniform(g, 1, 2e4);
    if (trial % 3 == 1) p.junction_angle = 45 + 10 * trial;
    const Model model = parallel ? Model::parallel : Model::perpendicular;
    const MassiveSolver<double> s(p, model);
    const MassiveFrame<LD>& frame = s.frame();
    REQUIRE(frame.split());
    const LD top = LD(s.solve(0, 8).roots[7].omega);
    for (int t = 0; t < 30; ++t) {
      const LD om = top * LD(log_uniform(g, 1e-3, 1.5)), Om = LD(log_uniform(g, 1, 3000));
      const MassiveFrameState<LD> st = frame.state(om);
      FrameCount<LD> split, whole;
      const auto add = [&](FrameCount<LD>& r, bool halves) {
        if (parallel)
          detail::add_tip_count<Model::parallel>(st.D_tip, frame.parameters(), om, Om, r, halves);
        else
          detail::add_tip_count<Model::perpendicular>(st.D_tip, frame.parameters(), om, Om, r,
                                                      halves);
      };
      split.det = whole.det = 1;
      add(split, true);
      add(whole, false);
      INFO("trial " << trial << ", omega " << double(om) << ", Omega " << double(Om));
      CHECK(split.count == whole.count);
      CHECK(std::abs(split.det / whole.det - 1) < 1e-12L);
      ++compared;
    }
  }
  CHECK(compared == 360);
}

// ---------------------------------------------------------------------------------------------
// The whole frame by finite elements: each beam cut into n consistent-mass elements on the
// frame route's layout, the spinner at the last node, and the eigenfrequencies of that finite
// system found by bisection on the inertia of its banded Hermitian K − ω²M + iωΩG (§12.3 holds
// for it: its K and M are positive definite).

namespace {

struct FeFrame {
  int n = 0, size = 0;
  static constexpr int band = 11;  // an element couples 12 consecutive DOFs
  MatrixL K, M, G;
};

// The parallel gyroscope (§14, §26.11): the X-beam alone, the spinner on its top node with the
// parallel model's mass and gyroscopic terms, and the twist held at every node.
FeFrame fe_frame(const Parameters<double>& p, const Densities& rho, int n,
                 Model model = Model::perpendicular) {
  const Parameters<LD> pl = detail::cast_parameters<LD>(p);
  const detail::FrameLayout<LD> lay = detail::frame_layout(pl, base_springs(pl));
  const bool parallel = model == Model::parallel;
  FeFrame f;
  f.n = n;
  f.size = 6 * ((parallel ? 1 : 2) * n + 1);
  f.K = MatrixL::Zero(f.size, f.size);
  f.M = MatrixL::Zero(f.size, f.size);
  f.G = MatrixL::Zero(f.size, f.size);
  const auto beam = [&](const Member<LD>& whole, const detail::Matrix3<LD>& R, int first) {
    Member<LD> e = whole;
    e.length = whole.length / n;
    const detail::Matrix12<LD> k =
        detail::element_to_global(detail::frame_element_stiffness(e.section, e.length), R);
    const detail::Matrix12<LD> m = detail::element_to_global(consistent_mass(e), R);
    for (int i = 0; i < n; ++i) {
      f.K.block(6 * (first + i), 6 * (first + i), 12, 12) += k;
      f.M.block(6 * (first + i), 6 * (first + i), 12, 12) += m;
    }
  };
  beam(circular_member<LD>(pl.a_x, pl.E_x, pl.G_x, rho.rho_x, pl.H), lay.R_x, 0);
  if (!parallel) beam(circular_member<LD>(pl.a_z, pl.E_z, pl.G_z, rho.rho_z, pl.L), lay.R_z, n);
  const auto hold = [&](int i) {
    f.K.row(i).setZero(), f.K.col(i).setZero(), f.M.row(i).setZero(), f.M.col(i).setZero();
    f.K(i, i) = 1;
  };
  for (int i = 0; i < 6; ++i) {
    f.K(i, i) += lay.spring(i);
    if (lay.held[i]) hold(i);
  }
  if (parallel) {
    for (int node = 0; node <= n; ++node) hold(6 * node + dof::theta_x);
    const Vector5<LD> mass = parallel_mass(pl);
    const int t = 6 * n;
    for (int i = 0; i < 5; ++i)
      f.M(t + parallel_dof::junction_index[i], t + parallel_dof::junction_index[i]) += mass(i);
    f.G(t + dof::theta_y, t + dof::theta_z) += pl.I1;
    f.G(t + dof::theta_z, t + dof::theta_y) -= pl.I1;
    return f;
  }
  // the spinner, given in the tip frame, in global components
  Matrix6<LD> Lam = Matrix6<LD>::Zero();
  Lam.topLeftCorner<3, 3>() = lay.turned.transpose();
  Lam.bottomRightCorner<3, 3>() = lay.turned.transpose();
  const Vector6<LD> mass = spinner_mass(pl);
  const int t = 6 * 2 * n;
  f.M.block(t, t, 6, 6) += Lam.transpose() * mass.asDiagonal() * Lam;
  f.G.block(t, t, 6, 6) += Lam.transpose() * gyroscopic_matrix(pl) * Lam;
  return f;
}

// Negative pivots of the LDLᴴ factorisation (no pivoting, banded) of K − ω²M + iωΩG.
int fe_count(const FeFrame& f, LD omega, LD Om) {
  using C = std::complex<LD>;
  const int N = f.size, bw = FeFrame::band;
  std::vector<C> L(static_cast<std::size_t>(N) * (bw + 1));  // L(i, j) at [i * (bw+1) + i − j]
  std::vector<LD> d(N);
  const auto A = [&](int i, int j) {
    return C(f.K(i, j) - omega * omega * f.M(i, j), omega * Om * f.G(i, j));
  };
  const auto l = [&](int i, int j) -> C& { return L[i * (bw + 1) + (i - j)]; };
  int neg = 0;
  for (int j = 0; j < N; ++j) {
    LD dj = A(j, j).real();
    for (int k = std::max(0, j - bw); k < j; ++k) dj -= std::norm(l(j, k)) * d[k];
    d[j] = dj;
    neg += dj < 0 ? 1 : 0;
    for (int i = j + 1; i <= std::min(N - 1, j + bw); ++i) {
      C s = A(i, j);
      for (int k = std::max(0, i - bw); k < j; ++k) s -= l(i, k) * std::conj(l(j, k)) * d[k];
      l(i, j) = s / dj;
    }
  }
  return neg;
}

// The k-th (1-based) eigenfrequency of the finite system, near `guess`, to long-double rounding.
LD fe_root(const FeFrame& f, int k, LD guess, LD Om) {
  LD lo = guess * 0.8L, hi = guess * 1.25L;
  while (fe_count(f, lo, Om) >= k) lo /= 1.5L;
  while (fe_count(f, hi, Om) < k) hi *= 1.5L;
  for (int it = 0; it < 80 && hi - lo > 1e-18L * hi; ++it) {
    const LD mid = (lo + hi) / 2;
    (fe_count(f, mid, Om) >= k ? hi : lo) = mid;
  }
  return (lo + hi) / 2;
}

// The extrapolated finite-element roots 1..count at Ω, started near `guess`.
std::vector<LD> fe_roots(const Parameters<double>& p, const Densities& rho, double Om,
                         const std::vector<double>& guess, Model model = Model::perpendicular) {
  std::vector<std::vector<LD>> per_root(guess.size());
  for (int n : {8, 16, 32, 64}) {
    const FeFrame f = fe_frame(p, rho, n, model);
    for (std::size_t k = 0; k < guess.size(); ++k)
      per_root[k].push_back(fe_root(f, static_cast<int>(k) + 1, guess[k], Om));
  }
  std::vector<LD> out;
  for (const auto& v : per_root) out.push_back(richardson(v));
  return out;
}

}  // namespace

TEST_CASE("massive solver: densities → 0 give the massless solver's roots", "[massive]") {
  for (const Parameters<double>& p : perpgyro_test::parameter_sets(2613, 2)) {
    const Solver<double> massless(p);
    for (double rho : {0.0, 2.7e-9}) {
      const MassiveSolver<double> s(massive(p, Densities{rho, rho * 3}));
      for (double Om : {0.0, 65.0, 400.0, 1600.0}) {
        const Spectrum<double> ref = massless.solve(Om);
        const MassiveSpectrum<double> r = s.solve(Om, 6);
        REQUIRE(r.status == Status::ok);
        for (int k = 0; k < 6; ++k) {
          INFO("base " << to_string(p.base) << ", rho " << rho << ", Omega " << Om << ", branch "
                       << k + 1);
          CHECK(std::abs(r.roots[k].omega / ref.roots[k].omega - 1) < 1e-9);
        }
      }
    }
  }
  const Parameters<double> p;
  CHECK_THROWS_AS(MassiveSolver<double>(massive(p, Densities{})).solve(0, 7), ParameterError);
  CHECK_THROWS_AS(MassiveSolver<double>(massive(p, Densities{1, 1})).solve(0, 201),
                  ParameterError);
  CHECK_THROWS_AS(MassiveSolver<double>(massive(p, Densities{-1, 1})), ParameterError);
  CHECK_THROWS_AS(MassiveSolver<double>(massive(p, Densities{1, NAN})), ParameterError);
  CHECK_THROWS_AS(MassiveBranches<double>(massive(p, Densities{1, 1}), 0), ParameterError);
  CHECK_THROWS_AS(MassiveBranches<double>(p, 7), ParameterError);
}

TEST_CASE("massless routes refuse beams with mass, naming the density", "[massive]") {
  // a density the massless formulas have no term for must not be dropped silently
  for (const Densities d : {Densities{2700, 0}, Densities{0, 1e-30}}) {
    const Parameters<double> p = massive(Parameters<double>{}, d);
    const char* name = d.rho_x > 0 ? "rho_x" : "rho_z";
    const auto names = [&](const auto& construct) {
      try {
        construct();
      } catch (const ParameterError& e) {
        return e.parameter() == name;
      }
      return false;
    };
    CHECK(names([&] { Solver<double>{p}; }));
    CHECK(names([&] { ExCtbcSolver<double>{p}; }));
    CHECK(names([&] { ParallelSolver<double>{p}; }));
    CHECK(names([&] { model_system<Model::perpendicular>(p); }));
    CHECK(names([&] { frame_tip_flexibility(p); }));
    CHECK_NOTHROW(MassiveSolver<double>(p));  // the route that has the term
  }
}

TEST_CASE("massive sweep: settled roots go straight to the long double confirmation",
          "[massive]") {
  // Fine steps: most roots lie within an eighth of the tolerance of their extrapolation, so the
  // double search is skipped and the two long double counts alone certify them (§26.6). Each
  // is checked against the cold solve and by the count a little off it, as a swept root is.
  Parameters<double> p = massive(Parameters<double>{}, Densities{2700, 2700});
  const MassiveBranches<double> b(p, 8);
  const MassiveSolver<double>& solver = b.solver();
  const Grid<double> grid{100, 110, 0.01};
  const std::vector<MassiveSpectrum<double>> s = sweep(b, grid, 2);
  long settled = 0, roots = 0;
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double Om = grid.at(i);
    REQUIRE(s[i].status == Status::ok);
    const bool compare = i % 10 == 0;
    const MassiveSpectrum<double> one = compare ? solver.solve(Om, 8) : MassiveSpectrum<double>{};
    for (int k = 0; k < 8; ++k) {
      const double w = s[i].roots[k].omega;
      INFO("Omega " << Om << " branch " << k + 1);
      CHECK(solver.count(w * (1 - 1e-11), Om) == k);
      CHECK(solver.count(w * (1 + 1e-11), Om) == k + 1);
      if (compare) worst = std::max(worst, std::abs(w - one.roots[k].omega) / one.roots[k].omega);
      settled += s[i].roots[k].iterations == 2;  // the confirmation's two counts, nothing else
      ++roots;
    }
  }
  CHECK(worst <= 2e-12);
  INFO(settled << " of " << roots << " roots settled");
  CHECK(settled * 2 > roots);
}

TEST_CASE("massive sweep: continued from point to point, every root certified by the count",
          "[massive]") {
  // The sweep brackets each root about its extrapolation and keeps the bracket only where the
  // count at its ends isolates that root (docs/equations.md §26.6). Checked against the cold
  // solve at every point, and by the count itself a little off each root: exactly k roots below
  // ω_k (1 − 1e-11) and k + 1 below ω_k (1 + 1e-11).
  Parameters<double> p = massive(Parameters<double>{}, Densities{2700, 2700});
  const MassiveBranches<double> b(p, 8);
  const MassiveSolver<double>& solver = b.solver();
  Grid<double> grid;
  grid.omin = 0, grid.omax = 600, grid.step = 2;  // three continuation runs
  const std::vector<MassiveSpectrum<double>> s = sweep(b, grid, 2);
  REQUIRE(s.size() == 301);
  long swept = 0, cold = 0;
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double Om = grid.at(i);
    const MassiveSpectrum<double> one = solver.solve(Om, 8);
    REQUIRE(s[i].roots.size() == 8);
    REQUIRE(s[i].status == Status::ok);
    for (int k = 0; k < 8; ++k) {
      const double w = s[i].roots[k].omega;
      worst = std::max(worst, std::abs(w - one.roots[k].omega) / one.roots[k].omega);
      CHECK(solver.count(w * (1 - 1e-11), Om) == k);
      CHECK(solver.count(w * (1 + 1e-11), Om) == k + 1);
      swept += s[i].roots[k].iterations;
      cold += one.roots[k].iterations;
    }
  }
  // both within their certified brackets of 1e-12
  CHECK(worst <= 2e-12);
  // the continuation did the work: far fewer evaluations than solving every point afresh
  CHECK(swept * 2 < cold);
  // a jump in Ω (solve_points on arbitrary values): the extrapolation misses, the cold solve
  // takes over, same roots
  const std::vector<double> jumps = {0, 1, 2, 900, 901, 3};
  std::vector<MassiveSpectrum<double>> out(jumps.size());
  solve_points(b, jumps.data(), jumps.size(), out.data(), 1);
  for (std::size_t i = 0; i < jumps.size(); ++i) {
    const MassiveSpectrum<double> one = solver.solve(jumps[i], 8);
    REQUIRE(out[i].status == Status::ok);
    for (int k = 0; k < 8; ++k)
      CHECK(std::abs(out[i].roots[k].omega - one.roots[k].omega) <= 2e-12 * one.roots[k].omega);
  }
  const MassiveSpectrum<double> bad = b.solve(std::numeric_limits<double>::infinity());
  CHECK(bad.status == Status::failed);
  CHECK(bad.roots.size() == 8);
}

TEST_CASE("massive solver: the lowest 10 branches against extrapolated finite elements",
          "[massive]") {
  struct Case {
    BaseKind base;
    double angle, rho_x, rho_z, Om, spinner;
  };
  const Case cases[] = {{BaseKind::clamped, 90, 2700, 2700, 0, 1},
                        {BaseKind::clamped, 90, 2700, 7800, 400, 1},
                        {BaseKind::log_plate, 90, 2700, 2700, 65, 1},
                        {BaseKind::circular_plate, 120, 7800, 2700, 800, 1},
                        // the spinner all but gone: the L-frame's own frequencies
                        {BaseKind::clamped, 90, 2700, 2700, 0, 1e-12}};
  for (const Case& c : cases) {
    Parameters<double> p;
    p.base = c.base;
    p.junction_angle = c.angle;
    p.m *= c.spinner, p.I0 *= c.spinner, p.I1 *= c.spinner;
    const Densities rho{c.rho_x, c.rho_z};
    const MassiveSpectrum<double> r = MassiveSolver<double>(massive(p, rho)).solve(c.Om, 10);
    REQUIRE(r.status == Status::ok);
    std::vector<double> guess;
    for (const auto& x : r.roots) guess.push_back(x.omega);
    const std::vector<LD> fe = fe_roots(p, rho, c.Om, guess);
    for (int k = 0; k < 10; ++k) {
      const double err = double(std::abs(LD(r.roots[k].omega) / fe[k] - 1));
      INFO(to_string(c.base) << " angle " << c.angle << " Omega " << c.Om << " spinner "
                             << c.spinner << ": branch " << k + 1 << " " << r.roots[k].omega
                             << " vs FE " << double(fe[k]) << ", relative " << err);
      CHECK(err < 1e-8);
    }
  }
}

TEST_CASE("massive solver: a vanishing spinner on a straight beam gives the cantilever's roots",
          "[massive]") {
  // At 180° the frame is one uniform cantilever of length H + L: bending roots of
  // 1 + cos λ cosh λ = 0 (twice, two planes), axial and torsional (2n − 1)πc / (2ℓ).
  Parameters<double> p;
  p.junction_angle = 180;
  p.m = p.I0 = p.I1 = 1e-20;  // its inertia shifts the roots by about 1e-20 / (ρJ ℓ) ~ 1e-17
  const double rho = 2700;
  const MassiveSpectrum<double> r =
      MassiveSolver<double>(massive(p, Densities{rho, rho})).solve(0, 10);
  const LD l = LD(p.H) + LD(p.L);
  const Member<LD> m = circular_member<LD>(0.02L, 70e9L, 26e9L, rho, l);
  std::vector<LD> exact;
  for (int n = 1; n <= 6; ++n) {
    LD x = (n - 0.5L) * kPi;  // Newton on cos λ + sech λ
    for (int it = 0; it < 30; ++it) {
      const LD e = std::exp(-x), sech = 2 * e / (1 + e * e), th = (1 - e * e) / (1 + e * e);
      x -= (std::cos(x) + sech) / (-std::sin(x) - sech * th);
    }
    const LD w = x * x / (l * l) * std::sqrt(m.section.EI / m.rhoA);
    exact.insert(exact.end(), {w, w});
    exact.push_back((2 * n - 1) * kPi / (2 * l) * std::sqrt(m.section.EA / m.rhoA));
    exact.push_back((2 * n - 1) * kPi / (2 * l) * std::sqrt(m.section.GJ / m.rhoJ));
  }
  std::sort(exact.begin(), exact.end());
  CHECK(std::abs(exact[0] / 79.5L - 1) < 0.01L);  // the textbook 3.516 √(EI/ρA)/ℓ²
  for (int k = 0; k < 10; ++k) {
    INFO("branch " << k + 1 << ": " << r.roots[k].omega << " vs " << double(exact[k]));
    CHECK(usable(r.roots[k].status));
    CHECK(std::abs(r.roots[k].omega / exact[k] - 1) < 1e-10);
  }
  CHECK(r.roots[0].status == Status::multiple);
  CHECK(r.roots[0].multiplicity == 2);
}

TEST_CASE("parallel gyroscope with mass: massless limit, finite elements, the cantilever",
          "[massive]") {
  // docs/equations.md §26.11. Massless beams: the parallel model's own solver (§14), to the
  // tolerance; ρ = 1e-6 moves the roots by the beam's mass only.
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate}) {
    Parameters<double> p;
    p.base = base;
    const ModelSolver<double, Model::parallel> massless(p);
    const MassiveSolver<double> zero(p, Model::parallel);
    const MassiveSolver<double> light(massive(p, Densities{1e-6, 0}), Model::parallel);
    for (double Om : {0.0, 300.0, 1600.0}) {
      const auto a = massless.solve(Om);
      const MassiveSpectrum<double> b = zero.solve(Om, 5), c = light.solve(Om, 5);
      for (int k = 0; k < 5; ++k) {
        INFO(to_string(base) << " Omega " << Om << " branch " << k + 1);
        CHECK(std::abs(b.roots[k].omega / a.roots[k].omega - 1) < 2e-12);
        CHECK(std::abs(c.roots[k].omega / a.roots[k].omega - 1) < 1e-8);
      }
    }
    REQUIRE_THROWS_AS(zero.solve(0, 6), ParameterError);  // five branches on massless beams
  }
  // With mass, against the extrapolated finite elements, on both kinds of base.
  struct Case {
    BaseKind base;
    double rho, Om;
  };
  for (const Case& c : {Case{BaseKind::clamped, 2700, 300}, Case{BaseKind::circular_plate, 7800, 60},
                        Case{BaseKind::log_plate, 2700, 1600}}) {
    Parameters<double> p;
    p.base = c.base;
    const Densities rho{c.rho, 0};
    const MassiveSpectrum<double> r =
        MassiveSolver<double>(massive(p, rho), Model::parallel).solve(c.Om, 10);
    REQUIRE(r.status == Status::ok);
    std::vector<double> guess;
    for (const auto& x : r.roots) guess.push_back(x.omega);
    const std::vector<LD> fe = fe_roots(p, rho, c.Om, guess, Model::parallel);
    for (int k = 0; k < 10; ++k) {
      const double err = double(std::abs(LD(r.roots[k].omega) / fe[k] - 1));
      INFO(to_string(c.base) << " Omega " << c.Om << ": branch " << k + 1 << " "
                             << r.roots[k].omega << " vs FE " << double(fe[k]));
      CHECK(err < 1e-8);
    }
  }
  // A vanishing spinner: the X-beam is a cantilever, bending roots of 1 + cos λ cosh λ = 0 in
  // both planes and axial ones (2n − 1)πc / (2H); the twist is left out, so none of torsion.
  Parameters<double> p;
  p.m = p.I0 = p.I1 = 1e-20;
  const double rho = 2700;
  const MassiveSpectrum<double> r =
      MassiveSolver<double>(massive(p, Densities{rho, 0}), Model::parallel).solve(0, 10);
  const Member<LD> m = circular_member<LD>(LD(p.a_x), LD(p.E_x), LD(p.G_x), rho, LD(p.H));
  std::vector<LD> exact;
  for (int n = 1; n <= 6; ++n) {
    LD x = (n - 0.5L) * kPi;  // Newton on cos λ + sech λ
    for (int it = 0; it < 30; ++it) {
      const LD e = std::exp(-x), sech = 2 * e / (1 + e * e), th = (1 - e * e) / (1 + e * e);
      x -= (std::cos(x) + sech) / (-std::sin(x) - sech * th);
    }
    const LD w = x * x / (m.length * m.length) * std::sqrt(m.section.EI / m.rhoA);
    exact.insert(exact.end(), {w, w});
    exact.push_back((2 * n - 1) * kPi / (2 * m.length) * std::sqrt(m.section.EA / m.rhoA));
  }
  std::sort(exact.begin(), exact.end());
  for (int k = 0; k < 10; ++k) {
    INFO("branch " << k + 1 << ": " << r.roots[k].omega << " vs " << double(exact[k]));
    CHECK(usable(r.roots[k].status));
    CHECK(std::abs(r.roots[k].omega / exact[k] - 1) < 1e-10);
  }
  CHECK(r.roots[0].multiplicity == 2);
  // the Ex-CTBC model has no route with mass
  REQUIRE_THROWS_AS(MassiveSolver<double>(massive(p, Densities{rho, 0}), Model::ex_ctbc),
                    ParameterError);
}

TEST_CASE("massive solver: random densities, the count at random ω, heavier beams lower",
          "[massive]") {
  std::mt19937_64 g(2614);
  for (int trial = 0; trial < 12; ++trial) {
    const Parameters<double> p = perpgyro_test::random_parameters(
        g, perpgyro_test::closed_form_bases[trial % 3]);
    const Densities rho{log_uniform(g, 1, 2e4), log_uniform(g, 1, 2e4)};
    const double Om = trial % 2 ? 0.0 : log_uniform(g, 1, 3000);
    const MassiveSolver<double> s(massive(p, rho));
    const MassiveSpectrum<double> r = s.solve(Om, 8);
    INFO("trial " << trial << ", rho " << rho.rho_x << ", " << rho.rho_z << ", Omega " << Om);
    REQUIRE(perpgyro_test::resolved(r, 1e-9));
    for (int k = 1; k < 8; ++k) CHECK(r.roots[k].omega > r.roots[k - 1].omega);
    for (int t = 0; t < 20; ++t) {
      const double om = r.roots[7].omega * log_uniform(g, 1e-3, 1.0);
      int below = 0;
      bool near = false;
      for (const auto& x : r.roots) {
        below += x.omega < om;
        near |= std::abs(x.omega / om - 1) < 1e-9;
      }
      if (!near) CHECK(s.count(om, Om) == below);
    }
    // The determinant changes sign across each root (where no member pole lies between).
    for (const auto& x : r.roots) {
      const LD a = LD(x.omega) * (1 - 1e-8L), b = LD(x.omega) * (1 + 1e-8L);
      const auto fa = frame_count(s.frame(), a, LD(Om)), fb = frame_count(s.frame(), b, LD(Om));
      if (fb.count == fa.count + 1) CHECK((fa.det < 0) != (fb.det < 0));
    }
    if (Om == 0) {  // more mass, lower frequencies (Rayleigh's quotient)
      const MassiveSpectrum<double> heavy =
          MassiveSolver<double>(massive(p, Densities{rho.rho_x * 1.5, rho.rho_z * 1.5}))
              .solve(0, 8);
      for (int k = 0; k < 8; ++k) CHECK(heavy.roots[k].omega < r.roots[k].omega);
    }
  }
}

TEST_CASE("critical speeds with mass: on the solver's branches, and the massless ones as rho -> 0",
          "[massive]") {
  // the count on the line ω = kΩ locates each crossing (docs/equations.md §26.7); the
  // determinant solver at that Ω must put branch j on the line, and nearly massless beams must
  // give the exact crossings of the massless pencil (analysis/critical.hpp)
  Parameters<double> p;
  for (double k : {1.0, 3.0}) {
    const auto exact = critical_speeds(Solver<double>(p), k);
    Parameters<double> q = p;
    q.rho_x = q.rho_z = 1e-6;
    const auto light = massive_critical_speeds(MassiveSolver<double>(q), k, 6);
    REQUIRE(light.status == Status::ok);
    REQUIRE(static_cast<int>(light.crossings.size()) == exact.count);
    for (int i = 0; i < exact.count; ++i) {
      REQUIRE(light.crossings[i].branch == exact.crossings[i].branch);
      REQUIRE(light.crossings[i].gyricity == Approx(exact.crossings[i].gyricity).epsilon(1e-8));
    }
  }
  std::mt19937_64 g(2606);
  std::uniform_real_distribution<double> rho(100, 8000);
  for (int set = 0; set < 3; ++set) {
    Parameters<double> q = p;
    q.rho_x = rho(g), q.rho_z = rho(g);
    const MassiveSolver<double> solver(q);
    const auto cs = massive_critical_speeds(solver, 1.0, 8);
    INFO("rho " << q.rho_x << ", " << q.rho_z);
    REQUIRE(cs.status == Status::ok);
    REQUIRE(cs.crossings.size() == 8);  // I1/I0 = 0.5 < 1: every branch meets the line
    REQUIRE(cs.above.empty());
    for (const CriticalSpeed<double>& c : cs.crossings) {
      REQUIRE(c.omega == c.gyricity);
      const MassiveSpectrum<double> sp = solver.solve(c.gyricity, c.branch);
      REQUIRE(sp.roots.back().omega == Approx(c.omega).epsilon(1e-11));
    }
  }
  REQUIRE_THROWS_AS(massive_critical_speeds(MassiveSolver<double>(p), 0.0, 6), ParameterError);
  // massless beams and a disc (I1/I0 = 2 > k = 1): the nutation branch never meets the line, as
  // the massless pencil says; the count stops growing and branch 6 is left above
  Parameters<double> disc = p;
  disc.I1 = 2 * disc.I0;
  disc.I_z = disc.I1;
  const auto pencil = critical_speeds(Solver<double>(disc), 1.0);
  const auto counted = massive_critical_speeds(MassiveSolver<double>(disc), 1.0, 6);
  REQUIRE(pencil.missing == NoCrossing::nutation_above);
  REQUIRE(static_cast<int>(counted.crossings.size()) == pencil.count);
  REQUIRE(counted.above == std::vector<int>{6});
  for (int i = 0; i < pencil.count; ++i)
    REQUIRE(counted.crossings[i].gyricity == Approx(pencil.crossings[i].gyricity).epsilon(1e-12));
}

TEST_CASE("whirl with mass: the massless modes as rho -> 0, null vectors at rounding", "[massive]") {
  // docs/equations.md §26.8: the tip pencil's null vector with the condensed D_tip(ω)
  Parameters<double> p;
  Parameters<double> light = p, heavy = p;
  light.rho_x = light.rho_z = 1e-6;
  heavy.rho_x = 2700, heavy.rho_z = 1200;
  const Solver<double> s0(p);
  const ModeShapes<double> shapes(s0);
  // The heavy roots to 1e-15: a null vector's residual grows with the root's error (about ten
  // times the relative error here), and the default 1e-12 would be read as that, not as rounding.
  SolverOptions tight;
  tight.rel_tol = 1e-15;
  const MassiveSolver<double> ml(light), mh(heavy, tight);
  for (double Om : {0.0, 80.0, 400.0, 1600.0}) {
    const auto exact = shapes.modes(s0.solve(Om));
    const MassiveSpectrum<double> sl = ml.solve(Om, 6), sh = mh.solve(Om, 10);
    for (int k = 0; k < 6; ++k) {
      INFO("Omega " << Om << " branch " << k + 1);
      const TipMode<double, 6> t = massive_tip_mode(ml, sl.roots[k].omega, Om, k + 1);
      REQUIRE(t.whirl == exact[k].whirl);
      REQUIRE(t.tip_orbit.ellipticity == Approx(exact[k].tip_orbit.ellipticity).margin(1e-6));
      REQUIRE(t.axis_whirl == exact[k].axis_whirl);
    }
    for (int k = 0; k < 10; ++k) {
      const TipMode<double, 6> t = massive_tip_mode(mh, sh.roots[k].omega, Om, k + 1);
      INFO("heavy, Omega " << Om << " branch " << k + 1);
      REQUIRE(t.residual < 1e-12);
      if (Om == 0) REQUIRE(t.whirl == Whirl::linear);
    }
  }
  // no usable root, no vector
  REQUIRE(std::isnan(massive_tip_mode(mh, 100.0, 0.0, 1, Status::failed).tip(0).real()));
}

TEST_CASE("parallel modes with mass: the massless parallel modes as rho -> 0, null vectors",
          "[massive]") {
  // docs/equations.md §26.11: the X-beam's top, five DOFs, from the condensed D_tip(ω)
  Parameters<double> p;
  Parameters<double> light = p, heavy = p;
  light.rho_x = 1e-6;
  heavy.rho_x = 2700;
  const ParallelSolver<double> s0(p);
  const auto shapes = tip_modes(s0);
  SolverOptions tight;
  tight.rel_tol = 1e-15;
  const MassiveSolver<double> ml(light, Model::parallel), mh(heavy, tight, Model::parallel);
  for (double Om : {0.0, 80.0, 400.0, 1600.0}) {
    const auto exact = shapes.modes(s0.solve(Om));
    const MassiveSpectrum<double> sl = ml.solve(Om, 5), sh = mh.solve(Om, 9);
    for (int k = 0; k < 5; ++k) {
      INFO("Omega " << Om << " branch " << k + 1);
      // at Ω = 0 the two bending planes give double roots: no whirl, no single vector
      const TipMode<double, 5> t =
          massive_parallel_tip_mode(ml, sl.roots[k].omega, Om, k + 1, sl.roots[k].status);
      REQUIRE(t.status == exact[k].status);
      REQUIRE(t.whirl == exact[k].whirl);
      if (exact[k].status == Status::multiple) continue;
      REQUIRE(t.tip_orbit.ellipticity == Approx(exact[k].tip_orbit.ellipticity).margin(1e-6));
      REQUIRE(t.axis_whirl == exact[k].axis_whirl);
      // the same shape: |x₀ᴴ x| = ‖x₀‖ ‖x‖ up to the light beam's effect
      const double overlap = std::abs(exact[k].tip.dot(t.tip)) /
                             (exact[k].tip.norm() * t.tip.norm());
      REQUIRE(overlap == Approx(1).margin(1e-6));
    }
    for (int k = 0; k < 9; ++k) {
      const TipMode<double, 5> t =
          massive_parallel_tip_mode(mh, sh.roots[k].omega, Om, k + 1, sh.roots[k].status);
      INFO("heavy, Omega " << Om << " branch " << k + 1 << " " << to_string(t.status));
      if (t.status == Status::multiple) continue;
      REQUIRE(t.residual < 1e-12);
      if (Om == 0) REQUIRE(t.whirl == Whirl::linear);
    }
  }
  REQUIRE(std::isnan(massive_parallel_tip_mode(mh, 100.0, 0.0, 1, Status::failed).tip(0).real()));
  REQUIRE_THROWS_AS(massive_parallel_tip_mode(MassiveSolver<double>(heavy), 100.0, 0.0),
                    ParameterError);
}
