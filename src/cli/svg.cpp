#include "svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace perpgyro::cli {

namespace {

// Colour-blind-safe palette (Okabe and Ito): one colour per branch, or per family.
constexpr std::array<const char*, 7> colours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#E69F00", "#000000", "#56B4E9"};
const char* colour(std::size_t i) { return colours[i % colours.size()]; }

// Canvas and plot area in SVG user units.
constexpr double width = 760, height = 500;
constexpr double left = 80, right = 610, top = 50, bottom = 440;

struct Axis {
  double lo, hi, step;
  double to(double x, double a, double b) const { return a + (x - lo) / (hi - lo) * (b - a); }
};

// A tick step of 1, 2 or 5 times a power of ten giving about six intervals.
double tick_step(double span) {
  const double raw = span / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
}

std::string num(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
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

std::string text(double x, double y, const std::string& anchor, const std::string& body,
                 const std::string& extra = "") {
  return "<text x=\"" + num("%.1f", x) + "\" y=\"" + num("%.1f", y) + "\" text-anchor=\"" + anchor +
         "\"" + extra + ">" + escape(body) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const std::string& style) {
  return "<line x1=\"" + num("%.1f", x1) + "\" y1=\"" + num("%.1f", y1) + "\" x2=\"" +
         num("%.1f", x2) + "\" y2=\"" + num("%.1f", y2) + "\" " + style + "/>\n";
}

// The plot area as a <rect>, with extra attributes.
std::string plot_rect(const std::string& extra) {
  return "<rect x=\"" + num("%g", left) + "\" y=\"" + num("%g", top) + "\" width=\"" +
         num("%g", right - left) + "\" height=\"" + num("%g", bottom - top) + "\"" + extra + "/>";
}

// Grid lines, ticks and labels of one axis; `vertical` is the ω axis.
std::string ticks(const Axis& a, bool vertical) {
  std::string out;
  const double first = std::ceil(a.lo / a.step - 1e-9);
  for (double k = first; k * a.step <= a.hi + 1e-9 * a.step; ++k) {
    double v = k * a.step;
    if (std::abs(v) < 1e-9 * a.step) v = 0;  // no "-0" or "1e-17" labels
    const std::string label = num("%g", v);
    if (vertical) {
      const double y = a.to(v, bottom, top);
      out += line(left, y, right, y, "class=\"grid\"");
      out += line(left - 5, y, left, y, "class=\"axis\"");
      out += text(left - 8, y + 4, "end", label);
    } else {
      const double x = a.to(v, left, right);
      out += line(x, top, x, bottom, "class=\"grid\"");
      out += line(x, bottom, x, bottom + 5, "class=\"axis\"");
      out += text(x, bottom + 20, "middle", label);
    }
  }
  return out;
}

}  // namespace

CampbellPlot::CampbellPlot(std::size_t points, std::vector<Family> families,
                           std::size_t max_samples)
    : families_(std::move(families)),
      points_(points),
      stride_(std::max<std::size_t>(1, (points + max_samples - 1) / max_samples)) {
  for (const Family& f : families_) columns_ += static_cast<std::size_t>(f.branches);
  gyricity_.reserve(points_ / stride_ + 2);
  omega_.reserve((points_ / stride_ + 2) * columns_);
}

void CampbellPlot::add(double gyricity, const RootsView* views) {
  const std::size_t seen = seen_++;
  if (seen % stride_ != 0 && seen + 1 != points_) return;
  gyricity_.push_back(gyricity);
  for (std::size_t f = 0; f < families_.size(); ++f)
    for (int k = 0; k < views[f].branches; ++k)
      omega_.push_back(usable(views[f].roots[k].status) ? views[f].roots[k].omega
                                                        : std::numeric_limits<double>::quiet_NaN());
}

std::string CampbellPlot::svg(const std::string& title, const std::string& desc) const {
  Axis x{0, 1, 1}, y{0, 1, 1};
  if (!gyricity_.empty()) x = {gyricity_.front(), gyricity_.back(), 1};
  if (!(x.hi > x.lo)) x = {x.lo - 1, x.lo + 1, 1};  // a single Ω point
  x.step = tick_step(x.hi - x.lo);
  double top_omega = 0;
  for (double w : omega_)
    if (std::isfinite(w)) top_omega = std::max(top_omega, w);
  if (!(top_omega > 0)) top_omega = 1;
  y.step = tick_step(top_omega);
  y.hi = std::ceil(top_omega / y.step) * y.step;  // end the axis on a tick

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num("%g", width) + "\" height=\"" +
         num("%g", height) + "\" viewBox=\"0 0 " + num("%g", width) + " " + num("%g", height) +
         "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"13\">\n";
  out += "<title>" + escape(title) + "</title>\n";
  out += "<desc>" + escape(desc) + "</desc>\n";
  out +=
      "<style>.grid{stroke:#e4e4e4;stroke-width:1}.axis{stroke:#000;stroke-width:1}"
      ".branch{fill:none;stroke-width:1.8;stroke-linejoin:round;stroke-linecap:round}"
      "</style>\n";
  out += "<defs><clipPath id=\"plot-area\">" + plot_rect("") + "</clipPath></defs>\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  out += text(width / 2, 28, "middle", title, " font-size=\"16\"");
  out += ticks(x, false) + ticks(y, true);
  out += plot_rect(" fill=\"none\" class=\"axis\"") + "\n";
  out += text((left + right) / 2, bottom + 45, "middle", "gyricity \u03a9 [rad/s]");
  const double mid = (top + bottom) / 2;
  out += text(22, mid, "middle", "eigenfrequency \u03c9 [rad/s]",
              " transform=\"rotate(-90 22 " + num("%.1f", mid) + ")\"");

  // One <path> per branch; a point without a usable value starts a new subpath. The legend
  // names the branches of a single family, or the families.
  const bool by_family = families_.size() > 1;
  std::size_t column = 0;
  int legend_row = 0;
  auto legend = [&](const std::string& stroke, const std::string& dash, const std::string& label) {
    const double ly = top + 10 + 22 * legend_row++;
    out += line(right + 20, ly, right + 50, ly,
                "stroke=\"" + stroke + "\" stroke-width=\"2.5\"" + dash);
    out += text(right + 58, ly + 4, "start", label);
  };
  for (std::size_t f = 0; f < families_.size(); ++f) {
    const Family& fam = families_[f];
    const std::string dash = fam.dashed ? " stroke-dasharray=\"6,4\"" : "";
    for (int k = 0; k < fam.branches; ++k, ++column) {
      const std::string stroke = colour(by_family ? f : static_cast<std::size_t>(k));
      out += "<path class=\"branch\" stroke=\"";
      out += stroke;
      out += "\"";
      out += dash;
      out += " clip-path=\"url(#plot-area)\" d=\"";
      std::size_t run = 0;  // points so far in the current subpath
      for (std::size_t i = 0; i < gyricity_.size(); ++i) {
        const double w = omega_[i * columns_ + column];
        if (!std::isfinite(w)) {
          run = 0;
          continue;
        }
        out += run == 0 ? "M" : run == 1 ? "L" : " ";
        out += num("%.1f", x.to(gyricity_[i], left, right)) + "," +
               num("%.1f", y.to(w, bottom, top));
        ++run;
      }
      out += "\"/>\n";
      if (!by_family) legend(stroke, dash, "branch " + std::to_string(k + 1));
    }
    if (by_family) legend(colour(f), dash, fam.name);
  }
  // Overlay curves end where they leave the plot far above (an asymptote ∝ 1/Ω near Ω = 0).
  for (const Overlay::Curve& c : overlay_.curves) {
    const std::string dash = c.dotted ? " stroke-dasharray=\"2,3\"" : " stroke-dasharray=\"8,3,2,3\"";
    out += "<path class=\"overlay\" fill=\"none\" stroke-width=\"1.2\" stroke=\"" + c.stroke +
           "\"" + dash + " clip-path=\"url(#plot-area)\" d=\"";
    std::size_t run = 0;
    for (std::size_t i = 0; i < c.gyricity.size() && i < c.omega.size(); ++i) {
      const double w = c.omega[i];
      if (!std::isfinite(w) || w > 4 * y.hi || w < -y.hi) {
        run = 0;
        continue;
      }
      out += run == 0 ? "M" : run == 1 ? "L" : " ";
      out += num("%.1f", x.to(c.gyricity[i], left, right)) + "," + num("%.1f", y.to(w, bottom, top));
      ++run;
    }
    out += "\"/>\n";
    if (!c.label.empty()) legend(c.stroke, dash, c.label);
  }
  for (const Overlay::Marker& m : overlay_.markers) {
    if (!(m.gyricity >= x.lo && m.gyricity <= x.hi && m.omega >= y.lo && m.omega <= y.hi)) continue;
    out += "<circle class=\"crossing\" cx=\"" + num("%.1f", x.to(m.gyricity, left, right)) +
           "\" cy=\"" + num("%.1f", y.to(m.omega, bottom, top)) +
           "\" r=\"4\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace perpgyro::cli
