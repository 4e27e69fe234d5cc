// The perpendicular gyroscope's physical parameters, the paper's Table 1 as defaults,
// and their validation (MODEL.md §1).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace perpgyro {

/// How the X-beam's base is supported (MODEL.md §3).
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

/// Parses "clamped", "log-plate", "circular-plate", "square-plate" or "rectangular-plate";
/// empty on anything else.
inline std::optional<BaseKind> parse_base(std::string_view s) noexcept {
  if (s == "clamped") return BaseKind::clamped;
  if (s == "log-plate") return BaseKind::log_plate;
  if (s == "circular-plate") return BaseKind::circular_plate;
  if (s == "square-plate") return BaseKind::square_plate;
  if (s == "rectangular-plate") return BaseKind::rectangular_plate;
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

/// Thrown by `Parameters::validate`; `parameter()` is the member's name (e.g. "a_x").
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string parameter, const std::string& message)
      : std::invalid_argument(message), parameter_(std::move(parameter)) {}
  const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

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

/// All inputs of the model, SI units. Defaults: the paper's Table 1 with L = 0.5 m.
template <class T = double>
struct Parameters {
  // X-beam (vertical, base at x = -H, junction at x = 0)
  T H = 1;          ///< length [m]
  T a_x = T(0.02);  ///< radius [m]
  T E_x = 70e9;     ///< Young's modulus [Pa]
  T G_x = 26e9;     ///< shear modulus [Pa]
  // Z-beam (horizontal, junction at z = 0, spinner at z = L)
  T L = T(0.5);     ///< length [m]
  T a_z = T(0.02);  ///< radius [m]
  T E_z = 70e9;     ///< Young's modulus [Pa]
  T G_z = 26e9;     ///< shear modulus [Pa]
  // spinner at the Z-beam's tip, spin axis along z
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
  BaseKind base = BaseKind::clamped;

  /// Torsional inertia in the tip's twist condition (MODEL.md §4): I_z if set, else I1.
  T Iz() const { return I_z ? *I_z : I1; }

  Section<T> x_section() const { return circular_section(a_x, E_x, G_x); }
  Section<T> z_section() const { return circular_section(a_z, E_z, G_z); }

  /// Sides of the square or rectangular plate [m]: side_y / side_z if set, else 2R. A square
  /// plate has both sides equal to plate_side_y().
  T plate_side_y() const { return side_y ? *side_y : 2 * R; }
  T plate_side_z() const {
    return base == BaseKind::square_plate ? plate_side_y() : side_z ? *side_z : 2 * R;
  }

  /// Plate flexural rigidity D = E_p h^3 / (12 (1 - nu_p^2)) [Pa m^3].
  T plate_rigidity() const { return E_p * h * h * h / (12 * (1 - nu_p * nu_p)); }

  /// Rejects every non-physical value with a ParameterError naming it and its valid range.
  void validate() const {
    positive("H", "X-beam length [m]", H);
    positive("a_x", "X-beam radius [m]", a_x);
    positive("E_x", "X-beam Young's modulus [Pa]", E_x);
    positive("G_x", "X-beam shear modulus [Pa]", G_x);
    positive("L", "Z-beam length [m]", L);
    positive("a_z", "Z-beam radius [m]", a_z);
    positive("E_z", "Z-beam Young's modulus [Pa]", E_z);
    positive("G_z", "Z-beam shear modulus [Pa]", G_z);
    positive("m", "spinner mass [kg]", m);
    positive("I0", "spinner transverse inertia [kg m^2]", I0);
    positive("I1", "spinner axial inertia [kg m^2]", I1);
    if (I_z) positive("I_z", "spinner torsional inertia [kg m^2]", *I_z);
    if (!is_plate(base)) return;
    positive("R", "plate radius [m]", R);
    positive("h", "plate thickness [m]", h);
    positive("E_p", "plate Young's modulus [Pa]", E_p);
    if (!std::isfinite(static_cast<double>(nu_p)) || !(nu_p > -1 && nu_p < T(0.5)))
      fail("nu_p", "plate Poisson ratio", "in (-1, 0.5)", nu_p);
    if (side_y) positive("side_y", "plate side along y [m]", *side_y);
    if (side_z) positive("side_z", "plate side along z [m]", *side_z);
    if (!is_polygon_plate(base)) {
      if (!(a_x < R)) {
        std::ostringstream range;
        range << "below the plate radius R = " << static_cast<double>(R) << " on a plate base";
        fail("a_x", "X-beam radius [m]", range.str(), a_x);
      }
      return;
    }
    if (base == BaseKind::square_plate && side_z && !(*side_z == plate_side_y()))
      fail("side_z", "plate side along z [m]",
           "unset or equal to side_y on a square-plate base (use rectangular-plate)", *side_z);
    const T sy = plate_side_y(), sz = plate_side_z();
    if (!(2 * a_x < std::min(sy, sz))) {
      std::ostringstream range;
      range << "below half the plate's shorter side, " << static_cast<double>(std::min(sy, sz) / 2)
            << ", on a " << to_string(base) << " base";
      fail("a_x", "X-beam radius [m]", range.str(), a_x);
    }
    if (!(std::max(sy, sz) <= T(max_plate_aspect) * std::min(sy, sz))) {
      std::ostringstream range;
      range << "at most " << max_plate_aspect << " times the other side, "
            << static_cast<double>(T(max_plate_aspect) * std::min(sy, sz));
      const bool y_long = sy > sz;
      fail(y_long ? "side_y" : "side_z",
           y_long ? "plate side along y [m]" : "plate side along z [m]", range.str(),
           y_long ? sy : sz);
    }
  }

 private:
  static void positive(const char* name, const char* what, T value) {
    if (!std::isfinite(static_cast<double>(value)) || !(value > 0))
      fail(name, what, "finite and > 0", value);
  }
  [[noreturn]] static void fail(const char* name, const char* what, const std::string& range,
                                T value) {
    std::ostringstream s;
    s.precision(17);
    s << name << " (" << what << ") must be " << range << ", got " << static_cast<double>(value);
    throw ParameterError(name, s.str());
  }
};

namespace detail {

/// Copy of `p` in another scalar type, so that section and spring constants are formed at the
/// working precision rather than rounded to T first.
template <class W, class T>
Parameters<W> cast_parameters(const Parameters<T>& p) {
  Parameters<W> q;
  q.H = W(p.H);
  q.a_x = W(p.a_x);
  q.E_x = W(p.E_x);
  q.G_x = W(p.G_x);
  q.L = W(p.L);
  q.a_z = W(p.a_z);
  q.E_z = W(p.E_z);
  q.G_z = W(p.G_z);
  q.m = W(p.m);
  q.I0 = W(p.I0);
  q.I1 = W(p.I1);
  if (p.I_z) q.I_z = W(*p.I_z);
  q.R = W(p.R);
  q.h = W(p.h);
  q.E_p = W(p.E_p);
  q.nu_p = W(p.nu_p);
  if (p.side_y) q.side_y = W(*p.side_y);
  if (p.side_z) q.side_z = W(*p.side_z);
  q.base = p.base;
  return q;
}

}  // namespace detail

}  // namespace perpgyro
