// Sensitivities dω_k/dp from the null vector and the dual-number ∂F/∂p, against central finite
// differences of the determinant solver's roots (an independent route: the solver is simply
// rerun with p ± h), and the Ω-sensitivity against the slope of a swept branch.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <perpgyro/analysis/sensitivity.hpp>
#include <perpgyro/solve/sweep.hpp>

#include "random_parameters.hpp"

using namespace perpgyro;
using P = Parameters<double>;

namespace {

double P::*member(Sensitivity s) {
  switch (s) {
    case Sensitivity::H: return &P::H;
    case Sensitivity::L: return &P::L;
    case Sensitivity::junction_angle: return &P::junction_angle;
    case Sensitivity::m: return &P::m;
    case Sensitivity::I0: return &P::I0;
    case Sensitivity::I1: return &P::I1;
    case Sensitivity::a_x: return &P::a_x;
    case Sensitivity::a_z: return &P::a_z;
    case Sensitivity::E_x: return &P::E_x;
    case Sensitivity::E_z: return &P::E_z;
    case Sensitivity::G_x: return &P::G_x;
    case Sensitivity::G_z: return &P::G_z;
    case Sensitivity::R: return &P::R;
    case Sensitivity::h: return &P::h;
    case Sensitivity::E_p: return &P::E_p;
    case Sensitivity::nu_p: return &P::nu_p;
    default: return nullptr;
  }
}

const SolverOptions tight{1e-15, 400};

template <class SolverT>
void check_against_fd(const P& p, double gyricity) {
  constexpr int N = SolverT::branches;
  const SolverT solver(p, tight);
  const SensitivitySolver<SolverT> sens(solver);
  const auto spectrum = solver.solve(gyricity);
  const auto d = sens.at(spectrum);
  for (int s = 0; s < sensitivity_count; ++s) {
    const Sensitivity which = static_cast<Sensitivity>(s);
    if (!has_sensitivity(which)) continue;  // an optional parameter (I_z, the plate's sides)
    std::array<double, N> plus{}, minus{};
    double h = 0, scale_p = 1;
    if (which == Sensitivity::gyricity) {
      h = 1e-5 * std::max(std::abs(gyricity), 1.0);
      scale_p = std::max(std::abs(gyricity), 1.0);
      const auto a = solver.solve(gyricity + h), b = solver.solve(gyricity - h);
      for (int k = 0; k < N; ++k) plus[k] = a.roots[k].omega, minus[k] = b.roots[k].omega;
    } else {
      P q = p;
      double& x = q.*member(which);
      scale_p = x;
      h = 1e-5 * x;
      x = p.*member(which) + h;
      const auto a = SolverT(q, tight).solve(gyricity);
      x = p.*member(which) - h;
      const auto b = SolverT(q, tight).solve(gyricity);
      for (int k = 0; k < N; ++k) plus[k] = a.roots[k].omega, minus[k] = b.roots[k].omega;
    }
    for (int k = 0; k < N; ++k) {
      const double fd = (plus[k] - minus[k]) / (2 * h);
      const double w = spectrum.roots[k].omega;
      INFO("parameter " << to_string(which) << " branch " << k + 1 << " Omega " << gyricity
                        << ": analytic " << d[k][which] << ", finite difference " << fd);
      REQUIRE(usable(d[k].status));
      // 1e-6 relative, with a floor at 2e-8 of ω/p (the difference's rounding)
      REQUIRE(std::abs(d[k][which] - fd) <= 1e-6 * std::abs(fd) + 2e-8 * w / scale_p);
    }
  }
}

}  // namespace

TEST_CASE("sensitivities agree with central finite differences", "[sensitivity]") {
  std::mt19937_64 g(4242);
  std::uniform_real_distribution<double> omega(0, 2000);
  for (int n = 0; n < 15; ++n) {
    const BaseKind base = perpgyro_test::closed_form_bases[n % 3];
    const P p = n < 3 ? [&] { P q; q.base = base; return q; }()
                      : perpgyro_test::random_parameters(g, base);
    const double gyricity = n < 3 ? 300.0 : omega(g);
    INFO("set " << n << " base " << to_string(base));
    check_against_fd<Solver<double>>(p, gyricity);
    check_against_fd<ParallelSolver<double>>(p, gyricity + 1);
  }
}

TEST_CASE("the Omega-sensitivity is the slope of the swept branches", "[sensitivity]") {
  P p;
  p.base = BaseKind::log_plate;
  const Solver<double> solver(p, tight);
  const SensitivitySolver<Solver<double>> sens(solver);
  Grid<double> grid;
  grid.omin = 0;
  grid.omax = 1600;
  grid.step = 0.01;
  const auto sw = sweep(solver, grid);
  for (std::size_t i = 500; i + 1 < sw.size(); i += 7919) {
    const auto d = sens.at(sw[i]);
    for (int k = 0; k < 6; ++k) {
      const double slope = (sw[i + 1].roots[k].omega - sw[i - 1].roots[k].omega) / (2 * grid.step);
      INFO("Omega " << sw[i].gyricity << " branch " << k + 1);
      REQUIRE(d[k][Sensitivity::gyricity] == Approx(slope).epsilon(1e-5).margin(1e-9));
    }
  }
}

TEST_CASE("sensitivities: zero where a parameter does not enter, multiple at a double root",
          "[sensitivity]") {
  P p;  // clamped: the plate does not enter
  const Solver<double> solver(p);
  const auto d = SensitivitySolver<Solver<double>>(solver).at(solver.solve(100.0));
  for (int k = 0; k < 6; ++k)
    for (Sensitivity s : {Sensitivity::R, Sensitivity::h, Sensitivity::E_p, Sensitivity::nu_p})
      REQUIRE(d[k][s] == 0);
  // the parallel gyroscope has double roots at Ω = 0 and no Z-beam
  const ParallelSolver<double> par(p);
  const SensitivitySolver<ParallelSolver<double>> ps(par);
  const auto at_rest = ps.at(par.solve(0.0));
  int multiple = 0;
  for (const auto& r : at_rest) multiple += r.status == Status::multiple;
  REQUIRE(multiple == 4);
  const auto spun = ps.at(par.solve(50.0));
  for (const auto& r : spun) {
    REQUIRE(r.status == Status::ok);
    for (Sensitivity s : {Sensitivity::L, Sensitivity::a_z, Sensitivity::E_z, Sensitivity::G_z})
      REQUIRE(r[s] == 0);
  }
  REQUIRE(parse_sensitivity("E_x") == Sensitivity::E_x);
  REQUIRE(parse_sensitivity("Omega") == Sensitivity::gyricity);
  REQUIRE(std::string(sensitivity_parameter(Sensitivity::h)->option) == "thickness");
  REQUIRE(!parse_sensitivity("Ex"));
}
