// perpgyro modes and perpgyro plate: the mode shapes at one gyricity, as CSV and drawings.
#include <algorithm>
#include <boost/program_options.hpp>
#include <charconv>
#include <cmath>
#include <iostream>
#include <optional>
#include <string>
#include <perpgyro/plate/field.hpp>
#include <perpgyro/analysis/massive_fields.hpp>
#include <perpgyro/analysis/tip_modes.hpp>

#include "commands.hpp"
#include "csv.hpp"
#include "mode_svg.hpp"
#include "options.hpp"
#include "output.hpp"

namespace perpgyro::cli {

namespace po = boost::program_options;

std::string angle_text(const Parameters<double>& p);

namespace {

po::options_description mode_options(bool plate) {
  po::options_description o = option_group("Mode");
  o.add_options()("Omega", po::value<std::string>()->value_name("N"),
                  "gyricity Omega [rad/s], any finite value (required)")(
      "branch", po::value<std::string>()->value_name("K"),
      plate ? "branch whose plate field to draw, 1..6 (1..200 with beams with mass) (required)"
            : "only branch K, 1..6 (1..5 for --model parallel, 1..N with --n-branches N; "
              "default: all)");
  if (!plate)
    o.add_options()("n-branches", po::value<std::string>()->value_name("N"),
                    "with beams with mass (--rho-x, --rho-z): the modes of the N lowest "
                    "branches, 1..200 (default 6)");
  if (plate)
    o.add_options()("frames", po::value<std::string>()->value_name("F")->default_value("12"),
                    "phases drawn over one period, 1..48")(
        "animate", po::bool_switch(),
        "with --plot: one animated disc (SVG animation through the F phases) instead of a "
        "grid of F frames");
  return o;
}

double gyricity_of(const Settings& s) {
  if (!s.values.count("Omega")) throw UsageError("--Omega (gyricity [rad/s]) is required");
  const std::string t = s.values["Omega"].as<std::string>();
  double x = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
  if (ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(x))
    throw UsageError("--Omega (gyricity [rad/s]) must be a finite number, got '" + t + "'");
  return x;
}

int integer_of(const Settings& s, const char* name, int lo, int hi, const char* what) {
  return static_cast<int>(parse_integer(name, s.values[name].as<std::string>(), lo, hi, what));
}

void check_plate_model(const Settings& s) {
  if (s.model != Model::perpendicular)
    throw UsageError("--model must be perpendicular for the plate field, got '" +
                     std::string(to_string(*s.model)) + "'");
}

void add_complex(std::string& row, std::complex<double> z) {
  row += ',';
  append_number(row, z.real());
  row += ',';
  append_number(row, z.imag());
}

// The columns every model's mode row starts with:
// branch,omega,whirl,ellipticity,residual,status,sense, (the whirl only where the mode exists)
template <class ModeT>
void append_head(std::string& out, const ModeT& m, bool has, Units units) {
  out += std::to_string(m.branch) + ',';
  append_number(out, usable(m.status) ? in_units(m.omega, units) : NAN);  // failed: no frequency
  out += std::string(",") + to_string(has ? m.whirl : Whirl::undetermined) + ',';
  append_number(out, has ? m.tip_orbit.ellipticity : NAN);
  out += ',';
  append_number(out, m.residual);
  out += std::string(",") + to_string(m.status) + "," + std::to_string(m.tip_orbit.sense) + ",";
}

// modes --model ex-ctbc|parallel: the tip-level pencil's null vectors, tip columns only (these
// models have no junction fields here).
template <int N, class Modes>
int write_tip_modes(const Settings& s, int only, const Modes& all, const char* const (&dofs)[N]) {
  OutputFile csv(s.output, "--output");
  std::string out = "branch,omega" + std::string(units_suffix(s.units)) +
                    ",whirl,ellipticity,residual,status,sense,axis_whirl,axis_ellipticity";
  for (const char* d : dofs) out += std::string(",tip_") + d + "_re,tip_" + d + "_im";
  out += '\n';
  bool bad = false;
  for (const TipMode<double, N>& m : all) {
    if (only != 0 && m.branch != only) continue;
    const bool has = std::isfinite(std::abs(m.tip(0)));
    bad |= !usable(m.status) || !has;
    append_head(out, m, has, s.units);
    out += std::string(to_string(has ? m.axis_whirl : Whirl::undetermined)) + ',';
    append_number(out, has ? m.axis_orbit.ellipticity : NAN);
    for (int i = 0; i < N; ++i) add_complex(out, m.tip(i));
    out += '\n';
  }
  csv.write(out);
  csv.commit();
  return bad ? exit_incomplete : exit_ok;
}

template <int N, class SolverT>
int run_tip_modes(const Settings& s, double Om, int only, const SolverT& solver,
                  const char* const (&dofs)[N]) {
  return write_tip_modes(s, only, tip_modes(solver).modes(solver.solve(Om)), dofs);
}

// --show-branches against --branch and the number of branches there are.
void check_shown(const Settings& s, int only, int branches) {
  if (s.style.branches.empty()) return;
  if (only != 0) throw UsageError("--show-branches and --branch exclude each other");
  if (s.style.branches.back() > branches)
    throw UsageError("--show-branches: there is no branch " +
                     std::to_string(s.style.branches.back()) + " (the modes are 1-" +
                     std::to_string(branches) + ")");
}

// The perpendicular model's modes, massless or with mass: one row each with the tip, the
// junction and the base, and the drawing of the chosen ones.
template <class ModeT>
int write_frame_modes(const Settings& s, double Om, int only, const std::vector<ModeT>& all,
                      CommandOutputs& files, const std::string& beams) {
  std::vector<ModeT> chosen;
  for (const ModeT& m : all)
    if (only == 0 || m.branch == only) chosen.push_back(m);

  static const char* dofs[] = {"u", "v", "w", "thx", "thy", "thz"};
  std::string out = "branch,omega" + std::string(units_suffix(s.units)) +
                    ",whirl,ellipticity,residual,status,sense,junction_whirl,"
                    "junction_ellipticity,axis_whirl,axis_ellipticity";
  for (const char* d : dofs) out += std::string(",tip_") + d + "_re,tip_" + d + "_im";
  for (const char* d : dofs) out += std::string(",junction_") + d + "_re,junction_" + d + "_im";
  out += ",base_Up_re,base_Up_im,base_phiy_re,base_phiy_im,base_phiz_re,base_phiz_im\n";
  bool bad = false;
  for (const ModeT& m : chosen) {
    const bool has = std::isfinite(std::abs(m.junction(0)));
    bad |= !usable(m.status) || !has;
    append_head(out, m, has, s.units);
    out += std::string(to_string(has ? m.junction_whirl : Whirl::undetermined)) + ',';
    append_number(out, has ? m.junction_orbit.ellipticity : NAN);
    out += std::string(",") + to_string(has ? m.axis_whirl : Whirl::undetermined) + ',';
    append_number(out, has ? m.axis_orbit.ellipticity : NAN);
    for (int i = 0; i < 6; ++i) add_complex(out, m.tip(i));
    for (int i = 0; i < 6; ++i) add_complex(out, m.junction(i));
    add_complex(out, m.U_p);
    add_complex(out, m.phi_y);
    add_complex(out, m.phi_z);
    out += '\n';
  }
  files.table->write(out);
  std::string drawing;
  if (files.plot) {
    char t[240];
    std::snprintf(t, sizeof t,
                  "Modes of the perpendicular gyroscope, \u03a9 = %g %s, %s base%s%s%s",
                  in_units(Om, s.units), units_label(s.units), to_string(s.params.base),
                  plate_outline(s.params).c_str(), angle_text(s.params).c_str(), beams.c_str());
    std::vector<ModeT> drawn;  // --show-branches: some of them
    for (const ModeT& m : chosen)
      if (s.style.branches.empty() ||
          std::binary_search(s.style.branches.begin(), s.style.branches.end(), m.branch))
        drawn.push_back(m);
    drawing = modes_svg(s.params, drawn, s.style.title.value_or(t), provenance(s, "modes"),
                        s.units);
  }
  files.commit(drawing);
  return bad ? exit_incomplete : exit_ok;
}

// ", ρx = 2700, ρz = 900 kg/m³" in a title: the beams' densities.
std::string beams_text(const Parameters<double>& p) {
  return ", \u03c1x = " + shortest(p.rho_x) + ", \u03c1z = " + shortest(p.rho_z) + " kg/m\u00b3";
}

// The parallel gyroscope on a beam with mass: the N lowest roots' tip modes, tip columns only,
// as its massless modes (docs/equations.md §26.11).
int run_massive_parallel_modes(const Settings& s, double Om, int n, int only) {
  if (!s.plot.empty())
    throw UsageError("--plot draws the perpendicular model's frame; with --model parallel give "
                     "-o FILE or nothing (CSV on stdout)");
  std::vector<TipMode<double, 5>> all;
  try {
    const MassiveSolver<double> solver(s.params, Model::parallel);
    const MassiveSpectrum<double> sp = solver.solve(Om, n);
    for (int k = 0; k < n; ++k) {
      const Root<double>& r = sp.roots[static_cast<std::size_t>(k)];
      all.push_back(massive_parallel_tip_mode(solver, r.omega, Om, k + 1, r.status));
    }
  } catch (const ParameterError& e) {
    throw UsageError(option_message(e));
  }
  static const char* const dofs[5] = {"u", "v", "w", "thy", "thz"};
  return write_tip_modes(s, only, all, dofs);
}

// Beams with mass: the N lowest roots' modes along the beams (docs/equations.md §26.9).
int run_massive_modes(const Settings& s, double Om) {
  check_massive_model(s);
  const int shown = branch_request(s);
  const int n = shown > 0 ? shown : default_massive_branches_of(*s.model);
  const int only = s.values.count("branch") ? integer_of(s, "branch", 1, n, "branch") : 0;
  if (*s.model == Model::parallel) return run_massive_parallel_modes(s, Om, n, only);
  check_shown(s, only, n);
  CommandOutputs files(s.output, s.plot);
  std::vector<MassiveMode<double>> all;
  try {
    const MassiveSolver<double> solver(s.params);
    all = massive_modes(solver, solver.solve(Om, n));
  } catch (const ParameterError& e) {
    throw UsageError(option_message(e));
  }
  return write_frame_modes(s, Om, only, all, files, beams_text(s.params));
}

}  // namespace

po::options_description modes_options() { return mode_options(false); }
po::options_description plate_options() { return mode_options(true); }

// ", junction angle 60°" away from the paper's right angle.
std::string angle_text(const Parameters<double>& p) {
  return p.junction_angle == 90 ? std::string() : ", junction angle " + shortest(p.junction_angle) + "\u00b0";
}

int run_modes(const Settings& s) {
  const double Om = gyricity_of(s);
  if (!s.params.massless_beams()) return run_massive_modes(s, Om);
  if (s.values.count("n-branches"))
    throw UsageError("--n-branches is for beams with mass (--rho-x, --rho-z); massless beams "
                     "give every mode");
  const Model model = *s.model;
  const int branches = model == Model::parallel ? 5 : 6;
  const int only = s.values.count("branch") ? integer_of(s, "branch", 1, branches, "branch") : 0;
  if (model != Model::perpendicular) {
    if (!s.plot.empty())
      throw UsageError("--plot draws the perpendicular model's frame; with --model " +
                       std::string(to_string(model)) +
                       " give -o FILE or nothing (CSV on stdout)");
    if (model == Model::parallel) {
      static const char* const dofs[5] = {"u", "v", "w", "thy", "thz"};
      return run_tip_modes(s, Om, only, ParallelSolver<double>(s.params), dofs);
    }
    static const char* const dofs[6] = {"u", "v", "w", "thx", "thy", "thz"};
    return run_tip_modes(s, Om, only, ExCtbcSolver<double>(s.params), dofs);
  }
  check_shown(s, only, branches);
  CommandOutputs files(s.output, s.plot);

  const Solver<double> solver(s.params);
  const ModeShapes<double> shapes(solver);
  const auto modes = shapes.modes(solver.solve(Om));
  const std::vector<Mode<double>> all(modes.begin(), modes.end());
  return write_frame_modes(s, Om, only, all, files, "");
}

int run_plate(const Settings& s) {
  check_plate_model(s);
  const double Om = gyricity_of(s);
  if (!s.values.count("branch")) throw UsageError("--branch (1..6) is required");
  const bool massive = !s.params.massless_beams();  // the model is the perpendicular one here
  const int branch = integer_of(s, "branch", 1, massive ? max_massive_branches : 6, "branch");
  const int frames = integer_of(s, "frames", 1, 48, "phases drawn");
  if (s.params.base != BaseKind::circular_plate && s.params.base != BaseKind::log_plate)
    throw UsageError("--base " + std::string(to_string(s.params.base)) +
                     " has no circular plate to draw; use circular-plate or log-plate");
  const bool animate = s.values["animate"].as<bool>();
  if (animate && s.plot.empty()) throw UsageError("--animate draws an SVG and needs --plot FILE");
  if (animate && plot_format(s.plot) != PlotFormat::svg)
    throw UsageError("--animate draws an SVG animation: give --plot FILE.svg, got '" + s.plot + "'");
  if (s.plot.empty() && s.output.empty())
    throw UsageError("nothing to do: give --plot FILE.svg and/or -o FILE.csv");
  CommandOutputs files(s.output, s.plot, true);  // no CSV without -o

  // the plate is driven by the mode's base motion; with mass, the base node's of the frame
  // (docs/equations.md §26.9)
  Status status = Status::failed;
  PlateField<double> f;
  bool has = false;
  if (massive) {
    try {
      const MassiveSolver<double> solver(s.params);
      const MassiveSpectrum<double> sp = solver.solve(Om, branch);
      const Root<double>& r = sp.roots[static_cast<std::size_t>(branch - 1)];
      const MassiveMode<double> m = massive_mode(solver, r.omega, Om, branch, r.status);
      status = m.status;
      has = m.has_vector();
      if (has) f = plate_field(s.params, m);
    } catch (const ParameterError& e) {
      throw UsageError(option_message(e));
    }
  } else {
    const Solver<double> solver(s.params);
    const ModeShapes<double> shapes(solver);
    const Mode<double> m = shapes.modes(solver.solve(Om))[branch - 1];
    status = m.status;
    has = std::isfinite(std::abs(m.junction(0)));
    if (has) f = plate_field(s.params, m);
  }
  if (!has) {
    std::cerr << "error: branch " << branch << " at Omega = " << shortest(Om)
              << " has no single mode (status " << to_string(status) << ")\n";
    return exit_incomplete;
  }
  if (files.table) {
    std::string out = "r,theta,y,z,u_re,u_im\n";
    const int nr = 40, nt = 72;
    const double a = s.params.a_x, R = s.params.R, pi = 3.14159265358979323846;
    for (int i = 0; i <= nr; ++i)
      for (int j = 0; j < nt; ++j) {
        const double r = a + (R - a) * i / nr, t = 2 * pi * j / nt;
        const std::complex<double> u = f(r, t);
        for (double x : {r, t, r * std::cos(t), r * std::sin(t), u.real(), u.imag()}) {
          append_number(out, x);
          out += ',';
        }
        out.back() = '\n';
      }
    files.table->write(out);
  }
  std::string drawing;
  if (files.plot) {
    char t[260];
    std::snprintf(t, sizeof t, "Plate under branch %d (%.5g rad/s), \u03a9 = %g rad/s, %s base%s%s",
                  branch, f.omega, Om, to_string(s.params.base), angle_text(s.params).c_str(),
                  massive ? beams_text(s.params).c_str() : "");
    const std::string title = s.style.title.value_or(t);
    const double angle = s.params.junction_angle;
    drawing = animate ? plate_animation_svg(f, frames, title, provenance(s, "plate"), angle)
                      : plate_svg(f, frames, title, provenance(s, "plate"), angle);
  }
  files.commit(drawing);
  return exit_ok;
}

}  // namespace perpgyro::cli
