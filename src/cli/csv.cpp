#include "csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <utility>

#include "shortest.hpp"

namespace perpgyro::cli {

namespace {

// the longest text one number takes ("-2.2250738585072014e-308" has 24 characters)
constexpr std::size_t number_width = 32;

char* put_number(char* p, double x) {
  if (std::isnan(x)) return std::copy_n("nan", 3, p);  // to_chars: "-nan" with the sign bit set
  return write_shortest(p, x);
}

char* put_text(char* p, const char* text) {
  return std::copy_n(text, std::strlen(text), p);
}

}  // namespace

void append_number(std::string& out, double x) {
  char buf[number_width];
  out.append(buf, put_number(buf, x));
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
        append_number(out, omega_value(views[f].roots[k]));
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
  // the wide row written straight into `out`, grown once by a bound on its length
  std::size_t columns = 1 + np * static_cast<std::size_t>(views[0].branches);
  std::size_t texts = lead_value_.size();
  for (std::size_t f = 0; f < n; ++f) {
    columns += static_cast<std::size_t>(views[f].branches);
    texts += std::strlen(to_string(views[f].status)) + 1;
  }
  for (std::size_t l = 0; l < nl * static_cast<std::size_t>(views[0].branches); ++l)
    texts += std::strlen(text[l]) + 1;
  const std::size_t start = out.size();
  out.resize(start + columns * (number_width + 1) + texts + 1);
  char* const begin = &out[0];
  char* p = put_text(begin + start, lead_value_.c_str());
  p = put_number(p, value(gyricity));
  for (std::size_t f = 0; f < n; ++f)
    for (int k = 0; k < views[f].branches; ++k) {
      *p++ = ',';
      p = put_number(p, omega_value(views[f].roots[k]));
    }
  for (std::size_t f = 0; f < n; ++f) {
    *p++ = ',';
    p = put_text(p, to_string(views[f].status));
  }
  for (std::size_t q = 0; q < np; ++q)
    for (int k = 0; k < views[0].branches; ++k) {
      *p++ = ',';
      p = put_number(p, sensitivity(q, extra[k * np + q]));
    }
  for (std::size_t l = 0; l < nl; ++l)
    for (int k = 0; k < views[0].branches; ++k) {
      *p++ = ',';
      p = put_text(p, text[k * nl + l]);
    }
  *p++ = '\n';
  out.resize(static_cast<std::size_t>(p - begin));
}

void CsvWriter::flush() {
  out_.write(buf_);
  buf_.clear();
}

}  // namespace perpgyro::cli
