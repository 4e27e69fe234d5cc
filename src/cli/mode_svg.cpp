#include "mode_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <perpgyro/model/angle.hpp>

#include "csv.hpp"
#include "svg_doc.hpp"

namespace perpgyro::cli {

namespace {

constexpr double pi = 3.14159265358979323846;

using svg::circle;
using svg::line;
using svg::num;
using svg::polyline;
using svg::Anchor;
using svg::text;

std::string header(double w, double h, const std::string& title, const std::string& desc) {
  return svg::open_document({w, h, "sans-serif", 12, "%.1f"}, title, desc) +
         svg::background("white") + text(w / 2, 24, Anchor::middle, title, " font-size=\"15\"");
}

// Orthographic view from azimuth 35° off the +y axis towards +z, 20° above the y-z plane:
// x (the X-beam) is up on the page.
std::array<double, 2> project(double x, double y, double z) {
  const double az = 35 * pi / 180, el = 20 * pi / 180;
  const double right = z * std::cos(az) - y * std::sin(az);
  const double depth = z * std::sin(az) + y * std::cos(az);
  return {right, x * std::cos(el) + depth * std::sin(el)};
}

}  // namespace

namespace {

// The beams' kinematics at x (X-beam, global) and ζ (Z-beam, tip frame), for either kind of mode.
CVector6<double> x_beam_at(const Mode<double>& m, double x) {
  return x_beam_kinematics(m.x_beam, x);
}
CVector6<double> z_beam_at(const Mode<double>& m, double z) { return m.z_beam.kinematics(z); }
CVector6<double> x_beam_at(const MassiveMode<double>& m, double x) { return m.x_kinematics(x); }
CVector6<double> z_beam_at(const MassiveMode<double>& m, double z) { return m.z_kinematics(z); }

// `n` + 1 points along each beam: the massless fields are cubics, a massive mode may have
// several half-waves along a beam.
template <class ModeT>
std::string draw_modes(const Parameters<double>& p, const std::vector<ModeT>& modes,
                       const std::string& title, const std::string& desc, Units units, int n) {
  const int cols = std::min<int>(3, static_cast<int>(modes.size()));
  const int rows = (static_cast<int>(modes.size()) + cols - 1) / cols;
  // the key's lines (11 units high) and the title (15) must fit: a conservative 0.62 em per
  // character; the panels are centred on a canvas widened for them
  static const char* const key[2] = {
      "grey dashed: at rest; blue: X-beam; red: Z-beam; green: tip orbit (dot at phase 0, bar: "
      "sense); orange: spinner. x up, z right and back; the spin axis along the Z-beam.",
      "Deflections scaled so that the largest is 20% of the frame; shown at the phase where the "
      "motion is largest."};
  const double key_width =
      24 + 0.62 * 11 * double(std::max(svg::text_length(key[0]), svg::text_length(key[1])));
  const double pw = 300, ph = 300, h = rows * ph + 70;
  const double w = std::max({cols * pw, key_width, 24 + 0.62 * 15 * double(svg::text_length(title))});
  const double x0 = (w - cols * pw) / 2;
  std::string s = header(w, h, title, desc);
  // the Z-beam along e3 = (−cos α, 0, sin α); its fields and the tip are in the tip frame
  // (rows e1, e2, e3), turned to global components by Rᵀ (docs/equations.md §23.1)
  const Eigen::Matrix3d R = tip_frame(p);  // exact at 90° and 180°
  const double e3[3] = {R(2, 0), R(2, 1), R(2, 2)};
  auto global = [&](const std::complex<double>* q, std::complex<double> phase, int d) {
    // component d of Rᵀ q (q: tip-frame translation)
    return std::real((R(0, d) * q[0] + R(1, d) * q[1] + R(2, d) * q[2]) * phase);
  };
  const double top = std::max(0.0, p.L * e3[0]), right = p.L * e3[2];
  const double size = std::max(p.H + top, right);
  for (std::size_t k = 0; k < modes.size(); ++k) {
    const ModeT& m = modes[k];
    const std::size_t row = k / cols, column = k % cols;
    const double ox = x0 + static_cast<double>(column) * pw;
    const double oy = 40 + static_cast<double>(row) * ph;
    // page position: the frame spans about 70% of the panel
    const double scale = 0.55 * pw / size;
    const auto c0 = project((top - p.H) / 2, 0, right / 2);
    auto page = [&](double x, double y, double z) {
      const auto q = project(x, y, z);
      return std::array<double, 2>{ox + pw / 2 + (q[0] - c0[0]) * scale,
                                   oy + ph / 2 + 10 - (q[1] - c0[1]) * scale};
    };
    s += svg::rect("%.1f", ox + 4, oy + 4, pw - 8, ph - 8, " fill=\"none\" stroke=\"#ccc\"") + "\n";
    std::vector<std::array<double, 2>> rest = {page(-p.H, 0, 0), page(0, 0, 0),
                                               page(p.L * e3[0], 0, p.L * e3[2])};
    s += polyline(rest, "stroke=\"#999\" stroke-width=\"3\" stroke-dasharray=\"6,4\"");
    std::string caption = "branch " + std::to_string(m.branch) + ": " +
                          six_digits(in_units(m.omega, units)) + " " + units_label(units);
    if (!std::isfinite(std::abs(m.junction(0)))) {
      s += text(ox + pw / 2, oy + 22, caption, " text-anchor=\"middle\" font-weight=\"bold\"");
      s += text(ox + pw / 2, oy + 40, std::string("no single mode: ") + to_string(m.status),
                " text-anchor=\"middle\"");
      continue;
    }
    // the largest displacement along the frame drawn as 20% of the frame's size; the phase
    // at which the motion is largest
    double amp = 0, best_phase = 0, best = -1;
    for (int j = 0; j < 36; ++j) {
      const double ph = 2 * pi * j / 36;
      double big = 0;
      for (int i = 0; i <= n; ++i) {
        const auto qx = x_beam_at(m, -p.H * (1 - double(i) / n));
        const auto qz = z_beam_at(m, p.L * i / n);
        for (int d = 0; d < 3; ++d)
          big = std::max({big, std::abs(std::real(qx(d) * std::polar(1.0, ph))),
                          std::abs(std::real(qz(d) * std::polar(1.0, ph)))});
      }
      if (big > best) best = big, best_phase = ph;
      amp = std::max(amp, big);
    }
    const double g = amp > 0 ? 0.2 * size / amp : 0;
    const std::complex<double> e = std::polar(1.0, best_phase);
    std::vector<std::array<double, 2>> xb, zb, orbit;
    for (int i = 0; i <= n; ++i) {
      const double x = -p.H * (1 - double(i) / n), z = p.L * i / n;
      const auto qx = x_beam_at(m, x);
      const auto qz = z_beam_at(m, z);
      xb.push_back(page(x + g * std::real(qx(0) * e), g * std::real(qx(1) * e), g * std::real(qx(2) * e)));
      zb.push_back(page(z * e3[0] + g * global(qz.data(), e, 0), g * global(qz.data(), e, 1),
                        z * e3[2] + g * global(qz.data(), e, 2)));
    }
    s += polyline(xb, "stroke=\"#0072B2\" stroke-width=\"3\"");
    s += polyline(zb, "stroke=\"#D55E00\" stroke-width=\"3\"");
    for (int j = 0; j <= 72; ++j) {
      const std::complex<double> f = std::polar(1.0, 2 * pi * j / 72);
      orbit.push_back(page(p.L * e3[0] + g * global(m.tip.data(), f, 0),
                           g * global(m.tip.data(), f, 1),
                           p.L * e3[2] + g * global(m.tip.data(), f, 2)));
    }
    s += polyline(orbit, "stroke=\"#009E73\" stroke-width=\"1.5\"");
    // sense of the orbit: a dot at phase 0 and one a little later
    const auto a0 = orbit[0], a1 = orbit[4];
    s += circle(a0[0], a0[1], "3", "fill=\"#009E73\"");
    s += line(a0[0], a0[1], a1[0], a1[1], "stroke=\"#009E73\" stroke-width=\"3\"");
    // spinner
    const auto tip = page(p.L * e3[0] + g * global(m.tip.data(), e, 0),
                          g * global(m.tip.data(), e, 1),
                          p.L * e3[2] + g * global(m.tip.data(), e, 2));
    s += circle(tip[0], tip[1], "6", "fill=\"#E69F00\" stroke=\"black\"");
    s += text(ox + pw / 2, oy + 22, caption, " text-anchor=\"middle\" font-weight=\"bold\"");
    char line[160];
    std::snprintf(line, sizeof line, "tip %s (ellipticity %.3g), spin axis %s",
                  to_string(m.whirl), m.tip_orbit.ellipticity, to_string(m.axis_whirl));
    s += text(ox + pw / 2, oy + 40, line, " text-anchor=\"middle\" font-size=\"11\"");
  }
  // legend and axes
  const double ly = h - 22;
  s += text(12, ly, key[0], " font-size=\"11\"");
  s += text(12, ly + 14, key[1], " font-size=\"11\"");
  return s + svg::close_document();
}

}  // namespace

std::string modes_svg(const Parameters<double>& p, const std::vector<Mode<double>>& modes,
                      const std::string& title, const std::string& desc, Units units) {
  return draw_modes(p, modes, title, desc, units, 24);
}

std::string modes_svg(const Parameters<double>& p, const std::vector<MassiveMode<double>>& modes,
                      const std::string& title, const std::string& desc, Units units) {
  return draw_modes(p, modes, title, desc, units, 96);
}

namespace {

// Blue - white - red, v in [-1, 1].
std::string diverging(double v) {
  v = std::clamp(v, -1.0, 1.0);
  const double t = std::abs(v);
  const int hi = 255, lo = static_cast<int>(255 * (1 - t));
  char buf[16];
  if (v >= 0)
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", hi, lo, lo);
  else
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", lo, lo, hi);
  return buf;
}

// The largest deflection over a period on the (nr + 1) x nt polar grid: one colour scale.
double largest_deflection(const PlateField<double>& f, int nr, int nt) {
  const double a = f.shapes.a, R = f.shapes.R;
  double umax = 0;
  for (int i = 0; i <= nr; ++i)
    for (int j = 0; j < nt; ++j)
      umax = std::max(umax, std::abs(f(a + (R - a) * i / nr, 2 * pi * j / nt)));
  return umax > 0 ? umax : 1;
}

// The crest at `phase`, the largest deflection on a grid twice as fine, and whether there is
// one: a standing pattern passes through a flat plate twice a period (at Ω = 0, say), where the
// largest "deflection" is rounding and marks nothing.
// A plate pressed down everywhere has no crest above it, but is not flat.
struct Crest {
  double r, theta;
  bool flat;   // no deflection at all at this phase
  bool found;  // a crest above the plane to mark
};
Crest crest(const PlateField<double>& f, double phase, int nr, int nt, double umax) {
  const double a = f.shapes.a, R = f.shapes.R;
  double best = -1e300, bt = 0, br = a, largest = 0;
  for (int i = 0; i <= 2 * nr; ++i)
    for (int j = 0; j < 2 * nt; ++j) {
      const double r = a + (R - a) * std::pow(double(i) / (2 * nr), 1.5), t = pi * j / nt;
      const double v = f.at_phase(r, t, phase);
      largest = std::max(largest, std::abs(v));
      if (v > best) best = v, bt = t, br = r;
    }
  return {br, bt, !(largest > 1e-9 * umax), best > 1e-9 * umax};
}

// "ωt = 90°", and " (flat)" where the plate is flat at that phase.
std::string phase_label(int k, int frames, bool flat) {
  char lab[64];
  std::snprintf(lab, sizeof lab, "ωt = %d°%s", static_cast<int>(std::lround(360.0 * k / frames)),
                flat ? " (flat)" : "");
  return lab;
}

// The colour scale of the frames, at (x, y): deflection over the largest of all frames, −1 to 1.
std::string colour_bar(double x, double y) {
  constexpr int steps = 31;
  constexpr double width = 186, height = 10;
  std::string s = "<g class=\"colour-bar\">\n";
  for (int i = 0; i < steps; ++i)
    s += svg::rect("%.1f", x + width * i / steps, y, width / steps + 0.3, height,
                   " stroke=\"none\" fill=\"" + diverging(-1 + 2.0 * (i + 0.5) / steps) + "\"");
  s += svg::rect("%.1f", x, y, width, height, " fill=\"none\" stroke=\"black\"");
  s += text(x, y + height + 13, "\u22121", " text-anchor=\"middle\" font-size=\"11\"");
  s += text(x + width / 2, y + height + 13, "0", " text-anchor=\"middle\" font-size=\"11\"");
  s += text(x + width, y + height + 13, "+1", " text-anchor=\"middle\" font-size=\"11\"");
  s += text(x + width + 12, y + height - 1,
            "deflection along +x over the largest of all frames", " font-size=\"11\"");
  return s + "</g>\n";
}

// The plate's rim, the X-beam's base and the Z-beam's direction (towards +z, up on the page,
// foreshortened by sin α; at 180° it points straight at the viewer) on a disc drawn at (cx, cy),
// `sc` page units per metre.
std::string disc_marks(double cx, double cy, double sc, double a, double R, double angle) {
  std::string s = circle(cx, cy, num(sc * R), "fill=\"none\" stroke=\"black\"") +
                  circle(cx, cy, num(std::max(2.0, sc * a)), "fill=\"black\"");
  if (angle == 180) return s + text(cx + 6, cy - 6, "Z-beam (up, +x)", " font-size=\"10\"");
  const double reach = 0.5 * sc * R * detail::sin_cos_degrees(angle).sin;
  return s + line(cx, cy, cx, cy - reach, "stroke=\"#333\" stroke-width=\"2\"") +
         text(cx + 4, cy - reach, "Z-beam", " font-size=\"10\"");
}

std::string travel_text(const PlateField<double>& f) {
  const int sense = f.travel_sense();
  return sense > 0   ? "The crest (ring) travels counterclockwise as seen from above (+x)"
         : sense < 0 ? "The crest (ring) travels clockwise as seen from above (+x)"
                     : "A standing pattern (the tilt orbit is flat)";
}

}  // namespace

std::string plate_svg(const PlateField<double>& f, int frames, const std::string& title,
                      const std::string& desc, double junction_angle) {
  const int cols = std::min(frames, 4), rows = (frames + cols - 1) / cols;
  const double cell = 220, w = std::max(cols * cell, 560.0), h = rows * cell + 140;
  std::string s = header(w, h, title, desc);
  const double a = f.shapes.a, R = f.shapes.R;
  const int nr = 18, nt = 72;
  const double umax = largest_deflection(f, nr, nt);
  // radial cells spaced so that the region near the inclusion, where the field varies fastest,
  // is resolved: r = a + (R − a) ((i / nr)^1.5)
  auto radius = [&](int i) { return a + (R - a) * std::pow(double(i) / nr, 1.5); };
  for (int k = 0; k < frames; ++k) {
    const double phase = 2 * pi * k / frames;
    const int row = k / cols, column = k % cols;
    const double cx = column * cell + cell / 2, cy = 50 + row * cell + cell / 2;
    const double sc = 0.42 * cell / R;
    s += "<g stroke=\"none\">\n";
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < nt; ++j) {
        const double r0 = radius(i), r1 = radius(i + 1);
        const double t0 = 2 * pi * j / nt, t1 = 2 * pi * (j + 1) / nt;
        const double v = f.at_phase(0.5 * (r0 + r1), 0.5 * (t0 + t1), phase) / umax;
        // page: y to the right, z up (viewed from +x, above the plate)
        auto P = [&](double r, double t) {
          return num(cx + sc * r * std::cos(t)) + "," + num(cy - sc * r * std::sin(t));
        };
        s += "<path d=\"M" + P(r0, t0) + "L" + P(r1, t0) + "L" + P(r1, t1) + "L" + P(r0, t1) +
             "Z\" fill=\"" + diverging(v) + "\" stroke=\"" + diverging(v) +
             "\" stroke-width=\"0.3\"/>\n";
      }
    s += "</g>\n";
    s += disc_marks(cx, cy, sc, a, R, junction_angle);
    // the crest: largest deflection at this phase, if the plate is not flat
    const Crest c = crest(f, phase, nr, nt, umax);
    if (c.found)
      s += circle(cx + sc * c.r * std::cos(c.theta), cy - sc * c.r * std::sin(c.theta), "4",
                  "class=\"crest\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"");
    s += text(cx, cy + 0.5 * cell - 8, phase_label(k, frames, c.flat), " text-anchor=\"middle\"");
  }
  s += colour_bar(12, h - 82);
  const std::string travel = travel_text(f);
  s += text(12, h - 40, "Viewed from above (+x): y to the right, z up. Red: deflection along +x, "
                        "blue: along -x; one scale for all frames.", " font-size=\"11\"");
  s += text(12, h - 24, travel + "; black disc: the X-beam's base (radius a_x).", " font-size=\"11\"");
  return s + svg::close_document();
}

namespace {

// diverging() quantised to 15 steps a side, in the short #rgb form.
std::string diverging_short(double v) {
  const int q = static_cast<int>(std::lround(15 * std::clamp(v, -1.0, 1.0)));
  const char lo = "0123456789abcdef"[15 - std::abs(q)];
  return q >= 0 ? std::string{'#', 'f', lo, lo} : std::string{'#', lo, lo, 'f'};
}

std::string discrete_animation(const char* attribute, const std::string& values) {
  return std::string("<animate attributeName=\"") + attribute + "\" values=\"" + values +
         "\" dur=\"3s\" repeatCount=\"indefinite\" calcMode=\"discrete\"/>";
}

}  // namespace

std::string plate_animation_svg(const PlateField<double>& f, int frames, const std::string& title,
                                const std::string& desc,
                               double junction_angle) {
  const double cell = 360, w = 640, h = cell + 170;
  std::string s = header(w, h, title, desc);
  const double a = f.shapes.a, R = f.shapes.R;
  const int nr = 18, nt = 72;
  const double umax = largest_deflection(f, nr, nt);
  auto radius = [&](int i) { return a + (R - a) * std::pow(double(i) / nr, 1.5); };
  const double cx = w / 2, cy = 50 + cell / 2, sc = 0.42 * cell / R;
  auto P = [&](double r, double t) {
    return num(cx + sc * r * std::cos(t)) + "," + num(cy - sc * r * std::sin(t));
  };
  // one fill animation per cell; crisp edges instead of a matching stroke (which would need a
  // second animation) keep the seams between cells from showing
  s += "<g stroke=\"none\" shape-rendering=\"crispEdges\">\n";
  for (int i = 0; i < nr; ++i) {
    const double r0 = radius(i), r1 = radius(i + 1);
    std::vector<std::string> colours(nt);
    for (int j = 0; j < nt; ++j) {
      const double t = 2 * pi * (j + 0.5) / nt;
      for (int k = 0; k < frames; ++k)
        colours[j] += (k ? ";" : "") +
                      diverging_short(f.at_phase(0.5 * (r0 + r1), t, 2 * pi * k / frames) / umax);
    }
    for (int j = 0; j < nt;) {
      int e = j + 1;  // cells j..e-1 share their colours in every frame
      while (e < nt && colours[e] == colours[j]) ++e;
      const double t0 = 2 * pi * j / nt;
      std::string d = "M" + P(r0, t0);
      for (int m = j; m <= e; ++m) d += "L" + P(r1, 2 * pi * m / nt);
      for (int m = e; m > j; --m) d += "L" + P(r0, 2 * pi * m / nt);
      const std::string first = colours[j].substr(0, 4);
      s += "<path d=\"";
      s += d;
      s += "Z\" fill=\"" + first + "\">";
      s += discrete_animation("fill", colours[j]);
      s += "</path>\n";
      j = e;
    }
  }
  s += "</g>\n";
  s += disc_marks(cx, cy, sc, a, R, junction_angle);
  // the crest ring (hidden where the plate is flat) and the phase label, frame by frame
  std::string xs, ys, shown;
  std::vector<Crest> crests;
  for (int k = 0; k < frames; ++k) {
    crests.push_back(crest(f, 2 * pi * k / frames, nr, nt, umax));
    const Crest& c = crests.back();
    xs += (k ? ";" : "") + num(cx + sc * c.r * std::cos(c.theta));
    ys += (k ? ";" : "") + num(cy - sc * c.r * std::sin(c.theta));
    shown += std::string(k ? ";" : "") + (c.found ? "visible" : "hidden");
  }
  s += "<circle class=\"crest\" cx=\"" + xs.substr(0, xs.find(';')) + "\" cy=\"" +
       ys.substr(0, ys.find(';')) + "\" r=\"5\" fill=\"none\" stroke=\"black\" "
       "stroke-width=\"1.5\" visibility=\"" + shown.substr(0, shown.find(';')) + "\">" +
       discrete_animation("cx", xs) + discrete_animation("cy", ys) +
       discrete_animation("visibility", shown) + "</circle>\n";
  for (int k = 0; k < frames; ++k) {
    std::string vis;
    for (int m = 0; m < frames; ++m) vis += std::string(m ? ";" : "") + (m == k ? "visible" : "hidden");
    s += "<text class=\"phase\" x=\"" + num(cx) + "\" y=\"" + num(cy + 0.5 * cell - 4) +
         "\" text-anchor=\"middle\" visibility=\"" + (k == 0 ? "visible" : "hidden") + "\">" +
         svg::escape(phase_label(k, frames, crests[static_cast<std::size_t>(k)].flat)) +
         discrete_animation("visibility", vis) + "</text>\n";
  }
  s += colour_bar(12, h - 96);
  const std::string travel = travel_text(f);
  char per[96];
  std::snprintf(per, sizeof per, "One period in 3 s, %d phases; ", frames);
  s += text(12, h - 56, std::string(per) + "viewed from above (+x): y to the right, z up.",
            " font-size=\"11\"");
  s += text(12, h - 40, "Red: deflection along +x, blue: along -x; black disc: the X-beam's base.",
            " font-size=\"11\"");
  s += text(12, h - 24, travel + ".", " font-size=\"11\"");
  return s + svg::close_document();
}

}  // namespace perpgyro::cli
