// The Campbell diagram omega(Omega) of a sweep as a standalone SVG.
#pragma once

#include <cstddef>
#include <functional>
#include <perpgyro/solve/sweep.hpp>
#include <string>
#include <utility>
#include <vector>

#include "options.hpp"
#include "svg_doc.hpp"
#include "table.hpp"

namespace perpgyro::cli {

/// Lines drawn over the branches: excitation lines and asymptotes (dotted), and markers.
struct Overlay {
  struct Curve {
    std::vector<double> gyricity, omega;  ///< polyline; a non-finite ω breaks it
    std::string label;                    ///< legend entry; empty: none
    std::string stroke = "#555";
    bool dotted = false;
  };
  struct Marker {
    double gyricity, omega;
  };
  std::vector<Curve> curves;
  std::vector<Marker> markers;  ///< drawn as open circles
};

/// Collects a sweep point by point, keeping at most about `max_samples` evenly spaced Ω points
/// (always the first and the last), so memory stays bounded on any grid. One family: one colour
/// per branch. Several: one colour and line style per family, as the family says.
class CampbellPlot {
 public:
  static constexpr std::size_t default_samples = 2000;
  CampbellPlot(std::size_t points, std::vector<Family> families,
               std::size_t max_samples = default_samples);

  /// Draws every Ω and ω in `u` (and reads the style's ranges in it); rad/s until called, and
  /// to be called before the first add() or set_overlay().
  void set_units(Units u) { units_ = u; }

  /// One Ω point [rad/s]; views[f] holds family f's roots.
  void add(double gyricity, const RootsView* views);

  /// Lines and markers to draw over the branches (they do not change the axes), in rad/s.
  void set_overlay(Overlay overlay);

  /// The ω axis, the branches drawn, the title and the legend (check_style() first).
  void set_style(PlotStyle style) { style_ = std::move(style); }

  /// The SVG document. `desc` goes into its <desc> element (the parameters, for provenance).
  std::string svg(const std::string& title, const std::string& desc) const;

 private:
  // --inset's box, its window on the axes x, y and the lines between them
  std::string inset(const svg::Scale& x, const svg::Scale& y,
                    const std::function<bool(int)>& shown) const;
  std::vector<Family> families_;
  std::size_t columns_ = 0;  // branches of all families together
  std::size_t points_, stride_, seen_ = 0;
  std::vector<double> gyricity_;
  std::vector<double> omega_;  // columns_ per sample; NaN where not usable
  // --inset: the samples within its Ω window, at most 2 max_samples_ (halved as they come)
  std::size_t max_samples_, inset_stride_ = 1, inset_seen_ = 0;
  std::vector<double> inset_gyricity_, inset_omega_;
  Overlay overlay_;
  PlotStyle style_;
  Units units_ = Units::rad_s;
};

/// Throws UsageError when `style` names a branch no family has, or gives --legend labels that
/// do not match the legend's entries (one per branch drawn; several families: one per family).
void check_style(const PlotStyle& style, const std::vector<Family>& families);

}  // namespace perpgyro::cli
