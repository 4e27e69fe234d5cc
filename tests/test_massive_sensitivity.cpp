// Sensitivities with beams with mass (analysis/massive_sensitivity.hpp, docs/equations.md
// §26.12) against central differences of the certified solver's roots (solved to 1e-15) and,
// with massless beams, against the massless models' own sensitivities (§20), which differentiate
// the tip flexibility instead of the dynamic stiffness.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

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
                          double Om, int k) {
  const double v = p.*(spec.field), h = v * 1e-6;
  Parameters<double> a = p, b = p;
  a.*(spec.field) = v + h;
  b.*(spec.field) = v - h;
  const double wa = MassiveSolver<double>(a, tight()).solve(Om, k + 1).roots[k].omega;
  const double wb = MassiveSolver<double>(b, tight()).solve(Om, k + 1).roots[k].omega;
  return (wa - wb) / (2 * h);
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
    REQUIRE(r.status == Status::ok);
    for (int k : {0, 2, 5, 7}) {
      const double w = r.roots[k].omega;
      const RootSensitivity<double> d = massive_sensitivity(solver, w, Om);
      REQUIRE(d.status == Status::ok);
      // the gyricity: the branch slope
      const double h = 1e-3;
      const double slope = (solver.solve(Om + h, 8).roots[k].omega -
                            solver.solve(Om - h, 8).roots[k].omega) / (2 * h);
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
    REQUIRE(r.status == Status::ok);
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
  // the parallel model has no tip modes with mass yet, so no sensitivities
  Parameters<double> q;
  q.rho_x = 2700;
  const MassiveSolver<double> parallel(q, Model::parallel);
  REQUIRE_THROWS_AS(massive_sensitivity(parallel, 10.0, 0.0), ParameterError);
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
