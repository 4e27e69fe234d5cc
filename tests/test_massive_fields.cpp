// Fields along beams with mass (docs/equations.md §26.9), against routes that share nothing
// with the field's construction: central differences of the field itself for the member's
// equations, the member's dynamic stiffness (bending_coefficients) for its end forces, the
// massless mode shapes (polynomial fields, analysis/modes.hpp) as rho -> 0, and the balance of
// loads at the junction, the base springs and the spinner.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <perpgyro/analysis/massive_fields.hpp>
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/model/member.hpp>
#include <perpgyro/solve/massive.hpp>
#include <perpgyro/solve/model_solver.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using C = std::complex<double>;
using perpgyro_test::log_uniform;

namespace {

double max_abs(const CVector6<double>& a, int first, int n) {
  return a.segment(first, n).cwiseAbs().maxCoeff();
}

// A member of given length whose bending λ = βℓ is `lambda` at ω = 1 (the rod wavenumbers
// follow from the same density).
Member<double> member_at(double lambda, double radius, double length) {
  Member<double> m = circular_member(radius, 70e9, 26e9, 1.0, length);
  // β⁴ = ρA ω² / EI: scale both masses by the factor that puts λ where asked
  const double want = std::pow(lambda / length, 4) * m.section.EI;
  const double f = want / m.rhoA;
  m.rhoA *= f;
  m.rhoJ *= f;
  return m;
}

MemberField<double>::Ends random_ends(std::mt19937_64& g, double length) {
  std::normal_distribution<double> n(0, 1);
  MemberField<double>::Ends e;
  for (int i = 0; i < 12; ++i) {
    const double scale = (i % 6) < 3 ? 1.0 : 1.0 / length;  // rotations ~ displacement / ℓ
    e(i) = C(n(g), n(g)) * scale;
  }
  return e;
}

}  // namespace

TEST_CASE("member field: end values, end forces by the dynamic stiffness, the member's ODEs",
          "[massive_fields]") {
  std::mt19937_64 g(20261223);
  double worst_end = 0, worst_force = 0, worst_ode = 0;
  // λ across the series basis (< 2), the switch, the exponential basis, and far beyond cosh's
  // range in double (λ = 800)
  for (double lambda : {0.0, 1e-3, 0.3, 1.0, 1.999, 2.001, 3.7, 10.3, 41.0, 800.0}) {
    const double l = log_uniform(g, 0.1, 3), radius = l * log_uniform(g, 0.002, 0.05);
    const Member<double> m = member_at(lambda, radius, l);
    const double omega = 1;
    const MemberField<double>::Ends ends = random_ends(g, l);
    const MemberField<double> f(m, omega, ends);
    INFO("lambda " << lambda << " length " << l);
    // (c) end values: the nodal displacements
    const CVector6<double> q0 = f.kinematics(0), q1 = f.kinematics(l);
    const double scale = ends.cwiseAbs().maxCoeff();
    for (int i = 0; i < 6; ++i) {
      worst_end = std::max({worst_end, std::abs(q0(i) - ends(i)) / scale,
                            std::abs(q1(i) - ends(i + 6)) / scale});
      REQUIRE(std::abs(q0(i) - ends(i)) < 1e-12 * scale);
      REQUIRE(std::abs(q1(i) - ends(i + 6)) < 1e-12 * scale);
    }
    // (c) end forces: f1 = −R(0), f2 = R(ℓ) equal D(ω)·ends, D from bending_coefficients
    if (lambda < 700) {  // D's entries overflow nowhere, but λ³ e^λ-sized terms cancel there
      const detail::Matrix12<double> D = member_dynamic_stiffness(m, omega);
      const Eigen::Matrix<C, 12, 1> want = D.cast<C>() * ends;
      Eigen::Matrix<C, 12, 1> got;
      got << -f.resultants(0), f.resultants(l);
      const double fs = (D.cwiseAbs() * ends.cwiseAbs()).maxCoeff();
      worst_force = std::max(worst_force, (got - want).cwiseAbs().maxCoeff() / fs);
      REQUIRE((got - want).cwiseAbs().maxCoeff() < 1e-10 * fs);
    }
    // (b) the ODEs, by a fourth-order central difference of the field on a step well inside
    // the shortest wavelength: each derivative against the quantity it must equal
    const Section<double>& X = m.section;
    const double h = l / (400 * std::max(1.0, lambda));
    const double w2A = m.rhoA * omega * omega, w2J = m.rhoJ * omega * omega;
    // the difference and its rounding floor, a few ε of the differenced values over h
    struct Diff {
      C value;
      double floor;
    };
    const auto d_ds = [&](auto fn, double s, int i) {
      const C a = fn(s + 2 * h)(i), b = fn(s + h)(i), c = fn(s - h)(i), d = fn(s - 2 * h)(i);
      const double big = std::max({std::abs(a), std::abs(b), std::abs(c), std::abs(d)});
      return Diff{(-a + 8. * b - 8. * c + d) / (12 * h), 8e-16 * big / h};
    };
    const auto kin = [&](double s) { return f.kinematics(s); };
    const auto res = [&](double s) { return f.resultants(s); };
    std::vector<double> points;
    for (int j = 1; j < 8; ++j) points.push_back(l * j / 8.0);
    if (lambda > 10) points.push_back(l / lambda);  // inside the end's boundary layer
    for (double s : points) {
      const CVector6<double> q = kin(s), r = res(s);
      INFO("s / l " << s / l);
      struct Check {
        Diff lhs;
        C rhs;
      };
      // u′ = N/EA, N′ = −ρAω²u; θx′ = T/GJ, T′ = −ρJω²θx; v′ = θz, θz′ = Mz/EI, Mz′ = −Vy,
      // Vy′ = −ρAω²v (EI v⁗ = ρAω² v); w′ = −θy, θy′ = My/EI, My′ = Vz, Vz′ = −ρAω²w
      const Check checks[] = {
          {d_ds(kin, s, 0), r(0) / X.EA},       {d_ds(res, s, 0), -w2A * q(0)},
          {d_ds(kin, s, 3), r(3) / X.GJ},       {d_ds(res, s, 3), -w2J * q(3)},
          {d_ds(kin, s, 1), q(5)},              {d_ds(kin, s, 5), r(5) / X.EI},
          {d_ds(res, s, 5), -r(1)},             {d_ds(res, s, 1), -w2A * q(1)},
          {d_ds(kin, s, 2), -q(4)},             {d_ds(kin, s, 4), r(4) / X.EI},
          {d_ds(res, s, 4), r(2)},              {d_ds(res, s, 2), -w2A * q(2)}};
      // each relation relative to its own derivative's size along the member (its values
      // over the member times the wavenumber)
      int i = 0;
      for (const Check& c : checks) {
        INFO("relation " << i++);
        const double size = std::max(std::abs(c.lhs.value), std::abs(c.rhs));
        if (size > 1e9 * c.lhs.floor)  // far above the rounding floor: the truncation error
          worst_ode = std::max(worst_ode, std::abs(c.lhs.value - c.rhs) / size);
        REQUIRE(std::abs(c.lhs.value - c.rhs) <= 1e-7 * size + c.lhs.floor);
      }
    }
  }
  WARN("largest errors: end values " << worst_end << ", end forces " << worst_force
                                     << ", ODE relations " << worst_ode);
}

TEST_CASE("member field: the two bending bases agree at the switch, and large lambda is finite",
          "[massive_fields]") {
  std::mt19937_64 g(7);
  const double l = 1.3;
  const MemberField<double>::Ends ends = random_ends(g, l);
  const MemberField<double> below(member_at(2 * (1 - 1e-13), 0.02, l), 1.0, ends);
  const MemberField<double> above(member_at(2 * (1 + 1e-13), 0.02, l), 1.0, ends);
  for (double s : {0.0, 0.2, 0.5, 0.9, 1.3}) {
    const CVector6<double> a = below.kinematics(s), b = above.kinematics(s);
    const CVector6<double> ra = below.resultants(s), rb = above.resultants(s);
    for (int i = 0; i < 6; ++i) {
      REQUIRE(std::abs(a(i) - b(i)) < 1e-11 * ends.cwiseAbs().maxCoeff());
      REQUIRE(std::abs(ra(i) - rb(i)) < 1e-10 * ra.cwiseAbs().maxCoeff());
    }
  }
  // λ = 5000: cosh λ is far out of range, the field is not
  const MemberField<double> far(member_at(5000, 0.02, l), 1.0, ends);
  for (double s : {0.0, 1e-4, 0.65, l})
    REQUIRE(far.resultants(s).allFinite());
}

TEST_CASE("massive modes: the massless mode shapes return as rho -> 0", "[massive_fields]") {
  // docs/equations.md §26.9 against §21 and §23.7: junction, tip, base, both beams' kinematics
  // and resultants, clamped and plate bases, at 90° and other angles
  double worst = 0;
  const double tol = 1e-7;
  for (BaseKind base : {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate})
    for (double angle : {90.0, 60.0, 135.0, 180.0}) {
      Parameters<double> p;
      p.base = base;
      p.junction_angle = angle;
      Parameters<double> light = p;
      light.rho_x = light.rho_z = 1e-6;
      const Solver<double> s0(p);
      const ModeShapes<double> shapes(s0);
      const MassiveSolver<double> ml(light);
      for (double Om : {80.0, 400.0, 1600.0}) {
        const auto exact = shapes.modes(s0.solve(Om));
        const auto got = massive_modes(ml, ml.solve(Om, 6));
        for (int k = 0; k < 6; ++k) {
          const Mode<double>& e = exact[k];
          const MassiveMode<double>& m = got[k];
          INFO(to_string(base) << " angle " << angle << " Omega " << Om << " branch " << k + 1);
          REQUIRE(m.status == Status::ok);
          REQUIRE(m.has_vector());
          REQUIRE(m.omega == Approx(e.omega).epsilon(1e-9));
          // the same normalisation (largest junction unknown 1): compared directly, each
          // kind of quantity (translations, rotations, forces, moments) relative to its
          // largest value along the massless frame, so that the components a plane's
          // decoupling makes zero are measured against the mode's size, not their own
          std::vector<double> xs, zs;
          for (int j = 0; j <= 8; ++j) {
            xs.push_back(-p.H * (1 - j / 8.0));
            zs.push_back(p.L * j / 8.0);
          }
          double scale[4] = {0, 0, 0, 0};  // translation, rotation, force, moment
          for (int j = 0; j <= 8; ++j) {
            const CVector6<double> qx = x_beam_kinematics(e.x_beam, xs[j]);
            const CVector6<double> qz = e.z_beam.kinematics(zs[j]);
            const CVector6<double> fx = x_beam_resultants(p, e.x_beam, xs[j]);
            const CVector6<double> fz = e.z_beam.resultants(p, zs[j]);
            scale[0] = std::max({scale[0], max_abs(qx, 0, 3), max_abs(qz, 0, 3)});
            scale[1] = std::max({scale[1], max_abs(qx, 3, 3), max_abs(qz, 3, 3)});
            scale[2] = std::max({scale[2], max_abs(fx, 0, 3), max_abs(fz, 0, 3)});
            scale[3] = std::max({scale[3], max_abs(fx, 3, 3), max_abs(fz, 3, 3)});
          }
          // a kind the mode does not have at all (at 180°, no translation in a torsion mode):
          // measured against its partner over the frame's size
          const double size = p.H + p.L;
          scale[1] = std::max(scale[1], scale[0] / size);
          scale[0] = std::max(scale[0], scale[1] * size);
          scale[3] = std::max(scale[3], scale[2] * size);
          scale[2] = std::max(scale[2], scale[3] / size);
          // both are scaled so that the largest junction unknown is 1, but a circular whirl
          // (at 180°) has two of the same size: the massive mode is carried onto the massless
          // one by the complex factor that fits their junctions best
          const C fit = m.junction.dot(e.junction) / m.junction.squaredNorm();
          const auto close = [&](const CVector6<double>& a, const CVector6<double>& b, int kind,
                                 double tol) {
            const int first = kind % 2 == 0 ? 0 : 3;
            const double err = (fit * a - b).segment(first, 3).cwiseAbs().maxCoeff() / scale[kind];
            worst = std::max(worst, err);
            REQUIRE(err <= tol);
          };
          close(m.junction, e.junction, 0, tol);
          close(m.junction, e.junction, 1, tol);
          close(m.tip, e.tip, 0, tol);
          close(m.tip, e.tip, 1, tol);
          if (base != BaseKind::clamped) {
            REQUIRE(std::abs(fit * m.U_p - e.U_p) <= tol * scale[0]);
            REQUIRE(std::abs(fit * m.phi_y - e.phi_y) <= tol * scale[1]);
            REQUIRE(std::abs(fit * m.phi_z - e.phi_z) <= tol * scale[1]);
          } else {
            REQUIRE(m.U_p == C(0));
            REQUIRE(m.phi_y == C(0));
            REQUIRE(m.phi_z == C(0));
          }
          for (int j = 0; j <= 8; ++j) {
            const double x = xs[j], z = zs[j];
            for (int kind : {0, 1}) {
              close(m.x_kinematics(x), x_beam_kinematics(e.x_beam, x), kind, tol);
              close(m.z_kinematics(z), e.z_beam.kinematics(z), kind, tol);
            }
            for (int kind : {2, 3}) {
              close(m.x_resultants(x), x_beam_resultants(p, e.x_beam, x), kind, tol);
              close(m.z_resultants(z), e.z_beam.resultants(p, z), kind, tol);
            }
          }
          // the labels where the orbit is more than rounding (a torsion mode at 180° moves
          // the tip along no orbit at all, and its label is that of rounding)
          const double noise = 1e-9 * scale[0], tilt_noise = 1e-9 * scale[1];
          if (e.tip_orbit.major > noise) REQUIRE(m.whirl == e.whirl);
          if (e.junction_orbit.major > noise) REQUIRE(m.junction_whirl == e.junction_whirl);
          if (e.axis_orbit.major > tilt_noise) REQUIRE(m.axis_whirl == e.axis_whirl);
        }
      }
    }
  WARN("largest relative difference from the massless modes: " << worst);
}

TEST_CASE("massive modes: loads balance at the junction, the base and the spinner",
          "[massive_fields]") {
  // random sets, densities and junction angles on clamped and plate bases; the first 30
  // branches, beams' own modes among them
  std::mt19937_64 g(26);
  double worst = 0, worst_tip = 0;
  int sets = 0;
  while (sets < 9) {
    const BaseKind base = perpgyro_test::closed_form_bases[sets % 3];
    Parameters<double> p = perpgyro_test::random_parameters(g, base);
    p.rho_x = log_uniform(g, 100, 20000);
    p.rho_z = log_uniform(g, 100, 20000);
    p.junction_angle = std::uniform_real_distribution<double>(40, 180)(g);
    try {
      p.validate();
    } catch (const ParameterError&) {
      continue;  // the tip would reach the base plane
    }
    ++sets;
    const MassiveSolver<double> solver(p);
    const BaseSprings<double> springs = base_springs(p);
    const double Om = log_uniform(g, 1, 3000);
    const auto modes = massive_modes(solver, solver.solve(Om, 30));
    for (const MassiveMode<double>& m : modes) {
      INFO(to_string(base) << " set " << sets << " angle " << p.junction_angle << " branch "
                           << m.branch << " omega " << m.omega);
      REQUIRE(m.has_vector());
      // the field's ends are the nodes, in each output frame
      const Eigen::Matrix3d Tt = m.turned.transpose();
      const auto tipframe = [&](const CVector6<double>& q) {
        CVector6<double> out;
        out << Tt.cast<C>() * q.head<3>(), Tt.cast<C>() * q.tail<3>();
        return out;
      };
      const double amp = m.nodes.cwiseAbs().maxCoeff();
      REQUIRE((m.x_kinematics(-p.H) - m.nodes.segment<6>(0)).cwiseAbs().maxCoeff() < 1e-12 * amp);
      REQUIRE((m.x_kinematics(0) - m.junction).cwiseAbs().maxCoeff() < 1e-12 * amp);
      REQUIRE((m.z_kinematics(0) - tipframe(m.junction)).cwiseAbs().maxCoeff() < 1e-12 * amp);
      REQUIRE((m.z_kinematics(p.L) - m.tip).cwiseAbs().maxCoeff() < 1e-12 * amp);
      // the size of the forces and moments along the frame: the scale of each balance
      double Fs = 0, Ms = 0;
      for (int j = 0; j <= 16; ++j) {
        const CVector6<double> a = m.x_resultants(-p.H * j / 16.0);
        const CVector6<double> b = m.z_resultants(p.L * j / 16.0);
        Fs = std::max({Fs, max_abs(a, 0, 3), max_abs(b, 0, 3)});
        Ms = std::max({Ms, max_abs(a, 3, 3), max_abs(b, 3, 3)});
      }
      const auto relative = [&](const CVector6<double>& r) {
        return std::max(max_abs(r, 0, 3) / Fs, max_abs(r, 3, 3) / Ms);
      };
      const auto balance = [&](const CVector6<double>& r) {  // junction and base
        const double e = relative(r);
        worst = std::max(worst, e);
        return e;
      };
      // (d) junction: the X-beam's end load equals the Z-beam's, both in the tip frame
      REQUIRE(balance(tipframe(m.x_resultants(0)) - m.z_resultants(0)) < 1e-8);
      // the spinner: the Z-beam's tip load is the spinner's inertia, (ω²M − iωΩG) d, up to
      // P(ω)d = λ d, λ the condensed pencil's eigenvalue nearest 0 (D_tip from the frame's
      // condensation, §26.4): ω is a root only to rel_tol, and near a pole of D_tip (a high
      // branch whose tip hardly moves) P changes fast with ω
      const Matrix6<std::complex<double>> inertia =
          dynamic_stiffness(Matrix6<double>::Zero().eval(), p, m.omega, Om);
      using LD = long double;
      const auto& frame = solver.frame();
      const Matrix6<std::complex<LD>> P = dynamic_stiffness(
          frame.state(LD(m.omega)).D_tip, frame.parameters(), LD(m.omega), LD(Om));
      const double lambda = static_cast<double>(
          Eigen::SelfAdjointEigenSolver<Matrix6<std::complex<LD>>>(P, Eigen::EigenvaluesOnly)
              .eigenvalues()
              .cwiseAbs()
              .minCoeff());
      const double allowed = 1e-8 + 2 * lambda * std::max(max_abs(m.tip, 0, 3) / Fs,
                                                          max_abs(m.tip, 3, 3) / Ms);
      const double tip_error = relative(m.z_resultants(p.L) + inertia * m.tip);
      worst_tip = std::max(worst_tip, tip_error / allowed);
      REQUIRE(tip_error < allowed);
      // the base: held DOFs do not move, the springs carry the rest (F_x = k_a U_p,
      // M_y = k_y θy, M_z = k_z θz on the beam's face at the base)
      const CVector6<double> rb = m.x_resultants(-p.H);
      CVector6<double> rest = CVector6<double>::Zero();
      if (springs.clamped) {
        REQUIRE(m.nodes.segment<6>(0).cwiseAbs().maxCoeff() == 0);
      } else {
        rest(0) = rb(0) - springs.k_axial * m.nodes(dof::u);
        rest(4) = rb(4) - springs.k_tilt_y * m.nodes(dof::theta_y);
        rest(5) = rb(5) - springs.k_tilt_z * m.nodes(dof::theta_z);
        REQUIRE(balance(rest) < 1e-8);
        REQUIRE(m.nodes(dof::v) == C(0));
        REQUIRE(m.nodes(dof::w) == C(0));
        REQUIRE(m.nodes(dof::theta_x) == C(0));
        // the plate is driven by that base motion (§4.1: θy = −φ_y, θz = φ_z)
        const PlateField<double> pf = plate_field(p, m);
        REQUIRE(pf.U_p == m.nodes(dof::u));
        REQUIRE(pf.phi_y == -m.nodes(dof::theta_y));
        REQUIRE(pf.phi_z == m.nodes(dof::theta_z));
      }
    }
  }
  WARN("largest imbalance at the junction and base: " << worst
                                       << "; the spinner's, relative to its bound: "
                                       << worst_tip << " (bound 1e-8 + 2|lambda| |d|)");
}

TEST_CASE("massive modes: no usable root, no vector", "[massive_fields]") {
  Parameters<double> p;
  p.rho_x = p.rho_z = 2700;
  const MassiveSolver<double> solver(p);
  const MassiveMode<double> m = massive_mode(solver, 100.0, 0.0, 1, Status::failed);
  REQUIRE(!m.has_vector());
  REQUIRE(std::isnan(m.U_p.real()));
  p.base = BaseKind::log_plate;
  REQUIRE_THROWS_AS(plate_field(p, m), ParameterError);
  // the parallel gyroscope's frame has no Z-beam to carry the fields
  Parameters<double> q;
  q.rho_x = 2700;
  const MassiveSolver<double> parallel(q, {}, Model::parallel);
  REQUIRE_THROWS_AS(massive_mode(parallel, 100.0, 0.0), ParameterError);
}
