// Mode shapes: the null vector of Q against the frame model's Hermitian P, the beam fields
// against the conditions they were built from (evaluated at the ends and along the beams), the
// spin-reversal and Ω = 0 symmetries of the whirl, and the nutation / precession limits.
#include <catch2/catch.hpp>

#include <complex>
#include <random>

#include <Eigen/Dense>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/analysis/modes.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using perpgyro_test::closed_form_bases;
using perpgyro_test::parameter_sets;
using cd = std::complex<double>;

namespace {

double scale_of(const CVector6<double>& x) { return x.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("modes: the null vector's residual is at rounding level", "[modes]") {
  for (const Parameters<double>& p : parameter_sets(51, 3)) {
    const ModeShapes<double> shapes(p);
    const Solver<double> solver(p);
    for (double Om : {0.0, 65.0, 400.0, 1600.0}) {
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch << " status "
                               << to_string(m.status));
        REQUIRE(m.status == Status::ok);
        REQUIRE(m.residual < 1e-13);
        // the raw Q as well, without equilibration
        const Matrix6<cd> Q = shapes.q_matrix()(m.omega, Om);
        const double raw = (Q * m.junction).norm() /
                           (Q.jacobiSvd().singularValues()(0) * m.junction.norm());
        INFO("raw residual " << raw);
        REQUIRE(raw < 1e-11);  // weaker: the rows' scales differ by up to 1e8
        // normalised: largest component real and 1
        int k = 0;
        REQUIRE(m.junction.cwiseAbs().maxCoeff(&k) == Approx(1.0).epsilon(1e-15));
        REQUIRE(m.junction(k).imag() == 0.0);
      }
    }
  }
}

TEST_CASE("modes: the tip motion is the null vector of the frame model's Hermitian P",
          "[modes]") {
  // P = K − ω²M + iωΩG with K from the frame model (an independent assembly); its eigenvector
  // of the eigenvalue nearest zero, in the mass-scaled form, must be parallel to A r.
  for (const Parameters<double>& p : parameter_sets(52, 2)) {
    const Matrix6<double> K = frame_tip_stiffness(p);
    const ModeShapes<double> shapes(p);
    const Solver<double> solver(p);
    const Vector6<double> mass = spinner_mass(p);
    const Vector6<double> d = mass.cwiseSqrt().cwiseInverse();
    for (double Om : {0.0, 400.0, 1600.0})
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        const Matrix6<cd> P = d.cast<cd>().asDiagonal() * dynamic_stiffness(K, p, m.omega, Om) *
                              d.cast<cd>().asDiagonal();
        const auto es = linalg::self_adjoint(P);
        int k = 0;
        es.eigenvalues().cwiseAbs().minCoeff(&k);
        const CVector6<double> y_P = es.eigenvectors().col(k);
        const CVector6<double> y = mass.cwiseSqrt().cast<cd>().asDiagonal() * m.tip;  // M^½ x
        const double cosine = std::abs(y_P.dot(y)) / (y_P.norm() * y.norm());
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch);
        REQUIRE(1 - cosine < 1e-9);
      }
  }
}

TEST_CASE("modes: the beam fields meet the junction, base and tip conditions", "[modes]") {
  for (const Parameters<double>& p : parameter_sets(53, 3)) {
    const ModeShapes<double> shapes(p);
    const Solver<double> solver(p);
    const BaseSprings<double> springs = base_springs(p);
    const auto X = p.x_section();
    for (double Om : {0.0, 400.0}) {
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch);
        const double H = p.H, L = p.L;
        const CVector6<double> r = m.junction;
        // junction kinematics: both beams move with the junction
        const CVector6<double> qx0 = x_beam_kinematics(m.x_beam, 0.0);
        const CVector6<double> qz0 = m.z_beam.kinematics(0.0);
        REQUIRE((qx0 - r).cwiseAbs().maxCoeff() < 1e-14);
        REQUIRE((qz0 - r).cwiseAbs().maxCoeff() < 1e-14);
        // junction balance: the X-beam's end loads are the Z-beam's start loads
        const CVector6<double> fx0 = x_beam_resultants(p, m.x_beam, 0.0);
        const CVector6<double> fz0 = m.z_beam.resultants(p, 0.0);
        REQUIRE((fx0 - fz0).cwiseAbs().maxCoeff() < 1e-12 * scale_of(fx0));

        // base: lateral translations and twist held; axial translation and tilts as reported
        const CVector6<double> qb = x_beam_kinematics(m.x_beam, -H);
        const CVector6<double> fb = x_beam_resultants(p, m.x_beam, -H);
        const double lengths = std::max(H, L) * scale_of(r);
        REQUIRE(std::abs(qb(dof::v)) < 1e-14 * lengths);
        REQUIRE(std::abs(qb(dof::w)) < 1e-14 * lengths);
        REQUIRE(std::abs(qb(dof::theta_x)) < 1e-14 * scale_of(r));
        REQUIRE(std::abs(qb(dof::u) - m.U_p) < 1e-14 * lengths);
        REQUIRE(std::abs(qb(dof::theta_y) + m.phi_y) < 1e-14 * scale_of(r));  // θy = −φ_y
        REQUIRE(std::abs(qb(dof::theta_z) - m.phi_z) < 1e-14 * scale_of(r));  // θz = φ_z
        if (springs.clamped) {
          REQUIRE(m.U_p == cd(0));
          REQUIRE(m.phi_y == cd(0));
          REQUIRE(m.phi_z == cd(0));
        } else {
          // spring laws: EA u′ = k_a U_p, EI v″ = k_r φ_z, EI w″ = k_r φ_y at x = −H
          const double fs = scale_of(fb);
          REQUIRE(std::abs(fb(dof::u) - springs.k_axial * m.U_p) < 1e-12 * fs);
          REQUIRE(std::abs(fb(dof::theta_z) - springs.k_tilt_z * m.phi_z) < 1e-12 * fs);
          REQUIRE(std::abs(-fb(dof::theta_y) - springs.k_tilt_y * m.phi_y) < 1e-12 * fs);
          REQUIRE(std::abs(fb(dof::u) - X.EA * (x_beam_kinematics(m.x_beam, -H + 1e-3)(0) -
                                                qb(0)) / 1e-3) < 1e-6 * fs);
        }

        // tip: the Z-beam's end loads are the spinner's inertia loads on the beam,
        // F = mω² (u, v, w), M_x = I0ω²θx − iωΩI1 θy, M_y = I0ω²θy + iωΩI1 θx, M_z = Iz ω²θz
        const CVector6<double> qt = m.z_beam.kinematics(L);
        const CVector6<double> ft = m.z_beam.resultants(p, L);
        const double w2 = m.omega * m.omega;
        const cd g(0, m.omega * Om * p.I1);
        CVector6<double> inertia;
        inertia << p.m * w2 * qt(0), p.m * w2 * qt(1), p.m * w2 * qt(2),
            p.I0 * w2 * qt(3) - g * qt(4), p.I0 * w2 * qt(4) + g * qt(3), p.Iz() * w2 * qt(5);
        const double ts = std::max(scale_of(ft), scale_of(fx0));
        // each balance, in the equilibrated rows, against ‖Q̂‖₂ ‖ŷ‖ (the residual's scale):
        // single rows of the raw Q can carry up to 3e-8 of their own terms' size
        const Equilibration<double>& e = shapes.equilibration();
        const Matrix6<cd> Qs = e.row.cast<cd>().asDiagonal() * shapes.q_matrix()(m.omega, Om) *
                               e.col.cast<cd>().asDiagonal();
        const double bound = Qs.jacobiSvd().singularValues()(0) *
                             (e.col.cwiseInverse().cast<cd>().asDiagonal() * r).norm();
        for (int i = 0; i < 6; ++i) {
          INFO("tip row " << i + 1 << ": " << e.row(i) * std::abs(ft(i) - inertia(i)) / bound);
          REQUIRE(e.row(i) * std::abs(ft(i) - inertia(i)) <= 1e-13 * bound);
        }
        REQUIRE((qt - m.tip).cwiseAbs().maxCoeff() < 1e-14 * lengths);

        // along each beam: a massless segment is in static equilibrium (constant force,
        // moment changing by the lever arm), and the rotations are the slopes
        for (double t : {0.25, 0.5, 0.9}) {
          const double x = -H * t, z = L * t;
          const CVector6<double> fx = x_beam_resultants(p, m.x_beam, x);
          const CVector6<double> fz = m.z_beam.resultants(p, z);
          REQUIRE((fx.head<3>() - fx0.head<3>()).cwiseAbs().maxCoeff() < 1e-12 * ts);
          REQUIRE((fz.head<3>() - fz0.head<3>()).cwiseAbs().maxCoeff() < 1e-12 * ts);
          // X-beam, Δ = −x from x to 0: M_y(0) = M_y(x) + Δ F_z, M_z(0) = M_z(x) − Δ F_y
          REQUIRE(std::abs(fx0(4) - fx(4) - (-x) * fx0(2)) < 1e-11 * ts);
          REQUIRE(std::abs(fx0(5) - fx(5) + (-x) * fx0(1)) < 1e-11 * ts);
          REQUIRE(std::abs(fx0(3) - fx(3)) < 1e-11 * ts);
          // Z-beam, Δ = z from 0 to z: M_x(z) = M_x(0) + Δ F_y, M_y(z) = M_y(0) − Δ F_x
          REQUIRE(std::abs(fz(3) - fz0(3) - z * fz0(1)) < 1e-11 * ts);
          REQUIRE(std::abs(fz(4) - fz0(4) + z * fz0(0)) < 1e-11 * ts);
          REQUIRE(std::abs(fz(5) - fz0(5)) < 1e-11 * ts);
          // slopes by central differences: X-beam θy = −w′, θz = v′; Z-beam θx = −v′, θy = u′
          const double h = 1e-4 * std::min(H, L);
          const CVector6<double> dx =
              (x_beam_kinematics(m.x_beam, x + h) - x_beam_kinematics(m.x_beam, x - h)) / (2 * h);
          const CVector6<double> dz =
              (m.z_beam.kinematics(z + h) - m.z_beam.kinematics(z - h)) / (2 * h);
          const CVector6<double> qx = x_beam_kinematics(m.x_beam, x);
          const CVector6<double> qz = m.z_beam.kinematics(z);
          const double tol = 1e-7 * (scale_of(r) + (scale_of(qx) + scale_of(qz)) / std::min(H, L));
          REQUIRE(std::abs(qx(4) + dx(2)) < tol);
          REQUIRE(std::abs(qx(5) - dx(1)) < tol);
          REQUIRE(std::abs(qz(3) + dz(1)) < tol);
          REQUIRE(std::abs(qz(4) - dz(0)) < tol);
        }
      }
    }
  }
}

TEST_CASE("modes: orbit geometry", "[modes]") {
  // circle turning from axis 1 to axis 2: (cos ωt, sin ωt) = Re[(1, −i) e^{iωt}]
  Orbit<double> o = orbit(cd(1), cd(0, -1));
  REQUIRE(o.sense == 1);
  REQUIRE(o.ellipticity == Approx(1.0));
  o = orbit(cd(0, 2), cd(-1));  // (−2 sin ωt, −cos ωt): from +2 axis-1 at ωt = −π/2 ... clockwise
  REQUIRE(o.sense == -1);
  REQUIRE(o.major == Approx(2.0));
  REQUIRE(o.minor == Approx(1.0));
  o = orbit(cd(3, 3), cd(-1, -1));  // one phase: a line
  REQUIRE(o.sense == 0);
  REQUIRE(o.ellipticity < 1e-15);
  REQUIRE(whirl_of(orbit(cd(1), cd(0, -1)), -5.0) == Whirl::backward);
  REQUIRE(whirl_of(orbit(cd(1), cd(0, -1)), 5.0) == Whirl::forward);
  // the semi-axes by sampling the orbit
  const cd a(0.3, -1.2), b(0.7, 0.4);
  o = orbit(a, b);
  double rmax = 0, rmin = 1e9;
  for (int i = 0; i < 100000; ++i) {
    const double t = 2 * 3.14159265358979 * i / 100000;
    const double x = std::real(a * std::polar(1.0, t)), y = std::real(b * std::polar(1.0, t));
    rmax = std::max(rmax, std::hypot(x, y));
    rmin = std::min(rmin, std::hypot(x, y));
  }
  REQUIRE(o.major == Approx(rmax).epsilon(1e-8));
  REQUIRE(o.minor == Approx(rmin).epsilon(1e-8));
}

TEST_CASE("modes: at Omega = 0 every mode is linear", "[modes]") {
  for (const Parameters<double>& p : parameter_sets(54, 4)) {
    for (const Mode<double>& m : modes(p, 0.0)) {
      INFO(to_string(p.base) << " branch " << m.branch);
      REQUIRE(m.status == Status::ok);
      REQUIRE(m.tip_orbit.ellipticity < 1e-9);
      REQUIRE(m.junction_orbit.ellipticity < 1e-9);
      REQUIRE(m.axis_orbit.ellipticity < 1e-9);
      REQUIRE(m.whirl == Whirl::linear);
      REQUIRE(m.junction_whirl == Whirl::linear);
      REQUIRE(m.axis_whirl == Whirl::linear);
    }
  }
}

TEST_CASE("modes: reversing the spin reverses every orbit, not the whirl labels", "[modes]") {
  for (const Parameters<double>& p : parameter_sets(55, 3)) {
    for (double Om : {65.0, 400.0, 1600.0}) {
      const auto plus = modes(p, Om), minus = modes(p, -Om);
      for (int k = 0; k < 6; ++k) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << k + 1);
        REQUIRE(minus[k].omega == Approx(plus[k].omega).epsilon(1e-12));
        REQUIRE(minus[k].tip_orbit.sense == -plus[k].tip_orbit.sense);
        REQUIRE(minus[k].junction_orbit.sense == -plus[k].junction_orbit.sense);
        REQUIRE(minus[k].axis_orbit.sense == -plus[k].axis_orbit.sense);
        REQUIRE(minus[k].whirl == plus[k].whirl);
        REQUIRE(minus[k].axis_whirl == plus[k].axis_whirl);
        REQUIRE(minus[k].tip_orbit.ellipticity ==
                Approx(plus[k].tip_orbit.ellipticity).epsilon(1e-6).margin(1e-12));
        // the base tilts (the plate's travelling crest) turn the other way too
        if (is_plate(p.base) && plus[k].axis_orbit.sense != 0)
          REQUIRE(orbit(minus[k].phi_z, minus[k].phi_y).sense ==
                  -orbit(plus[k].phi_z, plus[k].phi_y).sense);
      }
    }
  }
}

TEST_CASE("modes: nutation whirls forward, precession backward (docs/model.md)", "[modes]") {
  // Large Ω: the θx-θy block K_c θ − ω² I0 θ + iωΩ I1 J θ = 0 (J = [[0, 1], [−1, 0]]).
  // Nutation, ω ≈ I1Ω/I0: inertia and gyroscopic terms balance, I0 ω θ = i Ω I1 J θ, so
  // θ ∝ (i, 1): a circle turning from θx to θy, i.e. about +z with the spin: forward.
  // Precession, ω → 0: stiffness and gyroscopic terms balance, K_c θ = −iωΩ I1 J θ; in the
  // principal axes of K_c (k₁, k₂), θ₂/θ₁ = i k₁/(ωΩI1) with ωΩI1 = √(k₁k₂): against the
  // spin, with axis ratio √(k_min/k_max).
  for (const Parameters<double>& p : parameter_sets(56, 4)) {
    const Solver<double> solver(p);
    const double top0 = solver.solve(0.0).roots[5].omega;
    const double Om = 200 * top0 * p.I0 / p.I1;  // nutation far above every other branch
    const auto ms = ModeShapes<double>(p).modes(solver.solve(Om));
    INFO(to_string(p.base) << " Omega " << Om);
    const Mode<double>& nutation = ms[5];
    const Mode<double>& precession = ms[0];
    REQUIRE(nutation.axis_whirl == Whirl::forward);
    REQUIRE(nutation.axis_orbit.ellipticity > 0.999);
    REQUIRE(precession.axis_whirl == Whirl::backward);
    // the tip, driven through the beam by the tilting spinner, follows the spin axis
    REQUIRE(nutation.whirl == Whirl::forward);
    REQUIRE(precession.whirl == Whirl::backward);
    // the precession's axis ratio from the frame model's K condensed on (θx, θy)
    const Matrix6<double> K = frame_tip_stiffness(p);
    Eigen::Matrix<double, 4, 4> Krr;
    Eigen::Matrix<double, 4, 2> Krc;
    const int rest[4] = {0, 1, 2, 5}, rot[2] = {3, 4};
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) Krr(i, j) = K(rest[i], rest[j]);
      for (int j = 0; j < 2; ++j) Krc(i, j) = K(rest[i], rot[j]);
    }
    Eigen::Matrix2d Kc;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) Kc(i, j) = K(rot[i], rot[j]);
    Kc -= Krc.transpose() * Krr.ldlt().solve(Krc);
    const Eigen::Vector2d k = linalg::self_adjoint(Eigen::MatrixXd(Kc)).eigenvalues();
    REQUIRE(precession.axis_orbit.ellipticity == Approx(std::sqrt(k(0) / k(1))).epsilon(1e-3));
    REQUIRE(precession.omega * Om == Approx(std::sqrt(k(0) * k(1)) / p.I1).epsilon(1e-3));
  }
  // and already at the paper's largest gyricity
  for (BaseKind base : closed_form_bases) {
    Parameters<double> p;
    p.base = base;
    const auto ms = modes(p, 1600.0);
    REQUIRE(ms[5].whirl == Whirl::forward);
    REQUIRE(ms[5].axis_whirl == Whirl::forward);
    REQUIRE(ms[0].whirl == Whirl::backward);
    REQUIRE(ms[0].axis_whirl == Whirl::backward);
  }
}

TEST_CASE("modes: a repeated root gives a status, not a vector", "[modes]") {
  // Tune the torsional inertia until an out-of-plane frequency equals an in-plane one at
  // Ω = 0 (the groups decouple there, docs/equations.md §10.4): a double root.
  Parameters<double> p;
  // clamped Table 1: in-plane 36.971, 227.160, 678.817; out-of-plane 33.685, 50.192, 210.676.
  // Lowering I_z sends the out-of-plane 210.676 up through the in-plane 227.160.
  auto gap = [&](double Iz) {
    Parameters<double> q = p;
    q.I_z = Iz;
    const auto s = eigenfrequencies(q, 0.0);
    return std::pair<double, double>(s.roots[3].omega, s.roots[4].omega);
  };
  // Bisect on the number of eigenfrequencies below the in-plane 227.16 (which does not depend
  // on I_z): it drops by one where the out-of-plane branch passes it.
  const double w_in = eigenfrequencies(p, 0.0).roots[4].omega;
  auto below = [&](double Iz) {
    Parameters<double> q = p;
    q.I_z = Iz;
    int n = 0;
    for (const auto& r : eigenfrequencies(q, 0.0).roots) n += r.omega < w_in * (1 - 1e-13);
    return n;
  };
  double lo = 0.01, hi = 2.0;
  const int n_lo = below(lo);
  REQUIRE(n_lo != below(hi));
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = (lo + hi) / 2;
    (below(mid) == n_lo ? lo : hi) = mid;
  }
  const auto [w4, w5] = gap(lo);
  p.I_z = lo;
  const ModeShapes<double> shapes(p);
  const Root<double> r4 = eigenfrequencies(p, 0.0).roots[3];
  const Mode<double> m4 = shapes.mode(w4, 0.0, 4, r4.status);
  INFO("I_z = " << lo << ": " << w4 << ", relative gap " << (w5 - w4) / w5 << ", separation "
                << m4.separation << ", root " << to_string(r4.status));
  REQUIRE(std::abs(w5 - w4) < 1e-8 * w5);
  REQUIRE(m4.status == r4.status);
  if (r4.status != Status::multiple) {  // two roots the solver tells apart: a vector (a mix)
    REQUIRE(m4.separation < ModeShapes<double>::close_threshold);
    REQUIRE(m4.residual < 1e-10);
  }
  // the solver's `multiple` alone decides that there is no single mode
  const Mode<double> m = shapes.mode(w4, 0.0, 4, Status::multiple);
  REQUIRE(m.status == Status::multiple);
  REQUIRE(std::isnan(m.junction(0).real()));
  REQUIRE(m.whirl == Whirl::undetermined);
}

TEST_CASE("modes: a mode's status is its root's, as a sweep writes it", "[modes]") {
  // Issue 17: badly scaled sets whose roots are well apart (a_x = 3e-5 m; Ω = 1e12 rad/s)
  // have a tiny separation; the modes must not call those roots multiple.
  struct Case {
    double a_x, gyricity;
  };
  for (const Case c : {Case{3e-5, 10.0}, Case{0.02, 1e12}, Case{0.02, 400.0}}) {
    Parameters<double> p;
    p.a_x = c.a_x;
    const Solver<double> solver(p);
    const Spectrum<double, 6> s = solver.solve(c.gyricity);
    const auto ms = ModeShapes<double>(solver).modes(s);
    for (int k = 0; k < 6; ++k) {
      INFO("a_x " << c.a_x << ", Omega " << c.gyricity << ", branch " << k + 1 << ": root "
                  << to_string(s.roots[k].status) << ", mode " << to_string(ms[k].status)
                  << ", separation " << ms[k].separation);
      // roots well apart: the solver's verdict, not a tie
      if (k > 0) REQUIRE(s.roots[k].omega > s.roots[k - 1].omega * (1 + 1e-6));
      REQUIRE(s.roots[k].status != Status::multiple);
      REQUIRE(ms[k].status == s.roots[k].status);
      REQUIRE(std::isfinite(ms[k].junction(0).real()));  // a vector for every usable root
    }
  }
}

TEST_CASE("modes at other angles: at 90 the flexibility route gives the paper's fields",
          "[modes][angle]") {
  // AngledBeams with K from the angled flexibility (docs/equations.md §23.2, not the paper's Q)
  // and the tip motion of the paper's mode: the junction, the Z-beam's fields and resultants
  for (const Parameters<double>& p : parameter_sets(57, 2)) {
    const ModeShapes<double> shapes(p);
    const Solver<double> solver(p);
    const BaseSprings<double> s = shapes.springs();
    const AngledBeams<double> beams(p, s, linalg::inverse(angled_tip_flexibility(p, s)));
    for (double Om : {0.0, 300.0, 1600.0})
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        INFO(to_string(p.base) << " Omega " << Om << " branch " << m.branch);
        const CVector6<double> r = beams.junction(m.tip);
        REQUIRE((r - m.junction).norm() <= 1e-9 * scale_of(m.junction));
        const ZBeamMode<double> z = beams.z_beam(m.junction, m.tip);
        for (double zeta : {0.0, 0.3 * p.L, 0.8 * p.L, p.L}) {
          const CVector6<double> q = z.kinematics(zeta), q0 = m.z_beam.kinematics(zeta);
          REQUIRE((q - q0).norm() <= 1e-9 * q0.norm());
          const CVector6<double> f = z.resultants(p, zeta), f0 = m.z_beam.resultants(p, zeta);
          REQUIRE((f - f0).norm() <= 1e-8 * f0.norm());
        }
      }
  }
}

TEST_CASE("modes at other angles: the tip's motion, the junction's balance, continuity",
          "[modes][angle]") {
  std::mt19937_64 g(5151);
  int n = 0;
  for (Parameters<double> p : parameter_sets(58, 2)) {
    std::uniform_real_distribution<double> angle(20, 180);
    do p.junction_angle = angle(g);
    while (!(p.H - p.L * std::cos(p.junction_angle * M_PI / 180) > 0.05 * p.H));
    const ModeShapes<double> shapes(p);
    const Solver<double> solver(p);
    const Matrix6<double> K = frame_tip_stiffness(p);  // formulation B: its own assembly
    const Matrix6<double> K_X = junction_stiffness(p, shapes.springs());
    const Matrix6<double> Lam = tip_frame_6(p);
    for (double Om : {0.0, 250.0, 1600.0})
      for (const Mode<double>& m : shapes.modes(solver.solve(Om))) {
        INFO(to_string(p.base) << " angle " << p.junction_angle << " Omega " << Om << " branch "
                               << m.branch);
        ++n;
        REQUIRE(m.status == Status::ok);
        REQUIRE(m.residual < 1e-12);
        int k = 0;
        REQUIRE(m.junction.cwiseAbs().maxCoeff(&k) == Approx(1.0).epsilon(1e-15));
        // the Z-beam's tip, by its cubics, solves the tip's equation of motion of the frame
        const Matrix6<cd> P = dynamic_stiffness(K, p, m.omega, Om);
        const double norm_P = linalg::self_adjoint(P, Eigen::EigenvaluesOnly)
                                  .eigenvalues()
                                  .cwiseAbs()
                                  .maxCoeff();
        REQUIRE((P * m.tip).norm() <= 1e-9 * norm_P * m.tip.norm());
        // the junction's balance: the X-beam's top load is the Z-beam's resultant at ζ = 0
        const CVector6<double> fx = K_X.cast<cd>() * m.junction;
        const CVector6<double> fz = Lam.transpose().cast<cd>() * m.z_beam.resultants(p, 0.0);
        REQUIRE((fx - fz).norm() <= 1e-9 * fx.norm());
        // the beams meet: the X-beam's top is the junction, the Z-beam starts there
        REQUIRE((x_beam_kinematics(m.x_beam, 0.0) - m.junction).norm() <= 1e-12);
        REQUIRE((Lam.transpose().cast<cd>() * m.z_beam.kinematics(0.0) - m.junction).norm() <=
                1e-12);
      }
  }
  REQUIRE(n > 0);
}
