// The Campbell-diagram analyses on the command line: excitation orders, critical speeds,
// asymptotes and sensitivity columns, shared by `critical`, `asymptotes` and `sweep`.
#pragma once

#include <boost/program_options/options_description.hpp>
#include <cmath>
#include <limits>
#include <perpgyro/analysis/asymptotes.hpp>
#include <perpgyro/analysis/critical.hpp>
#include <perpgyro/analysis/massive_asymptotes.hpp>
#include <perpgyro/analysis/massive_sensitivity.hpp>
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
/// With beams with mass (`with_mass`), the names of has_massive_sensitivity; of `model`'s
/// parameters only (in_model: the parallel gyroscope has no Z-beam).
std::vector<Sensitivity> parse_sensitivities(const std::string& text, bool with_mass = false,
                                             Model model = Model::perpendicular);

/// A sensitivity's name on the command line and in CSV headers: "Omega", else the parameter's
/// option name ("thickness").
std::string sensitivity_name(Sensitivity s);

/// The valid --sensitivity names, "|"-separated.
std::string sensitivity_names(bool with_mass = false, Model model = Model::perpendicular);

/// A note for a branch without a crossing: which, and why.
std::string no_crossing_note(NoCrossing why, int branch, double order, double slope);

/// The excitation lines over [omin, omax] and, as markers, the crossings `crossings(k)` gives
/// for each order k (any range of CriticalSpeed<double>). Crossings outside the grid are not
/// drawn.
template <class Crossings>
void add_order_lines(Overlay& overlay, const Grid<double>& grid, const std::vector<double>& orders,
                     const Crossings& crossings) {
  for (double k : orders) {
    Overlay::Curve line;
    line.gyricity = {grid.omin, grid.omax};
    line.omega = {k * grid.omin, k * grid.omax};
    line.label = "\u03c9 = " + shortest(k) + "\u03a9";
    line.stroke = "#777";
    overlay.curves.push_back(line);
    for (const CriticalSpeed<double>& c : crossings(k))
      if (usable(c.status) && c.gyricity >= grid.omin && c.gyricity <= grid.omax)
        overlay.markers.push_back({c.gyricity, c.omega});
  }
}

/// The excitation lines and the crossings of `solver`'s branches with them.
template <class SolverT>
void add_orders(Overlay& overlay, const SolverT& solver, const Grid<double>& grid,
                const std::vector<double>& orders) {
  add_order_lines(overlay, grid, orders, [&](double k) {
    const auto cs = critical_speeds(solver, k);
    return std::vector<CriticalSpeed<double>>(cs.crossings.begin(), cs.crossings.begin() + cs.count);
  });
}

/// Dotted asymptotes over the grid, leading(k, Omega) for k < count: the first (the
/// precession, ~ 1/Omega) at about 400 points, the others straight, at two.
template <class Leading>
void add_asymptote_curves(Overlay& overlay, const Grid<double>& grid, int count,
                          const Leading& leading) {
  for (int k = 0; k < count; ++k) {
    Overlay::Curve c;
    c.dotted = true;
    c.stroke = "#999";
    if (k == 0) c.label = "asymptotes";
    const int n = (k == 0) ? 400 : 2;
    for (int i = 0; i < n; ++i) {
      const double g = grid.omin + (grid.omax - grid.omin) * i / (n - 1);
      c.gyricity.push_back(g);
      c.omega.push_back(k == 0 && g == 0 ? std::numeric_limits<double>::quiet_NaN()
                                          : leading(k, g));
    }
    overlay.curves.push_back(c);
  }
}

/// The asymptotes of every branch as dotted curves over the grid.
template <class SolverT>
void add_asymptotes(Overlay& overlay, const SolverT& solver, const Grid<double>& grid) {
  const auto a = asymptotes(solver);
  add_asymptote_curves(overlay, grid, SolverT::branches,
                       [&](int k, double g) { return a.leading(k, g); });
}

/// With beams of mass: the N lowest branches' asymptotes, then the nutation's line, which
/// crosses the locked ones (docs/equations.md §26.10).
inline void add_asymptotes(Overlay& overlay, const MassiveAsymptotes<double>& a,
                           const Grid<double>& grid) {
  const int n = a.branches();
  add_asymptote_curves(overlay, grid, n + 1, [&](int k, double g) {
    return k < n ? a.leading(k, g) : a.nutation_slope * std::abs(g);
  });
}

}  // namespace perpgyro::cli
