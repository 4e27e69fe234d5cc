#include "refine.hpp"

#include <boost/program_options.hpp>
#include <limits>

#include "csv.hpp"

namespace perpgyro::cli {

namespace po = boost::program_options;

const po::options_description& refine_options() {
  static const po::options_description d = [] {
    po::options_description o = option_group("Avoided crossings (command line only)");
    o.add_options()(
        "refine", po::bool_switch(),
        "after the sweep, locate every local minimum of each gap omega_{k+1} - omega_k "
        "to 1e-9 rad/s in Omega and write them to stderr as CSV (branch pair, Omega, gap, "
        "kind: avoided | crossing | at_end | not_located). The located points are extra "
        "solves: the main CSV keeps the grid's rows only")(
        "crossings", po::value<std::string>()->value_name("FILE"),
        "write that report to FILE (atomically) instead of stderr; implies --refine");
    return o;
  }();
  return d;
}

std::string crossings_header(Units units) {
  std::string h = "lower_branch,upper_branch";
  for (const char* c : {"Omega", "Omega_error", "gap", "omega_lower", "omega_upper"})
    (h += ',') += std::string(c) + units_suffix(units);
  return h + ",kind,status\n";
}

void append_crossing(std::string& out, const GapMinimum<double>& m, Units units) {
  out += std::to_string(m.lower) + ',' + std::to_string(m.lower + 1) + ',';
  const double nan = std::numeric_limits<double>::quiet_NaN();  // from roots not usable
  const bool ok = usable(m.status);
  for (double x : {m.gyricity, m.gyricity_error, ok ? m.gap : nan, ok ? m.omega_lower : nan,
                   ok ? m.omega_upper : nan}) {
    append_number(out, in_units(x, units));
    out += ',';
  }
  ((out += to_string(m.kind)) += ',') += to_string(m.status);
  out += '\n';
}

}  // namespace perpgyro::cli
