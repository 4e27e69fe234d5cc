// The perpendicular gyroscope's physical parameters, the paper's Table 1 as defaults,
// and their validation (docs/equations.md §1).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <perpgyro/solve/status.hpp>

namespace perpgyro {

/// How the X-beam's base is supported (docs/equations.md §4-§6).
enum class BaseKind {
  clamped,        ///< all base motion held
  log_plate,      ///< Kirchhoff plate, leading-order logarithmic springs (paper 2.13-2.15)
  circular_plate,  ///< Kirchhoff plate, exact rigid-inclusion springs (paper B5, B6, B8)
  square_plate,    ///< plate clamped along a square of side side_y (springs computed numerically)
  rectangular_plate  ///< plate clamped along a side_y × side_z rectangle (computed numerically)
};

constexpr const char* to_string(BaseKind b) noexcept {
  switch (b) {
    case BaseKind::clamped: return "clamped";
    case BaseKind::log_plate: return "log-plate";
    case BaseKind::circular_plate: return "circular-plate";
    case BaseKind::square_plate: return "square-plate";
    case BaseKind::rectangular_plate: return "rectangular-plate";
  }
  return "clamped";
}

inline constexpr std::array<BaseKind, 5> all_bases = {
    BaseKind::clamped, BaseKind::log_plate, BaseKind::circular_plate, BaseKind::square_plate,
    BaseKind::rectangular_plate};

/// Parses a base's name (to_string's: "clamped", "log-plate", ...); empty on anything else.
inline std::optional<BaseKind> parse_base(std::string_view s) noexcept {
  for (BaseKind b : all_bases)
    if (s == to_string(b)) return b;
  return std::nullopt;
}

constexpr bool is_plate(BaseKind b) noexcept { return b != BaseKind::clamped; }

/// Plates clamped along straight edges, whose springs come from plate_stiffness.hpp.
constexpr bool is_polygon_plate(BaseKind b) noexcept {
  return b == BaseKind::square_plate || b == BaseKind::rectangular_plate;
}

/// The longest side over the shortest up to which the rectangular plate's solver converges to
/// 1e-8 (the Michell series is centred on the inclusion, so elongated outlines converge slowly).
inline constexpr double max_plate_aspect = 4;

/// Section constants of a solid circular beam.
template <class T>
struct Section {
  T EA;  ///< axial stiffness [N]
  T EI;  ///< bending stiffness, either axis [N m^2]
  T GJ;  ///< torsional stiffness [N m^2]
};

template <class T>
Section<T> circular_section(T radius, T E, T G) {
  const T pi = T(3.14159265358979323846264338327950288L);
  const T a2 = radius * radius;
  return {E * pi * a2, E * pi * a2 * a2 / 4, G * pi * a2 * a2 / 2};
}

/// All inputs of the model, SI units. Defaults: the paper's Table 1 with L = 0.5 m. Every
/// member is described once, in `parameter_table` below, from which validation, the copy into
/// another scalar type, the sensitivities and the command line's options all come.
template <class T = double>
struct Parameters {
  // X-beam (vertical, base at x = -H, junction at x = 0)
  T H = 1;          ///< length [m]
  T a_x = T(0.02);  ///< radius [m]
  T E_x = 70e9;     ///< Young's modulus [Pa]
  T G_x = 26e9;     ///< shear modulus [Pa]
  // Z-beam (from the junction to the spinner; along z at the paper's right angle)
  T L = T(0.5);     ///< length [m]
  /// angle between the X-beam (junction to base) and the Z-beam (junction to tip) [deg];
  /// 90 is the paper's model (docs/equations.md §23.1)
  T junction_angle = 90;
  T a_z = T(0.02);  ///< radius [m]
  T E_z = 70e9;     ///< Young's modulus [Pa]
  T G_z = 26e9;     ///< shear modulus [Pa]
  // spinner at the Z-beam's tip, spin axis along the Z-beam
  T m = 1;   ///< mass [kg]
  T I0 = 4;  ///< inertia about the two transverse axes [kg m^2]
  T I1 = 2;  ///< inertia about the spin axis, multiplies the gyricity [kg m^2]
  std::optional<T> I_z;  ///< torsional inertia carried by the tip's twist [kg m^2]; unset = I1
  // plate (used by the plate bases only)
  T R = 1;          ///< plate radius [m]
  T h = T(0.01);    ///< plate thickness [m]
  T E_p = 70e9;     ///< plate Young's modulus [Pa]
  T nu_p = T(0.3);  ///< plate Poisson ratio [-]
  std::optional<T> side_y;  ///< square/rectangular plate: side along y [m]; unset = 2R
  std::optional<T> side_z;  ///< rectangular plate: side along z [m]; unset = 2R
  // beam densities: 0 is the paper's massless beam (docs/equations.md §26); only MassiveSolver
  // (solve/massive.hpp) solves beams with mass, every massless route refuses them
  T rho_x = 0;  ///< X-beam density [kg/m^3]
  T rho_z = 0;  ///< Z-beam density [kg/m^3]
  BaseKind base = BaseKind::clamped;

  /// Both beams massless: the paper's model, which every solver but MassiveSolver assumes.
  bool massless_beams() const { return rho_x == T(0) && rho_z == T(0); }

  /// Torsional inertia in the tip's twist condition (docs/equations.md §3.3): I_z if set, else I1.
  T Iz() const { return I_z ? *I_z : I1; }

  Section<T> x_section() const { return circular_section(a_x, E_x, G_x); }
  Section<T> z_section() const { return circular_section(a_z, E_z, G_z); }

  /// Sides of the square or rectangular plate [m]: side_y / side_z if set, else 2R. A square
  /// plate has both sides equal to plate_side_y().
  T plate_side_y() const { return side_y ? *side_y : 2 * R; }
  T plate_side_z() const {
    return base == BaseKind::square_plate ? plate_side_y() : side_z ? *side_z : 2 * R;
  }

  /// Plate flexural rigidity D = E_p h^3 / (12 (1 - nu_p^2)) [Pa m^3]; 1 - nu_p^2 is formed as
  /// (1 - nu_p)(1 + nu_p), which keeps its digits as nu_p -> -1 (docs/equations.md §1.2).
  T plate_rigidity() const { return E_p * h * h * h / (12 * ((1 - nu_p) * (1 + nu_p))); }

  /// Rejects every non-physical value with a ParameterError naming it and its valid range
  /// (the ranges of parameter_table, then the plate's geometry).
  void validate() const;
};

/// One physical parameter: its names, its unit, its valid range and where it lives.
template <class T>
struct ParameterSpec {
  const char* option;  ///< the user's name: command-line option, config key, --vary, --sensitivity
  const char* member;  ///< the Parameters member (ParameterError::parameter() reports it)
  const char* group;   ///< heading of the group it opens in help and config files, or ""
  const char* what;    ///< description
  const char* unit;    ///< SI unit, "-" for none
  double lo, hi;       ///< valid values: the open interval (lo, hi), finite (see hi_included)
  bool plate;          ///< used by the plate bases only
  T Parameters<T>::*field = nullptr;  ///< the member, or nullptr for an optional one
  /// For an optional parameter: the member, its value when unset, and what unset means.
  std::optional<T> Parameters<T>::*optional = nullptr;
  T (Parameters<T>::*effective)() const = nullptr;
  const char* unset = nullptr;
  bool hi_included = false;  ///< valid values are (lo, hi] instead
  bool lo_included = false;  ///< valid values include lo
  /// a beam density: solved by MassiveSolver only, not differentiated (--sensitivity), not
  /// varied by the massless analyses
  bool beam_mass = false;
  /// a plate constant that enters the base springs through D = E h³/(12(1 − ν²)) alone, so that
  /// at a fixed geometry the springs scale with D (rescaled_springs, model/base.hpp)
  bool plate_rigidity = false;

  /// "X-beam radius [m]"
  std::string described() const { return std::string(what) + " [" + unit + "]"; }
  /// The value the model uses (for an unset optional one, what it follows).
  T value(const Parameters<T>& p) const { return field ? p.*field : (p.*effective)(); }
  bool is_set(const Parameters<T>& p) const { return field || (p.*optional).has_value(); }
  /// The value given (expects is_set).
  T given(const Parameters<T>& p) const { return field ? p.*field : *(p.*optional); }
  void set(Parameters<T>& p, T x) const {
    if (field)
      p.*field = x;
    else
      (p.*optional).emplace(x);
  }
  /// "> 0", ">= 0", "in (lo, hi)" or "in (lo, hi]".
  std::string range() const;
  bool in_range(double x) const {
    return (x > lo || (lo_included && x == lo)) && (x < hi || (hi_included && x == hi));
  }
};

namespace detail {
inline constexpr double unbounded = std::numeric_limits<double>::infinity();

/// sin and cos of an angle in degrees, exact at 90 and 180 (so that the paper's right angle
/// and the straight beam carry no rounding); for a dual number, the plain formulas.
template <class T>
struct SinCos {
  T sin, cos;
};
template <class T>
SinCos<T> sin_cos_degrees(const T& degrees) {
  if constexpr (std::is_floating_point_v<T>) {
    if (degrees == 90) return {T(1), T(0)};
    if (degrees == 180) return {T(0), T(-1)};
  }
  using std::cos;
  using std::sin;
  const T a = degrees * T(3.14159265358979323846264338327950288L) / 180;
  return {sin(a), cos(a)};
}
inline double cos_degrees(double degrees) { return sin_cos_degrees(degrees).cos; }
}  // namespace detail

/// Every physical parameter, in help and config order. The one list: adding a parameter is a
/// member in Parameters and a row here.
template <class T>
inline constexpr std::array<ParameterSpec<T>, 21> parameter_table = {{
    {"H", "H", "X-beam (vertical, from the base to the junction)", "X-beam length", "m", 0,
     detail::unbounded, false, &Parameters<T>::H},
    {"ax", "a_x", "", "X-beam radius", "m", 0, detail::unbounded, false, &Parameters<T>::a_x},
    {"Ex", "E_x", "", "X-beam Young's modulus", "Pa", 0, detail::unbounded, false, &Parameters<T>::E_x},
    {"Gx", "G_x", "", "X-beam shear modulus", "Pa", 0, detail::unbounded, false, &Parameters<T>::G_x},
    {"L", "L", "Z-beam (from the junction to the spinner)", "Z-beam length", "m", 0,
     detail::unbounded, false, &Parameters<T>::L},
    {"junction-angle", "junction_angle", "",
     "angle between the X-beam (to the base) and the Z-beam (to the tip)", "deg",
     0, 180, false, &Parameters<T>::junction_angle, nullptr, nullptr, nullptr, true},
    {"az", "a_z", "", "Z-beam radius", "m", 0, detail::unbounded, false, &Parameters<T>::a_z},
    {"Ez", "E_z", "", "Z-beam Young's modulus", "Pa", 0, detail::unbounded, false, &Parameters<T>::E_z},
    {"Gz", "G_z", "", "Z-beam shear modulus", "Pa", 0, detail::unbounded, false, &Parameters<T>::G_z},
    {"m", "m", "Spinner (at the Z-beam's tip, spin axis along the Z-beam)", "spinner mass", "kg",
     0, detail::unbounded, false, &Parameters<T>::m},
    {"I0", "I0", "", "spinner inertia about the transverse axes", "kg m^2", 0, detail::unbounded, false,
     &Parameters<T>::I0},
    {"I1", "I1", "", "spinner inertia about the spin axis", "kg m^2", 0, detail::unbounded, false,
     &Parameters<T>::I1},
    {"Iz", "I_z", "", "torsional inertia turned by the tip's twist", "kg m^2", 0, detail::unbounded, false,
     nullptr, &Parameters<T>::I_z, &Parameters<T>::Iz, "follows I1"},
    {"R", "R", "Plate (used by the plate bases, checked on every base)", "plate radius", "m", 0,
     detail::unbounded, true, &Parameters<T>::R},
    {"thickness", "h", "", "plate thickness", "m", 0, detail::unbounded, true, &Parameters<T>::h,
     nullptr, nullptr, nullptr, false, false, false, true},
    {"Ep", "E_p", "", "plate Young's modulus", "Pa", 0, detail::unbounded, true, &Parameters<T>::E_p,
     nullptr, nullptr, nullptr, false, false, false, true},
    {"nu", "nu_p", "", "plate Poisson ratio", "-", -1, 0.5, true, &Parameters<T>::nu_p, nullptr,
     nullptr, nullptr, false, false, false, true},
    {"side-y", "side_y", "", "square/rectangular plate: side along y", "m", 0, detail::unbounded, true,
     nullptr, &Parameters<T>::side_y, &Parameters<T>::plate_side_y, "2R"},
    {"side-z", "side_z", "", "rectangular plate: side along z", "m", 0, detail::unbounded, true, nullptr,
     &Parameters<T>::side_z, &Parameters<T>::plate_side_z, "2R"},
    {"rho-x", "rho_x", "Beam mass (0: the paper's massless beams)",
     "X-beam density", "kg/m^3", 0, detail::unbounded, false, &Parameters<T>::rho_x, nullptr,
     nullptr, nullptr, false, true, true},
    {"rho-z", "rho_z", "", "Z-beam density", "kg/m^3", 0, detail::unbounded, false,
     &Parameters<T>::rho_z, nullptr, nullptr, nullptr, false, true, true},
}};

inline constexpr int parameter_count = 21;

/// Row i of parameter_table.
template <class T>
constexpr const ParameterSpec<T>& parameter_row(int i) noexcept {
  return *(parameter_table<T>.data() + i);
}

/// Index of a row in parameter_table (by member or option name), or -1. An index, not a
/// pointer: GCC's -fsanitize=undefined cannot compare pointers into the table in a constant
/// expression (Sensitivity's values are computed here).
constexpr int parameter_index(std::string_view name) noexcept {
  int i = 0;
  for (const ParameterSpec<double>& s : parameter_table<double>) {
    if (name == std::string_view(s.option) || name == std::string_view(s.member)) return i;
    ++i;
  }
  return -1;
}

/// The table's row for a user name or a member name; nullptr if there is none.
template <class T = double>
constexpr const ParameterSpec<T>* find_parameter(std::string_view name) noexcept {
  const int i = parameter_index(name);
  return i < 0 ? nullptr : &parameter_row<T>(i);
}

namespace detail {

/// The error for a parameter outside its range. `range` may name other parameters as
/// {member}; ParameterError::message renders them in the caller's vocabulary.
template <class T>
[[noreturn]] void out_of_range(const ParameterSpec<T>& spec, const std::string& range, T value) {
  throw ParameterError(spec.member, spec.described(), range, static_cast<double>(value));
}

}  // namespace detail

template <class T>
std::string ParameterSpec<T>::range() const {
  if (lo == 0 && hi == detail::unbounded) return lo_included ? ">= 0" : "> 0";
  return std::string(lo_included ? "in [" : "in (") + detail::shortest(lo) + ", " +
         detail::shortest(hi) + (hi_included ? "]" : ")");
}

template <class T>
void Parameters<T>::validate() const {
  for (const ParameterSpec<T>& s : parameter_table<T>) {
    if ((s.plate && !is_plate(base)) || !s.is_set(*this)) continue;
    const T x = s.given(*this);
    if (!std::isfinite(static_cast<double>(x)) || !s.in_range(static_cast<double>(x)))
      detail::out_of_range(s, s.range(), x);
  }
  const auto& spec = [](const char* member) -> const ParameterSpec<T>& {
    return *find_parameter<T>(member);
  };
  using detail::shortest;
  // The tip must stay above the base: H − L cos(angle) > 0, i.e. angle > acos(H/L) when L > H.
  const double H_ = static_cast<double>(H), L_ = static_cast<double>(L);
  if (!(H_ - L_ * detail::cos_degrees(static_cast<double>(junction_angle)) > 0)) {
    const double limit = std::acos(H_ / L_) * 180 / 3.14159265358979323846;
    detail::out_of_range(spec("junction_angle"),
                         "> acos({H}/{L}) = " + shortest(std::round(limit * 1e9) / 1e9) +
                             ", so that the tip stays above the base ({H} - {L} cos(angle) > 0)",
                         junction_angle);
  }
  if (!is_plate(base)) return;
  if (!is_polygon_plate(base)) {
    if (!(a_x < R))
      detail::out_of_range(spec("a_x"),
                           "< {R} (" + shortest(static_cast<double>(R)) + ") on a " +
                               to_string(base) + " base",
                           a_x);
    return;
  }
  if (base == BaseKind::square_plate && side_z && !(*side_z == plate_side_y()))
    detail::out_of_range(spec("side_z"),
                         "equal to {side_y} (" + shortest(static_cast<double>(plate_side_y())) +
                             ") on a square-plate base; use {side}, or rectangular-plate",
                         *side_z);
  const T sy = plate_side_y(), sz = plate_side_z();
  const double shorter = static_cast<double>(std::min(sy, sz));
  if (!(2 * a_x < std::min(sy, sz)))
    detail::out_of_range(spec("a_x"),
                         "< half the plate's shorter side (" + shortest(shorter / 2) + ") on a " +
                             to_string(base) + " base",
                         a_x);
  if (!(std::max(sy, sz) <= T(max_plate_aspect) * std::min(sy, sz))) {
    const bool y_long = sy > sz;
    detail::out_of_range(spec(y_long ? "side_y" : "side_z"),
                         "at most " + shortest(max_plate_aspect) + " times the other side (" +
                             shortest(max_plate_aspect * shorter) + ")",
                         y_long ? sy : sz);
  }
}

namespace detail {

/// ParameterError unless both beams are massless: the massless routes (model_system, mode
/// shapes, the frame reference) have no term for a density, and ignoring one would give a
/// silently wrong answer. Beams with mass: MassiveSolver (docs/equations.md §26).
template <class T>
void require_massless(const Parameters<T>& p) {
  if (p.massless_beams()) return;
  const bool x = !(p.rho_x == T(0));
  const ParameterSpec<T>& s = *find_parameter<T>(x ? "rho_x" : "rho_z");
  out_of_range(s, "0 on this route (beams with mass are solved by MassiveSolver only)",
               x ? p.rho_x : p.rho_z);
}

/// Copy of `p` in another scalar type, so that section and spring constants are formed at the
/// working precision rather than rounded to T first.
template <class W, class T>
Parameters<W> cast_parameters(const Parameters<T>& p) {
  Parameters<W> q;
  for (int i = 0; i < parameter_count; ++i) {
    const ParameterSpec<T>& from = parameter_row<T>(i);
    if (from.is_set(p)) parameter_row<W>(i).set(q, W(from.given(p)));
  }
  q.base = p.base;
  return q;
}

}  // namespace detail

#if defined(PERPGYRO_EXTERN_TEMPLATES)  // see solve/model_solver.hpp
extern template void Parameters<double>::validate() const;
extern template std::string ParameterSpec<double>::range() const;
#endif

}  // namespace perpgyro
