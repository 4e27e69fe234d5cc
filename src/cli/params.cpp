#include <sstream>
#include <perpgyro/model/base.hpp>
#include <perpgyro/version.hpp>
#include <stdexcept>

#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"

namespace perpgyro::cli {

namespace {

// The springs the base puts on the X-beam, as comment lines (the INI still reads back).
std::string springs_text(const Parameters<double>& p) {
  if (!is_plate(p.base)) return "";
  const BaseSprings<double> s = base_springs(p);
  const bool computed = is_polygon_plate(p.base);
  auto line = [&](const char* name, double k, double error, const char* unit) {
    std::string out = "#   " + std::string(name) + " = " + shortest(k) + " " + unit;
    if (computed) {
      std::ostringstream e;
      e.precision(2);
      e << error;
      out += " (estimated error " + e.str() + ")";
    }
    return out + "\n";
  };
  std::string out = std::string("\n# Base springs of the ") + to_string(p.base) + " base" +
                    (computed ? ", computed by the plate solver (Michell series, least squares)"
                              : ", closed form") +
                    ":\n";
  out += line("k_u", s.k_axial, s.error_axial, "N/m");
  out += line("k_tilt_y", s.k_tilt_y, s.error_tilt_y, "N m/rad");
  out += line("k_tilt_z", s.k_tilt_z, s.error_tilt_z, "N m/rad");
  if (computed) out += std::string("#   status: ") + to_string(s.status) + "\n";
  return out;
}

}  // namespace

int run_params(const Settings& s) {
  OutputFile out("", "stdout");  // a full disk or a closed pipe as for every other command
  out.write("# perpgyro " + std::string(version) +
            ": effective parameters, SI units (angles in degrees).\n"
            "# Read back with: perpgyro sweep --config FILE\n" +
            to_ini(s) + springs_text(s.params));
  out.commit();
  return exit_ok;
}

}  // namespace perpgyro::cli
