#include "csv.hpp"

#include <array>
#include <charconv>

namespace perpgyro::cli {

void append_number(std::string& out, double x) {
  std::array<char, 32> buf;  // the longest shortest form of a double has 24 characters
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  out.append(buf.data(), ec == std::errc() ? end : buf.data());
}

std::string shortest(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

CsvWriter::CsvWriter(OutputFile& out, Format format) : out_(out), format_(format) {
  std::string header = "Omega";
  if (format_ == Format::long_) {
    header += ",branch,omega";
  } else {
    for (int k = 1; k <= Solver<double>::branches; ++k) header += ",omega_" + std::to_string(k);
  }
  out_.write(header + ",status\n");
}

void CsvWriter::write(const Spectrum<double>* first, std::size_t n) {
  buf_.clear();
  for (const Spectrum<double>* s = first; s != first + n; ++s) {
    if (format_ == Format::long_) {
      for (int k = 0; k < Solver<double>::branches; ++k) {
        append_number(buf_, s->gyricity);
        buf_ += ',' + std::to_string(k + 1) + ',';
        append_number(buf_, s->roots[k].omega);
        (buf_ += ',') += to_string(s->roots[k].status);
        buf_ += '\n';
      }
    } else {
      append_number(buf_, s->gyricity);
      for (const Root<double>& r : s->roots) {
        buf_ += ',';
        append_number(buf_, r.omega);
      }
      (buf_ += ',') += to_string(s->status);
      buf_ += '\n';
    }
  }
  out_.write(buf_);
}

}  // namespace perpgyro::cli
