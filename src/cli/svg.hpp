// The Campbell diagram omega(Omega) of a sweep as a standalone SVG.
#pragma once

#include <cstddef>
#include <perpgyro/sweep.hpp>
#include <string>
#include <vector>

#include "table.hpp"

namespace perpgyro::cli {

/// Collects a sweep point by point, keeping at most about `max_samples` evenly spaced Ω points
/// (always the first and the last), so memory stays bounded on any grid. One family: one colour
/// per branch. Several: one colour and line style per family, as the family says.
class CampbellPlot {
 public:
  static constexpr std::size_t default_samples = 2000;
  CampbellPlot(std::size_t points, std::vector<Family> families,
               std::size_t max_samples = default_samples);

  /// One Ω point; views[f] holds family f's roots.
  void add(double gyricity, const RootsView* views);

  /// The SVG document. `desc` goes into its <desc> element (the parameters, for provenance).
  std::string svg(const std::string& title, const std::string& desc) const;

 private:
  std::vector<Family> families_;
  std::size_t columns_ = 0;  // branches of all families together
  std::size_t points_, stride_, seen_ = 0;
  std::vector<double> gyricity_;
  std::vector<double> omega_;  // columns_ per sample; NaN where not usable
};

}  // namespace perpgyro::cli
