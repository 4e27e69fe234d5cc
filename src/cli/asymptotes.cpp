// perpgyro asymptotes: the high-spin asymptotes of every branch (precession, locked tilt,
// nutation) with the coefficient of their O(1/Omega^2) relative error.
#include <iostream>
#include <perpgyro/analysis/asymptotes.hpp>

#include "campbell.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"

namespace perpgyro::cli {

namespace {

template <class SolverT>
int write_asymptotes(const Settings& s, const SolverT& solver) {
  constexpr int N = SolverT::branches;
  OutputFile out(s.output, "--output");
  const auto a = asymptotes(solver);
  std::string csv = "branch,asymptote,coefficient,correction\n";
  for (int k = 0; k < N; ++k) {
    const char* kind = k == 0 ? "precession" : k == N - 1 ? "nutation" : "locked";
    const double coefficient = k == 0 ? a.precession : k == N - 1 ? a.nutation_slope : a.locked[k - 1];
    csv += std::to_string(k + 1) + "," + kind + ",";
    append_number(csv, coefficient);
    csv += ',';
    append_number(csv, a.correction[k]);
    csv += '\n';
  }
  out.write(csv);
  out.commit();
  if (!s.quiet)
    std::cerr << "note: omega_1 ~ coefficient/|Omega|, the middle branches ~ coefficient, "
                 "omega_" << N << " ~ coefficient*|Omega|; omega = asymptote*(1 + correction/"
                 "Omega^2 + ...), nan: the error is O(1/Omega)\n";
  return exit_ok;
}

}  // namespace

int run_asymptotes(const Settings& s) {
  return with_solver(s, [&](const auto& solver) { return write_asymptotes(s, solver); });
}

}  // namespace perpgyro::cli
