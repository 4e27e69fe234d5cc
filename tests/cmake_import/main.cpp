// A consumer of the installed package: solves one point and checks the result is sane.
#include <cstdio>

#include <perpgyro/perpgyro.hpp>

int main() {
  const perpgyro::Solver<double> solver(perpgyro::Parameters<double>{});
  const auto s = solver.solve(400.0);
  std::printf("perpgyro %s: omega_1 = %.12g rad/s at Omega = 400\n", perpgyro::version,
              s.roots[0].omega);
  return s.status == perpgyro::Status::ok ? 0 : 1;
}
