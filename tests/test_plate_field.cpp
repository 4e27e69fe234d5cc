// The plate's field: its edge conditions evaluated at r = R and at the inclusion against the
// X-beam's own base motion, biharmonicity by finite differences on a polar grid, and the
// plate's stiffness from its strain energy against the closed-form springs (paper B5, B6, B8).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <random>

#include <perpgyro/plate/field.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using cd = std::complex<double>;

namespace {

constexpr double pi = 3.14159265358979323846;

std::vector<Parameters<double>> plate_sets(std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Parameters<double>> out;
  for (BaseKind base : {BaseKind::circular_plate, BaseKind::log_plate}) {
    Parameters<double> p;
    p.base = base;
    out.push_back(p);
    for (int i = 0; i < 3; ++i) out.push_back(perpgyro_test::random_parameters(g, base));
  }
  return out;
}

// Polar Laplacian by central differences, step h in r and k in θ.
template <class F>
cd laplacian(const F& f, double r, double t, double h, double k) {
  const cd c = f(r, t);
  const cd frr = (f(r + h, t) - 2. * c + f(r - h, t)) / (h * h);
  const cd fr = (f(r + h, t) - f(r - h, t)) / (2 * h);
  const cd ftt = (f(r, t + k) - 2. * c + f(r, t - k)) / (k * k);
  return frr + fr / r + ftt / (r * r);
}

}  // namespace

TEST_CASE("plate field: clamped at r = R, moving with the X-beam's base at r = a",
          "[plate_field]") {
  for (const Parameters<double>& p : plate_sets(61)) {
    const Solver<double> solver(p);
    const ModeShapes<double> shapes(p);
    for (double Om : {0.0, 400.0})
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        const PlateField<double> f = plate_field(p, m);
        // the base motion as the X-beam's fields give it at x = −H
        const CVector6<double> qb = x_beam_kinematics(m.x_beam, -p.H);
        const double size = std::abs(qb(0)) + p.a_x * (std::abs(qb(4)) + std::abs(qb(5)));
        const double a = p.a_x, R = p.R, h = 1e-4 * a;
        // second-order one-sided differences at the two edges
        auto out_slope = [&](double r, double t, double step) {
          return (-3. * f(r, t) + 4. * f(r + step, t) - f(r + 2 * step, t)) / (2 * step);
        };
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch);
        for (int i = 0; i < 16; ++i) {
          const double t = 2 * pi * i / 16, y = a * std::cos(t), z = a * std::sin(t);
          // rigid motion of the inclusion: u = U_p + θy z − θz y, radial slope θy sin θ − θz cos θ
          const cd rigid = qb(0) + qb(4) * z - qb(5) * y;
          const cd rigid_slope = qb(4) * std::sin(t) - qb(5) * std::cos(t);
          REQUIRE(std::abs(f(a, t) - rigid) < 1e-12 * size);
          REQUIRE(std::abs(out_slope(a, t, h) - rigid_slope) < 1e-6 * size / a);
          REQUIRE(std::abs(f.radial_slope(a, t) - rigid_slope) < 1e-10 * size / a);
          REQUIRE(std::abs(f(R, t)) < 1e-12 * size);
          REQUIRE(std::abs(out_slope(R, t, -h)) < 1e-6 * size / a);
          REQUIRE(std::abs(f.radial_slope(R, t)) < 1e-10 * size / (R - a));
        }
      }
  }
}

TEST_CASE("plate field: biharmonic on a polar grid", "[plate_field]") {
  for (const Parameters<double>& p : plate_sets(62)) {
    const auto m = modes(p, 400.0)[2];
    const PlateField<double> f = plate_field(p, m);
    const double a = p.a_x, R = p.R;
    auto u = [&](double r, double t) { return f(r, t); };
    const double h = 2e-3 * (R - a), k = 2e-3 * 2 * pi;
    auto lap = [&](double r, double t) { return laplacian(u, r, t, h, k); };
    // a polynomial that is not biharmonic, ∇⁴ r⁴ = 64, shows the check can fail
    auto r4 = [&](double r, double) { return cd(std::pow(r / R, 4) * std::abs(f(a, 0.0))); };
    auto lap_r4 = [&](double r, double t) { return laplacian(r4, r, t, h, k); };
    double worst = 0, worst_r4 = 1e300;
    for (int i = 1; i < 12; ++i)
      for (int j = 0; j < 12; ++j) {
        const double r = a + (R - a) * (0.05 + 0.9 * i / 12.0), t = 2 * pi * j / 12;
        // compare ∇⁴u with the size of the terms it is made of: |∇²u| / (r ℓ) with ℓ = R − a
        const double terms = std::abs(lap(r, t)) / (r * (R - a)) + 1e-300;
        worst = std::max(worst, std::abs(laplacian(lap, r, t, h, k)) / terms);
        const double terms_r4 = std::abs(lap_r4(r, t)) / (r * (R - a));
        worst_r4 = std::min(worst_r4, std::abs(laplacian(lap_r4, r, t, h, k)) / terms_r4);
      }
    INFO(to_string(p.base) << ": ∇⁴u relative " << worst << ", for r⁴ " << worst_r4);
    REQUIRE(worst < 1e-2);  // finite-difference truncation and rounding
    REQUIRE(worst_r4 > 0.1);
  }
}

TEST_CASE("plate field: its strain energy gives the circular plate's springs (B5, B6, B8)",
          "[plate_field]") {
  // A rigid inclusion moving rigidly leaves no Gaussian-curvature term in the Kirchhoff energy,
  // so k = D ∫∫ (∇²u)² dA for a unit axial or tilt motion; ∇²u by finite differences,
  // the integral by Simpson's rule in ln r (the field varies on the scale of r near a).
  std::mt19937_64 g(63);
  for (int n = 0; n < 4; ++n) {
    Parameters<double> p;
    p.base = BaseKind::circular_plate;
    if (n > 0) p = perpgyro_test::random_parameters(g, BaseKind::circular_plate);
    if (n == 3) p.a_x = 0.3 * p.R;  // a large inclusion, where B5-B8 differ from the log form
    const BaseSprings<double> s = base_springs(p);
    const double D = p.plate_rigidity(), a = p.a_x, R = p.R;
    const AnnulusShapes<double> sh = annulus_shapes(a, R);
    for (int kind = 0; kind < 2; ++kind) {
      PlateField<double> f;
      f.shapes = sh;
      f.U_p = kind == 0 ? 1.0 : 0.0;
      f.phi_y = 0;
      f.phi_z = kind == 1 ? 1.0 : 0.0;
      auto u = [&](double r, double t) { return f(r, t); };
      const int nr = 400, nt = 64;
      const double s0 = std::log(a), s1 = std::log(R), ds = (s1 - s0) / nr;
      double energy = 0;
      for (int i = 0; i <= nr; ++i) {
        const double r = std::exp(s0 + i * ds), h = 1e-4 * r;
        const double w = (i == 0 || i == nr) ? 1 : (i % 2 ? 4 : 2);
        double ring = 0;
        for (int j = 0; j < nt; ++j) {
          const double t = 2 * pi * j / nt;
          ring += std::norm(laplacian(u, r, t, h, 1e-3)) * (2 * pi / nt);
        }
        energy += w * ring * r * r;  // dA = r dr dθ = r² ds dθ
      }
      const double k = D * energy * ds / 3;
      const double expect = kind == 0 ? s.k_axial : s.k_tilt_y;  // a circle: k_tilt_y = k_tilt_z
      INFO((kind == 0 ? "axial" : "tilt") << " a/R = " << a / R << ": energy " << k
                                          << ", closed form " << expect);
      REQUIRE(k == Approx(expect).epsilon(1e-5));
    }
  }
}

TEST_CASE("plate field: the crest travels the other way when the spin is reversed",
          "[plate_field]") {
  Parameters<double> p;
  p.base = BaseKind::circular_plate;
  for (double Om : {65.0, 400.0, 1600.0}) {
    const auto plus = modes(p, Om), minus = modes(p, -Om);
    for (int k = 0; k < 6; ++k) {
      const PlateField<double> fp = plate_field(p, plus[k]), fm = plate_field(p, minus[k]);
      INFO("Omega " << Om << " branch " << k + 1);
      REQUIRE(fp.travel_sense() != 0);
      REQUIRE(fm.travel_sense() == -fp.travel_sense());
      // the crest of the n = 1 part, followed over a quarter period, moves in that sense
      const double r = 0.5 * (p.a_x + p.R);
      auto crest = [&](const PlateField<double>& f, double phase) {
        PlateField<double> tilt_only = f;
        tilt_only.U_p = 0;
        double best = -1e300, at = 0;
        for (int j = 0; j < 3600; ++j) {
          const double t = 2 * pi * j / 3600, v = tilt_only.at_phase(r, t, phase);
          if (v > best) best = v, at = t;
        }
        return at;
      };
      const double d = std::remainder(crest(fp, 0.3) - crest(fp, 0.0), 2 * pi);
      REQUIRE((d > 0 ? 1 : -1) == fp.travel_sense());
    }
  }
  // at Ω = 0 the plate pattern stands
  for (const Mode<double>& m : modes(p, 0.0)) REQUIRE(plate_field(p, m).travel_sense() == 0);
}

TEST_CASE("plate field: refused where there is no circular plate", "[plate_field]") {
  Parameters<double> p;  // clamped
  const Mode<double> m = modes(p, 100.0)[0];
  REQUIRE_THROWS_AS(plate_field(p, m), std::invalid_argument);
  REQUIRE_THROWS_AS(annulus_shapes(0.5, 0.4), std::invalid_argument);
}
