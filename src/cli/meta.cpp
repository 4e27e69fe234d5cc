// --meta FILE.json: what produced a command's data, beside its CSV.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <perpgyro/model/base.hpp>
#include <perpgyro/version.hpp>
#include <string>

#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"

namespace perpgyro::cli {

namespace {

// A JSON string: quotes, backslashes and control characters escaped (UTF-8 passes through).
std::string quoted_json(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      (out += '\\') += c;
    } else if (u < 0x20 || u == 0x7f) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", u);
      out += b;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// A number as the CSV writes it; JSON has no infinity or NaN, so those are null.
std::string number_json(double x) { return std::isfinite(x) ? shortest(x) : "null"; }

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

bool has_grid(Command c) {
  return c == Command::sweep || c == Command::compare || c == Command::map;
}

// The springs on the X-beam's base, with the plate solver's error estimates (docs/model.md).
std::string springs_json(const Parameters<double>& p) {
  if (!is_plate(p.base)) return "null";
  const BaseSprings<double> s = base_springs(p);
  const bool computed = is_polygon_plate(p.base);
  auto error = [&](double e) { return computed ? number_json(e) : std::string("null"); };
  return "{\"source\": " +
         quoted_json(computed ? "plate solver (Michell series, least squares)" : "closed form") +
         ", \"k_u\": " + number_json(s.k_axial) + ", \"k_tilt_y\": " + number_json(s.k_tilt_y) +
         ", \"k_tilt_z\": " + number_json(s.k_tilt_z) +
         ", \"units\": {\"k_u\": \"N/m\", \"k_tilt_y\": \"N m/rad\", \"k_tilt_z\": \"N m/rad\"}" +
         ", \"error_k_u\": " + error(s.error_axial) + ", \"error_k_tilt_y\": " +
         error(s.error_tilt_y) + ", \"error_k_tilt_z\": " + error(s.error_tilt_z) +
         ", \"status\": " + quoted_json(to_string(s.status)) + "}";
}

}  // namespace

std::string meta_json(const Settings& s, Command command, int exit_code) {
  std::string out = "{\n  \"perpgyro\": " + quoted_json(version) + ",\n  \"command_line\": [";
  for (std::size_t i = 0; i < s.command_line.size(); ++i)
    out += (i ? ", " : "") + quoted_json(s.command_line[i]);
  out += "],\n  \"date\": " + quoted_json(utc_now());
  out += ",\n  \"model\": " + (s.model ? quoted_json(to_string(*s.model)) : std::string("null"));
  out += ",\n  \"base\": " + quoted_json(to_string(s.params.base));
  out += ",\n  \"units\": " + quoted_json(units_label(s.units));
  if (has_grid(command))
    out += ",\n  \"grid\": {\"omin\": " + number_json(s.grid.omin) + ", \"omax\": " +
           number_json(s.grid.omax) + ", \"step\": " + number_json(s.grid.step) +
           ", \"points\": " + std::to_string(s.grid.size()) + ", \"unit\": \"rad/s\"}";
  else
    out += ",\n  \"grid\": null";
  // every parameter's effective value, by its option name, as `params` prints them; the
  // optional ones left unset say what they follow
  std::string values, units, unset;
  for (const ParamOption& o : param_options()) {
    const std::string key = quoted_json(o.option);
    values += (values.empty() ? "" : ", ") + key + ": " + number_json(o.value(s.params));
    units += (units.empty() ? "" : ", ") + key + ": " + quoted_json(o.unit);
    if (!o.is_set(s.params)) unset += (unset.empty() ? "" : ", ") + key + ": " + quoted_json(o.unset);
  }
  out += ",\n  \"parameters\": {" + values + "}";
  out += ",\n  \"parameter_units\": {" + units + "}";
  out += ",\n  \"unset\": {" + unset + "}";
  out += ",\n  \"springs\": " + springs_json(s.params);
  // "-": the table went to stdout; null: there was none (plate without -o)
  const bool no_table = s.output.empty() && command == Command::plate;
  out += ",\n  \"outputs\": {\"output\": " +
         (no_table ? std::string("null") : quoted_json(s.output.empty() ? "-" : s.output)) +
         ", \"plot\": " + (s.plot.empty() ? std::string("null") : quoted_json(s.plot)) + "}";
  out += ",\n  \"exit_status\": " + std::to_string(exit_code) + "\n}\n";
  return out;
}

}  // namespace perpgyro::cli
