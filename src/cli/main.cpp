// perpgyro: command-line front end of the perpgyro library. Parsing, validation and output
// only; all the physics is in the library.
#include <exception>
#include <iostream>
#include <perpgyro/version.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "output.hpp"

namespace {

constexpr const char* usage =
    "Usage: perpgyro <command> [options]\n"
    "Eigenfrequency branches omega(Omega) of the perpendicular gyroscope\n"
    "(Madine & Colquitt, Phil. Trans. R. Soc. A 382 (2024) 20230358).\n"
    "\n"
    "Commands:\n"
    "  sweep    sweep the gyricity Omega; CSV to stdout or -o FILE, SVG with --plot FILE\n"
    "           (--model perpendicular | ex-ctbc | parallel)\n"
    "  compare  sweep the perpendicular and the parallel gyroscope on the same base and grid\n"
    "           into one CSV (and one SVG with --plot FILE)\n"
    "  map      the branches over Omega x one parameter (--vary NAME --from --to --count);\n"
    "           long CSV, colour map or contour SVG with --plot FILE\n"
    "  params   print the effective parameters as an INI file (for --config)\n"
    "  critical    the exact crossings of every branch with the lines omega = k Omega\n"
    "              (--orders 1,3); CSV order,branch,Omega,omega,status\n"
    "  asymptotes  the high-spin asymptotes of every branch, as CSV\n"
    "  modes    mode shapes and whirl at one Omega; CSV, SVG of each mode with --plot FILE\n"
    "  plate    the plate's deflection under one mode (plate bases); SVG colour maps over\n"
    "           a period with --plot FILE, the field on a polar grid with -o FILE\n"
    "\n"
    "Options:\n"
    "  -h [ --help ]   show this help; 'perpgyro <command> --help' lists a command's options\n"
    "  --version       print the version\n";

int run(const std::vector<std::string>& argv) {
  using namespace perpgyro::cli;
  if (argv.empty()) throw UsageError("no command given; try 'perpgyro --help'");
  const std::string& first = argv.front();
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (first == "--help" || first == "-h" || first == "help") {
    std::cout << usage;
    return exit_ok;
  }
  if (first == "--version") {
    std::cout << "perpgyro " << perpgyro::version << "\n";
    return exit_ok;
  }
  if (first == "sweep") return run_sweep(rest);
  if (first == "compare") return run_compare(rest);
  if (first == "params") return run_params(rest);
  if (first == "critical") return run_critical(rest);
  if (first == "asymptotes") return run_asymptotes(rest);
  if (first == "map") return run_map(rest);
  if (first == "modes") return run_modes(rest);
  if (first == "plate") return run_plate(rest);
  if (first.rfind('-', 0) == 0)
    throw UsageError("expected a command (sweep, compare, map, critical, asymptotes or params) "
                     "before option '" + first + "'");
  throw UsageError("unknown command '" + first + "'" +
                   suggestion(first, {"sweep", "compare", "map", "critical", "asymptotes",
                                      "modes", "plate", "params"}) +
                   " (commands: sweep, compare, map, critical, asymptotes, modes, plate, params)");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace perpgyro::cli;
  install_cleanup_handlers();
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_io_error;
  }
}
