// CSV output of a sweep, streamed block by block, numbers in shortest round-trip form.
#pragma once

#include <cstddef>
#include <perpgyro/sweep.hpp>
#include <string>

#include "options.hpp"
#include "output.hpp"

namespace perpgyro::cli {

/// Appends the shortest decimal text that reads back to exactly `x` ("nan" for NaN).
void append_number(std::string& out, double x);
std::string shortest(double x);

/// Writes the header on construction and one or six rows per Spectrum, as the format says.
class CsvWriter {
 public:
  CsvWriter(OutputFile& out, Format format);
  void write(const Spectrum<double>* first, std::size_t n);

 private:
  OutputFile& out_;
  Format format_;
  std::string buf_;  // reused between blocks
};

}  // namespace perpgyro::cli
