#include "svg_doc.hpp"

#include <cstdio>
#include <cstring>

namespace perpgyro::cli::svg {

std::string num(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string num(double x) { return num("%.1f", x); }

std::size_t text_length(std::string_view s) {
  std::size_t n = 0;
  for (const char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

double text_width(std::string_view s, double font_size) {
  double em = 0;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if ((u & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte
    if (u >= 0x80) em += 0.7;          // ², ³, Ω, ω, ...
    else if (c == ' ') em += 0.32;
    else if (std::strchr("iljI.,:;|!'()[]", c)) em += 0.4;
    else if (std::strchr("ftr", c)) em += 0.42;
    else if (std::strchr("mwMW", c)) em += 1.0;
    else if (c >= 'A' && c <= 'Z') em += 0.75;
    else em += 0.64;  // digits 0.636, lower case up to 0.635, signs
  }
  return em * font_size;
}

std::string subscript(int n) {
  std::string out;
  for (const char d : std::to_string(n))  // U+2080 + d: E2 82 (80 + d) in UTF-8
    out += {'\xe2', '\x82', static_cast<char>(0x80 + (d - '0'))};
  return out;
}

std::string escape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

std::string open_document(const Page& page, const std::string& title, const std::string& desc) {
  const std::string w = num(page.size_format, page.width), h = num(page.size_format, page.height);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
         "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"" + page.font_family +
         "\" font-size=\"" + std::to_string(page.font_size) + "\">\n<title>" + escape(title) +
         "</title>\n<desc>" + escape(desc) + "</desc>\n";
}

std::string style(const std::string& css) { return "<style>" + css + "</style>\n"; }

std::string background(const std::string& fill) {
  return "<rect width=\"100%\" height=\"100%\" fill=\"" + fill + "\"/>\n";
}

std::string text(double x, double y, const std::string& body, const std::string& attributes) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + attributes + ">" + escape(body) +
         "</text>\n";
}

std::string text(double x, double y, Anchor anchor, const std::string& body,
                 const std::string& attributes) {
  const char* name = anchor == Anchor::start ? "start" : anchor == Anchor::middle ? "middle" : "end";
  return text(x, y, body, std::string(" text-anchor=\"") + name + "\"" + attributes);
}

std::string line(double x1, double y1, double x2, double y2, const std::string& attributes) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
         num(y2) + "\" " + attributes + "/>\n";
}

std::string polyline(const std::vector<std::array<double, 2>>& points,
                     const std::string& attributes) {
  std::string s = "<polyline fill=\"none\" " + attributes + " points=\"";
  for (const auto& q : points) s += num(q[0]) + "," + num(q[1]) + " ";
  return s + "\"/>\n";
}

std::string circle(double cx, double cy, const std::string& r, const std::string& attributes) {
  return "<circle cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + r + "\" " + attributes +
         "/>\n";
}

std::string cell(double x, double y, double w, double h, const std::string& fill) {
  return rect("%.2f", x, y, w, h, " fill=\"" + fill + "\"") + "\n";
}

std::string rect(const char* format, double x, double y, double w, double h,
                 const std::string& attributes) {
  return "<rect x=\"" + num(format, x) + "\" y=\"" + num(format, y) + "\" width=\"" +
         num(format, w) + "\" height=\"" + num(format, h) + "\"" + attributes + "/>";
}

double tick_step(double span) {
  const double raw = span / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

std::vector<double> linear_ticks(double lo, double hi, double step) {
  std::vector<double> out;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k)
    out.push_back(std::abs(k) < 1e-9 ? 0.0 : k * step);  // no "-0" or "1e-17" labels
  return out;
}

std::vector<double> log_ticks(double lo, double hi) {
  std::vector<double> out;
  // decades counted in integers: a float loop counter would carry rounding from one to the next
  const int first = int(std::floor(std::log10(lo)));
  const int last = int(std::floor(std::log10(hi * (1 + 1e-9))));
  for (int e = first; e <= last; ++e) {
    const double d = std::pow(10.0, e);
    for (double m : {1.0, 2.0, 5.0})
      if (m * d >= lo * (1 - 1e-9) && m * d <= hi * (1 + 1e-9)) out.push_back(m * d);
  }
  return out;
}

std::vector<double> tick_values(const Scale& s) {
  return s.log ? log_ticks(s.lo, s.hi) : linear_ticks(s.lo, s.hi, tick_step(s.hi - s.lo));
}

std::string x_ticks(const Frame& f, const Scale& x, const std::vector<double>& values, bool grid) {
  std::string out;
  for (const double v : values) {
    const double at = x(v);
    if (grid) out += line(at, f.top, at, f.bottom, "class=\"grid\"");
    out += line(at, f.bottom, at, f.bottom + 5, "class=\"axis\"");
    out += text(at, f.bottom + 20, Anchor::middle, num("%g", v));
  }
  return out;
}

std::string y_ticks(const Frame& f, const Scale& y, const std::vector<double>& values, bool grid) {
  std::string out;
  for (const double v : values) {
    const double at = y(v);
    if (grid) out += line(f.left, at, f.right, at, "class=\"grid\"");
    out += line(f.left - 5, at, f.left, at, "class=\"axis\"");
    out += text(f.left - 8, at + 4, Anchor::end, num("%g", v));
  }
  return out;
}

}  // namespace perpgyro::cli::svg
