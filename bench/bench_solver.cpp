// Per-Ω-point cost of the determinant solver against the frame + Hermitian route, measured in
// one run, with the two routes' agreement over the same grid. Default parameters (the paper's
// clamped case, L = 0.5 m), Ω over 0..1600 rad/s, requested accuracy 1e-12.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/perpgyro.hpp>

namespace {

using namespace perpgyro;

const Parameters<double>& params() {
  static const Parameters<double> p = [] {
    Parameters<double> q;
    if (const char* base = std::getenv("PERPGYRO_BENCH_BASE"))
      if (auto b = parse_base(base)) q.base = *b;
    // a rectangular plate's sides, "2x3" [m]
    if (const char* sides = std::getenv("PERPGYRO_BENCH_SIDES")) {
      double y = 0, z = 0;
      if (std::sscanf(sides, "%lfx%lf", &y, &z) == 2) q.side_y = y, q.side_z = z;
    }
    return q;
  }();
  return p;
}

constexpr int grid_points = 1601;  // Ω = 0, 1, ..., 1600
double omega_at(int i) { return static_cast<double>(i % grid_points); }

void det_solver(benchmark::State& state) {
  const Solver<double> solver(params());
  int i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(omega_at(i++)));
  }
}

// The same grid swept as the library sweeps it: runs of points continued from the previous ones.
void det_solver_sweep(benchmark::State& state) {
  const Solver<double> solver(params());
  const Grid<double> grid{0, grid_points - 1, 1};
  std::vector<Spectrum<double>> out(grid.size());
  for (auto _ : state) {
    solve_range(solver, grid, 0, grid.size(), out.data(), 1);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(grid.size()));
}

void hermitian_route(benchmark::State& state) {
  const Matrix6<double> K = frame_tip_stiffness(params());
  int i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(hermitian_eigenfrequencies(K, params(), omega_at(i++)));
  }
}

void solver_setup(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(Solver<double>(params()).spectral());
}

void sweep_threads(benchmark::State& state) {
  const Solver<double> solver(params());
  Grid<double> grid;
  grid.omax = 1000000;
  // in blocks, as the CLI does: memory stays flat at 10^6 points
  auto sink = [](const Spectrum<double, 6>* b, std::size_t) { benchmark::DoNotOptimize(b->roots); };
  for (auto _ : state) sweep_blocks(solver, grid, sink, static_cast<int>(state.range(0)));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(grid.size()));
}

// Beams with mass (aluminium, 2700 kg/m³): the lowest 10 branches at one Ω point, certified by
// the Wittrick–Williams count, each point solved afresh as the sweeps do.
void massive_10_branches(benchmark::State& state) {
  Parameters<double> p = params();
  p.rho_x = p.rho_z = 2700;
  const MassiveBranches<double> solver(p, 10);
  int i = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.solve(omega_at(i++)));
  }
}

// The same swept: 1024 Ω points, step 1, each continued from its neighbours (§26.6).
void massive_10_branches_sweep(benchmark::State& state) {
  Parameters<double> p = params();
  p.rho_x = p.rho_z = 2700;
  const MassiveBranches<double> solver(p, 10);
  const Grid<double> grid{0, 1023, 1};
  for (auto _ : state) benchmark::DoNotOptimize(sweep(solver, grid, 1));
  state.SetItemsProcessed(state.iterations() * 1024);
}

// One evaluation of the Wittrick–Williams count and determinant (§26.5), in long double (what
// certifies a root) and in double (what finds it, §26.6).
template <class W>
void massive_count(benchmark::State& state) {
  Parameters<double> p = params();
  p.rho_x = p.rho_z = 2700;
  const Parameters<W> pw = detail::cast_parameters<W>(p);
  const MassiveFrame<W> frame(pw, base_springs(pw));
  W w = 100;
  for (auto _ : state) {
    benchmark::DoNotOptimize(frame_count(frame, w, W(50)));
    w = w < 2000 ? w + 1 : 100;
  }
}

BENCHMARK(det_solver);
BENCHMARK(det_solver_sweep)->Unit(benchmark::kMicrosecond);
BENCHMARK(hermitian_route);
BENCHMARK(solver_setup);
BENCHMARK(massive_10_branches)->Unit(benchmark::kMillisecond);
BENCHMARK(massive_10_branches_sweep)->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(massive_count, long double)
    ->Name("massive_count")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(massive_count, double)
    ->Name("massive_count_double")
    ->Unit(benchmark::kMicrosecond);
// the median of 7: on a shared machine the second core's speed varies from run to run
BENCHMARK(sweep_threads)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(7)
    ->ReportAggregatesOnly(true);

// Keeps each benchmark's time per iteration to print the ratios after the table.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      ns[r.benchmark_name()] = r.GetAdjustedRealTime() *
                               (r.time_unit == benchmark::kMillisecond   ? 1e6
                                : r.time_unit == benchmark::kMicrosecond ? 1e3
                                                                         : 1.0);
    ConsoleReporter::ReportRuns(runs);
  }
};

// Largest relative gap between the Hermitian route and the det solver, point by point and
// swept, over the benchmark grid, allowing for nothing.
std::array<double, 2> max_route_gap() {
  const Solver<double> solver(params());
  const Matrix6<double> K = frame_tip_stiffness(params());
  const auto swept = sweep(solver, Grid<double>{0, grid_points - 1, 1}, 1);
  std::array<double, 2> gap{};
  for (int i = 0; i < grid_points; ++i) {
    const Spectrum<double> s = solver.solve(omega_at(i));
    const std::array<double, 6> h = hermitian_eigenfrequencies(K, params(), omega_at(i));
    for (int k = 0; k < 6; ++k) {
      gap[0] = std::max(gap[0], std::abs(s.roots[k].omega / h[k] - 1));
      gap[1] = std::max(gap[1], std::abs(swept[i].roots[k].omega / h[k] - 1));
    }
  }
  return gap;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  const auto& t = collector.ns;
  auto get = [&](const std::string& name) {
    auto it = t.find(name);
    return it == t.end() ? std::nan("") : it->second;
  };
  const double det = get("det_solver"), herm = get("hermitian_route");
  const double swept = get("det_solver_sweep") / grid_points;
  const double s1 = get("sweep_threads/1/repeats:7/real_time_median"),
               s2 = get("sweep_threads/2/repeats:7/real_time_median");
  std::printf("\nbase %s, Omega 0..1600 rad/s, rel_tol 1e-12\n", to_string(params().base));
  std::printf("det solver       %8.3f us per Omega point (each point solved alone)\n", det / 1e3);
  std::printf("det solver sweep %8.3f us per Omega point (continued from point to point)\n",
              swept / 1e3);
  std::printf("Hermitian route  %8.3f us per Omega point\n", herm / 1e3);
  std::printf("ratio            %8.1f x (Hermitian / det solver)\n", herm / det);
  std::printf("ratio            %8.1f x (Hermitian / det solver sweep)\n", herm / swept);
  std::printf("solver setup     %8.3f us per parameter set\n", get("solver_setup") / 1e3);
  const double massive = get("massive_10_branches");
  const double massive_swept = get("massive_10_branches_sweep") / 1024;
  std::printf("beams with mass  %8.1f us per Omega point, 10 branches, alone (%.0f x the massless "
              "sweep's 6)\n",
              massive / 1e3, massive / swept);
  std::printf("beams with mass  %8.1f us per Omega point, 10 branches, swept (%.0f x the massless "
              "sweep's 6)\n",
              massive_swept / 1e3, massive_swept / swept);
  std::printf(
      "beams with mass  %8.2f us per count evaluation in long double, %.2f in double "
      "(ratio %.1f x)\n",
      get("massive_count") / 1e3, get("massive_count_double") / 1e3,
      get("massive_count") / get("massive_count_double"));
  std::printf("sweep of 1000001 points (median of 7): %.1f ms on 1 thread, %.1f ms on 2 "
              "(scaling %.2f x)\n",
              s1 / 1e6, s2 / 1e6, s1 / s2);
  const std::array<double, 2> gap = max_route_gap();
  std::printf("max relative gap between the routes over the grid: %.2e (swept: %.2e)\n", gap[0],
              gap[1]);
  return 0;
}
