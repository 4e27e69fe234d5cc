// `perpgyro sweep --refine`: the avoided crossings of a sweep, located (crossings.hpp) and
// written as CSV to stderr or to --crossings FILE. The main CSV keeps the uniform Ω grid.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <iostream>
#include <optional>
#include <perpgyro/analysis/crossings.hpp>
#include <string>
#include <vector>

#include "options.hpp"
#include "output.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// --refine and --crossings, for parse()'s `extra`.
const boost::program_options::options_description& refine_options();

/// The CSV header and one row of the crossings report.
std::string crossings_header(Units units = Units::rad_s);
void append_crossing(std::string& out, const GapMinimum<double>& m, Units units = Units::rad_s);

/// Collects the gap minima of one model's sweep point by point and, at the end, locates them
/// and writes the report. Construct before the sweep: it opens --crossings FILE at once.
template <class SolverT>
class Refiner {
 public:
  /// nullopt-like: `active()` is false when neither --refine nor --crossings was given.
  /// `branches`: how many the sweep's rows carry (the solver's).
  Refiner(const Settings& s, int branches) {
    const auto& vm = s.values;
    units_ = s.units;
    const bool to_file = vm.count("crossings") > 0;
    if (!to_file && !(vm.count("refine") && vm["refine"].as<bool>())) return;
    if (to_file) {
      const std::string& path = vm["crossings"].as<std::string>();
      if (path.empty() || path == "-")
        throw UsageError("--crossings needs a file name (without it the report goes to stderr)");
      check_distinct(path, "--crossings", s.output.empty() ? std::string("-") : s.output,
                     "--output");  // no --output: the table goes to stdout
      check_distinct(path, "--crossings", s.plot, "--plot");
      file_.emplace(path, "--crossings");
    }
    scanner_.emplace(s.grid, CrossingOptions{}, branches);
  }

  bool active() const { return scanner_.has_value(); }

  /// Renames the report written by finish() into place.
  void commit() {
    if (file_) file_->commit();
  }

  void add(const RootsView* views) { scanner_->add(views[0].roots); }

  /// Locates every minimum found and writes the report (to the file: written, not yet
  /// committed); returns how many were not located.
  std::size_t finish(const SolverT& solver) {
    std::string out = crossings_header(units_);
    std::size_t missed = 0;
    for (const auto& c : scanner_->finish()) {
      const GapMinimum<double> m = locate_gap_minimum(solver, scanner_->grid(), c);
      missed += m.kind == CrossingKind::not_located;
      append_crossing(out, m, units_);
    }
    if (file_) {
      file_->write(out);
      file_->flush();
    } else {
      std::cerr << out << std::flush;
    }
    return missed;
  }

 private:
  std::optional<OutputFile> file_;
  std::optional<GapScanner<double>> scanner_;
  Units units_ = Units::rad_s;
};

}  // namespace perpgyro::cli
