// What the certificate of the beams with mass costs at the least (docs/equations.md §26.6): the
// sweep of bench_solver's massive_10_branches_sweep (Table 1, beams of 2700 kg/m³, 10 branches,
// Ω = 0 … 1023 in steps of 1), then at each root's two certifying points x(1 ∓ 0.49 rel_tol)
// the count in double against the count in long double. Where they differ, double's rounding
// has moved the root past the point, and only long double certifies it. Prints that share per
// branch, the two counts' cost (best of 5 runs of 20 000) and the cost per swept point of two
// counts per root: long double where double differed at either point, double elsewhere; and
// the first-order rounding estimate of §26.6 per root in double, the test that would tell
// beforehand whether double's count can certify a root (the mean over the sweep's roots).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <perpgyro/perpgyro.hpp>

namespace {

using namespace perpgyro;

template <class W>
double count_us(const MassiveFrame<W>& frame) {
  double best = 1e300;
  W sink = 0;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 20000; ++i) sink += frame_count(frame, W(100 + i % 1900), W(50)).det;
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, us / 20000);
  }
  if (!(sink == sink)) std::printf(" ");  // keeps the counts from being optimised away
  return best;
}

}  // namespace

int main() {
  constexpr int branches = 10;
  Parameters<double> p;
  p.rho_x = p.rho_z = 2700;
  const MassiveBranches<double> solver(p, branches);
  const Grid<double> grid{0, 1023, 1};
  const auto points = sweep(solver, grid, 1);
  const double offset = 0.49 * solver.options().rel_tol;
  const MassiveFrame<double> fast(p, base_springs(p));
  const MassiveFrame<long double>& exact = solver.solver().frame();  // the certificate's own
  std::vector<int> differ(branches, 0);
  long roots = 0, probes = 0, differing = 0, need_long = 0;
  for (const auto& s : points) {
    for (int k = 0; k < branches; ++k) {
      const double x = s.roots[static_cast<std::size_t>(k)].omega;
      bool any = false;
      for (const double side : {-1.0, 1.0}) {
        const double w = x * (1 + side * offset);
        const bool d = frame_count(fast, w, s.gyricity).count !=
                       frame_count(exact, static_cast<long double>(w),
                                   static_cast<long double>(s.gyricity))
                           .count;
        ++probes;
        differing += d;
        any |= d;
      }
      ++roots;
      need_long += any;
      differ[static_cast<std::size_t>(k)] += any;
    }
  }
  const double ld = count_us(exact), dbl = count_us(fast);
  const auto t0 = std::chrono::steady_clock::now();
  double estimates = 0;
  for (const auto& s : points)
    for (const auto& r : s.roots) estimates += root_rounding(fast, r.omega, s.gyricity);
  const double estimate_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(roots);
  const double per_point =
      2 * (static_cast<double>(need_long) * ld + static_cast<double>(roots - need_long) * dbl) /
      static_cast<double>(points.size());
  std::printf("beams of 2700 kg/m3, %d branches, %zu swept points, certifying points at "
              "x(1 -/+ %.3g)\n", branches, points.size(), offset);
  std::printf("double's count differs from long double's at %ld of %ld points (%.2f%%); "
              "roots that need long double, per branch:", differing, probes,
              100.0 * static_cast<double>(differing) / static_cast<double>(probes));
  for (int k = 0; k < branches; ++k)
    std::printf(" %.1f%%", 100.0 * differ[static_cast<std::size_t>(k)] /
                               static_cast<double>(points.size()));
  std::printf("\none count: %.3f us in long double, %.3f us in double\n", ld, dbl);
  std::printf("two counts per root, long double only where needed: %.1f us per swept point "
              "(every count in double: %.1f us)\n", per_point,
              2.0 * branches * dbl);
  std::printf("the rounding estimate in double: %.2f us a root%s\n", estimate_us,
              estimates > 0 ? "" : " (none formed)");
  return 0;
}
