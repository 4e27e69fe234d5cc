// The Hermitian linearisation (hermitian.hpp) against a separate generalised eigensolve at zero
// gyricity, the inertia count of P(ω), residuals at the roots, the Ω → ∞ limits, the Ω → −Ω
// symmetry and reference roots of the paper's cases.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/model/parameters.hpp>
#include <perpgyro/model/spinner.hpp>

#include "support/eigen_reference.hpp"

using namespace perpgyro;
using LD = long double;

namespace {

const BaseKind kBases[] = {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate};

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> d(std::log(lo), std::log(hi));
  return std::exp(d(rng));
}

// Unequal X and Z constants and a random spinner, with moderate slenderness so that the six
// branches span a few decades at most.
Parameters<double> random_parameters(std::mt19937_64& rng, BaseKind base) {
  Parameters<double> p;
  p.H = log_uniform(rng, 0.2, 2.0);
  p.L = log_uniform(rng, 0.1, 1.5);
  p.a_x = log_uniform(rng, 0.01, 0.04);
  p.a_z = log_uniform(rng, 0.01, 0.04);
  p.E_x = log_uniform(rng, 50e9, 250e9);
  p.E_z = log_uniform(rng, 50e9, 250e9);
  p.G_x = log_uniform(rng, 20e9, 100e9);
  p.G_z = log_uniform(rng, 20e9, 100e9);
  p.m = log_uniform(rng, 0.3, 3.0);
  p.I0 = log_uniform(rng, 0.5, 8.0);
  p.I1 = log_uniform(rng, 0.3, 6.0);
  if (rng() % 2) p.I_z = log_uniform(rng, 0.3, 6.0);
  p.base = base;
  p.validate();
  return p;
}

double max_relative(const std::array<double, 6>& a, const std::array<double, 6>& b) {
  double worst = 0;
  for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / std::abs(b[i]));
  return worst;
}

int count_below(const std::array<double, 6>& roots, double omega) {
  return int(std::count_if(roots.begin(), roots.end(), [omega](double r) { return r < omega; }));
}

}  // namespace

TEST_CASE("hermitian: at zero gyricity the roots are those of the pencil (K, M)", "[hermitian]") {
  std::mt19937_64 rng(101);
  double worst = 0;
  for (BaseKind base : kBases) {
    for (int n = 0; n < 15; ++n) {
      Parameters<double> p = random_parameters(rng, base);
      if (n == 0) p = Parameters<double>{};  // the paper's parameters first
      p.base = base;
      const Matrix6<double> K = frame_tip_stiffness(p);
      const std::array<double, 6> w = hermitian_eigenfrequencies(K, p, 0.0);
      // Separate route: K x = λ M x by Cholesky of M (long double, so the comparison is limited
      // by the linearisation under test).
      const Matrix6<LD> M = spinner_mass(p).cast<LD>().asDiagonal();
      const auto ev = perpgyro_test::pencil_eigenvalues(K.cast<LD>(), M);
      std::array<double, 6> ref;
      for (int i = 0; i < 6; ++i) ref[i] = double(std::sqrt(ev(i)));
      const double d = max_relative(w, ref);
      INFO("base " << to_string(base) << " set " << n << ": max relative difference " << d);
      REQUIRE(d < 1e-12);
      worst = std::max(worst, d);
    }
  }
  WARN("Ω = 0 against the generalised eigensolve: worst relative difference " << worst);
}

TEST_CASE("hermitian: the spectrum is even in the gyricity", "[hermitian]") {
  std::mt19937_64 rng(102);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 10; ++n) {
      const Parameters<double> p = random_parameters(rng, base);
      const Matrix6<double> K = frame_tip_stiffness(p);
      const double Omega = log_uniform(rng, 1.0, 3000.0);
      const std::array<double, 6> plus = hermitian_eigenfrequencies(K, p, Omega);
      const std::array<double, 6> minus = hermitian_eigenfrequencies(K, p, -Omega);
      const double d = max_relative(minus, plus);
      INFO("base " << to_string(base) << " set " << n << " Ω " << Omega << ": " << d);
      REQUIRE(d < 1e-12);
      for (int i = 0; i < 5; ++i) REQUIRE(plus[i] < plus[i + 1]);
      REQUIRE(plus[0] > 0);
    }
  }
}

TEST_CASE("hermitian: the inertia count of P(ω) counts the roots below ω", "[hermitian]") {
  std::mt19937_64 rng(103);
  std::uniform_real_distribution<double> unit(0, 1);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 10; ++n) {
      const Parameters<double> p = random_parameters(rng, base);
      const Matrix6<double> K = frame_tip_stiffness(p);
      const double Omega = n % 3 == 0 ? 0.0 : log_uniform(rng, 1.0, 2000.0);
      const std::array<double, 6> w = hermitian_eigenfrequencies(K, p, Omega);
      INFO("base " << to_string(base) << " set " << n << " Ω " << Omega);
      REQUIRE(inertia_count(dynamic_stiffness(K, p, 1e-3 * w[0], Omega)) == 0);
      REQUIRE(inertia_count(dynamic_stiffness(K, p, 1.5 * w[5], Omega)) == 6);
      int tried = 0;
      while (tried < 30) {
        const double omega = w[0] * std::pow(2 * w[5] / w[0], unit(rng)) / 2;
        const bool near_root = std::any_of(
            w.begin(), w.end(), [omega](double r) { return std::abs(omega - r) <= 1e-6 * r; });
        if (near_root) continue;
        ++tried;
        const int count = inertia_count(dynamic_stiffness(K, p, omega, Omega));
        INFO("ω " << omega << ": inertia " << count << ", roots below " << count_below(w, omega));
        REQUIRE(count == count_below(w, omega));
      }
    }
  }
}

TEST_CASE("hermitian: P(ω) is singular at every root and the count steps there", "[hermitian]") {
  std::mt19937_64 rng(104);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 8; ++n) {
      Parameters<double> p = random_parameters(rng, base);
      if (n == 0) p = Parameters<double>{};
      p.base = base;
      const Matrix6<double> K = frame_tip_stiffness(p);
      const double Omega = n == 0 ? 400.0 : log_uniform(rng, 1.0, 2000.0);
      const std::array<double, 6> w = hermitian_eigenfrequencies(K, p, Omega);
      for (int i = 0; i < 6; ++i) {
        const auto P = dynamic_stiffness(K, p, w[i], Omega);
        const auto es = linalg::self_adjoint(P, Eigen::EigenvaluesOnly);
        const double smallest = es.eigenvalues().cwiseAbs().minCoeff();
        const double norm = es.eigenvalues().cwiseAbs().maxCoeff();
        INFO("base " << to_string(base) << " set " << n << " root " << i << " ω " << w[i]
                     << ": min |eig P| / ||P|| = " << smallest / norm);
        REQUIRE(smallest / norm < 1e-13);
        // A sign change of one eigenvalue of P brackets the root to 1e-9 relative.
        REQUIRE(inertia_count(dynamic_stiffness(K, p, w[i] * (1 - 1e-9), Omega)) == i);
        REQUIRE(inertia_count(dynamic_stiffness(K, p, w[i] * (1 + 1e-9), Omega)) == i + 1);
      }
    }
  }
}

TEST_CASE("hermitian: limits at very large gyricity", "[hermitian]") {
  std::mt19937_64 rng(105);
  for (BaseKind base : kBases) {
    for (int n = 0; n < 5; ++n) {
      Parameters<double> p = n == 0 ? Parameters<double>{} : random_parameters(rng, base);
      p.base = base;
      const Matrix6<double> K = frame_tip_stiffness(p);
      const double Omega = 1e5;
      const std::array<double, 6> w = hermitian_eigenfrequencies(K, p, Omega);
      INFO("base " << to_string(base) << " set " << n);
      // Nutation: the top branch tends to I1 Ω / I0.
      const double nutation = p.I1 * Omega / p.I0;
      INFO("top root " << w[5] << " vs I1 Ω / I0 = " << nutation);
      REQUIRE(std::abs(w[5] / nutation - 1) < 1e-3);
      // The gyroscope locks θx, θy: the middle four tend to the pencil on (u, v, w, θz). The
      // locked rows are kept as decoupled entries c on the diagonal, which puts their
      // eigenvalues far above the rest (and reuses the 6x6 solvers).
      const LD c = 1e4L * LD(K.cwiseAbs().maxCoeff());
      Matrix6<LD> Kr = K.cast<LD>();
      Matrix6<LD> Mr = spinner_mass(p).cast<LD>().asDiagonal();
      for (int i : {dof::theta_x, dof::theta_y}) {
        Kr.row(i).setZero();
        Kr.col(i).setZero();
        Kr(i, i) = c;
        Mr(i, i) = 1;
      }
      const auto ev = perpgyro_test::pencil_eigenvalues(Kr, Mr);
      for (int i = 0; i < 4; ++i) {
        const double mu = double(std::sqrt(ev(i)));
        INFO("middle root " << i + 1 << ": " << w[i + 1] << " vs locked " << mu);
        REQUIRE(std::abs(w[i + 1] / mu - 1) < 1e-3);
      }
      // Precession: ω_min Ω → sqrt(det K_c) / I1, K_c the Schur complement of K on (θx, θy),
      // det K_c = det K / det K_r, and the padded K_r above has determinant c² det K_r.
      const auto det = [](const Matrix6<LD>& A) {
        const Matrix6<LD> Lf = A.llt().matrixL();
        return Lf.diagonal().prod() * Lf.diagonal().prod();
      };
      const double precession =
          double(std::sqrt(det(K.cast<LD>()) * c * c / det(Kr))) / (p.I1 * Omega);
      INFO("lowest root " << w[0] << " vs precession " << precession);
      REQUIRE(std::abs(w[0] / precession - 1) < 1e-3);
    }
  }
}

TEST_CASE("hermitian: the paper's reference cases", "[hermitian]") {
  // Reference roots from an independent 40-digit multiprecision evaluation of det Q supplied
  // with the model derivation (the polynomial route, not this one).
  struct Case {
    BaseKind base;
    double Omega;
    std::array<double, 6> roots;
  };
  const Case cases[] = {
      {BaseKind::clamped,
       0,
       {33.6849702772, 36.9708716226, 50.1919031198, 210.675506619, 227.160459088, 678.816977222}},
      {BaseKind::clamped,
       400,
       {6.39034786575, 50.0918490808, 177.914589103, 215.195406864, 243.806168540, 679.591892004}},
      {BaseKind::log_plate,
       0,
       {32.0839305943, 33.5887620939, 43.7574664959, 162.556134224, 170.221098199, 436.253980779}},
  };
  for (const Case& c : cases) {
    Parameters<double> p;  // Table 1, L = 0.5
    p.base = c.base;
    const std::array<double, 6> w = hermitian_eigenfrequencies(frame_tip_stiffness(p), p, c.Omega);
    const double d = max_relative(w, c.roots);
    INFO(to_string(c.base) << " Ω " << c.Omega << ": max relative difference " << d);
    WARN(to_string(c.base) << " Ω " << c.Omega << ": max relative difference " << d);
    REQUIRE(d < 1e-9);

    // The same in long double throughout.
    Parameters<LD> q = detail::cast_parameters<LD>(p);
    const std::array<LD, 6> wl = hermitian_eigenfrequencies(frame_tip_stiffness(q), q, LD(c.Omega));
    for (int i = 0; i < 6; ++i) {
      const LD rel = std::abs(wl[i] - LD(c.roots[i])) / LD(c.roots[i]);
      INFO("long double root " << i << ": relative difference " << double(rel));
      REQUIRE(rel < 1e-9L);
      // Agreement with the double route is at the double's level, not the reference's.
      REQUIRE(std::abs(wl[i] - LD(w[i])) / wl[i] < 1e-14L);
    }
  }
}
