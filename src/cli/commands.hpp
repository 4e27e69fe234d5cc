// The subcommands of the perpgyro tool. Each takes the arguments after its name and returns
// the process exit code; bad input throws UsageError before anything is written.
#pragma once

#include <string>
#include <vector>

namespace perpgyro::cli {

int run_sweep(const std::vector<std::string>& args);
int run_compare(const std::vector<std::string>& args);
int run_params(const std::vector<std::string>& args);
int run_critical(const std::vector<std::string>& args);
int run_asymptotes(const std::vector<std::string>& args);
int run_map(const std::vector<std::string>& args);
int run_modes(const std::vector<std::string>& args);
int run_plate(const std::vector<std::string>& args);

}  // namespace perpgyro::cli
