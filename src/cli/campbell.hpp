// The Campbell-diagram analyses on the command line: excitation orders, critical speeds,
// asymptotes and sensitivity columns, shared by `critical`, `asymptotes` and `sweep`.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <cmath>
#include <limits>
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/sensitivity.hpp>
#include <string>
#include <vector>

#include "csv.hpp"
#include "options.hpp"
#include "svg.hpp"

namespace perpgyro::cli {

/// "--orders K1,K2,..." as numbers k > 0; throws UsageError naming the option.
std::vector<double> parse_orders(const std::string& text);

/// "--sensitivity P1,P2,..." as parameters; throws UsageError listing the valid names.
std::vector<Sensitivity> parse_sensitivities(const std::string& text);

/// A sensitivity's name on the command line and in CSV headers: "Omega", else the parameter's
/// option name ("thickness").
std::string sensitivity_name(Sensitivity s);

/// The valid --sensitivity names, "|"-separated.
std::string sensitivity_names();

/// A note for a branch without a crossing: which, and why.
std::string no_crossing_note(NoCrossing why, int branch, double order, double slope);

/// The excitation lines over [omin, omax] and the crossings of `solver`'s branches with them,
/// for the Campbell plot. Crossings outside the grid are not drawn.
template <class SolverT>
void add_orders(Overlay& overlay, const SolverT& solver, const Grid<double>& grid,
                const std::vector<double>& orders) {
  for (double k : orders) {
    Overlay::Curve line;
    line.gyricity = {grid.omin, grid.omax};
    line.omega = {k * grid.omin, k * grid.omax};
    line.label = "\u03c9 = " + shortest(k) + "\u03a9";
    line.stroke = "#777";
    overlay.curves.push_back(line);
    const auto cs = critical_speeds(solver, k);
    for (int i = 0; i < cs.count; ++i) {
      const auto& c = cs.crossings[i];
      if (usable(c.status) && c.gyricity >= grid.omin && c.gyricity <= grid.omax)
        overlay.markers.push_back({c.gyricity, c.omega});
    }
  }
}

/// The asymptotes of every branch as dotted curves over the grid (about 400 points).
template <class SolverT>
void add_asymptotes(Overlay& overlay, const SolverT& solver, const Grid<double>& grid) {
  constexpr int N = SolverT::branches;
  const auto a = asymptotes(solver);
  for (int k = 0; k < N; ++k) {
    Overlay::Curve c;
    c.dotted = true;
    c.stroke = "#999";
    if (k == 0) c.label = "asymptotes";
    const int n = (k == 0) ? 400 : 2;  // only the precession asymptote is curved
    for (int i = 0; i < n; ++i) {
      const double g = grid.omin + (grid.omax - grid.omin) * i / (n - 1);
      c.gyricity.push_back(g);
      c.omega.push_back(k == 0 && g == 0 ? std::numeric_limits<double>::quiet_NaN()
                                          : a.leading(k, g));
    }
    overlay.curves.push_back(c);
  }
}

}  // namespace perpgyro::cli
