// CSV output of a sweep, streamed block by block, numbers in shortest round-trip form.
#pragma once

#include <cstddef>
#include <limits>
#include <perpgyro/solve/sweep.hpp>
#include <string>
#include <vector>

#include "options.hpp"
#include "output.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// Appends the shortest decimal text that reads back to exactly `x` ("nan" for any NaN).
void append_number(std::string& out, double x);
std::string shortest(double x);
/// `x` to six significant digits ("%.6g"): a label on a plot, not a value to read back.
std::string six_digits(double x);

/// The CSV layout of a sweep, without any output: the header and the rows of each Ω point.
/// Wide layout: one row per Ω, the ω columns of every family, then one status column per
/// family (the worst of its roots). Long layout: one row per Ω, family and branch. Columns of a
/// named family carry its name as prefix (wide) or in a `model` column (long). The Python
/// package's Sweep.to_csv formats with it too, so that both write the same bytes.
class CsvTable {
 public:
  /// `sensitivities`: names of extra columns per branch, dω_k/d<name> (single family only):
  /// wide `domega_<k>_d<name>` after the status column, name-major; long `domega_d<name>`.
  /// `labels`: names of extra text columns per branch (single family only), after the
  /// sensitivities: wide `<name>_<k>`, name-major; long `<name>`.
  /// `lead`: the name of a first column, before Omega (map: the varied parameter), whose value
  /// set_lead() gives for the rows that follow.
  CsvTable(Format format, std::vector<Family> families, std::vector<std::string> sensitivities = {},
           std::vector<std::string> labels = {}, std::string lead = "");
  /// Writes every Ω and ω (and dω/dp, but not the slope dω/dΩ) in `u`, the column names
  /// suffixed (units_suffix); rad/s until called.
  void set_units(Units u) { units_ = u; }
  /// The header line, with its newline.
  std::string header() const;
  /// The lead column's text in the rows formatted from now on.
  void set_lead(const std::string& value) { lead_value_ = value + ','; }
  /// Appends the rows of one Ω point to `out`; views[f] holds family f's roots;
  /// `extra[k * names + p]` the sensitivity p of branch k (when sensitivities were named),
  /// `text[k * labels + l]` the label l of branch k (when labels were named). Const, so
  /// threads can format parts of a block into their own strings.
  void format(std::string& out, double gyricity, const RootsView* views,
              const double* extra = nullptr, const char* const* text = nullptr) const;

 private:
  Format format_;
  std::vector<Family> families_;
  std::vector<std::string> sensitivities_;
  std::vector<std::string> labels_;
  std::string lead_;
  bool named_;              // more than one family: prefixed columns
  std::string lead_value_;  // the lead column's value and its comma, or nothing
  Units units_ = Units::rad_s;
  double value(double rad_per_s) const { return in_units(rad_per_s, units_); }
  // A root's ω in the unit, or NaN ("nan") when its status is not usable (failed,
  // not_converged): the value a failed solve leaves is no eigenfrequency.
  double omega_value(const Root<double>& r) const {
    return usable(r.status) ? value(r.omega) : std::numeric_limits<double>::quiet_NaN();
  }
  // dω/dp in the unit; the slope dω/dΩ (sensitivity "Omega") has none
  double sensitivity(std::size_t p, double x) const {
    return sensitivities_[p] == "Omega" ? x : value(x);
  }
  std::string sensitivity_suffix(const std::string& p) const {
    return p == "Omega" ? "" : units_suffix(units_);
  }
};

/// A CsvTable streamed to an output: the header on construction, then the rows of each Ω
/// point added.
class CsvWriter {
 public:
  CsvWriter(OutputFile& out, Format format, std::vector<Family> families,
            std::vector<std::string> sensitivities = {}, std::vector<std::string> labels = {},
            const std::string& lead = "", Units units = Units::rad_s);
  void set_lead(const std::string& value) { table_.set_lead(value); }
  void add(double gyricity, const RootsView* views, const double* extra = nullptr,
           const char* const* text = nullptr) {
    table_.format(buf_, gyricity, views, extra, text);
  }
  void format(std::string& out, double gyricity, const RootsView* views,
              const double* extra = nullptr, const char* const* text = nullptr) const {
    table_.format(out, gyricity, views, extra, text);
  }
  void write(const std::string& rows) { out_.write(rows); }
  /// Hands the rows added so far to the output.
  void flush();

 private:
  OutputFile& out_;
  CsvTable table_;
  std::string buf_;  // reused between blocks
};

}  // namespace perpgyro::cli
