// The plate's field: its edge conditions evaluated at r = R and at the inclusion against the
// X-beam's own base motion, biharmonicity by finite differences on a polar grid, the
// plate's stiffness from its strain energy against the closed-form springs (paper B5, B6, B8),
// and the radial shapes against a 100-digit evaluation of the closed form of §22 from a thin
// ring (a/R = 1 − 1e-12) to a tiny inclusion (a/R = 1e-8).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <Eigen/LU>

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

// The closed form of docs/equations.md §22 as written (A + B ρ² + C ln ρ + D ρ² ln ρ and
// E ρ + F ρ³ + G/ρ + K ρ ln ρ), solved and summed in 100 digits at the exact double inputs. It
// cancels: its coefficients grow as (1 − a/R)^−3 on a thin ring and as (a/R)^−2 for a tiny
// inclusion, so it keeps at least 60 of its 100 digits over the ranges tested.
using mp = boost::multiprecision::number<boost::multiprecision::cpp_bin_float<100>,
                                         boost::multiprecision::et_off>;

struct ReferenceShapes {
  mp a, R;
  Eigen::Matrix<mp, 4, 1> axi, tilt;
  ReferenceShapes(double a_, double R_) : a(a_), R(R_) {
    const mp e = a / R, le = log(e);
    Eigen::Matrix<mp, 4, 4> A0, A1;
    A0 << 1, e * e, le, e * e * le, 0, 2 * e, 1 / e, 2 * e * le + e, 1, 1, 0, 0, 0, 2, 1, 1;
    A1 << e, e * e * e, 1 / e, e * le, 1, 3 * e * e, -1 / (e * e), le + 1, 1, 1, 1, 0, 1, 3, -1, 1;
    axi = A0.fullPivLu().solve(Eigen::Matrix<mp, 4, 1>(1, 0, 0, 0));
    tilt = A1.fullPivLu().solve(Eigen::Matrix<mp, 4, 1>(e, 1, 0, 0));
  }
  // f₀, f₀′, f₁, f₁′ at r
  std::array<mp, 4> operator()(double r_) const {
    const mp q = mp(r_) / R, l = log(q);
    const auto& c = axi;
    const auto& t = tilt;
    return {c(0) + c(1) * q * q + c(2) * l + c(3) * q * q * l,
            (2 * c(1) * q + c(2) / q + c(3) * (2 * q * l + q)) / R,
            R * (t(0) * q + t(1) * q * q * q + t(2) / q + t(3) * q * l),
            t(0) + 3 * t(1) * q * q - t(2) / (q * q) + t(3) * (l + 1)};
  }
};

// A plate of radius R round an inclusion of ratio ε, or (thin = true) of gap δ = 1 − a/R taken
// exactly: a = R − δ R.
std::pair<double, double> ring(double R, double value, bool thin) {
  return {thin ? R - value * R : value * R, R};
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

TEST_CASE("plate field: f0, f1 and their slopes against 100 digits, a/R from 1e-8 to 1 - 1e-12",
          "[plate_field]") {
  // ε either side of u = ln(R/a) = 2 and 1, where the forms of §22.1 switch
  const double small[] = {1e-8, 1e-6, 1e-4, 1e-2, 0.1, 0.1353352832366126, 0.1353352832366128,
                          0.3, 0.3678794411714423, 0.5, 0.7, 0.9};
  const double gaps[] = {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  const char* names[4] = {"f0", "f0'", "f1", "f1'"};
  double worst = 0, worst_pointwise = 0;
  for (double R : {1.0, 0.75})
    for (int thin = 0; thin < 2; ++thin)
      for (double v : thin ? std::vector<double>(std::begin(gaps), std::end(gaps))
                           : std::vector<double>(std::begin(small), std::end(small))) {
        const auto [a, Rr] = ring(R, v, thin);
        const AnnulusShapes<double> sh = annulus_shapes(a, Rr);
        const ReferenceShapes ref(a, Rr);
        // r from a to R evenly, and evenly in ln r (a tiny inclusion's boundary layer)
        std::vector<double> rs{a, Rr};
        for (int i = 1; i < 100; ++i) {
          rs.push_back(a + (Rr - a) * i / 100);
          if (!thin) rs.push_back(a * std::pow(Rr / a, i / 100.0));
        }
        std::vector<std::array<mp, 4>> exact;
        std::array<double, 4> scale{};
        for (double r : rs) {
          exact.push_back(ref(r));
          for (int k = 0; k < 4; ++k)
            scale[k] = std::max(scale[k], std::abs(static_cast<double>(exact.back()[k])));
        }
        for (std::size_t i = 0; i < rs.size(); ++i) {
          const std::array<double, 2> f0 = sh.f0(rs[i]), f1 = sh.f1(rs[i]);
          const double got[4] = {f0[0], f0[1], f1[0], f1[1]};
          for (int k = 0; k < 4; ++k) {
            const double x = static_cast<double>(exact[i][k]);
            const double err = static_cast<double>(abs(mp(got[k]) - exact[i][k]));
            INFO((thin ? "1 - a/R = " : "a/R = ") << v << ", R = " << R << ", r = " << rs[i]
                                               << ": " << names[k] << " " << got[k] << ", exact "
                                               << x);
            // relative to the shape's largest value on the ring ...
            REQUIRE(err <= 1e-12 * scale[k]);
            worst = std::max(worst, err / scale[k]);
            // ... and pointwise for the deflections, away from the double zero at the rim
            if ((k == 0 || k == 2) && std::abs(x) > 1e-3 * scale[k]) {
              REQUIRE(err <= 1e-12 * std::abs(x));
              worst_pointwise = std::max(worst_pointwise, err / std::abs(x));
            }
          }
        }
      }
  WARN("worst error relative to the scale " << worst << ", pointwise " << worst_pointwise);
}

TEST_CASE("plate field: exact edge values on a thin ring; finite for a/R = 1e-300",
          "[plate_field]") {
  for (double d : {1e-3, 1e-9, 1e-12, 0x1p-52}) {
    const double R = 0.75, a = R - d * R;
    const AnnulusShapes<double> sh = annulus_shapes(a, R);
    INFO("1 - a/R = " << d);
    // the rigid inclusion's motion and the clamped rim, to the last bit
    REQUIRE(sh.f0(a)[0] == 1);
    REQUIRE(sh.f0(a)[1] == 0);
    REQUIRE(sh.f1(a)[0] == a);
    REQUIRE(sh.f1(a)[1] == 1);
    for (double v : {sh.f0(R)[0], sh.f0(R)[1], sh.f1(R)[0], sh.f1(R)[1]}) REQUIRE(v == 0);
  }
  // g(s) = f₁/r and 1 − g(u − s) (s = ln(r/a), u = ln(R/a)) solve the same problem: f₁/r = 1/2
  // at r = √(aR), for every a/R; down to 1e-300, where no exponential may overflow. There f₀
  // differs from 1 by O(a/R · ln(R/a)).
  for (double e : {1e-300, 1e-100, 1e-8, 0.3}) {
    const AnnulusShapes<double> sh = annulus_shapes(e, 1.0);
    const double r = std::sqrt(e);
    INFO("a/R = " << e);
    REQUIRE(sh.f1(r)[0] / r == Approx(0.5).epsilon(1e-14));
    if (e < 1e-50) REQUIRE(sh.f0(r)[0] == Approx(1).epsilon(1e-15));
    REQUIRE(std::isfinite(sh.f1(r)[1]));
    REQUIRE(std::isfinite(sh.f0(r)[1]));
  }
}

TEST_CASE("plate field: strain energy of unit motions gives the springs, thin ring to 1e-8",
          "[plate_field]") {
  // k = D ∫∫ (∇²u)² dA (as above) from the analytic slopes: ∇²f₀ = f₀″ + f₀′/r and, for the
  // tilt's cos θ f₁, f₁″ + f₁′/r − f₁/r², with f″ by a central difference of f′ and Simpson's
  // rule in r (thin ring) or ln r.
  struct Case {
    double value;
    bool thin;
  };
  for (const Case c : {Case{1e-8, false}, Case{1e-4, false}, Case{0.3, false}, Case{1e-3, true},
                       Case{1e-7, true}, Case{1e-10, true}}) {
    Parameters<double> p;
    p.base = BaseKind::circular_plate;
    const auto [a, R] = ring(p.R, c.value, c.thin);
    p.a_x = a;
    const BaseSprings<double> s = base_springs(p);
    const AnnulusShapes<double> sh = annulus_shapes(a, R);
    const double D = p.plate_rigidity();
    const int n = 4000;  // Simpson's error at a/R = 1e-8 (ln r over 18.4): 1e-9
    double axial = 0, tilt = 0;
    for (int i = 0; i <= n; ++i) {
      const double r = c.thin ? a + (R - a) * i / n : a * std::pow(R / a, double(i) / n);
      const double h = 2e-5 * std::min(r, R - a), rp = r + h, rm = r - h;
      const double d2f0 = (sh.f0(rp)[1] - sh.f0(rm)[1]) / (rp - rm);
      const double d2f1 = (sh.f1(rp)[1] - sh.f1(rm)[1]) / (rp - rm);
      const double l0 = d2f0 + sh.f0(r)[1] / r, l1 = d2f1 + sh.f1(r)[1] / r - sh.f1(r)[0] / (r * r);
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      const double jac = c.thin ? r : r * r;  // dA / (dθ dx): x = r or ln r
      axial += w * 2 * pi * l0 * l0 * jac;
      tilt += w * pi * l1 * l1 * jac;
    }
    const double dx = c.thin ? (R - a) / n : std::log(R / a) / n;
    INFO((c.thin ? "1 - a/R = " : "a/R = ") << c.value << ": axial " << D * axial * dx / 3 / s.k_axial - 1
                                            << ", tilt " << D * tilt * dx / 3 / s.k_tilt_y - 1);
    REQUIRE(D * axial * dx / 3 == Approx(s.k_axial).epsilon(1e-7));
    REQUIRE(D * tilt * dx / 3 == Approx(s.k_tilt_y).epsilon(1e-7));
  }
}
