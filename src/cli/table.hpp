// What the CSV and SVG writers see of a sweep: per Ω point, one group of roots per model
// ("family"), each with its own number of branches.
#pragma once

#include <perpgyro/solve/gyroscopic.hpp>
#include <string>
#include <vector>

namespace perpgyro::cli {

/// One model's columns: its name (the CSV column prefix and the plot legend; empty for a
/// single-model table, whose columns then carry no prefix), branch count and line style.
struct Family {
  std::string name;  ///< the CSV columns' prefix
  int branches = 0;
  bool dashed = false;
  std::string label = {};  ///< the plot's legend entry; empty: the name
};

/// One model's roots at one Ω point, whatever its branch count.
struct RootsView {
  const Root<double>* roots;
  int branches;
  Status status;
};

template <int N>
RootsView view(const Spectrum<double, N>& s) {
  return {s.roots.data(), N, s.status};
}

}  // namespace perpgyro::cli
