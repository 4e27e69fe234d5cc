// perpgyro asymptotes: the high-spin asymptotes of every branch (precession, locked tilt,
// nutation) with the coefficient of their O(1/Omega^2) relative error; with beams of mass those
// of the N lowest branches (docs/equations.md §26.10).
#include <boost/program_options/value_semantic.hpp>
#include <iostream>
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/massive_asymptotes.hpp>

#include "campbell.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"

namespace perpgyro::cli {

namespace {

// One row: in another unit, u = f·rad/s, precession ω ~ c/Ω takes f² c, a locked tilt f c,
// the nutation slope none; ω = asymptote·(1 + correction/Ω²): the correction f². An empty
// branch: the nutation with mass, which is no one branch (docs/equations.md §26.10).
void add_row(std::string& csv, const std::string& branch, const char* kind, double coefficient,
             double correction, Units units) {
  const double f = in_units(1, units);
  const double scale = kind[0] == 'p' ? f * f : kind[0] == 'l' ? f : 1;
  csv += branch + "," + kind + ",";
  append_number(csv, scale * coefficient);
  csv += ',';
  append_number(csv, f * f * correction);
  csv += '\n';
}

std::string header(const Settings& s) {
  const std::string unit = units_suffix(s.units);
  return "branch,asymptote,coefficient" + unit + ",correction" + unit + "\n";
}

std::string units_note(const Settings& s) {
  return s.units == Units::rad_s ? "" : std::string("; Omega and omega in ") + units_label(s.units);
}

template <class SolverT>
int write_asymptotes(const Settings& s, const SolverT& solver) {
  constexpr int N = SolverT::branches;
  OutputFile out(s.output, "--output");
  const auto a = asymptotes(solver);
  std::string csv = header(s);
  for (int k = 0; k < N; ++k) {
    const char* kind = k == 0 ? "precession" : k == N - 1 ? "nutation" : "locked";
    const double coefficient = k == 0       ? a.precession
                               : k == N - 1 ? a.nutation_slope
                                            : a.locked[k - 1];
    add_row(csv, std::to_string(k + 1), kind, coefficient, a.correction[k], s.units);
  }
  out.write(csv);
  out.commit();
  if (!s.quiet)
    std::cerr << "note: omega_1 ~ coefficient/|Omega|, the middle branches ~ coefficient, "
                 "omega_" << N << " ~ coefficient*|Omega|; omega = asymptote*(1 + correction/"
                 "Omega^2 + ...), nan: the error is O(1/Omega)"
              << units_note(s) << "\n";
  return exit_ok;
}

// Beams with mass: branches 1..N, then the nutation, which rises through them (no branch).
int write_massive_asymptotes(const Settings& s, int branches) {
  const MassiveSolver<double> solver = [&] {
    try {
      return MassiveSolver<double>(s.params, SolverOptions{}, s.model.value_or(Model::perpendicular));
    } catch (const ParameterError& e) {
      throw UsageError(option_message(e));
    }
  }();
  OutputFile out(s.output, "--output");
  const MassiveAsymptotes<double> a = massive_asymptotes(solver, branches);
  std::string csv = header(s);
  std::vector<std::string> errors;
  for (int k = 0; k < branches; ++k) {
    const bool locked = k > 0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool good = usable(a.status[k]);
    add_row(csv, std::to_string(k + 1), locked ? "locked" : "precession",
            !good ? nan : locked ? a.locked[k - 1] : a.precession, good ? a.correction[k] : nan,
            s.units);
    if (!good) errors.push_back("error: branch " + std::to_string(k + 1) + ": the locked frequency is " +
                                to_string(a.status[k]));
  }
  add_row(csv, "", "nutation", a.nutation_slope, a.nutation_correction, s.units);
  out.write(csv);
  out.commit();
  for (const std::string& e : errors) std::cerr << e << "\n";
  if (!s.quiet)
    std::cerr << "note: omega_1 ~ coefficient/|Omega|, branches 2.." << branches
              << " ~ coefficient (the frame with the tip's tilts held); omega = asymptote*(1 + "
                 "correction/Omega^2 + ...), nan: the error is O(1/Omega); the nutation, "
                 "omega ~ coefficient*|Omega|, has no branch number: with beams with mass it "
                 "rises through the others (at Omega it is branch 2 + the number of locked "
                 "frequencies below coefficient*|Omega|) and has no 1/Omega^2 correction"
              << units_note(s) << "\n";
  return errors.empty() ? exit_ok : exit_incomplete;
}

}  // namespace

boost::program_options::options_description asymptotes_options() {
  namespace po = boost::program_options;
  po::options_description extra = option_group("Branches");
  extra.add_options()("n-branches", po::value<std::string>()->value_name("N"),
                      "with beams with mass (--rho-x, --rho-z): the asymptotes of the N lowest "
                      "branches, 1..200 (default 6, 5 for --model parallel), and the "
                      "nutation's; massless beams give all of theirs");
  return extra;
}

int run_asymptotes(const Settings& s) {
  const int shown = branch_request(s);
  if (!s.params.massless_beams()) {
    check_massive_model(s);
    return write_massive_asymptotes(
        s, shown > 0 ? shown : default_massive_branches_of(s.model.value_or(Model::perpendicular)));
  }
  if (shown > 0)
    throw UsageError("--n-branches is for beams with mass (--rho-x, --rho-z); massless beams "
                     "give the asymptotes of every branch");
  return with_solver(s, [&](const auto& solver) { return write_asymptotes(s, solver); });
}

}  // namespace perpgyro::cli
