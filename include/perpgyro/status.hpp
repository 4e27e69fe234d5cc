// Outcome codes for every numerical result the library returns.
#pragma once

namespace perpgyro {

/// Outcome of one root, one Ω point or one solve. Only caller mistakes throw;
/// numerical trouble is reported through these codes.
enum class Status {
  ok,              ///< converged to the requested accuracy
  multiple,        ///< a root of multiplicity > 1 (inertia count jumps by more than one)
  ill_conditioned, ///< converged, but rounding limits the accuracy below the request (to 1e-6)
  not_converged,   ///< iteration limit reached; the value is the best bracket midpoint
  failed           ///< no usable result (non-finite or badly rounded data, internal error)
};

/// Stable lower-case name, used in CSV status columns.
constexpr const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::multiple: return "multiple";
    case Status::ill_conditioned: return "ill_conditioned";
    case Status::not_converged: return "not_converged";
    case Status::failed: return "failed";
  }
  return "failed";
}

/// True when a value carrying this status can be used as an eigenfrequency.
constexpr bool usable(Status s) noexcept {
  return s == Status::ok || s == Status::multiple || s == Status::ill_conditioned;
}

/// The worse of two statuses (the order of the enumerators is the order of severity).
constexpr Status worst(Status a, Status b) noexcept { return a > b ? a : b; }

}  // namespace perpgyro
