// Fuzz target: argument vectors and config files through the CLI's parse layer (options.cpp).
// Input layout: the arguments separated by NUL bytes; a segment that starts with byte 0x01
// ends the arguments, and everything after that byte is a config file, passed as
// "--config FILE". The first byte picks the command (sweep, compare, params).
// Checked: parse() either returns valid Settings or throws UsageError (anything else escaping
// is a crash); returned Settings pass the library's validation; to_ini() of them, read back
// through --config, gives the same parameters and grid, bit for bit.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "options.hpp"

namespace {

using perpgyro::cli::Command;
using perpgyro::cli::Settings;
using perpgyro::cli::UsageError;

// One scratch file per process for the config file (the parse layer reads files by name).
const std::string& scratch_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir && *dir ? dir : "/tmp") + "/perpgyro_fuzz_cli_" +
                    std::to_string(::getpid()) + ".ini";
    return p;
  }();
  return path;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "fuzz_cli: %s\n", what);
  std::abort();
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void check_round_trip(Command command, const Settings& s) {
  s.params.validate();  // a returned Settings must be safe to run: throws (a crash) if not
  s.grid.validate();
  if (command == Command::compare) return;  // compare has no --model; a params run covers it
  write_file(scratch_path(), perpgyro::cli::to_ini(s));
  std::optional<Settings> back;
  try {
    back = perpgyro::cli::parse(Command::params, {"--config", scratch_path()});
  } catch (const UsageError& e) {
    std::fprintf(stderr, "to_ini output rejected: %s\n", e.what());
    fail("to_ini does not read back");
  }
  if (!back) fail("to_ini read back as --help");
  const auto& p = s.params;
  const auto& q = back->params;
  for (const auto& o : perpgyro::cli::param_options())
    if (o.field && !same(p.*o.field, q.*o.field)) fail("a parameter changed in the round trip");
  if (p.I_z.has_value() != q.I_z.has_value() || (p.I_z && !same(*p.I_z, *q.I_z)))
    fail("I_z changed in the round trip");
  if (p.base != q.base || back->model != s.model) fail("base or model changed in the round trip");
  if (!same(s.grid.omin, back->grid.omin) || !same(s.grid.omax, back->grid.omax) ||
      !same(s.grid.step, back->grid.step))
    fail("the grid changed in the round trip");
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // --help prints the option table; keep the fuzzer's terminal readable.
  if (!std::freopen("/dev/null", "w", stdout)) return 0;
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > 4096) return 0;
  const Command command = data[0] % 3 == 0   ? Command::sweep
                          : data[0] % 3 == 1 ? Command::compare
                                             : Command::params;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::vector<std::string> args;
  std::size_t at = 0;
  bool with_config = false;
  std::string config;
  while (at <= text.size()) {
    if (at < text.size() && text[at] == '\x01') {
      with_config = true;
      config = text.substr(at + 1);
      break;
    }
    const std::size_t end = std::min(text.find('\0', at), text.size());
    args.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  if (args.size() == 1 && args[0].empty()) args.clear();
  if (with_config) {
    write_file(scratch_path(), config);
    args.push_back("--config");
    args.push_back(scratch_path());
  }
  try {
    const std::optional<Settings> s = perpgyro::cli::parse(command, args);
    if (s) check_round_trip(command, *s);
  } catch (const UsageError& e) {
    if (std::strchr(e.what(), '\n')) fail("a usage error of more than one line");
  }
  // The suggestion helper runs on every unknown name; give it arbitrary words too.
  if (!args.empty()) (void)perpgyro::cli::closest(args.front(), {"sweep", "compare", "params"});
  return 0;
}
