// `perpgyro --man` and `perpgyro --bash-completion`: the man page perpgyro(1) and the bash
// completion script, generated from the command table and each command's options, as --help is.
#include <boost/program_options/options_description.hpp>
#include <optional>
#include <perpgyro/version.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"

namespace perpgyro::cli {

namespace {

namespace po = boost::program_options;

// Text for roff: backslashes escaped, hyphens as \- (so that options copy as ASCII), and no
// line starting with a control character.
std::string roff(const std::string& text) {
  std::string out;
  bool line_start = true;
  for (const char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    if (c == '\\')
      out += "\\e";
    else if (c == '-')
      out += "\\-";
    else if (c == '|')
      out += "|\\:";  // a break point: lists such as a|b|c|... are one word otherwise
    else
      out += c;
    line_start = c == '\n';
  }
  return out;
}

// A paragraph of the help text as one roff line each (the man reader fills them).
std::string paragraphs(const std::string& text) {
  std::string out, line;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.empty()) {
      if (!line.empty()) out += roff(line) + "\n.PP\n";
      line.clear();
      continue;
    }
    line += (line.empty() ? "" : " ") + l;
  }
  if (!line.empty()) out += roff(line) + "\n";
  return out;
}

po::options_description options_of(const CommandSpec& c) {
  std::optional<po::options_description> own;
  if (c.options) own.emplace(c.options());
  return command_options(c.id, own ? &*own : nullptr);
}

// "--name" and "-x" for an option; its value's name, if it takes one.
struct Names {
  std::string long_name, short_name, value, default_value;
};
Names names_of(const po::option_description& o) {
  Names n;
  n.long_name = "--" + o.long_name();
  const std::string shown = o.format_name();  // "-o [ --output ]" or "--output"
  if (shown.size() > 1 && shown[0] == '-' && shown[1] != '-') n.short_name = shown.substr(0, 2);
  const std::string p = o.format_parameter();  // "FILE (=wide)", "" for a switch
  n.value = p.substr(0, p.find(' '));
  const std::size_t d = p.find(" (=");
  if (d != std::string::npos && p.back() == ')') n.default_value = p.substr(d + 3, p.size() - d - 4);
  return n;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace

std::string man_page() {
  std::string out = ".TH PERPGYRO 1 \"\" \"perpgyro " + std::string(version) +
                    "\" \"User Commands\"\n"
                    ".SH NAME\nperpgyro \\- eigenfrequency branches of the perpendicular "
                    "gyroscope\n"
                    ".SH SYNOPSIS\n.B perpgyro\n.I command\n[\\fIoptions\\fR]\n.br\n"
                    ".B perpgyro\n\\fB\\-\\-help\\fR | \\fBhelp\\fR [\\fIcommand\\fR] | "
                    "\\fB\\-\\-version\\fR | \\fB\\-\\-man\\fR | \\fB\\-\\-bash\\-completion\\fR\n"
                    ".SH DESCRIPTION\n" +
                    paragraphs("Computes the eigenfrequency branches omega(Omega) of the "
                               "perpendicular gyroscope, a vertical beam (the X-beam), a "
                               "horizontal beam (the Z-beam) and a spinner at its tip, on a "
                               "clamped base or a flexural plate, as functions of the spin rate "
                               "(gyricity) Omega: Madine & Colquitt, Phil. Trans. R. Soc. A 382 "
                               "(2024) 20230358. Defaults are the paper's Table 1 with "
                               "L = 0.5 m; SI units throughout.") +
                    ".SH COMMANDS\n";
  for (const CommandSpec& c : commands()) {
    const std::string intro = help_intro(c.id);
    const std::size_t usage_end = intro.find('\n');
    std::string summary = c.summary;
    for (char& ch : summary)
      if (ch == '\n') ch = ' ';
    out += ".SS " + roff(c.name) + "\n" + roff(summary) + "\n.PP\n.B " +
           roff(intro.substr(std::string("Usage: ").size(), usage_end - 7)) + "\n.PP\n" +
           paragraphs(intro.substr(usage_end + 1));
    const po::options_description all = options_of(c);  // alive while its options are read
    for (const auto& o : all.options()) {
      const Names n = names_of(*o);
      out += ".TP\n\\fB" + roff(n.long_name) + "\\fR";
      if (!n.short_name.empty()) out += ", \\fB" + roff(n.short_name) + "\\fR";
      if (!n.value.empty()) out += " \\fI" + roff(n.value) + "\\fR";
      out += "\n" + roff(o->description()) +
             (n.default_value.empty() ? "" : roff(" (default: " + n.default_value + ")")) + "\n";
    }
    const std::string exits = exit_status_text(c.id);
    if (!exits.empty()) out += ".PP\n" + roff(exits) + "\n";
  }
  out += ".SH EXIT STATUS\n"
         ".TP\n0\ndone\n.TP\n1\nwriting an output failed (the old file is kept)\n"
         ".TP\n2\nbad input: a one-line message names the option and its valid range; nothing "
         "is written\n"
         ".TP\n3\nthe command ran, but some values are not usable (see the status column and "
         "stderr)\n"
         ".SH FILES\nAn output (\\fB\\-o\\fR, \\fB\\-\\-plot\\fR, \\fB\\-\\-meta\\fR, "
         "\\fB\\-\\-crossings\\fR) is written to a hidden temporary file beside it and renamed "
         "into place when complete.\n"
         ".SH SEE ALSO\nThe project's README.md and docs/model.md.\n";
  return out;
}

std::string bash_completion() {
  std::vector<std::string> command_names;
  for (const CommandSpec& c : commands()) command_names.push_back(c.name);
  std::string out =
      "# bash completion for perpgyro " + std::string(version) +
      " (generated by perpgyro --bash-completion)\n"
      "_perpgyro() {\n"
      "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]} opts\n"
      "  if (( COMP_CWORD == 1 )); then\n"
      "    COMPREPLY=($(compgen -W \"" + join(command_names) +
      " help --help --version --man --bash-completion\" -- \"$cur\"))\n"
      "    return\n"
      "  fi\n"
      "  case $prev in\n"
      "    --base) opts=\"" + join(base_names()) + "\" ;;\n"
      "    --model) opts=\"" + join(model_names()) + "\" ;;\n"
      "    --format) opts=\"" + join(format_names()) + "\" ;;\n"
      "    --units) opts=\"" + join(units_names()) + "\" ;;\n"
      "    --bases) opts=\"" + join(base_names()) + "\" ;;\n"
      "    -o|--output|--plot|--config|--crossings|--meta)\n"
      "      COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n"
      "  esac\n"
      "  if [[ -n $opts ]]; then COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\")); return; fi\n"
      "  case ${COMP_WORDS[1]} in\n"
      "    help) (( COMP_CWORD == 2 )) && opts=\"" + join(command_names) + "\" ;;\n";
  for (const CommandSpec& c : commands()) {
    std::set<std::string> seen;
    std::vector<std::string> words;
    const po::options_description all = options_of(c);
    for (const auto& o : all.options()) {
      const Names n = names_of(*o);
      if (seen.insert(n.long_name).second) words.push_back(n.long_name);
      if (!n.short_name.empty() && seen.insert(n.short_name).second) words.push_back(n.short_name);
    }
    out += "    " + std::string(c.name) + ") opts=\"" + join(words) + "\" ;;\n";
  }
  out += "  esac\n"
         "  COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "}\n"
         "complete -o default -F _perpgyro perpgyro\n";
  return out;
}

}  // namespace perpgyro::cli
