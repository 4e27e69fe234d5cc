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

// The CSV both routes write, row by row, with the notes for stderr and the progress bar;
// finish() writes it and gives the exit status.
class CriticalTable {
 public:
  CriticalTable(const Settings& s, std::size_t orders)
      : s_(s), out_(s.output, "--output"), progress_(!s.quiet, orders, "orders") {
    const std::string unit = units_suffix(s.units);
    csv_ = "order,branch,Omega" + unit + ",omega" + unit + ",status\n";
  }
  // one crossing of order k; `which` names it in the error note ("crossing 2", "branch 7")
  void add(double k, const CriticalSpeed<double>& c, const std::string& which) {
    csv_ += shortest(k) + "," + std::to_string(c.branch) + ",";
    const double nan = std::numeric_limits<double>::quiet_NaN();  // a failed crossing
    append_number(csv_, usable(c.status) ? in_units(c.gyricity, s_.units) : nan);
    csv_ += ',';
    append_number(csv_, usable(c.status) ? in_units(c.omega, s_.units) : nan);
    csv_ += std::string(",") + to_string(c.status) + "\n";
    if (!usable(c.status)) error("order " + shortest(k) + ", " + which + ": " + to_string(c.status));
  }
  void error(const std::string& what) {
    unusable_ = true;
    notes_.push_back("error: " + what);
  }
  void note(const std::string& what) { notes_.push_back(what); }
  void order_done() { progress_.advance(1); }
  int finish() {
    progress_.clear();
    out_.write(csv_);
    out_.commit();
    for (const std::string& n : notes_)
      if (!s_.quiet || n.rfind("error", 0) == 0) std::cerr << n << "\n";
    return unusable_ ? exit_incomplete : exit_ok;
  }

 private:
  const Settings& s_;
  OutputFile out_;
  Progress progress_;
  std::string csv_;
  std::vector<std::string> notes_;
  bool unusable_ = false;
};

template <class SolverT>
int write_critical(const Settings& s, const std::vector<double>& orders, const SolverT& solver) {
  CriticalTable table(s, orders.size());
  for (double k : orders) {
    const auto cs = critical_speeds(solver, k);
    table.order_done();
    for (int i = 0; i < cs.count; ++i)
      table.add(k, cs.crossings[i], "crossing " + std::to_string(i + 1));
    if (cs.missing != NoCrossing::none)
      table.note(no_crossing_note(cs.missing, cs.missing_branch, k, s.params.I1 / s.params.I0));
  }
  return table.finish();
}

// Beams with mass: the crossings of the N lowest branches (docs/equations.md §26.7).
int write_massive_critical(const Settings& s, const std::vector<double>& orders, int branches) {
  const MassiveSolver<double> solver = [&] {
    try {
      return MassiveSolver<double>(s.params, SolverOptions{}, *s.model);
    } catch (const ParameterError& e) {
      throw UsageError(option_message(e));
    }
  }();
  CriticalTable table(s, orders.size());
  for (double k : orders) {
    const MassiveCriticalSpeeds<double> cs = massive_critical_speeds(solver, k, branches);
    table.order_done();
    for (const CriticalSpeed<double>& c : cs.crossings)
      table.add(k, c, "branch " + std::to_string(c.branch));
    if (cs.status == Status::failed && cs.crossings.empty())
      table.error("order " + shortest(k) + ": the count on the line failed");
    for (const int j : cs.above)
      table.note("note: order " + shortest(k) + ": branch " + std::to_string(j) +
                 " never meets omega = " + shortest(k) + " Omega (it stays above the line)");
  }
  return table.finish();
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
    return write_massive_critical(s, orders,
                                  shown > 0 ? shown : default_massive_branches_of(*s.model));
  }
  if (shown > 0)
    throw UsageError("--n-branches is for beams with mass (--rho-x, --rho-z); massless beams "
                     "give the crossings of every branch");
  return with_solver(s, [&](const auto& solver) { return write_critical(s, orders, solver); });
}

}  // namespace perpgyro::cli
