// A consumer that solves one point: compiled by bench/compile_time.sh header-only and with
// perpgyro::compiled's extern-template declarations.
#include <cstdio>

#include <perpgyro/sweep.hpp>

int main() {
  const perpgyro::Solver<double> solver(perpgyro::Parameters<double>{});
  std::printf("%.12g\n", solver.solve(400.0).roots[0].omega);
  return 0;
}
