#include "campbell.hpp"

#include <charconv>

namespace perpgyro::cli {

std::vector<double> parse_orders(const std::string& text) {
  constexpr std::size_t max_orders = 100000;
  auto bad = [&](const std::string& why) {
    return UsageError("--orders must be a comma-separated list of numbers > 0 (k of the lines "
                      "omega = k Omega) or ranges FIRST:LAST:STEP" + why + ", got '" + text + "'");
  };
  auto number = [&](const std::string& item) {
    double k = 0;
    const char* end = item.data() + item.size();
    const auto [ptr, ec] = std::from_chars(item.data(), end, k);
    if (item.empty() || ec != std::errc() || ptr != end || !std::isfinite(k) || !(k > 0))
      throw bad("");
    return k;
  };
  std::vector<double> out;
  for (const std::string& item : split_list(text)) {
    const std::vector<std::string> parts = split_list(item, ':');
    if (parts.size() == 1) {
      out.push_back(number(item));
      continue;
    }
    if (parts.size() != 3) throw bad("");
    // a range is a grid: FIRST + i STEP as the decimal it means, none above LAST
    Grid<double> g;
    g.omin = number(parts[0]), g.omax = number(parts[1]), g.step = number(parts[2]);
    if (!(g.omax >= g.omin)) throw bad(" (a range's LAST >= FIRST)");
    if (!((g.omax - g.omin) / g.step < double(max_orders))) throw bad(" (at most 100000 orders)");
    const GridPoints<double> points = g.points();
    for (std::size_t i = 0; i < g.size(); ++i) out.push_back(points.at(i));
    if (out.size() > max_orders) throw bad(" (at most 100000 orders)");
  }
  return out;
}

std::string sensitivity_name(Sensitivity s) {
  const ParamOption* p = sensitivity_parameter(s);
  return p ? p->option : "Omega";
}

namespace {
bool available(Sensitivity s, bool with_mass, Model model) {
  return (with_mass ? has_massive_sensitivity(s) : has_sensitivity(s)) && in_model(s, model);
}
}  // namespace

std::string sensitivity_names(bool with_mass, Model model) {
  std::string list;
  for (int i = 0; i < sensitivity_count; ++i)
    if (available(static_cast<Sensitivity>(i), with_mass, model))
      list += (list.empty() ? "" : "|") + sensitivity_name(static_cast<Sensitivity>(i));
  return list;
}

std::vector<Sensitivity> parse_sensitivities(const std::string& text, bool with_mass,
                                             Model model) {
  std::vector<Sensitivity> out;
  for (const std::string& item : split_list(text)) {
    std::optional<Sensitivity> s;  // by the option's name, as everywhere on the command line
    for (int i = 0; i < sensitivity_count; ++i)
      if (available(static_cast<Sensitivity>(i), with_mass, model) &&
          item == sensitivity_name(static_cast<Sensitivity>(i)))
        s = static_cast<Sensitivity>(i);
    if (!s) {
      bool absent = false;  // a parameter of another model
      for (int i = 0; i < sensitivity_count; ++i)
        absent = absent || (!in_model(static_cast<Sensitivity>(i), model) &&
                            item == sensitivity_name(static_cast<Sensitivity>(i)));
      throw UsageError("--sensitivity must be a comma-separated list of " +
                       sensitivity_names(with_mass, model) +
                       (with_mass ? " with beams with mass" : "") +
                       (model == Model::parallel ? " for --model parallel" : "") + ", got '" +
                       item + "'" +
                       (absent ? " (the parallel gyroscope has no Z-beam and no junction)" : ""));
    }
    out.push_back(*s);
  }
  return out;
}

std::string no_crossing_note(NoCrossing why, int branch, double order, double slope) {
  const std::string head = "note: order " + shortest(order) + ": branch " +
                           std::to_string(branch) + " (nutation) never meets omega = " +
                           shortest(order) + " Omega: ";
  if (why == NoCrossing::nutation_parallel)
    return head + "its slope tends to I1/I0 = " + shortest(slope) +
           ", the line's own, so it meets it only at infinity";
  return head + "its slope tends to I1/I0 = " + shortest(slope) + " > " + shortest(order) +
         ", so it stays above the line";
}

}  // namespace perpgyro::cli
