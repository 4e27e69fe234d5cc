// Sensitivities with beams with mass (analysis/massive_sensitivity.hpp, docs/equations.md
// §26.12) against central differences of the certified solver's roots (solved to 1e-15) and,
// with massless beams, against the massless models' own sensitivities (§20), which differentiate
// the tip flexibility instead of the dynamic stiffness; for the perpendicular gyroscope and the
// parallel one (§26.11).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "massive_tolerance.hpp"
#include <perpgyro/analysis/crossings.hpp>
#include <perpgyro/analysis/massive_sensitivity.hpp>
#include <perpgyro/solve/model_solver.hpp>

using namespace perpgyro;

namespace {

SolverOptions tight() {
  SolverOptions o;
  o.rel_tol = 1e-15;
  return o;
}

// dω_k/dp by central differences of relative step 1e-6: truncation and the roots' 1e-15 are
// both near 1e-9 of ω/p.
double central_difference(const Parameters<double>& p, const ParameterSpec<double>& spec,
                          double Om, int k, Model model = Model::perpendicular) {
  const double v = p.*(spec.field), h = v * 1e-6;
  Parameters<double> a = p, b = p;
  a.*(spec.field) = v + h;
  b.*(spec.field) = v - h;
  const double wa = MassiveSolver<double>(a, tight(), model).solve(Om, k + 1).roots[k].omega;
  const double wb = MassiveSolver<double>(b, tight(), model).solve(Om, k + 1).roots[k].omega;
  return (wa - wb) / (2 * h);
}

// dω_k/dΩ: the branch's slope by central differences, Ω ± 1e-3.
double slope_difference(const MassiveSolver<double>& solver, double Om, int k) {
  const double h = 1e-3;
  return (solver.solve(Om + h, 8).roots[k].omega - solver.solve(Om - h, 8).roots[k].omega) /
         (2 * h);
}

}  // namespace

TEST_CASE("sensitivities with mass: every parameter against central differences", "[massive]") {
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate}) {
    Parameters<double> p;
    p.base = base;
    p.rho_x = 2700, p.rho_z = 1200;
    const double Om = 150;
    const MassiveSolver<double> solver(p, tight());
    const MassiveSpectrum<double> r = solver.solve(Om, 8);
    REQUIRE(perpgyro_test::resolved(r, 1e-13));
    for (int k : {0, 2, 5, 7}) {
      const double w = r.roots[k].omega;
      const RootSensitivity<double> d = massive_sensitivity(solver, w, Om);
      REQUIRE(d.status == Status::ok);
      // the gyricity: the branch slope
      const double slope = slope_difference(solver, Om, k);
      CHECK(std::abs(d[Sensitivity::gyricity] - slope) <= 1e-7 * (std::abs(slope) + w / Om));
      for (int i = 1; i < sensitivity_count; ++i) {
        const Sensitivity s = static_cast<Sensitivity>(i);
        if (!has_massive_sensitivity(s)) {
          CHECK(std::isnan(d[s]));
          continue;
        }
        const ParameterSpec<double>& spec = parameter_row<double>(i - 1);
        if (spec.plate && base == BaseKind::clamped) {
          CHECK(d[s] == 0);  // the clamped base has no plate
          continue;
        }
        const double fd = central_difference(p, spec, Om, k);
        INFO(to_string(base) << " branch " << k + 1 << " d omega / d " << spec.option << ": "
                             << d[s] << " vs " << fd);
        // on the scale ω/p of a parameter that moves ω by its own order
        CHECK(std::abs(d[s] - fd) <= 1e-6 * std::abs(fd) + 1e-8 * w / std::abs(p.*(spec.field)));
      }
    }
  }
}

TEST_CASE("sensitivities with mass: the junction angle away from 90 degrees", "[massive]") {
  // the Z-beam and the tip frame turn together (§26.12): against central differences at 60
  // and 135 degrees, on a plate, where the turn couples every block of the tip
  const ParameterSpec<double>& spec = *sensitivity_parameter(Sensitivity::junction_angle);
  for (double angle : {60.0, 135.0}) {
    Parameters<double> p;
    p.base = BaseKind::circular_plate;
    p.rho_x = 2700, p.rho_z = 7800;
    p.junction_angle = angle;
    const double Om = 220;
    const MassiveSolver<double> solver(p, tight());
    const MassiveSpectrum<double> r = solver.solve(Om, 9);
    REQUIRE(perpgyro_test::resolved(r, 1e-13));
    for (int k = 0; k < 9; ++k) {
      const double w = r.roots[k].omega;
      const RootSensitivity<double> d = massive_sensitivity(solver, w, Om);
      REQUIRE(d.status == Status::ok);
      const double fd = central_difference(p, spec, Om, k);
      INFO("angle " << angle << " branch " << k + 1 << ": " << d[Sensitivity::junction_angle]
                    << " vs " << fd);
      CHECK(std::abs(d[Sensitivity::junction_angle] - fd) <= 1e-6 * std::abs(fd) + 1e-8 * w / angle);
    }
  }
}

TEST_CASE("sensitivities with mass: massless beams give the massless sensitivities", "[massive]") {
  for (BaseKind base : {BaseKind::clamped, BaseKind::log_plate}) {
    Parameters<double> p;
    p.base = base;
    const Solver<double> massless(p);
    const SensitivitySolver<Solver<double>> reference(massless);
    const MassiveSolver<double> solver(p, tight());
    for (double Om : {0.0, 80.0, 400.0}) {
      const auto sp = massless.solve(Om);
      const auto ref = reference.at(sp);
      const MassiveSpectrum<double> r = solver.solve(Om, 6);
      for (int k = 0; k < 6; ++k) {
        if (!usable(ref[k].status) || ref[k].status == Status::multiple) continue;
        const RootSensitivity<double> d = massive_sensitivity(solver, r.roots[k].omega, Om);
        for (int i = 0; i < sensitivity_count; ++i) {
          const Sensitivity s = static_cast<Sensitivity>(i);
          if (!has_sensitivity(s) || !has_massive_sensitivity(s)) continue;
          const ParameterSpec<double>* spec = sensitivity_parameter(s);
          const double scale = r.roots[k].omega / (spec ? std::abs(p.*(spec->field)) : 100.0);
          INFO(to_string(base) << " Omega " << Om << " branch " << k + 1 << " "
                               << to_string(s) << ": " << d[s] << " vs " << ref[k][s]);
          CHECK(std::abs(d[s] - ref[k][s]) <= 1e-7 * std::abs(ref[k][s]) + 1e-9 * scale);
        }
      }
    }
  }
}

// ---- the parallel gyroscope (§26.11, §26.12): its top's five DOFs, the X-beam alone

namespace {
// The constants the parallel gyroscope does not have: the Z-beam's, the junction's, rho_z.
bool absent_from_parallel(Sensitivity s) {
  const std::string o = sensitivity_parameter(s) ? sensitivity_parameter(s)->option : "";
  return o == "L" || o == "junction-angle" || o == "az" || o == "Ez" || o == "Gz" || o == "rho-z";
}
}  // namespace

TEST_CASE("sensitivities with mass, parallel model: every parameter against central differences",
          "[massive]") {
  double worst = 0;
  for (BaseKind base : {BaseKind::clamped, BaseKind::circular_plate}) {
    Parameters<double> p;
    p.base = base;
    p.rho_x = 2700;
    const double Om = 150;
    const MassiveSolver<double> solver(p, tight(), Model::parallel);
    const MassiveSpectrum<double> r = solver.solve(Om, 8);
    REQUIRE(perpgyro_test::resolved(r, 1e-13));
    for (int k = 0; k < 8; ++k) {
      const double w = r.roots[k].omega;
      const RootSensitivity<double> d = massive_sensitivity(solver, w, Om);
      REQUIRE(d.status == Status::ok);
      const double slope = slope_difference(solver, Om, k);
      INFO(to_string(base) << " branch " << k + 1 << " slope " << d[Sensitivity::gyricity]
                           << " vs " << slope);
      CHECK(std::abs(d[Sensitivity::gyricity] - slope) <= 1e-7 * (std::abs(slope) + w / Om));
      for (int i = 1; i < sensitivity_count; ++i) {
        const Sensitivity s = static_cast<Sensitivity>(i);
        if (!has_massive_sensitivity(s)) {
          CHECK(std::isnan(d[s]));
          continue;
        }
        const ParameterSpec<double>& spec = parameter_row<double>(i - 1);
        if (absent_from_parallel(s) || (spec.plate && base == BaseKind::clamped)) {
          CHECK(d[s] == 0);  // not a constant of this model on this base
          if (spec.option != std::string("rho-z"))  // rho_z must stay 0
            CHECK(central_difference(p, spec, Om, k, Model::parallel) == 0);
          continue;
        }
        const double fd = central_difference(p, spec, Om, k, Model::parallel);
        const double scale = w / std::abs(p.*(spec.field));
        INFO(to_string(base) << " branch " << k + 1 << " d omega / d " << spec.option << ": "
                             << d[s] << " vs " << fd);
        CHECK(std::abs(d[s] - fd) <= 1e-6 * std::abs(fd) + 1e-8 * scale);
        if (std::abs(fd) > 1e-3 * scale) worst = std::max(worst, std::abs(d[s] / fd - 1));
      }
    }
  }
  INFO("worst relative gap to the central differences: " << worst);  // measured 1.0e-7
  CHECK(worst < 1e-6);
}

TEST_CASE("sensitivities with mass, parallel model: rho -> 0 gives the massless parallel ones",
          "[massive]") {
  double worst0 = 0, worst6 = 0;
  for (BaseKind base : {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate}) {
    Parameters<double> p;
    p.base = base;
    const ParallelSolver<double> massless(p);
    const SensitivitySolver<ParallelSolver<double>> reference(massless);
    for (double rho : {0.0, 1e-6}) {
      Parameters<double> q = p;
      q.rho_x = rho;
      const MassiveSolver<double> solver(q, tight(), Model::parallel);
      for (double Om : {0.0, 80.0, 400.0}) {
        const auto sp = massless.solve(Om);
        const auto ref = reference.at(sp);
        const MassiveSpectrum<double> r = solver.solve(Om, 5);
        for (int k = 0; k < 5; ++k) {
          const RootSensitivity<double> d = massive_sensitivity(
              solver, r.roots[k].omega, Om, r.roots[k].status, r.roots[k].multiplicity);
          if (ref[k].status == Status::multiple) {  // Ω = 0: the two bending planes
            CHECK(d.status == Status::multiple);
            continue;
          }
          REQUIRE(usable(ref[k].status));
          REQUIRE(usable(d.status));
          for (int i = 0; i < sensitivity_count; ++i) {
            const Sensitivity s = static_cast<Sensitivity>(i);
            if (!has_sensitivity(s) || !has_massive_sensitivity(s)) continue;
            const ParameterSpec<double>* spec = sensitivity_parameter(s);
            const double scale = r.roots[k].omega / (spec ? std::abs(p.*(spec->field)) : 100.0);
            INFO(to_string(base) << " rho " << rho << " Omega " << Om << " branch " << k + 1
                                 << " " << to_string(s) << ": " << d[s] << " vs " << ref[k][s]);
            CHECK(std::abs(d[s] - ref[k][s]) <= 1e-7 * std::abs(ref[k][s]) + 1e-9 * scale);
            const double gap = std::abs(d[s] - ref[k][s]) / (std::abs(ref[k][s]) + scale);
            (rho == 0 ? worst0 : worst6) = std::max(rho == 0 ? worst0 : worst6, gap);
          }
        }
      }
    }
  }
  // relative to |value| + ω/p: measured 3.4e-15 at ρ = 0 and 1.3e-9 at ρ = 1e-6
  INFO("worst gaps to the massless ones: " << worst0 << " at rho 0, " << worst6 << " at 1e-6");
  CHECK(worst0 < 1e-12);
  CHECK(worst6 < 1e-8);
}

TEST_CASE("avoided crossings with mass: the massless ones as rho -> 0, true minima of the gap",
          "[massive]") {
  // gap_minima (analysis/crossings.hpp) on a sweep with mass takes the slopes of §26.12.
  Grid<double> grid;
  grid.omin = 0, grid.omax = 200, grid.step = 2;
  const std::vector<GapMinimum<double>> massless = gap_minima(Solver<double>(Parameters<double>{}), grid);
  Parameters<double> light;
  light.rho_x = light.rho_z = 1e-6;
  const std::vector<GapMinimum<double>> near = gap_minima(MassiveBranches<double>(light, 6, tight()), grid);
  REQUIRE(near.size() == massless.size());
  for (std::size_t i = 0; i < near.size(); ++i) {
    CHECK(near[i].lower == massless[i].lower);
    CHECK(near[i].kind == massless[i].kind);
    CHECK(std::abs(near[i].gyricity - massless[i].gyricity) < 1e-6);
  }
  // heavy beams: each located avoided crossing is a minimum of the gap by the roots alone
  Parameters<double> heavy;
  heavy.rho_x = 2700, heavy.rho_z = 7800;
  const MassiveBranches<double> b(heavy, 8, tight());
  int avoided = 0;
  for (const GapMinimum<double>& m : gap_minima(b, grid)) {
    if (m.kind != CrossingKind::avoided || m.gyricity == 0) continue;
    ++avoided;
    const auto gap = [&](double Om) {
      const MassiveSpectrum<double> s = b.solve(Om);
      return s.roots[m.lower].omega - s.roots[m.lower - 1].omega;
    };
    INFO("branches " << m.lower << "-" << m.lower + 1 << " at Omega " << m.gyricity);
    CHECK(gap(m.gyricity) == Approx(m.gap).epsilon(1e-12));
    for (double d : {1e-2, 1e-3}) {
      CHECK(gap(m.gyricity - d) > m.gap);
      CHECK(gap(m.gyricity + d) > m.gap);
    }
  }
  CHECK(avoided > 0);
}

TEST_CASE("gap minima with mass, parallel model: the massless ones as rho -> 0, exact crossings",
          "[massive]") {
  Grid<double> grid;
  grid.omin = 0, grid.omax = 600, grid.step = 3;
  Parameters<double> p;
  p.base = BaseKind::circular_plate;
  const std::vector<GapMinimum<double>> massless = gap_minima(ParallelSolver<double>(p), grid);
  Parameters<double> light = p;
  light.rho_x = 1e-6;
  const std::vector<GapMinimum<double>> near =
      gap_minima(MassiveBranches<double>(light, 5, tight(), Model::parallel), grid);
  REQUIRE(near.size() == massless.size());
  for (std::size_t i = 0; i < near.size(); ++i) {
    INFO("minimum " << i << ": branches " << massless[i].lower << "-" << massless[i].lower + 1
                    << " at " << massless[i].gyricity << " (" << to_string(massless[i].kind)
                    << ") vs " << near[i].gyricity << " (" << to_string(near[i].kind) << ")");
    CHECK(near[i].lower == massless[i].lower);
    CHECK(near[i].kind == massless[i].kind);
    CHECK(std::abs(near[i].gyricity - massless[i].gyricity) < 1e-6);
  }
  // a heavy beam on a plate: its axisymmetric bending planes cross exactly, and the moving
  // branches cross the axial mode, which the spinner's tilts never see, exactly too; that
  // crossing located where the two roots meet, at the axial frequency of Ω = 0
  Parameters<double> heavy = p;
  heavy.rho_x = 7800;
  const MassiveBranches<double> b(heavy, 8, tight(), Model::parallel);
  const MassiveSpectrum<double> rest = b.solve(0.0);
  int crossings = 0;
  for (const GapMinimum<double>& m : gap_minima(b, grid)) {
    INFO("branches " << m.lower << "-" << m.lower + 1 << " at Omega " << m.gyricity << ": "
                     << to_string(m.kind) << ", gap " << m.gap);
    CHECK(m.kind != CrossingKind::not_located);
    if (m.kind != CrossingKind::crossing || m.gyricity == 0) continue;
    ++crossings;
    CHECK(m.gap <= 1e-12 * m.omega_upper);
    double axial = rest.roots[0].omega;
    for (const Root<double>& r : rest.roots)
      if (std::abs(r.omega - m.omega_lower) < std::abs(axial - m.omega_lower)) axial = r.omega;
    CHECK(m.omega_lower == Approx(axial).epsilon(1e-12));
    const auto gap = [&](double Om) {
      const MassiveSpectrum<double> s = b.solve(Om);
      return s.roots[m.lower].omega - s.roots[m.lower - 1].omega;
    };
    for (double d : {1e-2, 1e-3}) {
      CHECK(gap(m.gyricity - d) > 100 * m.gap);
      CHECK(gap(m.gyricity + d) > 100 * m.gap);
    }
  }
  CHECK(crossings > 0);
}
