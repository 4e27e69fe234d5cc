// perpgyro: command-line front end of the perpgyro library. Parsing, validation and output
// only; all the physics is in the library. The commands are in commands.cpp.
#include <cerrno>
#include <cstring>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "output.hpp"

int main(int argc, char** argv) {
  using namespace perpgyro::cli;
  install_cleanup_handlers();
  try {
    const int code = run_command_line(std::vector<std::string>(argv + 1, argv + argc));
    // help and version text go through std::cout
    if (!(std::cout << std::flush)) {
      if (errno == EPIPE) return exit_io_error;  // SIGPIPE ignored: quietly, as PipeClosed
      throw std::runtime_error(std::string("writing stdout failed: ") + std::strerror(errno));
    }
    return code;
  } catch (const PipeClosed&) {
    return exit_io_error;  // the reader has what it wanted: no message
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_io_error;
  }
}
