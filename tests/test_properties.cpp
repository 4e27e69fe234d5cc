// Property tests over random parameter sets far outside Table 1 (fixed seeds). At every point:
// the solver's statuses are usable or honestly flagged; every value is finite and the roots are
// ascending; the inertia count of P(ω) from the frame model's tip stiffness (an independent
// assembly) equals the number of returned roots below ω, between every pair of consecutive roots
// and at random ω; and the determinant solver agrees with the frame + Hermitian route within what
// the Hermitian route can resolve (absolute error ~ ε·ω_max).
//
// The CI run tries a few thousand sets. PERPGYRO_PROPERTY_SETS=N scales the count (tests/README.md
// has the offline command); PERPGYRO_PROPERTY_SEED=S shifts the seeds, so that offline runs can be
// split into independent parts. A failing point is printed with a `perpgyro sweep` command line
// that reproduces it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <perpgyro/reference/frame.hpp>
#include <perpgyro/reference/hermitian.hpp>
#include <perpgyro/solve/model_solver.hpp>
#include <perpgyro/solve/sweep.hpp>

#include "support/mp_reference.hpp"

using namespace perpgyro;
using P = Parameters<double>;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

std::uint64_t env_count(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  if (!s || !*s) return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 10);
  return (end && *end == 0) ? v : fallback;
}

double log_uniform(std::mt19937_64& g, double lo, double hi) {
  std::uniform_real_distribution<double> d(std::log(lo), std::log(hi));
  return std::exp(d(g));
}

double uniform(std::mt19937_64& g, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(g);
}

// Every input over its whole plausible range and beyond: lengths 1e-3..10 m, slenderness
// (length / radius) 1..1e4, moduli over four decades, mass 1e-3..1e3 kg, radius of gyration
// 1e-3..3 m, I1/I0 from 0.05 to 2 (disc-like above 1) and sometimes far beyond, which the library
// accepts; the plate's tilt stiffness from 1e-6 to 1e6 times the X-beam's bending stiffness EI/H.
P wide_parameters(std::mt19937_64& g, BaseKind base) {
  P p;
  p.base = base;
  p.H = log_uniform(g, 1e-3, 10);
  p.L = log_uniform(g, 1e-3, 10);
  p.a_x = p.H / log_uniform(g, 1, 1e4);
  p.a_z = p.L / log_uniform(g, 1, 1e4);
  p.E_x = log_uniform(g, 1e8, 1e12);
  p.E_z = log_uniform(g, 1e8, 1e12);
  p.G_x = log_uniform(g, 1e8, 1e12);
  p.G_z = log_uniform(g, 1e8, 1e12);
  p.m = log_uniform(g, 1e-3, 1e3);
  const double r_g = log_uniform(g, 1e-3, 3);
  p.I0 = p.m * r_g * r_g;
  p.I1 = p.I0 * (uniform(g, 0, 1) < 0.1 ? log_uniform(g, 2, 50) : log_uniform(g, 0.05, 2));
  if (uniform(g, 0, 1) < 0.5) p.I_z = p.I1 * log_uniform(g, 0.1, 10);
  // Plate: radius above the X-beam's, rigidity from the requested stiffness ratio.
  // One set in ten each: a thin ring of plate (1 - a_x/R down to 1e-12; the exact circular
  // plate only, as the logarithmic springs assume a_x << R), a Poisson's ratio within
  // 1e-12..1e-2 of either limit, and a Z-beam equal to the X-beam (near-coincident
  // frequencies): the regions where closed forms cancel and roots crowd.
  const bool ring = uniform(g, 0, 1) < 0.1 && base == BaseKind::circular_plate;
  const double poisson = uniform(g, 0, 1), twin = uniform(g, 0, 1);
  p.R = ring ? p.a_x / (1 - log_uniform(g, 1e-12, 1e-2)) : p.a_x * log_uniform(g, 1.5, 1e4);
  if (poisson < 0.1)
    p.nu_p = -1 + log_uniform(g, 1e-12, 1e-2);
  else if (poisson < 0.2)
    p.nu_p = 0.5 - log_uniform(g, 1e-12, 1e-2);
  else
    p.nu_p = uniform(g, -0.5, 0.49);
  if (twin < 0.1) p.L = p.H, p.a_z = p.a_x, p.E_z = p.E_x, p.G_z = p.G_x;
  p.E_p = log_uniform(g, 1e8, 1e12);
  const double ratio = log_uniform(g, 1e-6, 1e6);
  const double pi = 3.14159265358979323846;
  // the tilt spring is about 4 pi D / u for a wide plate and 12 pi D / u^3 for a thin ring,
  // u = ln(R / a_x)
  const double u = std::log(p.R / p.a_x);
  const double D = ratio * p.x_section().EI / p.H * (ring ? u * u * u / 3 : u) / (4 * pi);
  p.h = std::cbrt(12 * (1 - p.nu_p) * (1 + p.nu_p) * D / p.E_p);
  return p;
}

// Square and rectangular plates: a pool of outlines, each solved once with the inclusion's
// radius and D equal to 1, by the automatic solve and, as the reference, at twice the order it
// settled on (at most 400). A set takes one outline and scales it to its own a_x and D: the sides by a_x,
// the axial spring by D/a_x², the tilt springs by D (docs/equations.md §6.6). One outline in
// three has its inclusion near the edge, at 0.9 .. 0.995 of the shorter half-side.
struct Outline {
  BaseKind base = BaseKind::square_plate;
  double side_y = 0, side_z = 0;                 // over a_x
  BaseSprings<long double> springs, reference;  // at a_x = 1, D = 1
  int order = 0;
};

Outline make_outline(std::mt19937_64& g, BaseKind base) {
  Outline o;
  o.base = base;
  const bool near_edge = uniform(g, 0, 1) < 1.0 / 3;
  const double frac = near_edge ? 1 - log_uniform(g, 5e-3, 0.1) : log_uniform(g, 1e-3, 0.9);
  const double aspect = base == BaseKind::square_plate ? 1 : log_uniform(g, 1, max_plate_aspect);
  o.side_y = o.side_z = 2 / frac;
  (uniform(g, 0, 1) < 0.5 ? o.side_y : o.side_z) *= aspect;
  const PlateStiffness<long double> k =
      rectangular_plate_stiffness<long double>(o.side_y, o.side_z, 1, 1);
  o.order = k.max_order;
  PlateStiffnessOptions fine;
  fine.max_order = std::min(400, 2 * k.max_order);
  o.springs = springs_from(k);
  o.reference =
      springs_from(rectangular_plate_stiffness<long double>(o.side_y, o.side_z, 1, 1, fine));
  return o;
}

// The outline's springs for the set `p` (its sides, a_x and D).
BaseSprings<long double> scaled(const BaseSprings<long double>& s, const P& p) {
  const long double D = p.plate_rigidity(), a = p.a_x;
  BaseSprings<long double> out = s;
  out.k_axial *= D / (a * a), out.error_axial *= D / (a * a);
  out.k_tilt_y *= D, out.k_tilt_z *= D, out.error_tilt_y *= D, out.error_tilt_z *= D;
  return out;
}

// The command line of the failing point; a grid (omin, omax, step) for the continued sweep.
std::string reproducer(const P& p, double omin, double omax, double step) {
  std::ostringstream s;
  s.precision(17);
  s << "perpgyro sweep --base " << to_string(p.base) << " --H " << p.H << " --ax " << p.a_x
    << " --Ex " << p.E_x << " --Gx " << p.G_x << " --L " << p.L << " --az " << p.a_z << " --Ez "
    << p.E_z << " --Gz " << p.G_z << " --m " << p.m << " --I0 " << p.I0 << " --I1 " << p.I1;
  if (p.I_z) s << " --Iz " << *p.I_z;
  s << " --R " << p.R << " --thickness " << p.h << " --Ep " << p.E_p << " --nu " << p.nu_p;
  if (p.side_y) s << " --side-y " << *p.side_y;
  if (p.side_z && p.base == BaseKind::rectangular_plate) s << " --side-z " << *p.side_z;
  s << " --omin " << omin << " --omax " << omax;
  if (step > 0) s << " --step " << step;
  return s.str();
}

struct Tally {
  std::uint64_t sets = 0, points = 0, roots = 0, counts = 0, counts_skipped = 0;
  std::uint64_t compared = 0, not_comparable = 0, arbitrated_points = 0;
  std::uint64_t hermitian_limited = 0;  // Hermitian route off, the solver right (50-digit check)
  std::uint64_t oracle_limited = 0;     // inertia count of the double P off, the solver right
  std::uint64_t ok_above_rel_tol = 0;   // ok roots, error in (1e-12, 1e-9] against the reference
  std::uint64_t flagged_ill = 0, flagged_multiple = 0, unusable = 0;
  std::uint64_t frame_failed = 0;  // frame model's assembly not positive definite in long double
  std::uint64_t continued = 0;     // swept (continued) roots compared with single solves
  double worst_continued = 0;      // their largest relative gap where both are ok
  double worst_full_accuracy = 0;  // max gap of the ok roots that agree with a full-accuracy route
  double worst_ok_vs_reference = 0;
  std::uint64_t outlines = 0, outlines_flagged = 0, plate_sets = 0, plate_roots = 0;
  std::uint64_t plate_roots_floored = 0;  // usable roots flagged by their springs
  double worst_ok_vs_finer_plate = 0;     // ok roots against the roots on the reference springs
  double worst_ok_spring_gap = 0;         // ok springs against the reference solve
  std::vector<std::string> failures;
  std::uint64_t failure_total = 0;

  void fail(const std::string& what, const P& p, double Omega) { fail(what, p, Omega, Omega, 0); }
  void fail(const std::string& what, const P& p, double omin, double omax, double step) {
    static const std::uint64_t keep = env_count("PERPGYRO_PROPERTY_REPORT", 20);
    ++failure_total;
    if (failures.size() < keep)
      failures.push_back(what + "\n    " + reproducer(p, omin, omax, step));
  }
};

// Relative tolerance between the determinant solver and the Hermitian route for branch k: the
// Hermitian eigenvalues carry absolute errors ~ε·ω_max. Beyond it, K itself (assembled in long
// double, rounded to double) can be off for extreme stiffness contrasts: then the 50-digit
// reference decides which route is wrong.
double route_tolerance(const std::array<double, 6>& h, int k) {
  return std::max(1e-9, 1000 * eps * h[5] / h[k]);
}

// What a usable status promises: ok the requested accuracy (1e-12; 1e-9 allowed here), the
// flagged ones less, but not an arbitrary value.
double promised(Status st) { return st == Status::ok ? 1e-9 : 1e-6; }

// Counts with P(ω) scaled by M^{-1/2} on both sides (a congruence: same inertia) and in long
// double: the arbiter when the plain double count disagrees.
int careful_count(const Matrix6<double>& K, const P& p, double omega, double Omega) {
  using LD = long double;
  const Parameters<LD> q = detail::cast_parameters<LD>(p);
  const Vector6<LD> scale = spinner_mass(q).cwiseSqrt().cwiseInverse();
  const Matrix6<LD> Ks = scale.asDiagonal() * K.cast<LD>() * scale.asDiagonal();
  Matrix6<std::complex<LD>> Pm = Ks.cast<std::complex<LD>>();
  for (int i = 0; i < 6; ++i) Pm(i, i) -= LD(omega) * LD(omega);
  const std::complex<LD> gy(0, LD(omega) * LD(Omega) * q.I1 * scale(dof::theta_x) *
                                   scale(dof::theta_y));
  Pm(dof::theta_x, dof::theta_y) += gy;
  Pm(dof::theta_y, dof::theta_x) -= gy;
  return inertia_count(Pm);
}

std::string list(const std::array<double, 6>& x) {
  std::ostringstream m;
  m.precision(17);
  for (double v : x) m << " " << v;
  return m.str();
}

// One gyricity point, with the 50-digit reference computed on first use.
class Reference {
 public:
  Reference(const P& p, const BaseSprings<long double>* springs, double Omega, Tally& t)
      : p_(p), springs_(springs), Omega_(Omega), t_(t) {}
  const std::array<double, 6>* get() {
    if (!tried_) {
      tried_ = true;
      ++t_.arbitrated_points;
      have_ = springs_ ? perpgyro_test::reference_eigenfrequencies(p_, *springs_, Omega_, ref_)
                       : perpgyro_test::reference_eigenfrequencies(p_, Omega_, ref_);
    }
    return have_ ? &ref_ : nullptr;
  }

 private:
  const P& p_;
  const BaseSprings<long double>* springs_;  // the plate's, or null: p's own
  double Omega_;
  Tally& t_;
  bool tried_ = false, have_ = false;
  std::array<double, 6> ref_{};
};

template <class Spec>
std::string statuses(const Spec& s) {
  std::string out = " (statuses";
  for (const auto& r : s.roots) out += std::string(" ") + to_string(r.status);
  return out + ")";
}

void check_point(const Solver<double>& solver, const Matrix6<double>& K, const P& p,
                 const BaseSprings<long double>* springs, double Omega, std::mt19937_64& g,
                 Tally& t) {
  ++t.points;
  const auto s = solver.solve(Omega);
  std::ostringstream where;
  where.precision(17);
  where << to_string(p.base) << " Omega " << Omega << ": ";

  // Statuses: usable, or flagged; values finite, positive, ascending.
  bool all_usable = true, sane = true;
  for (int k = 0; k < 6; ++k) {
    const Root<double>& r = s.roots[k];
    all_usable &= usable(r.status);
    if (usable(r.status) && !(std::isfinite(r.omega) && r.omega > 0)) {
      std::ostringstream m;
      m << where.str() << "branch " << k + 1 << " has status " << to_string(r.status)
        << " but omega = " << r.omega;
      t.fail(m.str(), p, Omega);
      sane = false;
    }
    if (r.status == Status::not_converged && !std::isfinite(r.omega))
      t.fail(where.str() + "branch " + std::to_string(k + 1) + " not_converged and not finite",
             p, Omega);
    if (k > 0 && usable(r.status) && usable(s.roots[k - 1].status) &&
        !(r.omega >= s.roots[k - 1].omega))
      t.fail(where.str() + "roots not ascending at branch " + std::to_string(k + 1), p, Omega);
  }
  if (s.status == Status::ill_conditioned) ++t.flagged_ill;
  if (s.status == Status::multiple) ++t.flagged_multiple;
  if (!all_usable) {
    ++t.unusable;
    return;  // honestly flagged: nothing to compare
  }
  if (!sane) return;
  t.roots += 6;

  std::array<double, 6> w;
  for (int k = 0; k < 6; ++k) w[k] = s.roots[k].omega;
  const std::array<double, 6> h = hermitian_eigenfrequencies(K, p, Omega);
  Reference reference(p, springs, Omega, t);
  for (double x : h)
    if (!std::isfinite(x)) {
      // K rounded to double is not quite positive definite for the square root: only the
      // 50-digit reference can judge the solver here
      const std::array<double, 6>* ref = reference.get();
      bool right = ref != nullptr;
      for (int k = 0; k < 6 && right; ++k)
        right = std::abs(w[k] / (*ref)[k] - 1) <= promised(s.roots[k].status);
      if (!right)
        t.fail(where.str() + "Hermitian route not finite; solver" + list(w) + statuses(s) +
                   (ref ? "; reference" + list(*ref) : std::string("; no reference")),
               p, Omega);
      return;
    }
  bool reported = false;  // one report per point

  // The two routes, and the reference where they disagree.
  for (int k = 0; k < 6 && !reported; ++k) {
    const double tol = route_tolerance(h, k);
    const double rel = std::abs(w[k] / h[k] - 1);
    if (tol >= 1e-2) {
      ++t.not_comparable;
      continue;
    }
    ++t.compared;
    if (rel <= std::max(tol, s.roots[k].status == Status::ok ? 0.0 : 1e-6)) {
      // the margin left below the 1e-9 tolerance; disagreements go to the reference below
      if (tol == 1e-9 && s.roots[k].status == Status::ok)
        t.worst_full_accuracy = std::max(t.worst_full_accuracy, rel);
      continue;
    }
    const std::array<double, 6>* ref = reference.get();
    if (!ref) {
      t.fail(where.str() + "routes disagree and the 50-digit reference is unavailable", p, Omega);
      reported = true;
      continue;
    }
    bool solver_right = true;
    for (int j = 0; j < 6; ++j) {
      const double e = std::abs(w[j] / (*ref)[j] - 1);
      if (s.roots[j].status == Status::ok) {
        t.worst_ok_vs_reference = std::max(t.worst_ok_vs_reference, e);
        if (e > 1e-12 && e <= 1e-9) ++t.ok_above_rel_tol;
      }
      solver_right &= e <= promised(s.roots[j].status);
    }
    if (solver_right) {
      ++t.hermitian_limited;
      break;
    }
    t.fail(where.str() + "solver differs from the 50-digit reference; solver" + list(w) +
               statuses(s) + "; reference" + list(*ref) + "; Hermitian route" + list(h),
           p, Omega);
    reported = true;
  }

  // Inertia count: between consecutive roots, below the lowest, above the top, and at random ω.
  std::vector<double> probes;
  probes.push_back(w[0] / 2);
  for (int k = 0; k + 1 < 6; ++k) probes.push_back(std::sqrt(w[k] * w[k + 1]));
  probes.push_back(w[5] * 1.5);
  for (int i = 0; i < 2; ++i)
    probes.push_back(w[0] * std::pow(2 * w[5] / w[0], uniform(g, 0, 1)) / 2);
  for (double om : probes) {
    int below = 0;
    bool near = false;
    for (int k = 0; k < 6; ++k) {
      below += w[k] < om;
      // within what either route can resolve of a root (or of a cluster): not a valid probe
      near |= std::abs(om / w[k] - 1) <= std::max(1e-6, 10 * route_tolerance(h, k));
    }
    if (near) {
      ++t.counts_skipped;
      continue;
    }
    ++t.counts;
    if (inertia_count(dynamic_stiffness(K, p, om, Omega)) == below) continue;
    const int careful = careful_count(K, p, om, Omega);
    if (careful == below) continue;
    // The oracle's K may be too coarse this close to a root: ask the reference.
    const std::array<double, 6>* ref = reference.get();
    int below_ref = -1;
    if (ref)
      below_ref = int(std::count_if(ref->begin(), ref->end(), [om](double r) { return r < om; }));
    if (below_ref == below) {
      ++t.oracle_limited;
      continue;
    }
    if (reported) continue;
    std::ostringstream m;
    m.precision(17);
    m << where.str() << "at omega " << om << " the solver has " << below
      << " roots below, the inertia count says " << careful << ", the 50-digit reference "
      << below_ref << "; solver" << list(w) << statuses(s) << "; Hermitian route" << list(h);
    if (ref) m << "; reference" << list(*ref);
    t.fail(m.str(), p, Omega);
    reported = true;
  }
}

// A sweep continues each point from the previous ones (Halley steps from extrapolated roots);
// a single solve starts cold (all roots at once, else Laguerre, else bisection): two routes to
// the same roots. Both must flag the same points or agree to what their statuses promise.
void check_continued(const Solver<double>& solver, double omax, const P& p,
                     const std::string& where, Tally& t) {
  const Grid<double> grid{0, omax, omax / 63};
  const auto swept = sweep(solver, grid, 1);
  for (std::size_t i = 0; i < swept.size(); ++i) {
    const double Om = grid.at(i);
    const auto single = solver.solve(Om);
    for (int k = 0; k < 6; ++k) {
      const Root<double>& a = swept[i].roots[k];
      const Root<double>& b = single.roots[k];
      if (usable(a.status) != usable(b.status)) {
        t.fail(where + ": at Omega " + std::to_string(Om) + " root " + std::to_string(k + 1) +
                   " is " + to_string(a.status) + " swept but " + to_string(b.status) + " alone",
               p, grid.omin, grid.omax, grid.step);
        return;
      }
      if (!usable(a.status)) continue;
      ++t.continued;
      const double gap = std::abs(a.omega / b.omega - 1);
      const bool both_ok = a.status == Status::ok && b.status == Status::ok;
      if (both_ok) t.worst_continued = std::max(t.worst_continued, gap);
      if (gap > promised(both_ok ? Status::ok : Status::ill_conditioned)) {
        std::ostringstream m;
        m.precision(17);
        m << where << ": at Omega " << Om << " root " << k + 1 << " swept " << a.omega << " ("
          << to_string(a.status) << "), alone " << b.omega << " (" << to_string(b.status) << ")";
        t.fail(m.str(), p, grid.omin, grid.omax, grid.step);
        return;
      }
    }
  }
}

// Each outline's springs against its reference solve: an ok spring within 1e-8, and ten times
// the error estimate covering the gap down to 1e-9 (where near the edge both solves stall): the
// margin the roots' statuses assume (docs/equations.md §6.5, §6.7).
void check_outline(const Outline& o, Tally& t) {
  ++t.outlines;
  if (o.springs.status != Status::ok) ++t.outlines_flagged;
  const long double k[3] = {o.springs.k_axial, o.springs.k_tilt_y, o.springs.k_tilt_z};
  const long double e[3] = {o.springs.error_axial, o.springs.error_tilt_y, o.springs.error_tilt_z};
  const long double f[3] = {o.reference.k_axial, o.reference.k_tilt_y, o.reference.k_tilt_z};
  for (int i = 0; i < 3; ++i) {
    const double gap = double(std::abs(k[i] / f[i] - 1)), estimate = double(e[i] / k[i]);
    if (o.springs.status == Status::ok) t.worst_ok_spring_gap = std::max(t.worst_ok_spring_gap, gap);
    if ((o.springs.status == Status::ok && gap > 1e-8) || gap > std::max(10 * estimate, 1e-9)) {
      std::ostringstream m;
      m.precision(17);
      m << to_string(o.base) << " " << o.side_y << " x " << o.side_z << " (inclusion radius 1), "
        << "order " << o.order << ", spring " << i << " (axial, tilt y, tilt z) " << to_string(o.springs.status)
        << ": off by " << gap << " from the solve at twice the order, estimated " << estimate;
      t.failures.push_back(m.str());
      ++t.failure_total;
    }
  }
}

// An ok root on a plate's springs is within 1e-8 of the root on the reference solve's springs,
// a flagged one within 1e-6: the roots are no better than the springs (docs/equations.md §6.7).
void check_on_finer_plate(const Solver<double>& solver, const Solver<double>& finer, const P& p,
                          double Omega, Tally& t) {
  const auto s = solver.solve(Omega), f = finer.solve(Omega);
  for (int k = 0; k < 6; ++k) {
    const Root<double>& r = s.roots[k];
    if (!usable(r.status)) continue;
    ++t.plate_roots;
    if (r.status == Status::ill_conditioned) ++t.plate_roots_floored;
    if (!usable(f.roots[k].status)) continue;
    const double e = std::abs(r.omega / f.roots[k].omega - 1);
    if (r.status == Status::ok) t.worst_ok_vs_finer_plate = std::max(t.worst_ok_vs_finer_plate, e);
    if (e > (r.status == Status::ok ? 1e-8 : 1e-6)) {
      std::ostringstream m;
      m.precision(17);
      m << to_string(p.base) << " Omega " << Omega << ": root " << k + 1 << " " << to_string(r.status)
        << " is off by " << e << " from the root on the finer plate solve's springs";
      t.fail(m.str(), p, Omega);
      return;
    }
  }
}

void run_properties(std::uint64_t total_sets, std::uint64_t seed, std::uint64_t outline_count,
                    Tally& t) {
  const BaseKind bases[] = {BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate,
                            BaseKind::square_plate, BaseKind::rectangular_plate};
  std::mt19937_64 g(seed);
  std::vector<Outline> outlines;
  for (std::uint64_t i = 0; i < 2 * outline_count; ++i) {
    outlines.push_back(make_outline(g, i % 2 ? BaseKind::rectangular_plate : BaseKind::square_plate));
    check_outline(outlines.back(), t);
  }
  for (std::uint64_t n = 0; n < total_sets; ++n) {
    const BaseKind base = bases[n % 5];
    P p = wide_parameters(g, base);
    const Outline* outline = nullptr;
    BaseSprings<long double> springs, finer;
    if (is_polygon_plate(base)) {
      const std::uint64_t pick =
          2 * std::uniform_int_distribution<std::uint64_t>(0, outline_count - 1)(g) +
          (base == BaseKind::rectangular_plate);
      outline = &outlines[pick];
      p.side_y = p.a_x * outline->side_y;
      p.side_z = p.a_x * outline->side_z;
      springs = scaled(outline->springs, p);
      finer = scaled(outline->reference, p);
      ++t.plate_sets;
    }
    ++t.sets;
    std::ostringstream where;
    where << "set " << n << " (" << to_string(base) << ")";
    try {
      const Solver<double> solver = outline ? Solver<double>(p, springs) : Solver<double>(p);
      const Matrix6<double> K = outline ? frame_tip_stiffness(p, springs) : frame_tip_stiffness(p);
      const BaseSprings<long double>* own = outline ? &springs : nullptr;
      if (!K.allFinite()) {
        // The frame model's 18x18 assembly loses positive definiteness in long double for
        // extreme stiffness contrasts: only the 50-digit reference can check the solver here.
        ++t.frame_failed;
        for (double Om : {0.0, 1.0, 1e3}) {
          const auto s = solver.solve(Om);
          ++t.points;
          Reference reference(p, own, Om, t);
          const std::array<double, 6>* ref = reference.get();
          std::array<double, 6> w;
          bool right = ref != nullptr;
          for (int k = 0; k < 6; ++k) {
            w[k] = s.roots[k].omega;
            if (usable(s.roots[k].status) && ref)
              right &= std::abs(w[k] / (*ref)[k] - 1) <= promised(s.roots[k].status);
          }
          if (!usable(s.status)) ++t.unusable;
          else t.roots += 6;
          if (!right)
            t.fail(where.str() + ": frame model unavailable; solver" + list(w) + statuses(s) +
                       (ref ? "; reference" + list(*ref) : std::string("; no reference")),
                   p, Om);
        }
        continue;
      }
      // Where the set-up could not form the spectral data (every root then `failed`, which
      // check_point verifies), the gyricities are scaled by 1 rad/s and no sweep is continued.
      const bool formed = solver.spectral().valid;
      const double top = formed ? std::sqrt(solver.spectral().lambda[5]) : 1.0;
      const double sign = (n / 3) % 2 ? 1 : -1;
      const double gyricities[] = {
          0.0, sign * std::min(1e7, top * log_uniform(g, 1e-3, 1e3)), log_uniform(g, 1, 1e10)};
      for (double Om : gyricities) check_point(solver, K, p, own, Om, g, t);
      if (formed) check_continued(solver, std::abs(gyricities[1]) + top, p, where.str(), t);
      if (outline) {
        const Solver<double> on_finer(p, finer);
        for (double Om : gyricities) check_on_finer_plate(solver, on_finer, p, Om, t);
      }
    } catch (const std::exception& e) {
      t.fail(where.str() + ": threw " + e.what(), p, 0);
    }
  }
}

}  // namespace

TEST_CASE("properties over wide random parameter sets", "[properties]") {
  const std::uint64_t sets = env_count("PERPGYRO_PROPERTY_SETS", 3000);
  const std::uint64_t seed = 20240358 + env_count("PERPGYRO_PROPERTY_SEED", 0);
  const std::uint64_t outlines = std::max<std::uint64_t>(1, env_count("PERPGYRO_PROPERTY_OUTLINES", 4));
  Tally t;
  run_properties(sets, seed, outlines, t);
  for (const std::string& f : t.failures) FAIL_CHECK(f);
  WARN("property run (seed " << seed << "): " << t.sets << " parameter sets, " << t.points
       << " gyricity points, " << t.roots << " roots in usable spectra; " << t.compared
       << " roots compared with the Hermitian route (" << t.not_comparable
       << " below its resolution), worst gap of the agreeing ok roots where it is at full "
       << "accuracy " << t.worst_full_accuracy << "; " << t.continued << " swept roots compared with single "
       << "solves, worst gap " << t.worst_continued << "; " << t.counts
       << " inertia counts checked ("
       << t.counts_skipped << " probes too close to a root skipped); "
       << t.arbitrated_points << " points arbitrated by the 50-digit reference: "
       << t.hermitian_limited << " Hermitian-route and " << t.oracle_limited
       << " inertia-count limits, " << t.ok_above_rel_tol
       << " ok roots off by 1e-12..1e-9, worst ok root off by " << t.worst_ok_vs_reference
       << "; frame model unavailable for " << t.frame_failed << " sets; spectra flagged "
       << "ill_conditioned " << t.flagged_ill << ", multiple " << t.flagged_multiple
       << ", unusable " << t.unusable << "; plates: " << t.outlines << " outlines ("
       << t.outlines_flagged << " flagged), ok springs off by at most " << t.worst_ok_spring_gap
       << " from the finer solve; " << t.plate_sets << " sets on them, " << t.plate_roots
       << " usable roots (" << t.plate_roots_floored << " ill_conditioned), ok roots off by at "
       << "most " << t.worst_ok_vs_finer_plate << " from the roots on the finer solve's springs"
       << "; failures " << t.failure_total);
  REQUIRE(t.failure_total == 0);
  REQUIRE(t.sets == sets);
}
