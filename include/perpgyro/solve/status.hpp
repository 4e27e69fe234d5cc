// How the library reports: outcome codes for every numerical result, and ParameterError for
// every caller mistake.
#pragma once

#include <array>
#include <charconv>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace perpgyro {
namespace detail {

/// The shortest text that reads back to exactly x, as in every output of the project.
inline std::string shortest(double x) {
  std::array<char, 32> buf;  // the longest shortest form of a double has 24 characters
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), ec == std::errc() ? end : buf.data());
}

}  // namespace detail

/// Thrown on every caller mistake (a parameter, an option or an argument out of its range);
/// `parameter()` names it (a Parameters member such as "a_x", or the argument's name).
class ParameterError : public std::invalid_argument {
 public:
  ParameterError(std::string parameter, const std::string& message)
      : std::invalid_argument(message), parameter_(std::move(parameter)) {}

  /// A value outside its valid range: "<name> (<described>) must be <range>, got <value>",
  /// where `range` may name other parameters as {member}.
  ParameterError(std::string parameter, std::string described, std::string range, double value)
      : std::invalid_argument(render(parameter, described, range, value, same)),
        parameter_(std::move(parameter)),
        described_(std::move(described)),
        range_(std::move(range)),
        value_(value) {}

  const std::string& parameter() const noexcept { return parameter_; }

  /// The message with every parameter named by `rename(member)` (a command line's option
  /// names, say); what() names the members themselves.
  template <class Rename>
  std::string message(Rename&& rename) const {
    return range_.empty() ? std::string(what())
                          : render(parameter_, described_, range_, value_, rename);
  }

 private:
  static std::string same(const std::string& member) { return member; }

  template <class Rename>
  static std::string render(const std::string& parameter, const std::string& described,
                            const std::string& range, double value, Rename&& rename) {
    std::string r;
    for (std::size_t i = 0; i < range.size(); ++i) {
      const std::size_t close = range[i] == '{' ? range.find('}', i) : std::string::npos;
      if (close == std::string::npos) {
        r += range[i];
        continue;
      }
      r += rename(range.substr(i + 1, close - i - 1));
      i = close;
    }
    return rename(parameter) + " (" + described + ") must be " + r + ", got " +
           detail::shortest(value);
  }

  std::string parameter_, described_, range_;
  double value_ = 0;
};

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
