#include "svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "svg_doc.hpp"

namespace perpgyro::cli {

namespace {

using svg::num;
using svg::Anchor;
using svg::text;
using svg::line;

// Colour-blind-safe palette (Okabe and Ito): one colour per branch, or per family.
constexpr std::array<const char*, 7> colours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#E69F00", "#000000", "#56B4E9"};
const char* colour(std::size_t i) { return colours[i % colours.size()]; }
// Beyond seven branches the colours come round again, each round with its own dash, so that
// the first 21 branches (beams with mass: up to 200) are told apart.
std::string branch_dash(std::size_t k) {
  constexpr std::array<const char*, 3> dashes = {"", " stroke-dasharray=\"7,3\"",
                                                 " stroke-dasharray=\"2,2.5\""};
  return dashes[(k / colours.size()) % dashes.size()];
}
// Legend rows that fit beside the plot; the last says how many more branches there are.
constexpr int max_legend_rows = 17;

// Canvas and plot area in SVG user units. The canvas widens for long legend labels.
constexpr double min_width = 760, height = 500;
constexpr double left = 80, right = 610, top = 50, bottom = 440;
// a conservative width of one character of the 13-unit sans-serif text
constexpr double char_width = 8;
constexpr svg::Frame frame{left, right, top, bottom};

// The plot area as a <rect>, with extra attributes.
std::string plot_rect(const std::string& extra) {
  return svg::rect("%g", left, top, right - left, bottom - top, extra);
}

// <path> data through the points (x_at(i), omega_at(i)), i < n: a point that is not drawn
// (`skip`) ends the subpath, and the next one drawn starts a new one.
template <class X, class W, class Skip>
std::string broken_path(const svg::Scale& x, const svg::Scale& y, std::size_t n, X&& x_at,
                        W&& omega_at, Skip&& skip) {
  std::string out;
  std::size_t run = 0;  // points so far in the current subpath
  for (std::size_t i = 0; i < n; ++i) {
    const double w = omega_at(i);
    if (skip(w)) {
      run = 0;
      continue;
    }
    out += run == 0 ? "M" : run == 1 ? "L" : " ";
    out += num(x(x_at(i))) + "," + num(y(w));
    ++run;
  }
  return out;
}

}  // namespace

CampbellPlot::CampbellPlot(std::size_t points, std::vector<Family> families,
                           std::size_t max_samples)
    : families_(std::move(families)),
      points_(points),
      stride_(std::max<std::size_t>(1, (points + max_samples - 1) / max_samples)),
      max_samples_(max_samples) {
  for (const Family& f : families_) columns_ += static_cast<std::size_t>(f.branches);
  gyricity_.reserve(points_ / stride_ + 2);
  omega_.reserve((points_ / stride_ + 2) * columns_);
}

namespace {

// Appends one point's roots in `units`, NaN where not usable.
void append_roots(std::vector<double>& omega, std::size_t families, const RootsView* views,
                  Units units) {
  for (std::size_t f = 0; f < families; ++f)
    for (int k = 0; k < views[f].branches; ++k)
      omega.push_back(usable(views[f].roots[k].status)
                          ? in_units(views[f].roots[k].omega, units)
                          : std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

void CampbellPlot::set_overlay(Overlay overlay) {
  for (Overlay::Curve& c : overlay.curves) {
    for (double& g : c.gyricity) g = in_units(g, units_);
    for (double& w : c.omega) w = in_units(w, units_);
  }
  for (Overlay::Marker& m : overlay.markers)
    m.gyricity = in_units(m.gyricity, units_), m.omega = in_units(m.omega, units_);
  overlay_ = std::move(overlay);
}

void CampbellPlot::add(double gyricity_rad_s, const RootsView* views) {
  const double gyricity = in_units(gyricity_rad_s, units_);
  const std::size_t seen = seen_++;
  if (style_.inset && gyricity >= style_.inset->omin && gyricity <= style_.inset->omax &&
      inset_seen_++ % inset_stride_ == 0) {
    inset_gyricity_.push_back(gyricity);
    append_roots(inset_omega_, families_.size(), views, units_);
    if (inset_gyricity_.size() >= 2 * max_samples_) {  // keep every other one from now on
      for (std::size_t i = 0; 2 * i < inset_gyricity_.size(); ++i) {
        inset_gyricity_[i] = inset_gyricity_[2 * i];
        std::copy_n(inset_omega_.begin() + static_cast<std::ptrdiff_t>(2 * i * columns_), columns_,
                    inset_omega_.begin() + static_cast<std::ptrdiff_t>(i * columns_));
      }
      inset_gyricity_.resize((inset_gyricity_.size() + 1) / 2);
      inset_omega_.resize(inset_gyricity_.size() * columns_);
      inset_stride_ *= 2;
    }
  }
  if (seen % stride_ != 0 && seen + 1 != points_) return;
  gyricity_.push_back(gyricity);
  append_roots(omega_, families_.size(), views, units_);
}

void check_style(const PlotStyle& style, const std::vector<Family>& families) {
  int most = 0;
  for (const Family& f : families) most = std::max(most, f.branches);
  for (int b : style.branches)
    if (b > most)
      throw UsageError("--show-branches: there is no branch " + std::to_string(b) +
                       " (the plot has branches 1-" + std::to_string(most) + ")");
  if (style.labels.empty()) return;
  const std::size_t entries =
      families.size() > 1 ? families.size()
                          : (style.branches.empty() ? static_cast<std::size_t>(most)
                                                    : style.branches.size());
  if (style.labels.size() != entries)
    throw UsageError("--legend gives " + std::to_string(style.labels.size()) +
                     " labels, but the legend has " + std::to_string(entries) + " entries (" +
                     (families.size() > 1 ? "one per family" : "one per branch drawn") + ")");
}

std::string CampbellPlot::svg(const std::string& default_title, const std::string& desc) const {
  const std::string title = style_.title.value_or(default_title);
  const std::function<bool(int)> shown = [&](int k) {  // branch k + 1
    return style_.branches.empty() ||
           std::binary_search(style_.branches.begin(), style_.branches.end(), k + 1);
  };
  svg::Scale x{0, 1, false, left, right}, y{0, 1, false, bottom, top};
  if (!gyricity_.empty()) x.lo = gyricity_.front(), x.hi = gyricity_.back();
  if (!(x.hi > x.lo)) {  // a single Omega point
    const double g = x.lo;
    x.lo = g - 1, x.hi = g + 1;
  }
  const double x_step = svg::tick_step(x.hi - x.lo);
  double y_step = 1;
  if (style_.omega_range) {
    y.lo = style_.omega_range->first, y.hi = style_.omega_range->second;
    y_step = svg::tick_step(y.hi - y.lo);
  } else {
    // fitted to the branches drawn, on ticks; from 0 unless they all lie well above it
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (std::size_t i = 0; i < gyricity_.size(); ++i) {
      std::size_t column = 0;
      for (const Family& fam : families_)
        for (int k = 0; k < fam.branches; ++k, ++column) {
          const double w = omega_[i * columns_ + column];
          if (!shown(k) || !std::isfinite(w)) continue;
          lo = std::min(lo, w), hi = std::max(hi, w);
        }
    }
    if (!(hi > 0)) lo = 0, hi = 1;
    if (lo < 0.5 * hi) lo = 0;
    if (!(hi > lo)) lo = std::max(0.0, lo - 1), hi = hi + 1;  // one flat value
    y_step = svg::tick_step(hi - lo);
    y.lo = std::floor(lo / y_step) * y_step, y.hi = std::ceil(hi / y_step) * y_step;
  }

  // the legend's entries, to size the canvas
  const bool by_family = families_.size() > 1;
  std::vector<std::string> entries;
  if (style_.legend) {
    for (std::size_t f = 0; f < families_.size(); ++f) {
      if (by_family) {
        entries.push_back(families_[f].label.empty() ? families_[f].name : families_[f].label);
        continue;
      }
      for (int k = 0; k < families_[f].branches; ++k)
        if (shown(k)) entries.push_back("branch " + std::to_string(k + 1));
    }
    if (!style_.labels.empty()) entries = style_.labels;
  }
  std::size_t longest = 0;
  for (const std::string& e : entries) longest = std::max(longest, svg::text_length(e));
  for (const Overlay::Curve& c : overlay_.curves)
    if (style_.legend) longest = std::max(longest, svg::text_length(c.label));
  const double width = std::max({min_width, right + 58 + char_width * double(longest) + 12,
                                  svg::text_width(title, 16) + 40});

  std::string out =
      svg::open_document({width, height, "Helvetica, Arial, sans-serif", 13}, title, desc);
  out += svg::style(
      ".grid{stroke:#e4e4e4;stroke-width:1}.axis{stroke:#000;stroke-width:1}"
      ".branch{fill:none;stroke-width:1.8;stroke-linejoin:round;stroke-linecap:round}");
  out += "<defs><clipPath id=\"plot-area\">" + plot_rect("") + "</clipPath></defs>\n";
  out += svg::background("#fff");
  out += text(width / 2, 28, Anchor::middle, title, " font-size=\"16\"");
  out += svg::x_ticks(frame, x, svg::linear_ticks(x.lo, x.hi, x_step), true);
  out += svg::y_ticks(frame, y, svg::linear_ticks(y.lo, y.hi, y_step), true);
  out += plot_rect(" fill=\"none\" class=\"axis\"") + "\n";
  const std::string unit = units_label(units_);
  out += text((left + right) / 2, bottom + 45, Anchor::middle, "gyricity \u03a9 [" + unit + "]");
  const double mid = (top + bottom) / 2;
  out += text(22, mid, Anchor::middle, "eigenfrequency \u03c9 [" + unit + "]",
              " transform=\"rotate(-90 22 " + num(mid) + ")\"");

  // One <path> per branch drawn; a point without a usable value starts a new subpath. The
  // legend names the branches of a single family, or the families.
  std::size_t column = 0, entry = 0;
  int legend_row = 0;
  auto legend = [&](const std::string& stroke, const std::string& dash, const std::string& label) {
    if (!style_.legend || legend_row >= max_legend_rows) return;
    const double ly = top + 10 + 22 * legend_row++;
    if (legend_row == max_legend_rows && entries.size() > std::size_t(max_legend_rows)) {
      out += text(right + 20, ly + 4, Anchor::start,
                  "\u2026 and " + std::to_string(entries.size() - (max_legend_rows - 1)) + " more");
      return;
    }
    out += line(right + 20, ly, right + 50, ly,
                "stroke=\"" + stroke + "\" stroke-width=\"2.5\"" + dash);
    out += text(right + 58, ly + 4, Anchor::start, label);
  };
  for (std::size_t f = 0; f < families_.size(); ++f) {
    const Family& fam = families_[f];
    const std::string family_dash = fam.dashed ? " stroke-dasharray=\"6,4\"" : "";
    for (int k = 0; k < fam.branches; ++k, ++column) {
      if (!shown(k)) continue;
      const std::string stroke = colour(by_family ? f : static_cast<std::size_t>(k));
      const std::string dash = by_family ? family_dash : branch_dash(static_cast<std::size_t>(k));
      out += "<path class=\"branch\" stroke=\"";
      out += stroke;
      out += "\"";
      out += dash;
      out += " clip-path=\"url(#plot-area)\" d=\"";
      out += broken_path(
          x, y, gyricity_.size(), [&](std::size_t i) { return gyricity_[i]; },
          [&](std::size_t i) { return omega_[i * columns_ + column]; },
          [](double w) { return !std::isfinite(w); });
      out += "\"/>\n";
      if (!by_family && entry < entries.size()) legend(stroke, dash, entries[entry++]);
    }
    if (by_family && entry < entries.size()) legend(colour(f), family_dash, entries[entry++]);
  }
  // Overlay curves end where they leave the plot far above (an asymptote ∝ 1/Ω near Ω = 0).
  for (const Overlay::Curve& c : overlay_.curves) {
    const std::string dash = c.dotted ? " stroke-dasharray=\"2,3\"" : " stroke-dasharray=\"8,3,2,3\"";
    out += "<path class=\"overlay\" fill=\"none\" stroke-width=\"1.2\" stroke=\"" + c.stroke +
           "\"" + dash + " clip-path=\"url(#plot-area)\" d=\"";
    out += broken_path(
        x, y, std::min(c.gyricity.size(), c.omega.size()),
        [&](std::size_t i) { return c.gyricity[i]; }, [&](std::size_t i) { return c.omega[i]; },
        [&](double w) {
          const double span = y.hi - y.lo;
          return !std::isfinite(w) || w > y.hi + 3 * span || w < y.lo - span;
        });
    out += "\"/>\n";
    if (!c.label.empty()) legend(c.stroke, dash, c.label);
  }
  for (const Overlay::Marker& m : overlay_.markers) {
    if (!(m.gyricity >= x.lo && m.gyricity <= x.hi && m.omega >= y.lo && m.omega <= y.hi)) continue;
    out += "<circle class=\"crossing\" cx=\"" + num(x(m.gyricity)) + "\" cy=\"" +
           num(y(m.omega)) + "\" r=\"4\" fill=\"none\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
  }
  if (style_.inset) out += inset(x, y, shown);
  out += svg::close_document();
  return out;
}

std::string CampbellPlot::inset(const svg::Scale& x, const svg::Scale& y,
                                const std::function<bool(int)>& shown) const {
  const PlotStyle::Inset& in = *style_.inset;
  // the window on the main axes, clipped to them
  const double wx0 = x(std::max(in.omin, x.lo)), wx1 = x(std::min(in.omax, x.hi));
  const double wy0 = y(std::min(in.wmax, y.hi)), wy1 = y(std::max(in.wmin, y.lo));
  // the box: in the corner of the plot whose area holds the fewest drawn points and not the
  // window
  const double bw = 0.42 * (right - left), bh = 0.40 * (bottom - top), pad = 10;
  const std::array<std::array<double, 2>, 4> corners = {{{right - pad - bw, top + pad},
                                                         {left + pad, top + pad},
                                                         {right - pad - bw, bottom - pad - bh},
                                                         {left + pad, bottom - pad - bh}}};
  std::size_t best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const double bx = corners[c][0], by = corners[c][1];
    const bool covers = wx1 > bx && wx0 < bx + bw && wy1 > by && wy0 < by + bh;
    double cost = covers ? 1e9 : 0;
    for (std::size_t i = 0; i < gyricity_.size(); ++i) {
      const double px = x(gyricity_[i]);
      if (px < bx || px > bx + bw) continue;
      for (std::size_t k = 0; k < columns_; ++k) {
        const double w = omega_[i * columns_ + k];
        if (std::isfinite(w) && y(w) >= by && y(w) <= by + bh) cost += 1;
      }
    }
    if (cost < best_cost) best_cost = cost, best = c;
  }
  const double bx = corners[best][0], by = corners[best][1];
  // the inner axes leave room for the tick labels inside the box
  const double il = bx + 38, ir = bx + bw - 8, it = by + 8, ib = by + bh - 20;
  const svg::Scale xs{in.omin, in.omax, false, il, ir}, ys{in.wmin, in.wmax, false, ib, it};
  std::string out = "<g class=\"inset\">\n";
  out += svg::rect("%g", wx0, wy0, wx1 - wx0, wy1 - wy0,
                   " class=\"inset-window\" fill=\"none\" stroke=\"#333\" stroke-width=\"1\"");
  // two lines from the window to the box, between the sides that face each other
  struct Segment {
    double x0, y0, x1, y1;
  };
  const auto [w, c] = bx >= wx1           ? std::pair{Segment{wx1, wy0, wx1, wy1}, Segment{bx, by, bx, by + bh}}
                      : bx + bw <= wx0    ? std::pair{Segment{wx0, wy0, wx0, wy1},
                                                   Segment{bx + bw, by, bx + bw, by + bh}}
                      : by + bh <= wy0    ? std::pair{Segment{wx0, wy0, wx1, wy0},
                                                   Segment{bx, by + bh, bx + bw, by + bh}}
                                          : std::pair{Segment{wx0, wy1, wx1, wy1}, Segment{bx, by, bx + bw, by}};
  const std::string connector = "stroke=\"#888\" stroke-width=\"0.8\"";
  out += line(w.x0, w.y0, c.x0, c.y0, connector) + line(w.x1, w.y1, c.x1, c.y1, connector);
  out += svg::rect("%g", bx, by, bw, bh, " class=\"inset-box\" fill=\"#fff\" stroke=\"#333\"");
  out += "<clipPath id=\"inset-area\">" + svg::rect("%g", il, it, ir - il, ib - it, "") +
         "</clipPath>\n";
  const std::string small = " font-size=\"10\"";
  for (double v : svg::linear_ticks(in.omin, in.omax, svg::tick_step(in.omax - in.omin)))
    out += line(xs(v), ib, xs(v), ib - 4, "class=\"axis\"") +
           text(xs(v), ib + 12, Anchor::middle, num("%g", v), small);
  for (double v : svg::linear_ticks(in.wmin, in.wmax, svg::tick_step(in.wmax - in.wmin)))
    out += line(il, ys(v), il + 4, ys(v), "class=\"axis\"") +
           text(il - 3, ys(v) + 3, Anchor::end, num("%g", v), small);
  out += svg::rect("%g", il, it, ir - il, ib - it, " fill=\"none\" class=\"axis\"");
  const bool by_family = families_.size() > 1;
  std::size_t column = 0;
  for (std::size_t f = 0; f < families_.size(); ++f) {
    const std::string family_dash = families_[f].dashed ? " stroke-dasharray=\"6,4\"" : "";
    for (int k = 0; k < families_[f].branches; ++k, ++column) {
      if (!shown(k)) continue;
      const std::string dash =
          by_family ? family_dash : branch_dash(static_cast<std::size_t>(k));
      out += "<path class=\"branch inset-branch\" stroke=\"" +
             std::string(colour(by_family ? f : static_cast<std::size_t>(k))) + "\"" + dash +
             " clip-path=\"url(#inset-area)\" d=\"" +
             broken_path(
                 xs, ys, inset_gyricity_.size(), [&](std::size_t i) { return inset_gyricity_[i]; },
                 [&](std::size_t i) { return inset_omega_[i * columns_ + column]; },
                 [](double w) { return !std::isfinite(w); }) +
             "\"/>\n";
    }
  }
  return out + "</g>\n";
}

}  // namespace perpgyro::cli
