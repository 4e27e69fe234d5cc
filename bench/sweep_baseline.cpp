// The C++ side of bench/python.py: the sweep a Python call makes (a solver for the paper's
// clamped set, then solve_points over the grid 0, step, ... of POINTS points), timed with the
// same clock, median of RUNS. Prints the median in seconds.
// Usage: sweep_baseline POINTS THREADS RUNS
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <perpgyro/sweep.hpp>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: sweep_baseline POINTS THREADS RUNS\n");
    return 2;
  }
  const auto n = static_cast<std::size_t>(std::atol(argv[1]));
  const int threads = std::atoi(argv[2]), runs = std::atoi(argv[3]);
  const perpgyro::Grid<double> grid{0, 1600, 1600.0 / static_cast<double>(n - 1)};
  std::vector<double> points(grid.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = grid.at(i);
  std::vector<double> times;
  double last = 0;  // a result read back, so that no part of the solve is left out
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const perpgyro::Solver<double> solver(perpgyro::Parameters<double>{});
    std::vector<perpgyro::Spectrum<double>> out(points.size());
    perpgyro::solve_points(solver, points.data(), points.size(), out.data(), threads);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    last = out.back().roots[0].omega;
  }
  if (!(last > 0)) {
    std::fprintf(stderr, "sweep_baseline: no usable root at the last point\n");
    return 1;
  }
  std::sort(times.begin(), times.end());
  std::printf("%.6g\n", times[times.size() / 2]);
  return 0;
}
