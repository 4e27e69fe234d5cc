// The branches over a 2-D grid (Ω × one parameter) as a standalone SVG: one branch as a colour
// map with a colour bar, or every branch as contour lines.
#pragma once

#include <cstddef>
#include <perpgyro/solve/gyroscopic.hpp>
#include <string>
#include <vector>

#include "options.hpp"

namespace perpgyro::cli {

/// Throws UsageError when `style` asks a map for what it cannot draw: --show-branches or
/// --legend without --contours (`branch` > 0: a colour map, whose key is its colour bar), a
/// branch it does not have, or a number of labels other than the branches contoured.
void check_map_style(const PlotStyle& style, int branches, int branch);

class MapPlot {
 public:
  struct Axes {
    std::string param_label;  ///< y axis, with unit
    bool log_param = false;   ///< geometric parameter values: logarithmic y axis
    Units units = Units::rad_s;  ///< Ω and ω drawn in it (added in rad/s)
  };
  /// `rows` parameter values × `columns` Ω points, `branches` roots each. `branch` (1-based)
  /// is drawn as a colour map; 0 draws every branch as contour lines. At most about
  /// max_rows × max_columns evenly spaced cells are kept, whatever the grid.
  MapPlot(std::size_t rows, std::size_t columns, int branches, int branch, Axes axes,
          std::size_t max_rows = 240, std::size_t max_columns = 320);

  /// Grid point (row, column): parameter value, Ω and its roots.
  void add(std::size_t row, std::size_t column, double param, double gyricity,
           const Root<double>* roots);

  /// --omega-range: the colour scale, or the range of the contour levels, in the plot's unit;
  /// --show-branches: the branches contoured; --legend: the contours' legend (check_map_style()
  /// first).
  void set_style(PlotStyle style) { style_ = std::move(style); }

  std::string svg(const std::string& title, const std::string& desc) const;

 private:
  bool kept(std::size_t i, std::size_t n, std::size_t stride) const {
    return i % stride == 0 || i + 1 == n;
  }
  std::size_t index(std::size_t i, std::size_t stride) const { return (i + stride - 1) / stride; }
  std::size_t rows_, columns_;
  int branches_, branch_;
  Axes axes_;
  PlotStyle style_;
  std::size_t row_stride_, column_stride_, kept_rows_, kept_columns_;
  std::vector<double> param_, gyricity_;
  std::vector<double> omega_;  // [kept row][kept column][branch]; NaN where not usable
};

}  // namespace perpgyro::cli
