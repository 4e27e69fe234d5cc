// The SVG drawing layer shared by the plots (svg.cpp, heatmap.cpp, mode_svg.cpp): the
// document's start, number formatting, escaped text, lines, polylines, rectangles and axes
// with their ticks. Each helper returns the element's text, ending in a newline where the
// element stands on a line of its own.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace perpgyro::cli::svg {

/// `x` formatted by the printf `format` ("%g", "%.2f", ...).
std::string num(const char* format, double x);
/// `x` with one decimal, the plots' coordinate format.
std::string num(double x);

/// The text with &, < and > escaped, for element content and attribute values in quotes.
std::string escape(std::string_view s);

/// The number of characters (UTF-8 code points) in `s`, to estimate its drawn width.
std::size_t text_length(std::string_view s);
/// The width of `s` set at `font_size`, from the advance widths of DejaVu Sans (the widest of
/// the fonts a renderer falls back to here) by character class: an estimate that rather
/// overstates, for laying out titles.
double text_width(std::string_view s, double font_size);

/// `n` (>= 0) in Unicode subscript digits, for labels such as ω₁.
std::string subscript(int n);

/// The page: its size, written with `size_format`, and the default font.
struct Page {
  double width, height;
  const char* font_family;
  int font_size;
  const char* size_format = "%g";
};

/// The XML declaration, the opening <svg> tag, <title> and <desc> (the provenance).
std::string open_document(const Page& page, const std::string& title, const std::string& desc);
/// The closing tag.
inline std::string close_document() { return "</svg>\n"; }
/// A <style> element holding `css`.
std::string style(const std::string& css);
/// A rectangle filling the page with `fill`.
std::string background(const std::string& fill);

/// <text> at (x, y); `attributes` (each with a leading space) follow the position.
std::string text(double x, double y, const std::string& body, const std::string& attributes = "");
/// Where a text stands relative to its position.
enum class Anchor { start, middle, end };
/// The same with a text-anchor before the other attributes.
std::string text(double x, double y, Anchor anchor, const std::string& body,
                 const std::string& attributes = "");

/// <line> from (x1, y1) to (x2, y2); `attributes` without a leading space.
std::string line(double x1, double y1, double x2, double y2, const std::string& attributes);

/// <polyline> through `points`, unfilled; `attributes` without a leading space.
std::string polyline(const std::vector<std::array<double, 2>>& points,
                     const std::string& attributes);

/// <circle> at (cx, cy) with the radius as written (`r`); `attributes` without a leading space.
std::string circle(double cx, double cy, const std::string& r, const std::string& attributes);

/// A filled <rect>, coordinates with two decimals (the cells of a colour map).
std::string cell(double x, double y, double w, double h, const std::string& fill);

/// A <rect> with coordinates written with `format` and extra `attributes` (each with a leading
/// space), with no line end: for use inside other elements (a clip path) too.
std::string rect(const char* format, double x, double y, double w, double h,
                 const std::string& attributes);

/// Maps axis values to page coordinates, linearly or logarithmically: lo to a, hi to b.
struct Scale {
  double lo, hi;
  bool log;
  double a, b;
  double operator()(double v) const {
    const double t = log ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
};

/// A tick step of 1, 2 or 5 times a power of ten giving about six intervals over `span`.
double tick_step(double span);
/// The multiples of `step` in [lo, hi] (to rounding), -0 written as 0.
std::vector<double> linear_ticks(double lo, double hi, double step);
/// 1, 2 and 5 times each power of ten in [lo, hi] (to rounding).
std::vector<double> log_ticks(double lo, double hi);
/// The ticks of a scale: log_ticks on a log scale, else linear_ticks with tick_step.
std::vector<double> tick_values(const Scale& s);

/// The plot area of a chart, in page coordinates (top < bottom).
struct Frame {
  double left, right, top, bottom;
};

/// The x axis's ticks below the frame at `values` (placed by `x`), labelled with "%g"; with
/// `grid`, a grid line across the frame before each tick.
std::string x_ticks(const Frame& f, const Scale& x, const std::vector<double>& values, bool grid);
/// The same for the y axis, left of the frame.
std::string y_ticks(const Frame& f, const Scale& y, const std::vector<double>& values, bool grid);

}  // namespace perpgyro::cli::svg
