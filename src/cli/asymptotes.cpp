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
  // in another unit, u = f·rad/s: precession ω ~ c/Ω takes f² c, a locked tilt f c, the
  // nutation slope none; ω = asymptote·(1 + correction/Ω²): the correction f²
  const double f = in_units(1, s.units);
  const std::string unit = units_suffix(s.units);
  std::string csv = "branch,asymptote,coefficient" + unit + ",correction" + unit + "\n";
  for (int k = 0; k < N; ++k) {
    const char* kind = k == 0 ? "precession" : k == N - 1 ? "nutation" : "locked";
    const double coefficient = k == 0       ? f * f * a.precession
                               : k == N - 1 ? a.nutation_slope
                                            : f * a.locked[k - 1];
    csv += std::to_string(k + 1) + "," + kind + ",";
    append_number(csv, coefficient);
    csv += ',';
    append_number(csv, f * f * a.correction[k]);
    csv += '\n';
  }
  out.write(csv);
  out.commit();
  if (!s.quiet)
    std::cerr << "note: omega_1 ~ coefficient/|Omega|, the middle branches ~ coefficient, "
                 "omega_" << N << " ~ coefficient*|Omega|; omega = asymptote*(1 + correction/"
                 "Omega^2 + ...), nan: the error is O(1/Omega)"
              << (s.units == Units::rad_s ? "" : std::string("; Omega and omega in ") +
                                                     units_label(s.units))
              << "\n";
  return exit_ok;
}

}  // namespace

int run_asymptotes(const Settings& s) {
  return with_solver(s, [&](const auto& solver) { return write_asymptotes(s, solver); });
}

}  // namespace perpgyro::cli
