// perpgyro: command-line front end of the perpgyro library. Parsing, validation and output
// only; all the physics is in the library. The commands are in commands.cpp.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "output.hpp"

int main(int argc, char** argv) {
  using namespace perpgyro::cli;
  install_cleanup_handlers();
  try {
    return run_command_line(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_io_error;
  }
}
