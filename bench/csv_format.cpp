// What one number of the CSV costs (docs/output.md §1): the branches of the paper's clamped
// sweep over Ω = 0 … 100 000 in steps of 1 (the whole-process figure's grid), each written by
// the tool's write_shortest and by std::to_chars, one after the other into one buffer as a row
// is; best of 15 passes over all of them. Prints both in ns per number and their ratio.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <vector>

#include <perpgyro/sweep.hpp>

#include "shortest.hpp"

namespace {

template <class Write>
double ns_per_number(const std::vector<double>& xs, std::vector<char>& buf, Write write) {
  double best = 1e300;
  for (int pass = 0; pass < 15; ++pass) {
    const auto t0 = std::chrono::steady_clock::now();
    char* p = buf.data();
    for (const double x : xs) {
      p = write(p, x);
      *p++ = ',';
    }
    const double ns =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, ns / static_cast<double>(xs.size()));
    if (p == buf.data()) return 0;  // keeps the writes from being optimised away
  }
  return best;
}

}  // namespace

int main() {
  const perpgyro::Solver<double> solver(perpgyro::Parameters<double>{});
  const perpgyro::Grid<double> grid{0, 100000, 1};
  std::vector<double> xs;
  for (const auto& s : perpgyro::sweep(solver, grid))
    for (int k = 0; k < s.branches; ++k) xs.push_back(s.roots[static_cast<std::size_t>(k)].omega);
  std::vector<char> buf(xs.size() * 33);
  const double ours = ns_per_number(xs, buf, [](char* p, double x) {
    return perpgyro::cli::write_shortest(p, x);
  });
  const double standard = ns_per_number(xs, buf, [](char* p, double x) {
    return std::to_chars(p, p + 32, x).ptr;
  });
  std::printf("CSV numbers (%zu branch values of sweep --omax 100000): write_shortest %.1f ns, "
              "std::to_chars %.1f ns a number (%.2f x)\n",
              xs.size(), ours, standard, standard / ours);
  return 0;
}
