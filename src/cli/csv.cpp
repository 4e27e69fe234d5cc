#include "csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace perpgyro::cli {

void append_number(std::string& out, double x) {
  if (std::isnan(x)) {  // to_chars writes "-nan" for a NaN with its sign bit set
    out += "nan";
    return;
  }
  std::array<char, 32> buf;  // the longest shortest form of a double has 24 characters
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  out.append(buf.data(), ec == std::errc() ? end : buf.data());
}

void append_root(std::string& out, const Root<double>& r) {
  append_number(out, usable(r.status) ? r.omega : std::numeric_limits<double>::quiet_NaN());
}

std::string shortest(double x) {
  std::string s;
  append_number(s, x);
  return s;
}

std::string six_digits(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

CsvTable::CsvTable(Format format, std::vector<Family> families,
                   std::vector<std::string> sensitivities, std::vector<std::string> labels,
                   std::string lead)
    : format_(format),
      families_(std::move(families)),
      sensitivities_(std::move(sensitivities)),
      labels_(std::move(labels)),
      lead_(std::move(lead)),
      named_(families_.size() > 1) {}

void CsvTable::append_omega(std::string& out, const Root<double>& r) const {
  append_number(out, usable(r.status) ? value(r.omega) : std::numeric_limits<double>::quiet_NaN());
}

std::string CsvTable::header() const {
  const std::string unit = units_suffix(units_);
  std::string header = (lead_.empty() ? "" : lead_ + ",") + "Omega" + unit;
  if (format_ == Format::long_) {
    header += (named_ ? ",model,branch,omega" : ",branch,omega") + unit;
    header += ",status";
    for (const std::string& p : sensitivities_) header += ",domega_d" + p + sensitivity_suffix(p);
    for (const std::string& l : labels_) header += "," + l;
  } else {
    for (const Family& f : families_)
      for (int k = 1; k <= f.branches; ++k)
        header += "," + (named_ ? f.name + "_" : "") + "omega_" + std::to_string(k) + unit;
    for (const Family& f : families_) header += "," + (named_ ? f.name + "_" : "") + "status";
    for (const std::string& p : sensitivities_)
      for (int k = 1; k <= families_.front().branches; ++k)
        header += ",domega_" + std::to_string(k) + "_d" + p + sensitivity_suffix(p);
    for (const std::string& l : labels_)
      for (int k = 1; k <= families_.front().branches; ++k) header += "," + l + "_" + std::to_string(k);
  }
  return header + "\n";
}

CsvWriter::CsvWriter(OutputFile& out, Format format, std::vector<Family> families,
                     std::vector<std::string> sensitivities, std::vector<std::string> labels,
                     const std::string& lead, Units units)
    : out_(out), table_(format, std::move(families), std::move(sensitivities), std::move(labels), lead) {
  table_.set_units(units);
  out_.write(table_.header());
}

void CsvTable::format(std::string& out, double gyricity, const RootsView* views,
                       const double* extra, const char* const* text) const {
  const std::size_t n = families_.size(), np = extra ? sensitivities_.size() : 0;
  const std::size_t nl = text ? labels_.size() : 0;
  if (format_ == Format::long_) {
    for (std::size_t f = 0; f < n; ++f)
      for (int k = 0; k < views[f].branches; ++k) {
        out += lead_value_;
        append_number(out, value(gyricity));
        if (named_) (out += ',') += families_[f].name;
        out += ',';
        out += std::to_string(k + 1);
        out += ',';
        append_omega(out, views[f].roots[k]);
        (out += ',') += to_string(views[f].roots[k].status);
        for (std::size_t p = 0; p < np; ++p) {
          out += ',';
          append_number(out, sensitivity(p, extra[k * np + p]));
        }
        for (std::size_t l = 0; l < nl; ++l) (out += ',') += text[k * nl + l];
        out += '\n';
      }
    return;
  }
  out += lead_value_;
  append_number(out, value(gyricity));
  for (std::size_t f = 0; f < n; ++f)
    for (int k = 0; k < views[f].branches; ++k) {
      out += ',';
      append_omega(out, views[f].roots[k]);
    }
  for (std::size_t f = 0; f < n; ++f) (out += ',') += to_string(views[f].status);
  for (std::size_t p = 0; p < np; ++p)
    for (int k = 0; k < views[0].branches; ++k) {
      out += ',';
      append_number(out, sensitivity(p, extra[k * np + p]));
    }
  for (std::size_t l = 0; l < nl; ++l)
    for (int k = 0; k < views[0].branches; ++k) (out += ',') += text[k * nl + l];
  out += '\n';
}

void CsvWriter::flush() {
  out_.write(buf_);
  buf_.clear();
}

}  // namespace perpgyro::cli
