// perpgyro critical: the exact crossings of every branch with the lines omega = k Omega.
#include <boost/program_options/value_semantic.hpp>
#include <iostream>
#include <limits>
#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/massive_critical.hpp>

#include "campbell.hpp"
#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"
#include "sweep_loop.hpp"

namespace perpgyro::cli {

namespace {

template <class SolverT>
int write_critical(const Settings& s, const std::vector<double>& orders, const SolverT& solver) {
  OutputFile out(s.output, "--output");
  const std::string unit = units_suffix(s.units);
  std::string csv = "order,branch,Omega" + unit + ",omega" + unit + ",status\n";
  std::vector<std::string> notes;
  bool unusable = false;
  Progress progress(!s.quiet, orders.size(), "orders");
  for (double k : orders) {
    const auto cs = critical_speeds(solver, k);
    progress.advance(1);
    for (int i = 0; i < cs.count; ++i) {
      const auto& c = cs.crossings[i];
      csv += shortest(k) + "," + std::to_string(c.branch) + ",";
      const double nan = std::numeric_limits<double>::quiet_NaN();  // a failed crossing
      append_number(csv, usable(c.status) ? in_units(c.gyricity, s.units) : nan);
      csv += ',';
      append_number(csv, usable(c.status) ? in_units(c.omega, s.units) : nan);
      csv += std::string(",") + to_string(c.status) + "\n";
      if (!usable(c.status)) {
        unusable = true;
        notes.push_back("error: order " + shortest(k) + ", crossing " + std::to_string(i + 1) +
                        ": " + to_string(c.status));
      }
    }
    if (cs.missing != NoCrossing::none)
      notes.push_back(no_crossing_note(cs.missing, cs.missing_branch, k,
                                       s.params.I1 / s.params.I0));
  }
  progress.clear();
  out.write(csv);
  out.commit();
  for (const std::string& n : notes)
    if (!s.quiet || n.rfind("error", 0) == 0) std::cerr << n << "\n";
  return unusable ? exit_incomplete : exit_ok;
}

// Beams with mass: the crossings of the N lowest branches (docs/equations.md §26.7).
int write_massive_critical(const Settings& s, const std::vector<double>& orders, int branches) {
  OutputFile out(s.output, "--output");
  const MassiveSolver<double> solver = [&] {
    try {
      return MassiveSolver<double>(s.params);
    } catch (const ParameterError& e) {
      throw UsageError(option_message(e));
    }
  }();
  const std::string unit = units_suffix(s.units);
  std::string csv = "order,branch,Omega" + unit + ",omega" + unit + ",status\n";
  std::vector<std::string> notes;
  bool unusable = false;
  Progress progress(!s.quiet, orders.size(), "orders");
  for (double k : orders) {
    const MassiveCriticalSpeeds<double> cs = massive_critical_speeds(solver, k, branches);
    progress.advance(1);
    std::vector<bool> met(static_cast<std::size_t>(branches) + 1, false);
    for (const CriticalSpeed<double>& c : cs.crossings) {
      met[static_cast<std::size_t>(c.branch)] = true;
      csv += shortest(k) + "," + std::to_string(c.branch) + ",";
      const double nan = std::numeric_limits<double>::quiet_NaN();
      append_number(csv, usable(c.status) ? in_units(c.gyricity, s.units) : nan);
      csv += ',';
      append_number(csv, usable(c.status) ? in_units(c.omega, s.units) : nan);
      csv += std::string(",") + to_string(c.status) + "\n";
      if (!usable(c.status)) {
        unusable = true;
        notes.push_back("error: order " + shortest(k) + ", branch " + std::to_string(c.branch) +
                        ": " + to_string(c.status));
      }
    }
    if (cs.status == Status::failed && cs.crossings.empty()) {
      unusable = true;
      notes.push_back("error: order " + shortest(k) + ": the count on the line failed");
    }
    for (int j = 1; j <= branches; ++j)
      if (!met[static_cast<std::size_t>(j)])
        notes.push_back("note: order " + shortest(k) + ": branch " + std::to_string(j) +
                        " never meets omega = " + shortest(k) + " Omega (it stays above the line)");
  }
  progress.clear();
  out.write(csv);
  out.commit();
  for (const std::string& n : notes)
    if (!s.quiet || n.rfind("error", 0) == 0) std::cerr << n << "\n";
  return unusable ? exit_incomplete : exit_ok;
}

}  // namespace

boost::program_options::options_description critical_options() {
  namespace po = boost::program_options;
  po::options_description extra = option_group("Critical speeds");
  extra.add_options()("orders", po::value<std::string>()->value_name("K1,K2,..."),
                      "required: the excitation orders k of the lines omega = k Omega, each > 0, "
                      "as a list 1,3 or ranges FIRST:LAST:STEP (at most 100000) "
                      "(1: unbalance, 3: three-bladed rotor)")(
      "n-branches", po::value<std::string>()->value_name("N"),
      "with beams with mass (--rho-x, --rho-z): the crossings of the N lowest branches, "
      "1..200 (default 6); massless beams give all of theirs");
  return extra;
}

int run_critical(const Settings& s) {
  if (!s.values.count("orders")) throw UsageError("--orders is required, e.g. --orders 1,3");
  const std::vector<double> orders = parse_orders(s.values["orders"].as<std::string>());
  const int shown = branch_request(s);
  if (!s.params.massless_beams()) {
    check_massive_model(s);
    return write_massive_critical(s, orders, shown > 0 ? shown : default_massive_branches);
  }
  if (shown > 0)
    throw UsageError("--n-branches is for beams with mass (--rho-x, --rho-z); massless beams "
                     "give the crossings of every branch");
  return with_solver(s, [&](const auto& solver) { return write_critical(s, orders, solver); });
}

}  // namespace perpgyro::cli
