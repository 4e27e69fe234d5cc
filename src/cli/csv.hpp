// CSV output of a sweep, streamed block by block, numbers in shortest round-trip form.
#pragma once

#include <cstddef>
#include <perpgyro/sweep.hpp>
#include <string>
#include <vector>

#include "options.hpp"
#include "output.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// Appends the shortest decimal text that reads back to exactly `x` ("nan" for NaN).
void append_number(std::string& out, double x);
std::string shortest(double x);

/// Writes the header on construction, then the rows of each Ω point added. Wide layout: one
/// row per Ω, the ω columns of every family, then one status column per family (the worst of
/// its roots). Long layout: one row per Ω, family and branch. Columns of a named family carry
/// its name as prefix (wide) or in a `model` column (long).
class CsvWriter {
 public:
  /// `sensitivities`: names of extra columns per branch, dω_k/d<name> (single family only):
  /// wide `domega_<k>_d<name>` after the status column, name-major; long `domega_d<name>`.
  CsvWriter(OutputFile& out, Format format, std::vector<Family> families,
            std::vector<std::string> sensitivities = {});
  /// The rows of one Ω point; views[f] holds family f's roots; `extra[k * names + p]` the
  /// sensitivity p of branch k (when sensitivities were named).
  void add(double gyricity, const RootsView* views, const double* extra = nullptr) {
    format(buf_, gyricity, views, extra);
  }
  /// The same rows appended to `out` instead: const, so threads can format parts of a block
  /// into their own strings, handed over in order with write().
  void format(std::string& out, double gyricity, const RootsView* views,
              const double* extra = nullptr) const;
  void write(const std::string& rows) { out_.write(rows); }
  /// Hands the rows added so far to the output.
  void flush();

 private:
  OutputFile& out_;
  Format format_;
  std::vector<Family> families_;
  std::vector<std::string> sensitivities_;
  bool named_;       // more than one family: prefixed columns
  std::string buf_;  // reused between blocks
};

}  // namespace perpgyro::cli
