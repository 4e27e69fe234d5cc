// A consumer of the installed package, built twice by run.cmake: header-only
// (perpgyro::perpgyro) and linking the compiled instantiations (perpgyro::compiled). Both must
// reproduce the six roots of the clamped model at Omega = 400 rad/s (the paper's Table 1,
// L = 0.5 m) from the independent 40-digit reference the test suite also uses.
#include <cmath>
#include <cstdio>

#include <perpgyro/sweep.hpp>
#include <perpgyro/version.hpp>

int main() {
  const double reference[6] = {6.39034786575, 50.0918490808, 177.914589103,
                               215.195406864, 243.806168540, 679.591892004};
  const perpgyro::Solver<double> solver(perpgyro::Parameters<double>{});
  const auto s = solver.solve(400.0);
  int bad = s.status == perpgyro::Status::ok ? 0 : 1;
  for (int k = 0; k < 6; ++k) {
    const double w = s.roots[k].omega;
    std::printf("perpgyro %s: omega_%d = %.12g rad/s at Omega = 400\n", perpgyro::version, k + 1,
                w);
    if (!(std::abs(w / reference[k] - 1) < 1e-10)) bad = 1;  // the reference has 12 digits
  }
  return bad;
}
