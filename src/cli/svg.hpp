// The Campbell diagram omega(Omega) of a sweep as a standalone SVG.
#pragma once

#include <array>
#include <cstddef>
#include <perpgyro/sweep.hpp>
#include <string>
#include <vector>

namespace perpgyro::cli {

/// Collects a sweep block by block, keeping at most about `max_samples` evenly spaced Ω points
/// (always the first and the last), so memory stays bounded on any grid.
class CampbellPlot {
 public:
  static constexpr std::size_t default_samples = 2000;
  explicit CampbellPlot(std::size_t points, std::size_t max_samples = default_samples);

  void add(const Spectrum<double>* first, std::size_t n);

  /// The SVG document. `desc` goes into its <desc> element (the parameters, for provenance).
  std::string svg(const std::string& title, const std::string& desc) const;

 private:
  struct Sample {
    double gyricity;
    std::array<double, Solver<double>::branches> omega;  // NaN where not usable
  };
  std::size_t points_, stride_, seen_ = 0;
  std::vector<Sample> samples_;
};

}  // namespace perpgyro::cli
