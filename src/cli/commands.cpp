#include "commands.hpp"

#include <algorithm>
#include <iostream>
#include <optional>
#include <perpgyro/version.hpp>

#include "output.hpp"

namespace perpgyro::cli {

namespace po = boost::program_options;

const std::vector<CommandSpec>& commands() {
  static const std::vector<CommandSpec> table = {
      {"sweep", Command::sweep,
       "sweep the gyricity Omega; CSV to stdout or -o FILE, SVG with --plot FILE\n"
       "(--model perpendicular | ex-ctbc | parallel)",
       9, sweep_options, run_sweep},
      {"compare", Command::compare,
       "sweep the perpendicular and the parallel gyroscope on the same base and grid\n"
       "into one CSV (and one SVG with --plot FILE)",
       9, compare_options, run_compare},
      {"map", Command::map,
       "the branches over Omega x one parameter (--vary NAME --from --to --count);\n"
       "long CSV, colour map or contour SVG with --plot FILE",
       9, map_options, run_map},
      {"params", Command::params, "print the effective parameters as an INI file (for --config)",
       9, nullptr, run_params},
      // critical and asymptotes align as a pair
      {"critical", Command::critical,
       "the exact crossings of every branch with the lines omega = k Omega\n"
       "(--orders 1,3); CSV order,branch,Omega,omega,status",
       12, critical_options, run_critical},
      {"asymptotes", Command::asymptotes, "the high-spin asymptotes of every branch, as CSV", 12,
       asymptotes_options, run_asymptotes},
      {"modes", Command::modes,
       "mode shapes and whirl at one Omega; CSV, SVG of each mode with --plot FILE", 9,
       modes_options, run_modes},
      {"plate", Command::plate,
       "the plate's deflection under one mode (plate bases); SVG colour maps over\n"
       "a period with --plot FILE, the field on a polar grid with -o FILE",
       9, plate_options, run_plate},
      {"plot", Command::plot,
       "overlay the branches of CSV files from sweep or compare in one plot\n"
       "(perpgyro plot a.csv b.csv --plot ab.svg)",
       9, plot_options, run_plot},
  };
  return table;
}

std::string provenance(const Settings& s, const std::string& command) {
  return "perpgyro " + std::string(version) + " " + command + ", parameters:\n" + to_ini(s);
}

namespace {

// Filled to the terminal's width (help_width()); a summary's line breaks are spaces.
std::string usage() {
  const unsigned width = help_width();
  std::string out = "Usage: perpgyro <command> [options]\n" +
                    fill("Eigenfrequency branches omega(Omega) of the perpendicular gyroscope "
                         "(Madine & Colquitt, Phil. Trans. R. Soc. A 382 (2024) 20230358).",
                         width) +
                    "\nCommands:\n";
  for (const CommandSpec& c : commands())
    out += two_columns("  " + std::string(c.name), 2 + static_cast<std::size_t>(c.name_width),
                       c.summary, width);
  return out + "\nOptions:\n" +
         two_columns("  -h [ --help ]", 18,
                     "show this help; 'perpgyro <command> --help' lists a command's options",
                     width) +
         two_columns("  --version", 18, "print the version", width) +
         two_columns("  --man", 18, "print the man page perpgyro(1) (roff)", width) +
         two_columns("  --bash-completion", 18,
                     "print the bash completion script (source it, or install it)", width);
}

// The command names, separated by ", " and the last one by `last`.
std::string name_list(const char* last) {
  std::string out;
  const auto& all = commands();
  for (std::size_t i = 0; i < all.size(); ++i)
    out += (i == 0 ? "" : i + 1 == all.size() ? last : ", ") + std::string(all[i].name);
  return out;
}

const CommandSpec& find_command(const std::string& word) {
  const auto& all = commands();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const CommandSpec& c) { return word == c.name; });
  if (it != all.end()) return *it;
  if (word.rfind('-', 0) == 0)
    throw UsageError("expected a command (" + name_list(" or ") + ") before option '" + word +
                     "'");
  std::vector<std::string> names(all.size());
  std::transform(all.begin(), all.end(), names.begin(),
                 [](const CommandSpec& c) { return std::string(c.name); });
  throw UsageError("unknown command '" + word + "'" + suggestion(word, names) + " (commands: " +
                   name_list(", ") + ")");
}

// The command's own options, built once per call of run() or help().
class OwnOptions {
 public:
  explicit OwnOptions(const CommandSpec& c) {
    if (c.options) options_.emplace(c.options());
  }
  const po::options_description* get() const { return options_ ? &*options_ : nullptr; }

 private:
  std::optional<po::options_description> options_;
};

int run(const CommandSpec& c, const std::vector<std::string>& args) {
  const OwnOptions own(c);
  std::optional<Settings> s = parse(c.id, args, own.get());
  if (!s) return exit_ok;  // --help: parse() printed the command's help
  if (s->meta.empty()) return c.run(*s);
  // --meta: opened with the other outputs' checks, before anything is computed, and committed
  // after the command has committed its data (a failed run leaves no meta file)
  s->command_line = {"perpgyro", c.name};
  s->command_line.insert(s->command_line.end(), args.begin(), args.end());
  const bool table = !(c.id == Command::plate && s->output.empty());
  if (table) check_distinct(s->meta, "--meta", s->output.empty() ? "-" : s->output, "--output");
  check_distinct(s->meta, "--meta", s->plot, "--plot");
  if (s->values.count("crossings"))
    check_distinct(s->meta, "--meta", s->values["crossings"].as<std::string>(), "--crossings");
  OutputFile meta(s->meta, "--meta");
  const int code = c.run(*s);
  meta.write(meta_json(*s, c.id, code));
  meta.commit();
  return code;
}

// `perpgyro help [COMMAND]`: the top-level help, or the command's, as COMMAND --help prints it.
int help(const std::vector<std::string>& args) {
  if (args.empty() || args.front() == "--help" || args.front() == "-h") {
    std::cout << usage();
    return exit_ok;
  }
  const CommandSpec& c = find_command(args.front());
  if (args.size() > 1)
    throw UsageError("unexpected argument '" + args[1] + "' after 'perpgyro help " +
                     args.front() + "'");
  const OwnOptions own(c);
  std::cout << help_text(c.id, own.get());
  return exit_ok;
}

}  // namespace

int run_command_line(const std::vector<std::string>& argv) {
  if (argv.empty()) throw UsageError("no command given; try 'perpgyro --help'");
  const std::string& first = argv.front();
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (first == "--help" || first == "-h") {
    std::cout << usage();
    return exit_ok;
  }
  if (first == "help") return help(rest);
  if (first == "--version") {
    std::cout << "perpgyro " << perpgyro::version << "\n";
    return exit_ok;
  }
  if (first == "--man" || first == "--bash-completion") {
    if (!rest.empty())
      throw UsageError("unexpected argument '" + rest.front() + "' after '" + first + "'");
    std::cout << (first == "--man" ? man_page() : bash_completion());
    return exit_ok;
  }
  return run(find_command(first), rest);
}

}  // namespace perpgyro::cli
