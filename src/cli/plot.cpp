// `perpgyro plot A.csv [B.csv ...] --plot OUT`: the branches of CSV files written by sweep or
// compare, overlaid in one Campbell diagram (one colour and line style per file and model).
#include <algorithm>
#include <boost/program_options.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <perpgyro/version.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "csv.hpp"
#include "options.hpp"
#include "output.hpp"
#include "svg.hpp"

namespace perpgyro::cli {

namespace {

namespace po = boost::program_options;

// One CSV of sweep or compare: per Ω point the roots of every model in it, as written.
struct Table {
  std::string path;
  Units units = Units::rad_s;
  std::vector<std::string> models;  // "" for a single-model table
  std::vector<int> branches;        // per model
  std::vector<double> gyricity;     // as written, in `units` (run_plot turns both to rad/s)
  std::vector<double> omega;        // per point, every model's branches in turn; NaN: unusable
  int columns() const {
    int n = 0;
    for (int b : branches) n += b;
    return n;
  }
};

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void bad(std::size_t line, const std::string& why) const {
    throw UsageError("plot: " + path_ + (line ? " line " + std::to_string(line) : "") + ": " + why);
  }

  double number(const std::string& text, std::size_t line) const {
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    double x = 0;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
    if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(x))
      bad(line, "'" + text + "' is not a number");
    return x;
  }

  Table read() const {
    const std::string text = read_text_file(path_, "plot");
    std::vector<std::vector<std::string>> rows;
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      rows.push_back(split_list(text.substr(start, end - start)));
      start = end + 1;
    }
    if (rows.empty()) bad(0, "empty, not a CSV of sweep or compare");
    const std::vector<std::string>& head = rows.front();
    Table t;
    t.path = path_;
    const std::string& first = head.front();
    if (first == "Omega_hz")
      t.units = Units::hz;
    else if (first == "Omega_rpm")
      t.units = Units::rpm;
    else if (first != "Omega")
      bad(1, "its first column is '" + first + "', not Omega: not a CSV of sweep or compare "
                                               "(map's tables are drawn by map --plot)");
    const std::string unit = units_suffix(t.units);
    for (std::size_t r = 1; r < rows.size(); ++r)
      if (rows[r].size() != head.size())
        bad(r + 1, std::to_string(rows[r].size()) + " fields, the header has " +
                       std::to_string(head.size()));
    int branch_col = -1, model_col = -1, omega_col = -1;
    for (std::size_t j = 0; j < head.size(); ++j) {
      if (head[j] == "branch") branch_col = static_cast<int>(j);
      if (head[j] == "model") model_col = static_cast<int>(j);
      if (head[j] == "omega" + unit) omega_col = static_cast<int>(j);
    }
    if (branch_col >= 0) {
      if (omega_col < 0) bad(1, "a long table without an omega" + unit + " column");
      read_long(rows, t, branch_col, model_col, omega_col);
    } else {
      read_wide(rows, t, unit);
    }
    if (t.gyricity.empty()) bad(0, "no rows");
    return t;
  }

 private:
  // Omega,[model,]branch,omega,status,...: a point's rows are consecutive, each model's
  // branches 1..N in turn; a point starts at the first model's branch 1
  void read_long(const std::vector<std::vector<std::string>>& rows, Table& t, int branch_col,
                 int model_col, int omega_col) const {
    std::vector<std::vector<double>> point;  // [model][branch - 1]
    auto finish = [&](std::size_t line) {
      if (t.gyricity.size() == 1) {
        for (const auto& m : point) t.branches.push_back(static_cast<int>(m.size()));
      } else {
        for (std::size_t m = 0; m < point.size(); ++m)
          if (static_cast<int>(point[m].size()) != t.branches[m])
            bad(line, "Omega = " + shortest(t.gyricity.back()) +
                          " has another branch count than the first Omega");
      }
      for (const auto& m : point)
        for (double w : m) t.omega.push_back(w);
    };
    for (std::size_t r = 1; r < rows.size(); ++r) {
      const std::vector<std::string>& row = rows[r];
      const std::size_t line = r + 1;
      const double g = number(row[0], line);
      const std::string model = model_col >= 0 ? row[static_cast<std::size_t>(model_col)] : "";
      const double k = number(row[static_cast<std::size_t>(branch_col)], line);
      if (k == 1 && (t.models.empty() || model == t.models.front())) {
        if (!t.gyricity.empty()) finish(line - 1);
        t.gyricity.push_back(g);
        point.assign(t.models.size(), {});
      } else if (t.gyricity.empty()) {
        bad(line, "the first row is not branch 1");
      } else if (g != t.gyricity.back()) {
        bad(line, "Omega changes within a point's rows");
      }
      std::size_t m = 0;
      while (m < t.models.size() && t.models[m] != model) ++m;
      if (m == t.models.size()) {
        if (t.gyricity.size() > 1) bad(line, "model '" + model + "' is not in the first Omega's rows");
        t.models.push_back(model);
        point.emplace_back();
      }
      if (k != static_cast<double>(point[m].size() + 1))
        bad(line, "branch " + row[static_cast<std::size_t>(branch_col)] + " out of order");
      point[m].push_back(number(row[static_cast<std::size_t>(omega_col)], line));
    }
    if (!t.gyricity.empty()) finish(rows.size());
  }

  // Omega,omega_1..,status (or <model>_omega_k.., <model>_status, ...)
  void read_wide(const std::vector<std::vector<std::string>>& rows, Table& t,
                 const std::string& unit) const {
    const std::vector<std::string>& head = rows.front();
    std::vector<std::size_t> cols;
    for (std::size_t j = 1; j < head.size(); ++j) {
      const std::string& h = head[j];
      if (h.size() < unit.size() || h.compare(h.size() - unit.size(), unit.size(), unit) != 0)
        continue;
      const std::string bare = h.substr(0, h.size() - unit.size());
      const std::size_t at = bare.rfind("omega_");
      if (at == std::string::npos || (at > 0 && bare[at - 1] != '_')) continue;
      const std::string digits = bare.substr(at + 6);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      const std::string model = at == 0 ? "" : bare.substr(0, at - 1);
      const int k = std::stoi(digits);
      if (t.models.empty() || t.models.back() != model) {
        t.models.push_back(model);
        t.branches.push_back(0);
      }
      if (k != t.branches.back() + 1) bad(1, "column " + h + " out of order");
      ++t.branches.back();
      cols.push_back(j);
    }
    if (cols.empty()) bad(1, "no omega_1" + unit + " column: not a CSV of sweep or compare");
    for (std::size_t r = 1; r < rows.size(); ++r) {
      t.gyricity.push_back(number(rows[r][0], r + 1));
      for (std::size_t j : cols) t.omega.push_back(number(rows[r][j], r + 1));
    }
  }

  std::string path_;
};

// Each parameter's value in a meta file (--meta): "parameters": {"H": 1, ...}, and its base.
std::map<std::string, std::string> meta_values(const std::string& path) {
  std::map<std::string, std::string> out;
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return out;
  std::fclose(f);
  const std::string text = read_text_file(path, "plot");
  auto string_after = [&](const std::string& key) {
    const std::size_t at = text.find("\"" + key + "\": \"");
    if (at == std::string::npos) return std::string();
    const std::size_t from = at + key.size() + 5, to = text.find('"', from);
    return to == std::string::npos ? std::string() : text.substr(from, to - from);
  };
  if (!string_after("base").empty()) out["base"] = string_after("base");
  const std::size_t p = text.find("\"parameters\": {");
  if (p == std::string::npos) return out;
  const std::size_t end = text.find('}', p);
  std::size_t i = p + 15;
  while (i < end) {
    const std::size_t k0 = text.find('"', i);
    if (k0 == std::string::npos || k0 >= end) break;
    const std::size_t k1 = text.find('"', k0 + 1);
    const std::size_t colon = text.find(':', k1);
    std::size_t v1 = text.find_first_of(",}", colon);
    if (k1 == std::string::npos || colon == std::string::npos || v1 == std::string::npos) break;
    std::string value = text.substr(colon + 1, v1 - colon - 1);
    value.erase(0, value.find_first_not_of(' '));
    out[text.substr(k0 + 1, k1 - k0 - 1)] = value;
    i = v1 + 1;
  }
  return out;
}

std::string stem(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string meta_path(const std::string& csv) {
  const std::size_t dot = csv.rfind('.'), slash = csv.rfind('/');
  const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (ext ? csv.substr(0, dot) : csv) + ".json";
}

// One label per file: --labels, else the parameters in which the meta files differ, else the
// file names.
std::vector<std::string> file_labels(const Settings& s) {
  const std::size_t n = s.inputs.size();
  if (s.values.count("labels")) {
    std::vector<std::string> l = split_list(s.values["labels"].as<std::string>());
    if (l.size() != n)
      throw UsageError("--labels gives " + std::to_string(l.size()) + " labels for " +
                       std::to_string(n) + " files");
    return l;
  }
  std::vector<std::map<std::string, std::string>> metas;
  for (const std::string& in : s.inputs) metas.push_back(meta_values(meta_path(in)));
  std::vector<std::string> out(n);
  bool all = n > 1;
  for (const auto& m : metas) all = all && !m.empty();
  if (all) {
    for (const auto& [key, value] : metas.front()) {
      bool differs = false;
      for (const auto& m : metas) {
        const auto it = m.find(key);
        differs = differs || it == m.end() || it->second != value;
      }
      if (!differs) continue;
      const ParamOption* o = find_parameter(key);
      for (std::size_t f = 0; f < n; ++f) {
        const auto it = metas[f].find(key);
        if (!out[f].empty()) out[f] += ", ";
        out[f] += key;
        out[f] += " = ";
        out[f] += it == metas[f].end() ? "?" : it->second;
        if (o && std::string(o->unit) != "-") (out[f] += ' ') += o->unit;
      }
    }
  }
  for (std::size_t f = 0; f < n; ++f)
    if (out[f].empty()) out[f] = stem(s.inputs[f]);
  return out;
}

}  // namespace

po::options_description plot_options() {
  po::options_description o = option_group("Overlay");
  o.add_options()("labels", po::value<std::string>()->value_name("A,B,..."),
                  "one label per file for the legend (default: the parameters in which the "
                  "files' meta files differ, else the file names)");
  return o;
}

int run_plot(const Settings& s) {
  std::vector<Table> tables;
  for (const std::string& in : s.inputs) {
    check_distinct(in, "the input", s.plot, "--plot");
    tables.push_back(Reader(in).read());
  }
  const Table& first = tables.front();
  // One Omega axis: every file's points, in rad/s. A file is drawn over its own range, its
  // branches interpolated linearly at the others' points (on its own polyline, so drawn as
  // written).
  std::vector<double> grid;
  for (Table& t : tables) {
    const double per_rad_s = in_units(1, t.units);
    for (std::size_t i = 0; i < t.gyricity.size(); ++i)
      if (i > 0 && !(t.gyricity[i] > t.gyricity[i - 1]))
        throw UsageError("plot: " + t.path + ": Omega does not increase at " +
                         shortest(t.gyricity[i]) + "; not a CSV of sweep or compare");
    for (double& g : t.gyricity) grid.push_back(g /= per_rad_s);  // from here on in rad/s
    for (double& w : t.omega) w /= per_rad_s;
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  const double per_rad_s = in_units(1, first.units);  // drawn in the first file's unit
  if (s.style.inset && !(s.style.inset->omax > grid.front() * per_rad_s &&
                         s.style.inset->omin < grid.back() * per_rad_s))
    throw UsageError("--inset: the window's Omega must lie within the files' (" +
                     shortest(grid.front() * per_rad_s) + " to " +
                     shortest(grid.back() * per_rad_s) + ")");
  const std::vector<std::string> labels = file_labels(s);
  std::vector<Family> families;
  for (std::size_t f = 0; f < tables.size(); ++f)
    for (std::size_t m = 0; m < tables[f].models.size(); ++m) {
      const std::string& model = tables[f].models[m];
      const std::string label = labels[f] + (model.empty() ? "" : " " + model);
      families.push_back({label, tables[f].branches[m], families.size() % 2 == 1, label});
    }
  check_style(s.style, families);
  CommandOutputs out("", s.plot, true);  // no table
  CampbellPlot plot(grid.size(), families);
  plot.set_units(first.units);
  plot.set_style(s.style);
  std::vector<Root<double>> roots;
  std::vector<RootsView> views;
  std::vector<std::size_t> next(tables.size(), 0);  // per file: its first point >= the grid's
  for (const double g : grid) {
    roots.clear();
    views.clear();
    for (std::size_t f = 0; f < tables.size(); ++f) {
      const Table& t = tables[f];
      std::size_t& j = next[f];
      while (j < t.gyricity.size() && t.gyricity[j] < g) ++j;
      const auto columns = static_cast<std::size_t>(t.columns());
      for (std::size_t c = 0; c < columns; ++c) {
        double w = std::numeric_limits<double>::quiet_NaN();  // outside the file's range
        if (j < t.gyricity.size()) {
          const double hi = t.gyricity[j], w_hi = t.omega[j * columns + c];
          if (hi == g) {
            w = w_hi;
          } else if (j > 0) {
            const double lo = t.gyricity[j - 1], w_lo = t.omega[(j - 1) * columns + c];
            w = w_lo + (w_hi - w_lo) * ((g - lo) / (hi - lo));  // NaN when either end is
          }
        }
        Root<double> r;
        r.omega = w;
        r.status = std::isfinite(w) ? Status::ok : Status::failed;
        roots.push_back(r);
      }
    }
    std::size_t at = 0;
    for (const Table& t : tables)
      for (int b : t.branches) {
        views.push_back({roots.data() + at, b, Status::ok});
        at += static_cast<std::size_t>(b);
      }
    plot.add(g, views.data());
  }
  std::string names;
  for (const std::string& in : s.inputs) names += (names.empty() ? "" : ", ") + stem(in);
  std::string desc = "perpgyro " + std::string(version) + " plot";
  for (const std::string& in : s.inputs) desc += " " + in;
  out.commit(plot.svg("Campbell diagram: " + names, desc));
  return exit_ok;
}

}  // namespace perpgyro::cli
