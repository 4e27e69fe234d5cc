#include <iostream>
#include <perpgyro/version.hpp>
#include <stdexcept>

#include "commands.hpp"
#include "options.hpp"

namespace perpgyro::cli {

int run_params(const std::vector<std::string>& args) {
  const std::optional<Settings> s = parse(Command::params, args);
  if (!s) return exit_ok;  // --help
  std::cout << "# perpgyro " << version << ": effective parameters, SI units.\n"
            << "# Read back with: perpgyro sweep --config FILE\n"
            << to_ini(*s) << std::flush;
  if (!std::cout) throw std::runtime_error("writing stdout failed");
  return exit_ok;
}

}  // namespace perpgyro::cli
