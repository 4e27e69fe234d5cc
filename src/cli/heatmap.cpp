#include "heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "svg_doc.hpp"

namespace perpgyro::cli {

namespace {

using svg::num;
using svg::Scale;
using svg::Anchor;
using svg::text;
using svg::line;

constexpr double width = 820, height = 560;
constexpr double left = 90, right = 640, top = 50, bottom = 470;
constexpr svg::Frame frame{left, right, top, bottom};
constexpr int levels = 48;  // colours of the colour map

// Okabe–Ito, one colour per branch in the contour plot (as in the Campbell diagram).
constexpr std::array<const char*, 7> branch_colours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                       "#E69F00", "#000000", "#56B4E9"};

// Viridis at nine evenly spaced stops: perceptually uniform, readable in grey and by
// colour-blind readers.
constexpr std::array<std::array<double, 3>, 9> viridis = {{{68, 1, 84},
                                                           {71, 45, 123},
                                                           {59, 82, 139},
                                                           {44, 114, 142},
                                                           {33, 145, 140},
                                                           {40, 174, 128},
                                                           {94, 201, 98},
                                                           {173, 220, 48},
                                                           {253, 231, 37}}};

std::string colour_of(double t) {  // t in [0, 1]
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(viridis.size() - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(t), viridis.size() - 2);
  const double f = t - static_cast<double>(i);
  char buf[8];
  int c[3];
  for (int k = 0; k < 3; ++k)
    c[k] = static_cast<int>(std::lround(viridis[i][k] + f * (viridis[i + 1][k] - viridis[i][k])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// Cell edges around sample positions (midpoints, in the axis's own scale), screen coordinates.
std::vector<double> edges(const std::vector<double>& v, const Scale& s) {
  std::vector<double> e(v.size() + 1);
  for (std::size_t i = 0; i < v.size(); ++i) e[i + 1] = s(v[i]);
  if (v.size() == 1) return {s.a, s.b};
  for (std::size_t i = 1; i < v.size(); ++i) e[i] = (s(v[i - 1]) + s(v[i])) / 2;
  e[0] = s(v.front());
  e[v.size()] = s(v.back());
  return e;
}

}  // namespace

MapPlot::MapPlot(std::size_t rows, std::size_t columns, int branches, int branch, Axes axes,
                 std::size_t max_rows, std::size_t max_columns)
    : rows_(rows),
      columns_(columns),
      branches_(branches),
      branch_(branch),
      axes_(std::move(axes)),
      row_stride_(std::max<std::size_t>(1, (rows + max_rows - 1) / max_rows)),
      column_stride_(std::max<std::size_t>(1, (columns + max_columns - 1) / max_columns)) {
  kept_rows_ = (rows_ - 1) / row_stride_ + 1 + ((rows_ - 1) % row_stride_ != 0);
  kept_columns_ = (columns_ - 1) / column_stride_ + 1 + ((columns_ - 1) % column_stride_ != 0);
  param_.assign(kept_rows_, std::numeric_limits<double>::quiet_NaN());
  gyricity_.assign(kept_columns_, std::numeric_limits<double>::quiet_NaN());
  omega_.assign(kept_rows_ * kept_columns_ * branches_, std::numeric_limits<double>::quiet_NaN());
}

void MapPlot::add(std::size_t row, std::size_t column, double param, double gyricity,
                  const Root<double>* roots) {
  if (!kept(row, rows_, row_stride_) || !kept(column, columns_, column_stride_)) return;
  const std::size_t r = index(row, row_stride_), c = index(column, column_stride_);
  param_[r] = param;
  gyricity_[c] = in_units(gyricity, axes_.units);
  double* out = &omega_[(r * kept_columns_ + c) * branches_];
  for (int k = 0; k < branches_; ++k)
    out[k] = usable(roots[k].status) ? in_units(roots[k].omega, axes_.units)
                                     : std::numeric_limits<double>::quiet_NaN();
}

namespace {

// A label's extent on the page, conservatively: 0.6 em per character of its 9-unit text.
struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// One label for a contour level at the midpoint of one of its segments: the one nearest a
// place along the plot that differs from level to level and branch to branch (the golden
// ratio's steps spread them), among those whose label overlaps no label already placed and
// stays inside the plot; none if there is no such segment.
std::string contour_label(const std::vector<std::array<double, 2>>& mids, const std::string& value,
                          const char* colour, int branch, int level, std::vector<Box>& placed) {
  if (mids.empty()) return "";
  const double phase = std::fmod(0.618034 * level + 0.29 * branch, 1.0);
  const double target = left + (right - left) * (0.12 + 0.76 * phase);
  std::vector<std::size_t> order(mids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(mids[a][0] - target) < std::abs(mids[b][0] - target);
  });
  const double half_w = 0.6 * 9 * static_cast<double>(value.size()) / 2 + 1, half_h = 5.5;
  for (std::size_t i : order) {
    const Box b{mids[i][0] - half_w, mids[i][1] - half_h, mids[i][0] + half_w, mids[i][1] + half_h};
    if (b.x0 < left || b.x1 > right || b.y0 < top || b.y1 > bottom) continue;
    if (std::any_of(placed.begin(), placed.end(), [&](const Box& o) { return o.overlaps(b); }))
      continue;
    placed.push_back(b);
    return "<text class=\"contour-label\" x=\"" + num(mids[i][0]) + "\" y=\"" +
           num(mids[i][1] + 3) + "\" text-anchor=\"middle\" font-size=\"9\" fill=\"" + colour +
           "\" stroke=\"#fff\" stroke-width=\"2.5\" paint-order=\"stroke\">" + value +
           "</text>\n";
  }
  return "";
}

}  // namespace

void check_map_style(const PlotStyle& style, int branches, int branch) {
  const bool contours = branch == 0;
  if (!contours && !style.branches.empty())
    throw UsageError("--show-branches picks the branches --contours draws; the colour map draws "
                     "one, --branch K");
  if (!contours && (!style.legend || !style.labels.empty()))
    throw UsageError("--legend is for --contours: the colour map's key is its colour bar");
  for (int b : style.branches)
    if (b > branches)
      throw UsageError("--show-branches: there is no branch " + std::to_string(b) +
                       " (the map has branches 1-" + std::to_string(branches) + ")");
  const std::size_t drawn = style.branches.empty() ? static_cast<std::size_t>(branches)
                                                   : style.branches.size();
  if (!style.labels.empty() && style.labels.size() != drawn)
    throw UsageError("--legend gives " + std::to_string(style.labels.size()) +
                     " labels, but the map contours " + std::to_string(drawn) + " branches");
}

std::string MapPlot::svg(const std::string& title, const std::string& desc) const {
  // a single value gets an axis of ±10% around it (±1 around 0), so that a positive
  // parameter keeps a positive axis
  auto widen = [](Scale& a) {
    if (a.hi > a.lo) return;
    if (a.log) {
      a.lo /= 1.1, a.hi *= 1.1;
      return;
    }
    const double d = a.lo != 0 ? 0.1 * std::abs(a.lo) : 1;
    a.lo -= d, a.hi += d;
  };
  Scale x{gyricity_.front(), gyricity_.back(), false, left, right};
  widen(x);
  Scale y{param_.front(), param_.back(), axes_.log_param, bottom, top};
  widen(y);
  const std::vector<double> xe = edges(gyricity_, x), ye = edges(param_, y);

  std::string out =
      svg::open_document({width, height, "Helvetica, Arial, sans-serif", 13}, title, desc);
  out += svg::style(".axis{stroke:#000;stroke-width:1}.grid{stroke:#000;stroke-opacity:0.15}"
                    ".contour{fill:none;stroke-width:1.3}");
  out += svg::background("#fff");
  out += text(width / 2, 28, Anchor::middle, title, " font-size=\"16\"");

  auto value = [&](std::size_t r, std::size_t c, int k) {
    return omega_[(r * kept_columns_ + c) * branches_ + k];
  };
  if (branch_ > 0) {
    // Colour map: quantised to `levels` colours; equal neighbours in a row merge into one rect.
    const int k = branch_ - 1;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (std::size_t r = 0; r < kept_rows_; ++r)
      for (std::size_t c = 0; c < kept_columns_; ++c)
        if (std::isfinite(value(r, c, k))) lo = std::min(lo, value(r, c, k)), hi = std::max(hi, value(r, c, k));
    if (!(hi >= lo)) lo = 0, hi = 1;
    if (!(hi > lo)) lo -= 0.5, hi += 0.5;
    if (style_.omega_range) lo = style_.omega_range->first, hi = style_.omega_range->second;
    auto level = [&](double w) {  // values beyond the scale take its end colours
      return std::isfinite(w) ? std::clamp(static_cast<int>(std::floor((w - lo) / (hi - lo) * levels)),
                                           0, levels - 1)
                              : -1;
    };
    out += "<g shape-rendering=\"crispEdges\">\n";
    for (std::size_t r = 0; r < kept_rows_; ++r)
      for (std::size_t c = 0; c < kept_columns_;) {
        const int l = level(value(r, c, k));
        std::size_t e = c + 1;
        while (e < kept_columns_ && level(value(r, e, k)) == l) ++e;
        const std::string fill = l < 0 ? "#d0d0d0" : colour_of((l + 0.5) / levels);
        // rows run upwards: ye[r] is the lower edge on screen (larger y)
        out += svg::cell(xe[c], ye[r + 1], xe[e] - xe[c] + 0.3, ye[r] - ye[r + 1] + 0.3, fill);
        c = e;
      }
    out += "</g>\n";
    // colour bar
    const double bx = right + 30, bw = 18;
    for (int l = 0; l < levels; ++l) {
      const double y1 = bottom - (l + 1) * (bottom - top) / levels;
      out += svg::cell(bx, y1, bw, (bottom - top) / levels + 0.3, colour_of((l + 0.5) / levels));
    }
    out += svg::rect("%g", bx, top, bw, bottom - top, " fill=\"none\" class=\"axis\"") + "\n";
    const Scale bar{lo, hi, false, bottom, top};
    for (double v : svg::tick_values(bar)) {
      out += line(bx + bw, bar(v), bx + bw + 5, bar(v), "class=\"axis\"");
      out += text(bx + bw + 8, bar(v) + 4, Anchor::start, num("%g", v));
    }
    const double mid = (top + bottom) / 2, lx = bx + bw + 75;
    out += text(lx, mid, Anchor::middle, "\u03c9" + svg::subscript(branch_) + " [" +
                                                  units_label(axes_.units) + "]",
                " transform=\"rotate(-90 " + num(lx) + " " + num(mid) + ")\"");
  } else {
    // Contour lines of every branch, by marching squares on the kept cells' centres, each level
    // labelled once where its label overlaps no other (drawn after every line)
    int row = 0;
    std::string labels;
    std::vector<Box> placed;
    std::size_t entry = 0;
    for (int k = 0; k < branches_; ++k) {
      if (!style_.branches.empty() &&
          !std::binary_search(style_.branches.begin(), style_.branches.end(), k + 1))
        continue;
      const std::string name = style_.labels.empty() ? "branch " + std::to_string(k + 1)
                                                     : style_.labels[std::min(entry, style_.labels.size() - 1)];
      ++entry;
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (std::size_t r = 0; r < kept_rows_; ++r)
        for (std::size_t c = 0; c < kept_columns_; ++c)
          if (std::isfinite(value(r, c, k))) lo = std::min(lo, value(r, c, k)), hi = std::max(hi, value(r, c, k));
      if (style_.omega_range)  // levels only within the range asked for
        lo = std::max(lo, style_.omega_range->first), hi = std::min(hi, style_.omega_range->second);
      if (!(hi > lo)) continue;
      const double step = svg::tick_step((hi - lo) / 2);  // about twelve levels
      const char* stroke = branch_colours[k % branch_colours.size()];
      std::string d;
      // levels counted in integers (a float counter would accumulate the step's rounding)
      const double first = std::ceil(lo / step);
      for (int level = 0; (first + level) * step < hi; ++level) {
        const double v = (first + level) * step;
        std::vector<std::array<double, 2>> mids;  // the level's segments' midpoints
        for (std::size_t r = 0; r + 1 < kept_rows_; ++r)
          for (std::size_t c = 0; c + 1 < kept_columns_; ++c) {
            const double z[4] = {value(r, c, k), value(r, c + 1, k), value(r + 1, c + 1, k),
                                 value(r + 1, c, k)};
            const double px[4] = {x(gyricity_[c]), x(gyricity_[c + 1]), x(gyricity_[c + 1]),
                                  x(gyricity_[c])};
            const double py[4] = {y(param_[r]), y(param_[r]), y(param_[r + 1]), y(param_[r + 1])};
            if (!(std::isfinite(z[0]) && std::isfinite(z[1]) && std::isfinite(z[2]) &&
                  std::isfinite(z[3])))
              continue;
            double cx[4], cy[4];
            int n = 0;
            for (int e = 0; e < 4; ++e) {  // crossing points on the square's edges
              const int f = (e + 1) % 4;
              if ((z[e] < v) != (z[f] < v)) {
                const double t = (v - z[e]) / (z[f] - z[e]);
                cx[n] = px[e] + t * (px[f] - px[e]);
                cy[n] = py[e] + t * (py[f] - py[e]);
                ++n;
              }
            }
            for (int i = 0; i + 1 < n; i += 2) {  // 2 or 4 crossings: one or two segments
              d += "M" + num(cx[i]) + "," + num(cy[i]) + "L" +
                   num(cx[i + 1]) + "," + num(cy[i + 1]);
              mids.push_back({(cx[i] + cx[i + 1]) / 2, (cy[i] + cy[i + 1]) / 2});
            }
          }
        labels += contour_label(mids, num("%g", v), stroke, k, level, placed);
      }
      out += "<path class=\"contour\" stroke=\"" + std::string(stroke) + "\" d=\"" + d + "\"/>\n";
      if (!style_.legend) continue;
      const double ly = top + 10 + 36 * row++;
      out += line(right + 20, ly, right + 50, ly,
                  "stroke=\"" + std::string(stroke) + "\" stroke-width=\"2.5\"");
      out += text(right + 58, ly + 4, Anchor::start, name);
      out += text(right + 58, ly + 20, Anchor::start,
                  "every " + num("%g", step) + " " + units_label(axes_.units),
                  " font-size=\"11\"");
    }
    out += labels;
  }
  // axes on top of the cells
  out += svg::rect("%g", left, top, right - left, bottom - top, " fill=\"none\" class=\"axis\"") +
         "\n";
  out += svg::x_ticks(frame, x, svg::tick_values(x), false);
  out += svg::y_ticks(frame, y, svg::tick_values(y), false);
  out += text((left + right) / 2, bottom + 45, Anchor::middle,
               "gyricity \u03a9 [" + std::string(units_label(axes_.units)) + "]");
  const double mid = (top + bottom) / 2;
  out += text(24, mid, Anchor::middle, axes_.param_label,
              " transform=\"rotate(-90 24 " + num(mid) + ")\"");
  out += svg::close_document();
  return out;
}

}  // namespace perpgyro::cli
