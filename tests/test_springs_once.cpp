// A plate's springs are computed once per parameter set, whatever is asked: every route that
// needs them (the solvers' spectral data, the models' systems, modes with their fields, tip
// modes, whirl) takes the ones it is given. The plate's thickness h enters the model only
// through the springs, so handing a thin plate's parameters the springs of a thick plate must
// reproduce the thick plate's results exactly; a route that recomputed the springs from its
// parameters would give the thin plate's instead (the two differ by far more than rounding).
#include <catch2/catch.hpp>

#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/modes.hpp>
#include <perpgyro/analysis/tip_modes.hpp>

using namespace perpgyro;
using P = Parameters<double>;
using LD = long double;

namespace {

P plate(BaseKind base, double h) {
  P p;
  p.base = base;
  p.h = h;
  return p;
}

template <class SolverT>
void same_spectrum(const SolverT& a, const SolverT& b, double gyricity) {
  const auto x = a.solve(gyricity), y = b.solve(gyricity);
  for (int k = 0; k < SolverT::branches; ++k) {
    INFO("branch " << k + 1 << " at Omega = " << gyricity);
    REQUIRE(usable(x.roots[k].status));
    REQUIRE(x.roots[k].omega == y.roots[k].omega);
  }
}

}  // namespace

TEST_CASE("solvers and systems use the springs they are given", "[springs]") {
  for (BaseKind base : {BaseKind::circular_plate, BaseKind::log_plate, BaseKind::square_plate}) {
    INFO(to_string(base));
    const P thin = plate(base, 0.004), thick = plate(base, 0.02);
    const BaseSprings<LD> thick_springs = base_springs(detail::cast_parameters<LD>(thick));
    const BaseSprings<LD> thin_springs = base_springs(detail::cast_parameters<LD>(thin));
    // the check can fail: the two plates' springs are far apart
    REQUIRE(std::abs(thin_springs.k_tilt_y / thick_springs.k_tilt_y - 1) > 0.5L);

    const Solver<double> expect(thick), given(thin, thick_springs);
    REQUIRE(given.springs().k_tilt_y == thick_springs.k_tilt_y);
    for (double g : {0.0, 150.0, 900.0}) same_spectrum(expect, given, g);
    same_spectrum(ExCtbcSolver<double>(thick), ExCtbcSolver<double>(thin, thick_springs), 300.0);
    same_spectrum(ParallelSolver<double>(thick), ParallelSolver<double>(thin, thick_springs), 300.0);

    const auto sa = expect.system(), sb = given.system();
    REQUIRE((sa.F - sb.F).norm() == 0);
    REQUIRE((model_system(expect).F - model_system(given).F).norm() == 0);
  }
}

TEST_CASE("modes, fields and whirl use the solver's springs", "[springs][modes]") {
  for (BaseKind base : {BaseKind::circular_plate, BaseKind::square_plate}) {
    INFO(to_string(base));
    const P thin = plate(base, 0.004), thick = plate(base, 0.02);
    const BaseSprings<LD> thick_springs = base_springs(detail::cast_parameters<LD>(thick));
    const Solver<double> expect(thick), given(thin, thick_springs);
    const ModeShapes<double> ma(expect), mb(given);
    const auto spectrum = expect.solve(400.0);
    const auto a = ma.modes(spectrum), b = mb.modes(spectrum);
    for (int k = 0; k < 6; ++k) {
      INFO("branch " << k + 1);
      REQUIRE(a[k].status == Status::ok);
      REQUIRE(b[k].status == a[k].status);
      REQUIRE((a[k].junction - b[k].junction).norm() == 0);
      REQUIRE((a[k].tip - b[k].tip).norm() == 0);
      // the base motion comes from the springs alone
      REQUIRE(a[k].U_p == b[k].U_p);
      REQUIRE(a[k].phi_y == b[k].phi_y);
      REQUIRE(a[k].whirl == b[k].whirl);
    }
    // and the thin plate's own modes differ: the comparison above can fail
    const auto own = ModeShapes<double>(thin).modes(Solver<double>(thin).solve(400.0));
    REQUIRE(std::abs(own[0].omega - a[0].omega) > 1e-3 * a[0].omega);

    const auto ta = tip_modes(ExCtbcSolver<double>(thick)),
               tb = tip_modes(ExCtbcSolver<double>(thin, thick_springs));
    REQUIRE((ta.stiffness() - tb.stiffness()).norm() == 0);
    const auto pa = tip_modes(ParallelSolver<double>(thick)),
               pb = tip_modes(ParallelSolver<double>(thin, thick_springs));
    REQUIRE((pa.stiffness() - pb.stiffness()).norm() == 0);
  }
}
