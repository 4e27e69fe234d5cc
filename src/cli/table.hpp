// What the CSV and SVG writers see of a sweep: per Ω point, one group of roots per model
// ("family"), each with its own number of branches.
#pragma once

#include <perpgyro/solve/gyroscopic.hpp>
#include <perpgyro/solve/massive.hpp>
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

inline RootsView view(const MassiveSpectrum<double>& s) {
  return {s.roots.data(), static_cast<int>(s.roots.size()), s.status};
}

/// The `n` lowest branches of `v` (all when n is 0 or not fewer), its status theirs.
inline RootsView first_branches(RootsView v, int n) {
  if (n <= 0 || n >= v.branches) return v;
  v.branches = n;
  v.status = Status::ok;
  for (int k = 0; k < n; ++k) v.status = worst(v.status, v.roots[k].status);
  return v;
}

}  // namespace perpgyro::cli
